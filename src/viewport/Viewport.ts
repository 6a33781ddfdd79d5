import {
  AxesHelper,
  BufferGeometry,
  type Camera,
  Color,
  GridHelper,
  Line,
  LineBasicMaterial,
  Mesh,
  type PerspectiveCamera,
  Raycaster,
  Scene as ThreeScene,
  Box3,
  Vector2,
  Vector3,
  WebGLRenderer,
} from 'three';
import { kind } from '../core/kinds.js';
import type { Scene } from '../core/Scene.js';
import type { Vec3 } from '../core/types.js';
import type { EditorSession } from '../editor/EditorSession.js';
import type { ViewControls, ViewName } from '../editor/actions.js';
import type { TransformKind } from '../editor/TransformInput.js';
import { CameraNavigator, VIEW_LABELS } from './CameraNavigator.js';
import { Manipulator } from './Manipulator.js';
import { MotionPathView } from './MotionPathView.js';
import { ObjectTransform } from './ObjectTransform.js';
import { ObjectView } from './ObjectView.js';
import { canTransform } from './poseEdits.js';
import { LensCamera } from '../three/LensCamera.js';
import { poseNodes } from '../three/ObjectNode.js';
import { BACKGROUND, backgroundColor, createLights, enableShadows, fitShadows, hasSceneLights, lightStage } from '../three/stage.js';

/** Pixels a press may wander and still be a click (a pick, or the right button's menu). */
const CLICK_SLOP = 4;

/** Scratch for the target lines, drawn every frame. */
const EYE = new Vector3();
const AT = new Vector3();

/** Milliseconds of the last frame's work, for the benchmark and the curious. */
export interface FrameTiming {
  /** Evaluator plus writing the values into the three.js objects. */
  update: number;
  render: number;
}

/**
 * The 3D view of the session's scene. Each frame takes every value from the core's Evaluator in one call and writes
 * it into the three.js objects; React is not involved per frame. Renders on demand (a change, a frame, a drag).
 */
export class Viewport implements ViewControls {
  readonly renderer: WebGLRenderer;
  readonly scene3d = new ThreeScene();
  readonly views = new Map<number, ObjectView>();
  readonly navigator: CameraNavigator;
  readonly manipulator: Manipulator;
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
  private readonly motionPaths = new MotionPathView();
  private readonly lights = createLights();
  /** The render settings' background, behind stills only. */
  private readonly stillBackground = new Color();
  private grid!: GridHelper;
  private axes!: AxesHelper;
  private readonly targetLines = new Map<number, Line>();
  private values = new Float64Array(0);
  private matrices = new Float64Array(0);
  private boundScene: Scene | null = null;
  private renderQueued = false;
  private readonly unsubscribe: (() => void)[] = [];
  private readonly viewListeners = new Set<() => void>();
  private readonly resizeObserver: ResizeObserver;

  constructor(
    readonly container: HTMLElement,
    private readonly session: EditorSession,
  ) {
    this.renderer = new WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.renderer.domElement.setAttribute('aria-label', '3D viewport');
    this.renderer.domElement.setAttribute('role', 'img');
    this.renderer.domElement.tabIndex = 0;
    container.appendChild(this.renderer.domElement);
    this.scene3d.background = BACKGROUND;
    this.addStage();
    this.navigator = new CameraNavigator(this.renderer.domElement, () => {
      this.requestRender();
      // Orbiting from the front, side or top view turns it into a perspective one.
      this.viewChanged();
    });
    this.manipulator = new Manipulator(this.navigator.camera, this.renderer.domElement, this.scene3d, session, this.views, () => this.requestRender());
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

  dispose(): void {
    this.unsubscribe.forEach((u) => u());
    this.resizeObserver.disconnect();
    this.motionPaths.dispose();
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
    return this.lookThrough !== null && this.views.has(this.lookThrough) ? this.sceneCamera : this.navigator.camera;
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
   * position (Blender's G, R, S); null when none can be transformed so (a locator neither turns nor scales, a camera
   * aimed at a target does not turn) or another drag is in progress (of a manipulator, of keys).
   */
  beginTransform(how: TransformKind, clientX: number, clientY: number): ObjectTransform | null {
    if (this.session.history.dragging) return null;
    // Objects made in this very task (a duplicate-move's copies) have no views until the session's change reaches
    // the views at its end: made now.
    this.sync();
    const ids = this.session
      .selectedObjects()
      .filter((o) => o.visible && this.views.has(o.id) && canTransform(o, how))
      .map((o) => o.id);
    if (ids.length === 0) return null;
    return new ObjectTransform(how, this.session, this.views, ids, this.activeCamera, this.renderer.domElement, clientX, clientY);
  }

  private viewChanged(): void {
    for (const listener of this.viewListeners) listener();
  }

  /** Frames the selected objects, or all when none is selected or `all` is set: each object's box fills the view. */
  frameObjects(all: boolean): void {
    const ids = all || this.session.selection.all.length === 0 ? [...this.views.keys()] : this.session.selection.all;
    const corners: Vector3[] = [];
    for (const id of ids) {
      const view = this.views.get(id);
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
    this.applyFrame(this.session.frame);
    const t1 = performance.now();
    this.motionPaths.update(this.session.motionPaths.paths(), this.session.frame);
    this.manipulator.sync();
    if (this.renderer.shadowMap.enabled) fitShadows(this.lights, this.scene3d);
    this.renderer.render(this.scene3d, this.activeCamera);
    const t2 = performance.now();
    this.timing.update = t1 - t0;
    this.timing.render = t2 - t1;
  }

  /**
   * A renderer for stills (frames, video), separate from the one on screen, with the scene's render settings for
   * antialiasing and shadows; the caller disposes it.
   */
  createStillRenderer(width: number, height: number): WebGLRenderer {
    const { antialias, shadows } = this.session.scene.render;
    const renderer = new WebGLRenderer({ antialias, preserveDrawingBuffer: true });
    renderer.setPixelRatio(1);
    renderer.setSize(width, height, false);
    enableShadows(renderer, shadows);
    return renderer;
  }

  /**
   * Renders `frame` with `renderer`, from a scene camera or the current view, as a picture: on the render settings'
   * background, and without the editor's helpers and selection unless the settings show helpers.
   */
  renderStill(renderer: WebGLRenderer, frame: number, cameraId: number | null): void {
    const settings = this.session.scene.render;
    const { width, height } = renderer.domElement;
    this.applyFrame(frame);
    let camera: PerspectiveCamera = this.navigator.perspective.clone();
    if (cameraId !== null) {
      const through = this.sceneCamera.clone();
      this.placeSceneCamera(cameraId, through);
      camera = through;
    }
    // A lens camera's field of view follows its lens at the picture's aspect.
    camera.aspect = width / height;
    camera.updateProjectionMatrix();
    const helper = this.manipulator.controls.getHelper();
    helper.visible = false;
    const selected = this.session.selection.all;
    const highlight = (on: boolean) => {
      for (const id of selected) this.views.get(id)?.updateProperties(this.session.scene.requireObject(id), on);
    };
    if (!settings.helpers) {
      highlight(false);
      this.showHelpers(false);
    }
    this.scene3d.background = backgroundColor(settings.background, this.stillBackground);
    if (renderer.shadowMap.enabled) fitShadows(this.lights, this.scene3d);
    renderer.render(this.scene3d, camera);
    this.scene3d.background = BACKGROUND;
    this.showHelpers(true);
    highlight(true);
    helper.visible = true;
    this.applyFrame(this.session.frame);
    this.requestRender();
  }

  /** Evaluates every channel at `frame` and poses the three.js objects from the world pose of those values. */
  applyFrame(frame: number): void {
    const evaluator = this.session.evaluator;
    const objects = this.session.scene.objects;
    if (this.values.length !== evaluator.outputLength) this.values = new Float64Array(evaluator.outputLength);
    if (this.matrices.length !== objects.length * 16) this.matrices = new Float64Array(objects.length * 16);
    const values = this.values;
    evaluator.evaluate(frame, values);
    if (frame === this.session.frame) this.session.applyOverrides(values);
    poseNodes(objects, values, evaluator.objectOffsets, this.matrices, (id) => this.views.get(id));
    this.drawTargetLines();
  }

  /** Makes the three.js scene match the session's objects and their properties. */
  private sync(): void {
    this.navigator.keymap = this.session.keymap;
    const scene = this.session.scene;
    if (scene !== this.boundScene) {
      for (const view of this.views.values()) this.removeView(view);
      this.boundScene = scene;
    }
    const present = new Set(scene.objects.map((o) => o.id));
    for (const view of [...this.views.values()]) if (!present.has(view.id)) this.removeView(view);
    // A deleted camera cannot be looked through: back to the viewport's own camera.
    if (this.lookThrough !== null && !present.has(this.lookThrough)) this.lookThrough = null;
    for (const object of scene.objects) {
      let view = this.views.get(object.id);
      if (!view) {
        view = new ObjectView(object.id, object.type);
        this.views.set(object.id, view);
        this.scene3d.add(view.root);
      }
      view.updateProperties(object, this.session.selection.has(object.id));
      if (kind(object.type).aims) this.ensureTargetLine(object.id);
    }
    for (const [id, line] of this.targetLines) {
      if (!present.has(id)) {
        this.scene3d.remove(line);
        line.geometry.dispose();
        this.targetLines.delete(id);
      }
    }
    this.showShadows(scene.render.shadows);
    lightStage(this.lights, hasSceneLights(scene));
    // At once, not at the next frame: a click right after a selection change must meet the right handles.
    this.manipulator.sync();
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

  private removeView(view: ObjectView): void {
    this.scene3d.remove(view.root);
    view.dispose();
    this.views.delete(view.id);
  }

  private ensureTargetLine(id: number): void {
    if (this.targetLines.has(id)) return;
    const line = new Line(new BufferGeometry().setFromPoints([new Vector3(), new Vector3()]), new LineBasicMaterial({ color: 0x9aa0a6 }));
    line.frustumCulled = false;
    this.targetLines.set(id, line);
    this.scene3d.add(line);
  }

  /** Draws the line from every camera to its target: pivot to pivot, where the world pose aims it. */
  private drawTargetLines(): void {
    for (const object of this.session.scene.objects) {
      if (!kind(object.type).aims) continue;
      const view = this.views.get(object.id);
      const target = object.target === null ? undefined : this.views.get(object.target);
      const line = this.targetLines.get(object.id);
      if (!view || !line) continue;
      line.visible = !!target && object.visible;
      if (!target) continue;
      const eye = view.pivotWorld(EYE);
      const at = target.pivotWorld(AT);
      line.geometry.attributes.position!.setXYZ(0, eye.x, eye.y, eye.z);
      line.geometry.attributes.position!.setXYZ(1, at.x, at.y, at.z);
      line.geometry.attributes.position!.needsUpdate = true;
    }
    if (this.lookThrough !== null) this.placeSceneCamera(this.lookThrough, this.sceneCamera);
  }

  /** Puts `camera` where a scene camera's view is, with its lens and clipping, keeping `camera`'s own aspect. */
  private placeSceneCamera(id: number, camera: LensCamera): void {
    const through = this.views.get(id)?.parts.camera;
    if (!through) return;
    through.matrixWorld.decompose(camera.position, camera.quaternion, camera.scale);
    camera.lens = through.lens;
    camera.near = through.near;
    camera.far = through.far;
    camera.updateProjectionMatrix();
    camera.updateMatrixWorld();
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
    const candidates = [...this.views.values()].filter((v) => v.root.visible).flatMap((v) => v.pickables);
    const hit = raycaster.intersectObjects(candidates, false)[0];
    return hit ? (hit.object.userData.objectId as number) : null;
  }

  /** Where an object's pivot is drawn, in client pixels (for scripts, tests and tooltips). */
  screenPosition(id: number): { x: number; y: number } | null {
    const view = this.views.get(id);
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

  /**
   * The grid and the axes lie in the ground plane, on each other and on any plane there (which ObjectView pushes back
   * in depth). Lines at one depth fight for it, and show dashed: so the grid is drawn after the objects, tested
   * against them but writing no depth, and the axes after the grid, over it.
   */
  private addStage(): void {
    this.grid = new GridHelper(40, 40, 0x5a5f68, 0x3a3e45);
    this.grid.material.depthWrite = false;
    this.grid.renderOrder = 1;
    this.axes = new AxesHelper(1.5);
    this.axes.renderOrder = 2;
    this.scene3d.add(this.grid, this.axes, this.motionPaths.group, ...this.lights);
  }

  /**
   * Shows or hides what only the editor draws: the grid, the axes, motion paths, camera bodies, locators, light
   * bulbs and the lines from cameras to their targets. Renders leave them out.
   */
  private showHelpers(shown: boolean): void {
    this.grid.visible = shown;
    this.axes.visible = shown;
    this.motionPaths.group.visible = shown;
    for (const view of this.views.values()) view.showHelper(shown);
    for (const line of this.targetLines.values()) line.visible = shown;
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
