import { type Camera, OrthographicCamera, Spherical, Vector3 } from 'three';

import type { ViewName } from '../editor/actions.js';
import type { Keymap } from '../editor/keymap.js';
import { OPENING_VIEW, aimView, createViewCamera } from '../three/viewCamera.js';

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
 * The Maya keymap answers both; the Blender keymap leaves Alt with the buttons to other uses.
 * Front, side and top are orthographic; orbiting from them returns to perspective, as Blender does.
 */
export class CameraNavigator {
  readonly perspective = createViewCamera();
  readonly orthographic = new OrthographicCamera(-1, 1, 1, -1, -1000, 1000);
  view: ViewName = 'perspective';
  /** The keymap in use: the viewport keeps it the session's. */
  keymap: Keymap = 'maya';
  /** The orbit centre; new objects appear here. */
  readonly target = new Vector3(OPENING_VIEW.target.x, OPENING_VIEW.target.y, OPENING_VIEW.target.z);
  private readonly spherical = new Spherical(OPENING_VIEW.radius, OPENING_VIEW.phi, OPENING_VIEW.theta);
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

  /**
   * Frames points (the corners of objects' boxes), looking from where the view looks now: centred on them as the view
   * sees them, and as close as lets every point in, with a margin, whichever of the width and the height binds. (A
   * bounding sphere, or one box around all, would leave a flat or spread-out scene small in the middle.)
   */
  frame(points: readonly Vector3[]): void {
    if (points.length === 0 || !points.every((p) => Number.isFinite(p.x + p.y + p.z))) return;
    // The view's axes: right, up, and back towards the eye.
    const back = new Vector3().setFromSpherical(this.spherical).normalize();
    const right = new Vector3(0, 1, 0).cross(back).normalize();
    const up = back.clone().cross(right);
    const axes = [right, up, back];
    const low = [Infinity, Infinity, Infinity];
    const high = [-Infinity, -Infinity, -Infinity];
    for (const p of points) {
      axes.forEach((axis, i) => {
        const d = p.dot(axis);
        low[i] = Math.min(low[i]!, d);
        high[i] = Math.max(high[i]!, d);
      });
    }
    const centre = axes.map((_, i) => (low[i]! + high[i]!) / 2) as [number, number, number];
    const tanV = Math.tan(((this.perspective.fov / 2) * Math.PI) / 180) * FRAME_FILL;
    const tanH = tanV * this.aspect;
    const perspective = this.view === 'perspective';
    /** Each point in the view's axes, from the centre: right, up, towards the eye. */
    const offsets = () => points.map((p) => axes.map((axis, i) => p.dot(axis) - centre[i]!) as [number, number, number]);
    // A point nearer the eye needs the eye further back in perspective; an orthographic view only widens.
    // (Reduced, not spread into Math.max: 20,000 objects have 160,000 corners.)
    const distanceNeeded = () => offsets().reduce((d, [x, y, z]) => Math.max(d, Math.max(Math.abs(x) / tanH, Math.abs(y) / tanV) + (perspective ? z : 0)), 0);
    // In perspective nearer points look larger, so the middle of the points as seen is not the middle of their
    // extent: a few steps move the centre across, by the middle of where they are seen, until they sit evenly.
    for (let step = 0; perspective && step < 4; step++) {
      const distance = distanceNeeded();
      const seen = offsets().map(([x, y, z]) => [x / Math.max(distance - z, 1e-6), y / Math.max(distance - z, 1e-6)] as const);
      const middle = (values: number[]) => (values.reduce((a, b) => Math.min(a, b)) + values.reduce((a, b) => Math.max(a, b))) / 2;
      centre[0] += middle(seen.map(([x]) => x)) * distance;
      centre[1] += middle(seen.map(([, y]) => y)) * distance;
    }
    const distance = distanceNeeded();
    this.target.set(0, 0, 0);
    axes.forEach((axis, i) => this.target.addScaledVector(axis, centre[i]!));
    this.spherical.radius = clamp(distance, MIN_FRAMED_DISTANCE, 1500);
    this.update();
  }

  private readonly onPointerDown = (event: PointerEvent): void => {
    const mode = navigationMode(event, this.keymap);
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
    for (const camera of [this.perspective, this.orthographic]) aimView(camera, this.target, this.spherical);
    this.perspective.aspect = this.aspect;
    this.perspective.updateProjectionMatrix();
    const h = this.worldHeight() / 2;
    Object.assign(this.orthographic, { left: -h * this.aspect, right: h * this.aspect, top: h, bottom: -h });
    this.orthographic.updateProjectionMatrix();
    this.onChange();
  }
}

/** How much of the view's height (or width) a framed box fills. */
const FRAME_FILL = 0.9;
/** The closest a framed view comes: a point or a tiny object is not shown from inside it. */
const MIN_FRAMED_DISTANCE = 1;

function navigationMode(e: PointerEvent, keymap: Keymap): 'orbit' | 'pan' | 'dolly' | null {
  if (e.altKey && keymap === 'maya') return e.button === 0 ? 'orbit' : e.button === 1 ? 'pan' : e.button === 2 ? 'dolly' : null;
  if (e.button === 1) return e.shiftKey ? 'pan' : e.ctrlKey ? 'dolly' : 'orbit';
  return null;
}

function clamp(x: number, lo: number, hi: number): number {
  return Math.min(hi, Math.max(lo, x));
}
