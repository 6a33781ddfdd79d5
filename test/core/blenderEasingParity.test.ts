import { describe, expect, it } from 'vitest';
import { createChannel } from '../../src/core/Channel.js';
import { Evaluator } from '../../src/core/Evaluator.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import type { Cycles, Extrapolation } from '../../src/core/types.js';
import { blenderReference, float32Tolerance, illConditionedInFloat32, type ReferenceKey, referenceKeyframe } from '../support/blender.js';

/**
 * Easing interpolations and the CYCLES modifier against Blender's own F-curves: the channels and Blender's answers
 * come from scripts/blender-easing-reference.py, run by Blender here when it is installed, otherwise the values it
 * wrote into test/reference (checked in).
 */
interface ReferenceChannel {
  extrapolation: Extrapolation;
  cycles: Cycles | null;
  keys: ReferenceKey[];
  blenderHandles: [number, number, number, number][];
  frames: number[];
  values: number[];
}

describe('easing and cycles match Blender 3.4', () => {
  const { source, data } = blenderReference<{ channels: ReferenceChannel[] }>(
    'scripts/blender-easing-reference.py',
    'test/reference/blender-easing-cycles.json',
  );
  const channels = data.channels;
  const scene = new Scene();
  let id = 1;
  const objects = channels.map((channel) => {
    const keys = channel.keys.map((k) =>
      referenceKeyframe(id++, k),
    );
    const object = new SceneObject(id++, 'Cube');
    object.channels[0] = createChannel('TRANSLATE_X', keys, channel.extrapolation, channel.cycles);
    scene.insertObject(object);
    return object;
  });

  it(`covers every easing, mode and cycle mode with counts 0 to 3 in 600+ channels (${source})`, () => {
    expect(channels.length).toBeGreaterThanOrEqual(600);
    const keys = channels.flatMap((c) => c.keys);
    expect(new Set(keys.map((k) => k.interpolation)).size).toBe(13);
    expect(new Set(keys.map((k) => k.easing)).size).toBe(4);
    expect(new Set(keys.map((k) => k.handle)).size).toBe(5);
    const cycles = channels.flatMap((c) => (c.cycles ? [c.cycles] : []));
    expect(new Set(cycles.flatMap((c) => [c.before, c.after])).size).toBe(4);
    expect(new Set(cycles.flatMap((c) => [c.beforeCount, c.afterCount]))).toEqual(new Set([0, 1, 2, 3]));
    expect(keys.some((k) => k.back === 0) && keys.some((k) => k.period === 0) && keys.some((k) => k.amplitude > 0 && k.amplitude < 1)).toBe(true);
  });

  it('computes the handles Blender computes, cycle-aware on cyclic channels', () => {
    let compared = 0;
    channels.forEach((channel, i) => {
      const tol = float32Tolerance(channel.keys);
      objects[i]!.channels[0]!.keys.forEach((key, k) => {
        if (key.handle === 'ALIGNED' && illConditionedInFloat32(channel.keys[k]!)) return;
        const ours = [key.frame + key.inTangent.x, key.value + key.inTangent.y, key.frame + key.outTangent.x, key.value + key.outTangent.y];
        channel.blenderHandles[k]!.forEach((theirs, j) => {
          if (Math.abs(ours[j]! - theirs) > tol) throw new Error(`channel ${i} key ${k} (${key.handle}) handle ${j}: ours ${ours[j]}, Blender ${theirs}`);
          compared++;
        });
      });
    });
    expect(compared).toBeGreaterThan(5000);
  });

  it('evaluates every quarter frame to three cycles beyond both ends as Blender does, within 1e-5 relative', () => {
    const evaluator = new Evaluator(scene);
    let compared = 0;
    channels.forEach((channel, i) => {
      const channelTol = float32Tolerance(channel.keys);
      const first = channel.keys[0]!.frame;
      const last = channel.keys.at(-1)!.frame;
      channel.frames.forEach((frame, f) => {
        const ours = evaluator.evaluateChannel(objects[i]!.id, 'TRANSLATE_X', frame);
        const theirs = channel.values[f]!;
        // Beyond the keys a linear extrapolation carries the float32 error of Blender's end handle along: the
        // tolerance grows with the distance, in spans of the keys (cycled frames map back and do not need it).
        const beyond = Math.max(first - frame, frame - last, 0) / (last - first);
        const tol = Math.max(channelTol, 1e-5 * Math.abs(theirs)) * (1 + beyond);
        if (!(Math.abs(ours - theirs) <= tol)) {
          throw new Error(`channel ${i} at frame ${frame}: ours ${ours}, Blender ${theirs} (${JSON.stringify(channel.cycles)})`);
        }
        compared++;
      });
    });
    expect(compared).toBeGreaterThan(100_000);
  });
});
