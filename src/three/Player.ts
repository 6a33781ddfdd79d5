import { renderCamera } from '../core/RenderSettings.js';
import { Group } from 'three';
import { Evaluator } from '../core/Evaluator.js';
import type { Scene } from '../core/Scene.js';
import type { LensCamera } from './LensCamera.js';
import { ObjectNode, poseNodes } from './ObjectNode.js';

export interface PlayerOptions {
  /** Draw camera bodies, locators and light bulbs, as the editor does (default false: a picture of the scene leaves them out). */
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
   * the first), or undefined. Its lens and clipping follow the frame; set its aspect and update its projection as
   * for any three.js camera, and the field of view follows the lens for that aspect.
   */
  camera(objectId?: number): LensCamera | undefined;
  /** Stops following the scene and frees the geometry and materials. */
  dispose(): void;
}

/**
 * Builds the player of a scene: one node per object, the same shapes, lights, materials and pivots as the editor's
 * viewport. It follows the scene, so commands applied to it show at the next setFrame. A scene with lights of its
 * own is lit by them: a page dims its stage with lightStage (stage.ts).
 */
export function createPlayer(scene: Scene, options: PlayerOptions = {}): Player {
  const root = new Group();
  root.name = 'Animation Playground scene';
  const nodes = new Map<number, ObjectNode>();
  const evaluator = new Evaluator(scene);
  let values = new Float64Array(0);
  let matrices = new Float64Array(0);
  let frame = scene.frameCurrent;

  const sync = () => {
    const present = new Set(scene.objects.map((o) => o.id));
    for (const [id, node] of nodes) {
      if (present.has(id)) continue;
      root.remove(node.root);
      node.dispose();
      nodes.delete(id);
    }
    for (const object of scene.objects) {
      let node = nodes.get(object.id);
      if (!node) {
        node = new ObjectNode(object.id, object.type);
        node.showHelper(options.showHelpers ?? false);
        nodes.set(object.id, node);
        root.add(node.root);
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
      if (matrices.length !== scene.objects.length * 16) matrices = new Float64Array(scene.objects.length * 16);
      evaluator.evaluate(f, values);
      poseNodes(scene.objects, values, evaluator.objectOffsets, matrices, (id) => nodes.get(id));
    },
    node: (id) => nodes.get(id),
    camera: (id = renderCamera(scene) ?? undefined) => (id === undefined ? undefined : (nodes.get(id)?.parts.camera ?? undefined)),
    dispose() {
      unsubscribe();
      evaluator.dispose();
      for (const node of nodes.values()) node.dispose();
      nodes.clear();
    },
  };
  sync();
  player.setFrame(frame);
  return player;
}
