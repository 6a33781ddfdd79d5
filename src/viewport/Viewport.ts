import { type Camera, Mesh, Raycaster, Box3, Vector2, Vector3, WebGLRenderer } from 'three';
import type { Vec3 } from '../core/types.js';
import type { EditorSession } from '../editor/EditorSession.js';
import type { ViewControls, ViewName } from '../editor/actions.js';
import type { ModalTransform } from './ModalTransform.js';
import type { TransformKind } from '../editor/TransformInput.js';
import { CameraNavigator, VIEW_LABELS } from './CameraNavigator.js';
import { MotionPathKeys } from './MotionPathKeys.js';
import { PathEditView } from './PathEditView.js';
import { PathPointsTransform } from './PathPointsTransform.js';
import { Manipulator } from './Manipulator.js';
import { ObjectTransform } from './ObjectTransform.js';
import { canTransform } from './poseEdits.js';
import { SessionScene } from './SessionScene.js';
import { LensCamera } from '../three/LensCamera.js';
import { BACKGROUND, enableShadows } from '../three/stage.js';

/** Pixels a press may wander and still be a click (a pick, or the right button's menu). */
const CLICK_SLOP = 4;

/** Milliseconds of the last frame's work, for the benchmark and the curious. */
export interface FrameTiming {
  /** Evaluator plus writing the values into the three.js objects. */
  update: number;
  render: number;
}

/**
 * The 3D view of the session's scene, with its helpers, that the animator navigates, picks in and manipulates.
 * Each frame takes every value from the core's Evaluator in one call and writes it into the three.js objects; React
 * is not involved per frame. Renders on demand (a change, a frame, a drag).
 */
export class Viewport extends SessionScene implements ViewControls {
  readonly renderer: WebGLRenderer;
  readonly navigator: CameraNavigator;
  readonly manipulator: Manipulator;
  /** A path's points and handles while it is edited (Tab). */
  readonly pathEdit: PathEditView;
  /** Keys dragged in space on the motion paths. */
  readonly motionPathKeys: MotionPathKeys;
  readonly timing: FrameTiming = { update: 0, render: 0 };
  /** A scene camera to look through, or null for the viewport's own camera. */
  lookThrough: number | null = null;
  /**
   * Hears a click of the right button (without Alt, not during a drag or a navigation): on an object (its id) or on
   * empty space (null), at client pixels. The editor opens its context menu there.
   */
  onContextMenu: ((objectId: number | null, clientX: number, clientY: number) => void) | null = null;
  /** The view through the scene camera looked through, at the viewport's aspect. */
  private readonly sceneCamera = new LensCamera();
  private renderQueued = false;
  private readonly unsubscribe: (() => void)[] = [];
  private readonly viewListeners = new Set<() => void>();
  private readonly resizeObserver: ResizeObserver;

  constructor(
    readonly container: HTMLElement,
    session: EditorSession,
  ) {
    super(session, true);
    this.renderer = new WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.renderer.domElement.setAttribute('aria-label', '3D viewport');
    this.renderer.domElement.setAttribute('role', 'img');
    this.renderer.domElement.tabIndex = 0;
    container.appendChild(this.renderer.domElement);
    this.navigator = new CameraNavigator(this.renderer.domElement, () => {
      this.requestRender();
      // Orbiting from the front, side or top view turns it into a perspective one.
      this.viewChanged();
    });
    this.manipulator = new Manipulator(this.navigator.camera, this.renderer.domElement, this.scene3d, session, this.nodes, () => this.requestRender());
    this.pathEdit = new PathEditView(session, this.nodes, this.renderer.domElement, () => this.activeCamera, () => this.requestRender());
    this.motionPathKeys = new MotionPathKeys(session, this.renderer.domElement, () => this.activeCamera, () => this.requestRender());
    this.listenForPicks();
    this.listenForFrameSteps();
    this.unsubscribe.push(
      session.subscribe(() => this.sync()),
      session.subscribeFrame(() => this.requestRender()),
    );
    this.resizeObserver = new ResizeObserver(() => this.resize());
    this.resizeObserver.observe(container);
    this.resize();
    this.sync();
  }

  override dispose(): void {
    this.unsubscribe.forEach((u) => u());
    this.resizeObserver.disconnect();
    this.pathEdit.dispose();
    this.motionPathKeys.dispose();
    super.dispose();
    this.renderer.dispose();
    this.renderer.domElement.remove();
  }

  get focus(): Vec3 {
    const { x, y, z } = this.navigator.target;
    return { x, y, z };
  }

  /** Width over height of the view. */
  get aspect(): number {
    return (this.container.clientWidth || 1) / (this.container.clientHeight || 1);
  }

  get activeCamera(): Camera {
    return this.lookThrough !== null && this.nodes.has(this.lookThrough) ? this.sceneCamera : this.navigator.camera;
  }

  /** What the view shows, named as Blender's viewport names it: the camera looked through, or "Front Orthographic"… */
  get viewLabel(): string {
    const camera = this.lookThrough === null ? undefined : this.session.scene.object(this.lookThrough);
    return camera ? camera.name : VIEW_LABELS[this.navigator.view];
  }

  /** Calls `listener` when the view may have changed: another view, another camera, the camera renamed. */
  subscribeView(listener: () => void): () => void {
    this.viewListeners.add(listener);
    return () => this.viewListeners.delete(listener);
  }

  setView(view: ViewName): void {
    this.lookThrough = null;
    this.navigator.setView(view);
    this.manipulator.setCamera(this.navigator.camera);
    this.viewChanged();
  }

  setLookThrough(cameraId: number | null): void {
    this.lookThrough = cameraId;
    this.requestRender();
    this.viewChanged();
  }

  /**
   * Starts a move, rotation or scale of the selected visible objects that follows the pointer from a client
   * position (Blender's G, R, S), or in a path's edit mode of its selected points and handles; null when none can be
   * transformed so (a locator neither turns nor scales, a camera aimed at a target does not turn, no point is
   * selected) or another drag is in progress (of a manipulator, of keys).
   */
  beginTransform(how: TransformKind, clientX: number, clientY: number): ModalTransform | null {
    if (this.session.history.dragging) return null;
    const path = this.session.pathEditing.path;
    if (path !== null) {
      // In a path's edit mode its selected points and handles, never the objects.
      const view = this.nodes.get(path.id);
      const move = view === undefined ? null : this.session.pathEditing.beginMove();
      if (move === null) return null;
      return new PathPointsTransform(how, move, view!.root.matrixWorld.clone(), this.activeCamera, this.renderer.domElement, clientX, clientY);
    }
    // Objects made in this very task (a duplicate-move's copies) have no views until the session's change reaches
    // the views at its end: made now.
    this.sync();
    const ids = this.session
      .selectedObjects()
      .filter((o) => o.visible && this.nodes.has(o.id) && canTransform(o, how))
      .map((o) => o.id);
    if (ids.length === 0) return null;
    return new ObjectTransform(how, this.session, this.nodes, ids, this.activeCamera, this.renderer.domElement, clientX, clientY);
  }

  private viewChanged(): void {
    for (const listener of this.viewListeners) listener();
  }

  /** Frames the selected objects, or all when none is selected or `all` is set: each object's box fills the view. */
  frameObjects(all: boolean): void {
    // Where the objects are now, not at the last frame drawn: an edit just made (a field's Enter) is drawn at the
    // next animation frame, which a key pressed at once comes before.
    this.sync();
    this.pose(this.session.frame);
    const ids = all || this.session.selection.all.length === 0 ? [...this.nodes.keys()] : this.session.selection.all;
    const corners: Vector3[] = [];
    for (const id of ids) {
      const view = this.nodes.get(id);
      if (!view?.root.visible) continue;
      const { min, max } = new Box3().setFromObject(view.root);
      if (min.x > max.x) continue;
      for (let i = 0; i < 8; i++) corners.push(new Vector3(i & 1 ? max.x : min.x, i & 2 ? max.y : min.y, i & 4 ? max.z : min.z));
    }
    this.navigator.frame(corners);
  }

  requestRender(): void {
    if (this.renderQueued) return;
    this.renderQueued = true;
    requestAnimationFrame(() => {
      this.renderQueued = false;
      this.renderNow();
    });
  }

  /** Brings the scene to the current frame and draws it. */
  renderNow(): void {
    const t0 = performance.now();
    this.pose(this.session.frame);
    if (this.lookThrough !== null) this.placeSceneCamera(this.lookThrough, this.sceneCamera);
    const t1 = performance.now();
    this.manipulator.sync();
    this.draw(this.renderer, this.activeCamera, BACKGROUND);
    const t2 = performance.now();
    this.timing.update = t1 - t0;
    this.timing.render = t2 - t1;
  }

  /**
   * A picture of the session's scene for stills (frames, video) of its own, as the render settings say, apart from
   * this view, which a still then leaves as it was; without a scene camera it looks through this view's. The
   * caller disposes it.
   */
  createStillScene(): SessionScene {
    const still = new SessionScene(this.session, this.scene.render.helpers);
    still.viewCamera = this.navigator.perspective;
    return still;
  }

  /** Makes the three.js scene match the session's objects and their properties. */
  override sync(): void {
    this.navigator.keymap = this.session.keymap;
    super.sync();
    // A deleted camera cannot be looked through: back to the viewport's own camera.
    if (this.lookThrough !== null && !this.nodes.has(this.lookThrough)) this.lookThrough = null;
    this.showShadows(this.scene.render.shadows);
    // At once, not at the next frame: a click right after a selection change must meet the right handles.
    this.manipulator.sync();
    this.pathEdit.sync();
    this.requestRender();
    // The camera looked through may have been renamed or deleted.
    this.viewChanged();
  }

  /** The viewport shows shadows as the renders do. Shaders are built for one or the other, so a change rebuilds them. */
  private showShadows(on: boolean): void {
    if (this.renderer.shadowMap.enabled === on) return;
    enableShadows(this.renderer, on);
    this.scene3d.traverse((o) => {
      if (o instanceof Mesh) for (const material of [o.material].flat()) material.needsUpdate = true;
    });
  }

  private listenForPicks(): void {
    const element = this.renderer.domElement;
    let down: { x: number; y: number } | null = null;
    // The right button's menu: a press alone (a second button during a drag comes as a move, never as a press).
    let menuDown: { x: number; y: number } | null = null;
    element.addEventListener('pointerdown', (e) => {
      const free = !e.altKey && !this.navigator.navigating;
      down = e.button === 0 && free && !this.manipulator.dragging ? { x: e.clientX, y: e.clientY } : null;
      // Over a handle the right button still opens the menu, as anywhere in Blender: only a drag under way stops it.
      menuDown = e.button === 2 && e.buttons === 2 && free && !this.manipulator.grabbing ? { x: e.clientX, y: e.clientY } : null;
    });
    element.addEventListener('pointermove', (e) => {
      // Another button joined the press (a chord): it is not a click of the right button any more.
      if (menuDown && e.buttons !== 2) menuDown = null;
    });
    element.addEventListener('pointerup', (e) => {
      const press = menuDown;
      menuDown = null;
      if (e.button !== 2 || !press || Math.hypot(e.clientX - press.x, e.clientY - press.y) > CLICK_SLOP) return;
      if (this.manipulator.grabbing || this.navigator.navigating) return;
      this.onContextMenu?.(this.pick(e.clientX, e.clientY), e.clientX, e.clientY);
    });
    element.addEventListener('pointerup', (e) => {
      if (e.button !== 0 || !down || Math.hypot(e.clientX - down.x, e.clientY - down.y) > CLICK_SLOP || this.navigator.navigating) return;
      down = null;
      const id = this.pick(e.clientX, e.clientY);
      if (e.shiftKey) {
        if (id !== null) this.session.select([id], 'toggle');
      } else {
        this.session.select(id === null ? [] : [id], 'replace');
      }
    });
  }

  /** Blender's Alt+wheel steps frames (down: the next); it comes before the wheel's zoom. */
  private listenForFrameSteps(): void {
    const stepFrames = (e: WheelEvent) => {
      if (this.session.keymap !== 'blender' || !e.altKey || e.deltaY === 0) return;
      e.preventDefault();
      e.stopImmediatePropagation();
      this.session.stepFrame(e.deltaY > 0 ? 1 : -1);
    };
    this.renderer.domElement.addEventListener('wheel', stepFrames, { capture: true, passive: false });
  }

  /** The id of the nearest visible object under a client position, or null. */
  pick(clientX: number, clientY: number): number | null {
    const rect = this.renderer.domElement.getBoundingClientRect();
    const pointer = new Vector2(((clientX - rect.left) / rect.width) * 2 - 1, -((clientY - rect.top) / rect.height) * 2 + 1);
    const raycaster = new Raycaster();
    raycaster.params.Line = { threshold: 0.1 };
    raycaster.setFromCamera(pointer, this.activeCamera);
    const candidates = [...this.nodes.values()].filter((v) => v.root.visible).flatMap((v) => v.pickables);
    const hit = raycaster.intersectObjects(candidates, false)[0];
    return hit ? (hit.object.userData.objectId as number) : null;
  }

  /** Where an object's pivot is drawn, in client pixels (for scripts, tests and tooltips). */
  screenPosition(id: number): { x: number; y: number } | null {
    const view = this.nodes.get(id);
    return view ? this.project(view.pivotWorld()) : null;
  }

  /** Where to grab a manipulator handle ('X', 'Y', 'Z', 'XY', …), in client pixels; null when none is shown. */
  handleScreenPosition(axis: string): { x: number; y: number } | null {
    this.renderNow();
    const centre = this.manipulator.handleCentre(axis);
    return centre ? this.project(centre) : null;
  }

  private project(world: Vector3): { x: number; y: number } {
    const p = world.clone().project(this.activeCamera);
    const rect = this.renderer.domElement.getBoundingClientRect();
    return { x: rect.left + ((p.x + 1) / 2) * rect.width, y: rect.top + ((1 - p.y) / 2) * rect.height };
  }

  private resize(): void {
    const width = this.container.clientWidth || 1;
    const height = this.container.clientHeight || 1;
    this.renderer.setSize(width, height, false);
    this.renderer.domElement.style.width = '100%';
    this.renderer.domElement.style.height = '100%';
    this.navigator.setAspect(width / height);
    this.sceneCamera.aspect = width / height;
    this.sceneCamera.updateProjectionMatrix();
    this.requestRender();
  }
}
