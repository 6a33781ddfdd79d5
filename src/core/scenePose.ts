import type { Evaluator } from './Evaluator.js';
import { identityMatrix, multiplyAffine } from './matrix.js';
import type { Scene } from './Scene.js';
import type { SceneObject } from './SceneObject.js';
import { worldMatrices } from './worldPose.js';

/**
 * Every object's world and local matrices at one frame (worldPose.ts), by id: what commands that keep objects where
 * they are (parenting with Keep Transform, deleting a parent) are decided from.
 */
export class ScenePose {
  private readonly index: Map<number, number>;

  constructor(
    ids: readonly number[],
    private readonly worlds: Float64Array,
    private readonly locals: Float64Array,
  ) {
    this.index = new Map(ids.map((id, i) => [id, i * 16]));
  }

  /** The object's world matrix (16 numbers, column-major). */
  world(id: number): Float64Array {
    return this.matrix(this.worlds, id);
  }

  /** The object's matrix in its parent's frame: its own transform, or what a constraint made of it. */
  local(id: number): Float64Array {
    return this.matrix(this.locals, id);
  }

  /**
   * The frame an object's own transform is in, in the world: its parent's world times its parent inverse, or the
   * identity at the top of the scene. A new matrix.
   */
  frame(object: SceneObject): Float64Array {
    const out = new Float64Array(16);
    if (object.parent === null) return identityMatrix(out);
    const parentWorld = this.world(object.parent);
    if (object.parentInverse === null) {
      out.set(parentWorld);
      return out;
    }
    return multiplyAffine(parentWorld, 0, object.parentInverse, 0, out, 0);
  }

  private matrix(matrices: Float64Array, id: number): Float64Array {
    const at = this.index.get(id);
    if (at === undefined) throw new RangeError(`no object with id ${id} was posed`);
    return matrices.subarray(at, at + 16);
  }
}

/**
 * The pose of the scene at `frame`, from `evaluator` (which follows `scene`); `adjust` may change the values first
 * (the editor applies its edits that are not keyed yet, so the pose is the one shown).
 */
export function scenePose(scene: Scene, evaluator: Evaluator, frame: number, adjust?: (values: Float64Array) => void): ScenePose {
  const values = new Float64Array(evaluator.outputLength);
  evaluator.evaluate(frame, values);
  adjust?.(values);
  const objects = evaluator.objectIds.map((id) => scene.requireObject(id));
  const worlds = new Float64Array(objects.length * 16);
  const locals = new Float64Array(objects.length * 16);
  worldMatrices(objects, values, evaluator.objectOffsets, worlds, locals);
  return new ScenePose(objects.map((o) => o.id), worlds, locals);
}
