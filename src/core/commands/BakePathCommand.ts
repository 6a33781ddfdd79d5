import { type Channel, createChannel } from '../Channel.js';
import { Evaluator } from '../Evaluator.js';
import { propertyIndices } from '../kinds.js';
import { transformValues } from '../localTransform.js';
import type { FollowPath } from '../path/FollowPath.js';
import { PROPERTIES, type PropertyName } from '../properties.js';
import { rotationProperty } from '../rotationModes.js';
import { type Scene, SceneError } from '../Scene.js';
import type { ObjectProperties, SceneObject } from '../SceneObject.js';
import { objectPoses } from '../scenePose.js';
import { BAKE_SUBSTEPS, linearKeys, sampleBounds } from '../keyReduction.js';
import type { Command } from './Command.js';

/** What a bake keeps to: the frames it covers, and how far the keys may stray between whole frames. */
export interface BakeOptions {
  readonly start: number;
  readonly end: number;
  /**
   * Scene units a baked place may lie from the path's between whole frames (and the radians a baked turn may differ
   * by); at whole frames the keys are exact, to rounding.
   */
  readonly tolerance: number;
}


/**
 * Bake: an object that follows a path gets translation and rotation keys that put it where the path did, and
 * follows it no more, as Blender's Bake Action with Visual Keying and Clear Constraints. Its local matrix (the
 * constrained pose in its parent's frame) is sampled every BAKE_SUBSTEPS-th of a frame and split into its channels
 * (the rotation in its own rotation mode, angles kept continuous from sample to sample); each channel then keeps the
 * fewest LINEAR keys, from those samples, that reproduce it at every whole frame to rounding and between them within
 * the tolerance. Its distance and bank keep their keys, should it follow the path again. Undo gives the follow back
 * with the channels as they were.
 */
export class BakePathCommand implements Command {
  readonly label: string;
  /** Decided at the first apply, so that a redo repeats it. */
  private baked: { id: number; follow: FollowPath; before: Channel[]; after: Channel[] }[] | null = null;

  constructor(
    private readonly ids: readonly number[],
    private readonly options: BakeOptions,
  ) {
    this.label = ids.length === 1 ? 'Bake path' : `Bake ${ids.length} paths`;
    const { start, end, tolerance } = options;
    if (!(Number.isFinite(start) && Number.isFinite(end) && Math.floor(end) > Math.ceil(start))) {
      throw new SceneError(`a bake needs two whole frames or more, from a start to an end, not ${start} to ${end}`);
    }
    if (!(tolerance > 0 && Number.isFinite(tolerance))) throw new SceneError(`a bake's tolerance is a positive number, not ${tolerance}`);
  }

  apply(scene: Scene): void {
    this.baked ??= this.bake(scene);
    for (const { id, after } of this.baked) {
      scene.setObjectProperties(id, { follow: null });
      for (const channel of after) scene.setChannel(id, channel);
    }
  }

  revert(scene: Scene): void {
    for (const { id, follow, before } of this.baked!) {
      for (const channel of before) scene.setChannel(id, channel);
      scene.setObjectProperties(id, { follow });
    }
  }

  private bake(scene: Scene): { id: number; follow: FollowPath; before: Channel[]; after: Channel[] }[] {
    const objects = this.ids.map((id) => scene.requireObject(id));
    const idle = objects.find((o) => o.follow === null);
    if (idle) throw new SceneError(`${idle.name} follows no path: there is nothing to bake`);
    const first = Math.ceil(this.options.start);
    const frames = Math.floor(this.options.end) - first;
    const times = Float64Array.from({ length: frames * BAKE_SUBSTEPS + 1 }, (_, j) => first + j / BAKE_SUBSTEPS);
    const evaluator = new Evaluator(scene);
    try {
      return objects.map((object) => {
        const { locals } = objectPoses(scene, evaluator, object, times);
        const samples = sampleChannels(object, locals, times.length);
        const before: Channel[] = [];
        const after: Channel[] = [];
        for (const [index, values] of samples) {
          const channel = object.channels[index]!;
          const bound = sampleBounds(times, values, toleranceOf(object.slots[index]!.property.name, this.options.tolerance));
          before.push(channel);
          after.push(createChannel(channel.type, linearKeys(times, values, bound, () => scene.allocateId()), channel.extrapolation));
        }
        return { id: object.id, follow: object.follow!, before, after };
      });
    } finally {
      evaluator.dispose();
    }
  }
}

/**
 * The values of the object's translation and rotation channels at each sample, by channel index, from its local
 * matrices (16 numbers a sample).
 */
function sampleChannels(object: SceneObject, locals: Float64Array, count: number): Map<number, Float64Array> {
  const baked: PropertyName[] = ['translation', rotationProperty(object.rotationMode)];
  const out = new Map<number, Float64Array>();
  for (const name of baked) for (const index of propertyIndices(object.type, name)) out.set(index, new Float64Array(count));
  let near: Pick<ObjectProperties, 'rotation' | 'quaternion' | 'scale'> = object;
  for (let j = 0; j < count; j++) {
    const values = transformValues(object, locals, j * 16, near);
    near = { rotation: values.rotation ?? near.rotation, quaternion: values.quaternion ?? near.quaternion, scale: near.scale };
    for (const name of baked) {
      const components = PROPERTIES[name].read(values as ObjectProperties);
      propertyIndices(object.type, name).forEach((index, c) => (out.get(index)![j] = components[c]!));
    }
  }
  return out;
}

/**
 * How far a channel's value may stray between frames for the pose to stay within `tolerance`: the translation in
 * scene units; an angle in degrees, a third of the tolerance in radians, as three angles add up; a quaternion's
 * component, a quarter of it.
 */
function toleranceOf(property: PropertyName, tolerance: number): number {
  if (property === 'rotation') return ((tolerance / 3) * 180) / Math.PI;
  if (property === 'quaternion') return tolerance / 4;
  return tolerance;
}
