import {
  AxesHelper,
  BufferGeometry,
  type Camera,
  Color,
  GridHelper,
  Light,
  Line,
  LineBasicMaterial,
  type PerspectiveCamera,
  Scene as ThreeScene,
  Vector2,
  Vector3,
  type WebGLRenderer,
} from 'three';
import { Evaluator } from '../core/Evaluator.js';
import { kind } from '../core/kinds.js';
import { Scene } from '../core/Scene.js';
import type { SceneObject } from '../core/SceneObject.js';
import type { ObjectType } from '../core/types.js';
import { LensCamera } from './LensCamera.js';
import { ObjectNode, poseNodes } from './ObjectNode.js';
import { backgroundColor, createLights, fitShadows, hasSceneLights, lightStage } from './stage.js';
import { openingView } from './viewCamera.js';

/**
 * A scene and the values that pose it at a frame, laid out as its Evaluator lays them out (objectOffsets): the
 * Evaluator's own, or the editor's, which at its current frame shows the changes not keyed yet.
 */
export interface PosedScene {
  readonly scene: Scene;
  readonly evaluator: Evaluator;
  evaluate(frame: number, values: Float64Array): void;
}

/** What a scene is drawn with: a WebGLRenderer, of which drawing needs no more than this. */
export type Renderer = Pick<WebGLRenderer, 'render' | 'getSize' | 'shadowMap'>;

/** Scratch for the target lines, drawn every frame. */
const EYE = new Vector3();
const AT = new Vector3();
const SIZE = new Vector2();

/**
 * A scene drawn as its render settings say: looked at through a scene camera at a frame, on the settings'
 * background, lit by the stage or by the scene's own lights, with shadows when the renderer casts them, and with
 * what only the editor draws (the grid, the axes, camera bodies, locators, light bulbs, the lines from cameras to
 * their targets) when `helpers` is set. It owns its three.js scene and needs neither the DOM nor the editor: the
 * command line's render page and the editor's exports each draw with one of their own, apart from the viewport,
 * which is one too, with the editor's helpers always shown.
 */
export class SceneRenderer<N extends ObjectNode = ObjectNode> {
  readonly scene3d = new ThreeScene();
  /** One node per object of the scene, by id, as of the last sync. */
  readonly nodes = new Map<number, N>();
  /** What a still without a scene camera looks through: the editor's view as it opens, unless a view sets its own. */
  viewCamera: PerspectiveCamera = openingView();
  private readonly lights = createLights();
  private readonly grid = new GridHelper(40, 40, 0x5a5f68, 0x3a3e45);
  private readonly axes = new AxesHelper(1.5);
  private readonly targetLines = new Map<number, Line<BufferGeometry, LineBasicMaterial>>();
  private readonly source: PosedScene;
  /** The Evaluator made for a scene given alone: the renderer's own, disposed with it. */
  private readonly ownEvaluator: Evaluator | null = null;
  private boundScene: Scene | null = null;
  private values = new Float64Array(0);
  private matrices = new Float64Array(0);
  private readonly stillBackground = new Color();

  constructor(
    source: Scene | PosedScene,
    readonly helpers: boolean,
  ) {
    if (source instanceof Scene) {
      const evaluator = new Evaluator(source);
      this.ownEvaluator = evaluator;
      source = { scene: source, evaluator, evaluate: (frame, values) => evaluator.evaluate(frame, values) };
    }
    this.source = source;
    // The grid and the axes lie in the ground plane, on each other and on any plane there (which addNode pushes
    // back in depth). Lines at one depth fight for it, and show dashed: so the grid is drawn after the objects,
    // tested against them but writing no depth, and the axes after the grid, over it.
    this.grid.material.depthWrite = false;
    this.grid.renderOrder = 1;
    this.axes.renderOrder = 2;
    this.grid.visible = helpers;
    this.axes.visible = helpers;
    this.scene3d.add(this.grid, this.axes, ...this.lights);
  }

  get scene(): Scene {
    return this.source.scene;
  }

  /** Makes the three.js scene match the scene's objects and their properties; a scene of its own starts afresh. */
  sync(): void {
    const scene = this.source.scene;
    if (scene !== this.boundScene) {
      for (const id of [...this.nodes.keys()]) this.removeNode(id);
      this.boundScene = scene;
    }
    const present = new Set(scene.objects.map((o) => o.id));
    for (const id of [...this.nodes.keys()]) if (!present.has(id)) this.removeNode(id);
    for (const object of scene.objects) {
      this.updateNode(this.nodes.get(object.id) ?? this.addNode(object), object);
      if (this.helpers && kind(object.type).aims) this.ensureTargetLine(object.id);
    }
    lightStage(this.lights, hasSceneLights(scene));
  }

  /** Poses every node at `frame`, from the values the scene's PosedScene gives and the world pose of them. */
  pose(frame: number): void {
    const { scene, evaluator } = this.source;
    const objects = scene.objects;
    if (this.values.length !== evaluator.outputLength) this.values = new Float64Array(evaluator.outputLength);
    if (this.matrices.length !== objects.length * 16) this.matrices = new Float64Array(objects.length * 16);
    this.source.evaluate(frame, this.values);
    poseNodes(objects, this.values, evaluator.objectOffsets, this.matrices, (id) => this.nodes.get(id));
    if (this.helpers) this.drawTargetLines(objects);
  }

  /**
   * Draws `frame` with `renderer` as a picture, through a scene camera, or through `viewCamera` when `cameraId` is
   * null, at the renderer's aspect. The nodes stay posed at `frame` afterwards.
   */
  renderStill(renderer: Renderer, frame: number, cameraId: number | null): void {
    this.sync();
    this.pose(frame);
    const camera = cameraId === null ? this.viewCamera.clone() : this.placeSceneCamera(cameraId, new LensCamera());
    // A lens camera's field of view follows its lens at the picture's aspect.
    const { x: width, y: height } = renderer.getSize(SIZE);
    camera.aspect = width / height;
    camera.updateProjectionMatrix();
    this.draw(renderer, camera, backgroundColor(this.scene.render.background, this.stillBackground));
  }

  /** Draws the nodes as posed through `camera`, on `background`. */
  protected draw(renderer: Renderer, camera: Camera, background: Color): void {
    this.scene3d.background = background;
    if (renderer.shadowMap.enabled) fitShadows(this.lights, this.scene3d);
    renderer.render(this.scene3d, camera);
  }

  /** Puts `camera` where a scene camera's view is, with its lens and clipping, keeping `camera`'s own aspect. */
  protected placeSceneCamera(id: number, camera: LensCamera): LensCamera {
    const through = this.nodes.get(id)?.parts.camera;
    if (!through) return camera;
    through.matrixWorld.decompose(camera.position, camera.quaternion, camera.scale);
    camera.lens = through.lens;
    camera.near = through.near;
    camera.far = through.far;
    camera.updateProjectionMatrix();
    camera.updateMatrixWorld();
    return camera;
  }

  /** The node of a new object. */
  protected createNode(id: number, type: ObjectType): N {
    return new ObjectNode(id, type) as N;
  }

  /** Shows an object's properties on its node (visibility, pivot, name). */
  protected updateNode(node: N, object: SceneObject): void {
    node.setProperties(object);
  }

  dispose(): void {
    for (const id of [...this.nodes.keys()]) this.removeNode(id);
    this.grid.dispose();
    this.axes.dispose();
    for (const light of this.lights) if (light instanceof Light) light.dispose();
    this.ownEvaluator?.dispose();
  }

  private addNode(object: SceneObject): N {
    const node = this.createNode(object.id, object.type);
    // A plane on the ground lies where the grid and the axes are drawn: pushed back in depth by a hair, it lets
    // their lines show on it whole, instead of fighting them for the same depth (dashed lines on the floor). So in
    // every picture, with helpers or without, for the plane to be drawn alike in both.
    const surface = node.parts.surface;
    if (kind(object.type).floor && surface) Object.assign(surface, { polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1 });
    node.showHelper(this.helpers);
    this.nodes.set(object.id, node);
    this.scene3d.add(node.root);
    return node;
  }

  private removeNode(id: number): void {
    const node = this.nodes.get(id);
    if (node) {
      this.scene3d.remove(node.root);
      node.dispose();
      this.nodes.delete(id);
    }
    const line = this.targetLines.get(id);
    if (line) {
      this.scene3d.remove(line);
      line.geometry.dispose();
      line.material.dispose();
      this.targetLines.delete(id);
    }
  }

  private ensureTargetLine(id: number): void {
    if (this.targetLines.has(id)) return;
    const line = new Line(new BufferGeometry().setFromPoints([new Vector3(), new Vector3()]), new LineBasicMaterial({ color: 0x9aa0a6 }));
    line.frustumCulled = false;
    this.targetLines.set(id, line);
    this.scene3d.add(line);
  }

  /** Draws the line from every camera to its target: pivot to pivot, where the world pose aims it. */
  private drawTargetLines(objects: readonly SceneObject[]): void {
    for (const object of objects) {
      const line = this.targetLines.get(object.id);
      if (!line) continue;
      const view = this.nodes.get(object.id)!;
      const target = object.target === null ? undefined : this.nodes.get(object.target);
      line.visible = !!target && object.visible;
      if (!target) continue;
      const eye = view.pivotWorld(EYE);
      const at = target.pivotWorld(AT);
      line.geometry.attributes.position!.setXYZ(0, eye.x, eye.y, eye.z);
      line.geometry.attributes.position!.setXYZ(1, at.x, at.y, at.z);
      line.geometry.attributes.position!.needsUpdate = true;
    }
  }
}
