import type { Evaluator } from './Evaluator.js';
import { identityMatrix, multiplyAffine } from './matrix.js';
import type { Scene } from './Scene.js';
import type { SceneObject } from './SceneObject.js';
import { pathFrame, withDependencies, worldMatrices } from './worldPose.js';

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
    /** The world frame of each object that follows a path, by id: what its path puts before its own world (pathFrame). */
    private readonly pathFrames: ReadonlyMap<number, Float64Array> = new Map(),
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
   * identity at the top of the scene; for an object on a path, that with the path's frame before it. A new matrix.
   */
  frame(object: SceneObject): Float64Array {
    const out = new Float64Array(16);
    if (object.parent === null) identityMatrix(out);
    else if (object.parentInverse === null) out.set(this.world(object.parent));
    else multiplyAffine(this.world(object.parent), 0, object.parentInverse, 0, out, 0);
    const onPath = this.pathFrames.get(object.id);
    return onPath === undefined ? out : multiplyAffine(onPath, 0, out, 0, out, 0);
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
  const index = new Map(objects.map((o, i) => [o.id, i]));
  const pathFrames = new Map<number, Float64Array>();
  objects.forEach((o, i) => {
    const path = o.follow === null ? undefined : index.get(o.follow.path);
    if (path !== undefined) pathFrames.set(o.id, pathFrame(o, values, evaluator.objectOffsets[i]!, objects[path]!, worlds, path * 16, new Float64Array(16), 0));
  });
  return new ScenePose(objects.map((o) => o.id), worlds, locals, pathFrames);
}

/**
 * One object posed at each of `frames`: its world and local matrices (16 numbers a frame, in order), from the
 * Evaluator's curves of it and of what it is posed from alone (its parents, target and path: no other object moves
 * it). Channels without keys hold their static values at every frame: only the animated ones are evaluated per
 * frame. What motion paths draw and a bake keys.
 */
export function objectPoses(scene: Scene, evaluator: Evaluator, object: SceneObject, frames: ArrayLike<number>): { worlds: Float64Array; locals: Float64Array } {
  const objects = withDependencies([object], (id) => scene.object(id));
  const offsets = new Int32Array(objects.length + 1);
  objects.forEach((o, k) => (offsets[k + 1] = offsets[k]! + o.channels.length));
  const values = new Float64Array(offsets[objects.length]!);
  const animated: { id: number; channel: number; at: number }[] = [];
  objects.forEach((o, k) => {
    o.channels.forEach((channel, c) => {
      values[offsets[k]! + c] = o.staticValue(c);
      if (channel.keyCount > 0) animated.push({ id: o.id, channel: c, at: offsets[k]! + c });
    });
  });
  const worldScratch = new Float64Array(objects.length * 16);
  const localScratch = new Float64Array(objects.length * 16);
  const worlds = new Float64Array(frames.length * 16);
  const locals = new Float64Array(frames.length * 16);
  for (let i = 0; i < frames.length; i++) {
    const f = frames[i]!;
    for (const a of animated) values[a.at] = evaluator.evaluateChannel(a.id, a.channel, f);
    worldMatrices(objects, values, offsets, worldScratch, localScratch);
    // The object is the first of those posed.
    worlds.set(worldScratch.subarray(0, 16), i * 16);
    locals.set(localScratch.subarray(0, 16), i * 16);
  }
  return { worlds, locals };
}
