import { renderCamera } from '../core/RenderSettings.js';
import { Group, PerspectiveCamera } from 'three';
import { Evaluator } from '../core/Evaluator.js';
import type { Scene } from '../core/Scene.js';
import { ObjectNode, poseNodes } from './ObjectNode.js';
import { CAMERA_LENS } from './shapes.js';

export interface PlayerOptions {
  /** Draw camera bodies and locators, as the editor does (default false: a picture of the scene leaves them out). */
  showHelpers?: boolean;
}

/** A scene as a three.js object tree, posed at any frame: what a web page needs to play an animation. */
export interface Player {
  /** Add this to a three.js scene. */
  readonly root: Group;
  /** The frame last posed. */
  readonly frame: number;
  /** Poses every object at `frame` (fractional and negative frames too), exactly as the editor does. */
  setFrame(frame: number): void;
  /** The node of an object (its name is the object's), or undefined. */
  node(objectId: number): ObjectNode | undefined;
  /**
   * A three.js camera that looks through a scene camera (when no id is given, the render settings' camera, else
   * the first), or undefined.
   */
  camera(objectId?: number): PerspectiveCamera | undefined;
  /** Stops following the scene and frees the geometry and materials. */
  dispose(): void;
}

/**
 * Builds the player of a scene: one node per object, the same shapes, materials and pivots as the editor's
 * viewport. It follows the scene, so commands applied to it show at the next setFrame.
 */
export function createPlayer(scene: Scene, options: PlayerOptions = {}): Player {
  const root = new Group();
  root.name = 'Animation Playground scene';
  const nodes = new Map<number, ObjectNode>();
  const cameras = new Map<number, PerspectiveCamera>();
  const evaluator = new Evaluator(scene);
  let values = new Float64Array(0);
  let frame = scene.frameCurrent;

  const sync = () => {
    const present = new Set(scene.objects.map((o) => o.id));
    for (const [id, node] of nodes) {
      if (present.has(id)) continue;
      root.remove(node.root);
      node.dispose();
      nodes.delete(id);
      cameras.delete(id);
    }
    for (const object of scene.objects) {
      let node = nodes.get(object.id);
      if (!node) {
        node = new ObjectNode(object.id, object.type);
        node.showHelper(options.showHelpers ?? false);
        nodes.set(object.id, node);
        root.add(node.root);
        if (object.type === 'Camera') {
          const camera = new PerspectiveCamera(CAMERA_LENS.fov, 1, CAMERA_LENS.near, CAMERA_LENS.far);
          camera.name = `${object.name} camera`;
          // On the node's root, not its body: the camera sits at the pivot, where the editor looks through it.
          node.root.add(camera);
          cameras.set(object.id, camera);
        }
      }
      node.setProperties(object);
    }
  };

  const unsubscribe = scene.subscribe(() => {
    sync();
    player.setFrame(frame);
  });

  const player: Player = {
    root,
    get frame() {
      return frame;
    },
    setFrame(f: number) {
      frame = f;
      if (values.length !== evaluator.outputLength) values = new Float64Array(evaluator.outputLength);
      evaluator.evaluate(f, values);
      poseNodes(scene.objects, (id) => nodes.get(id), values);
      root.updateMatrixWorld(true);
    },
    node: (id) => nodes.get(id),
    camera: (id = renderCamera(scene) ?? undefined) => (id === undefined ? undefined : cameras.get(id)),
    dispose() {
      unsubscribe();
      evaluator.dispose();
      for (const node of nodes.values()) node.dispose();
      nodes.clear();
      cameras.clear();
    },
  };
  sync();
  player.setFrame(frame);
  return player;
}
