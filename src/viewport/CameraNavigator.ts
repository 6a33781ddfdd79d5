import { type Camera, OrthographicCamera, PerspectiveCamera, Sphere, Spherical, Vector3 } from 'three';

import type { ViewName } from '../editor/actions.js';

/**
 * What Blender's viewport calls each view in its corner: the front, side and top views are orthographic, and the
 * side one looks from the right (+X), as Blender's numpad 3 does.
 */
export const VIEW_LABELS: Record<ViewName, string> = {
  perspective: 'User Perspective',
  front: 'Front Orthographic',
  side: 'Right Orthographic',
  top: 'Top Orthographic',
};

/**
 * The viewport's own camera and how the mouse moves it, in both schemes animators know:
 * Maya: Alt+left orbit, Alt+middle pan, Alt+right or wheel dolly.
 * Blender: middle orbit, Shift+middle pan, Ctrl+middle or wheel zoom.
 * Front, side and top are orthographic; orbiting from them returns to perspective, as Blender does.
 */
export class CameraNavigator {
  readonly perspective = new PerspectiveCamera(40, 1, 0.05, 2000);
  readonly orthographic = new OrthographicCamera(-1, 1, 1, -1, -1000, 1000);
  view: ViewName = 'perspective';
  /** The orbit centre; new objects appear here. */
  readonly target = new Vector3(0, 1, 0);
  private readonly spherical = new Spherical(16, 1.15, 0.5);
  private aspect = 1;
  private drag: { mode: 'orbit' | 'pan' | 'dolly'; x: number; y: number } | null = null;

  constructor(
    private readonly element: HTMLElement,
    private readonly onChange: () => void,
  ) {
    element.addEventListener('pointerdown', this.onPointerDown);
    element.addEventListener('wheel', this.onWheel, { passive: false });
    element.addEventListener('contextmenu', (e) => e.preventDefault());
    this.update();
  }

  get camera(): Camera {
    return this.view === 'perspective' ? this.perspective : this.orthographic;
  }

  /** True while the pointer drives the camera (so clicks are not picks). */
  get navigating(): boolean {
    return this.drag !== null;
  }

  setAspect(aspect: number): void {
    this.aspect = aspect;
    this.update();
  }

  setView(view: ViewName): void {
    this.view = view;
    if (view === 'front') this.spherical.set(this.spherical.radius, Math.PI / 2, 0);
    if (view === 'side') this.spherical.set(this.spherical.radius, Math.PI / 2, Math.PI / 2);
    if (view === 'top') this.spherical.set(this.spherical.radius, 1e-4, 0);
    this.update();
  }

  /** Centres the view on a sphere and backs off until it fits. */
  frame(bounds: Sphere): void {
    if (bounds.isEmpty() || !Number.isFinite(bounds.radius)) return;
    this.target.copy(bounds.center);
    const radius = Math.max(bounds.radius, 0.5);
    this.spherical.radius = radius / Math.sin(((this.perspective.fov / 2) * Math.PI) / 180) * 1.15;
    this.update();
  }

  private readonly onPointerDown = (event: PointerEvent): void => {
    const mode = navigationMode(event);
    if (!mode) return;
    event.preventDefault();
    event.stopImmediatePropagation();
    this.drag = { mode, x: event.clientX, y: event.clientY };
    this.element.setPointerCapture(event.pointerId);
    const move = (e: PointerEvent) => this.onPointerMove(e);
    const up = (e: PointerEvent) => {
      this.drag = null;
      this.element.releasePointerCapture(e.pointerId);
      this.element.removeEventListener('pointermove', move);
      this.element.removeEventListener('pointerup', up);
    };
    this.element.addEventListener('pointermove', move);
    this.element.addEventListener('pointerup', up);
  };

  private onPointerMove(event: PointerEvent): void {
    const drag = this.drag;
    if (!drag) return;
    const dx = event.clientX - drag.x;
    const dy = event.clientY - drag.y;
    drag.x = event.clientX;
    drag.y = event.clientY;
    const height = this.element.clientHeight || 1;
    if (drag.mode === 'orbit') {
      this.view = 'perspective';
      this.spherical.theta -= (dx / height) * Math.PI * 1.5;
      this.spherical.phi = clamp(this.spherical.phi - (dy / height) * Math.PI * 1.5, 1e-3, Math.PI - 1e-3);
    } else if (drag.mode === 'pan') {
      const worldPerPixel = this.worldHeight() / height;
      const right = new Vector3().setFromMatrixColumn(this.camera.matrix, 0);
      const up = new Vector3().setFromMatrixColumn(this.camera.matrix, 1);
      this.target.addScaledVector(right, -dx * worldPerPixel).addScaledVector(up, dy * worldPerPixel);
    } else {
      this.dolly(Math.exp((dx - dy) * 0.01));
    }
    this.update();
  }

  private readonly onWheel = (event: WheelEvent): void => {
    event.preventDefault();
    this.dolly(Math.exp(event.deltaY * 0.001));
    this.update();
  };

  private dolly(factor: number): void {
    this.spherical.radius = clamp(this.spherical.radius * factor, 0.2, 1500);
  }

  private worldHeight(): number {
    return 2 * this.spherical.radius * Math.tan(((this.perspective.fov / 2) * Math.PI) / 180);
  }

  private update(): void {
    const offset = new Vector3().setFromSpherical(this.spherical);
    for (const camera of [this.perspective, this.orthographic]) {
      camera.position.copy(this.target).add(offset);
      camera.up.set(0, 1, 0);
      camera.lookAt(this.target);
      camera.updateMatrixWorld();
    }
    this.perspective.aspect = this.aspect;
    this.perspective.updateProjectionMatrix();
    const h = this.worldHeight() / 2;
    Object.assign(this.orthographic, { left: -h * this.aspect, right: h * this.aspect, top: h, bottom: -h });
    this.orthographic.updateProjectionMatrix();
    this.onChange();
  }
}

function navigationMode(e: PointerEvent): 'orbit' | 'pan' | 'dolly' | null {
  if (e.altKey) return e.button === 0 ? 'orbit' : e.button === 1 ? 'pan' : e.button === 2 ? 'dolly' : null;
  if (e.button === 1) return e.shiftKey ? 'pan' : e.ctrlKey ? 'dolly' : 'orbit';
  return null;
}

function clamp(x: number, lo: number, hi: number): number {
  return Math.min(hi, Math.max(lo, x));
}
