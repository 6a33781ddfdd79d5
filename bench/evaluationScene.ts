/** The evaluation benchmarks' scene: objects × 9 channels × 10 Bezier keys 24 frames apart, random values. */
import { createChannel } from '../src/core/Channel.js';
import { createKeyframe } from '../src/core/Keyframe.js';
import { Scene } from '../src/core/Scene.js';
import { SEED_CHANNEL_TYPES } from '../src/core/properties.js';
import { SceneObject, placeChannels } from '../src/core/SceneObject.js';
import { random } from './stats.js';

export const KEYS = 10;
export const KEY_SPACING = 24;
export const keyFrames = Array.from({ length: KEYS }, (_, i) => i * KEY_SPACING);

/** values[o][c][k] of `objects` objects, always the same for the same count. */
export function keyValues(objects: number): number[][][] {
  const rand = random(2006);
  return Array.from({ length: objects }, () => SEED_CHANNEL_TYPES.map(() => keyFrames.map(() => rand() * 20 - 10)));
}

export function buildScene(values: readonly (readonly (readonly number[])[])[]): Scene {
  const scene = new Scene();
  for (const objectValues of values) scene.insertObject(animatedCube(scene, objectValues));
  return scene;
}

/** A cube whose nine channels are keyed with `values[c][k]` at keyFrames. */
export function animatedCube(scene: Scene, values: readonly (readonly number[])[]): SceneObject {
  const id = scene.allocateId();
  const channels = SEED_CHANNEL_TYPES.map((type, c) =>
    createChannel(type, keyFrames.map((f, k) => createKeyframe(scene.allocateId(), f, values[c]![k]!)), 'CONSTANT'),
  );
  return new SceneObject(id, 'Cube', {}, placeChannels('Cube', channels));
}
