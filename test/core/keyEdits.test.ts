import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { type Channel, ChannelError, createChannel } from '../../src/core/Channel.js';
import { eulerFilter } from '../../src/core/eulerFilter.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import { flattenTangents, frameShiftLimits, moveKeys, pasteKeys, placeKeys, setKeyFields, snapKeys } from '../../src/core/keyEdits.js';
import { Evaluator } from '../../src/core/Evaluator.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import { CHANNEL_TYPES } from '../../src/core/types.js';

const channelOf = (type: Channel['type'], keys: [number, number][]) =>
  createChannel(
    type,
    keys.map(([frame, value], i) => createKeyframe(i + 1, frame, value)),
    'CONSTANT',
  );

function evaluateChannelAt(channel: Channel, frame: number): number {
  const scene = new Scene();
  const object = new SceneObject(1, 'Cube');
  object.channels[CHANNEL_TYPES.indexOf(channel.type)] = channel;
  scene.insertObject(object);
  return new Evaluator(scene).evaluateChannel(1, channel.type, frame);
}

describe('key edits of the graph editor', () => {
  it('flattens tangents: level handles of unchanged length in time, kept as user handles', () => {
    const c = channelOf('TRANSLATE_Y', [[0, 0], [10, 5], [20, 7], [30, 12]]);
    const before = c.keys[1]!;
    const flat = flattenTangents(c, new Set([2]));
    const key = flat.keys[1]!;
    expect(before.outTangent.y).not.toBe(0);
    expect(key.inTangent).toEqual({ x: before.inTangent.x, y: 0 });
    expect(key.outTangent).toEqual({ x: before.outTangent.x, y: 0 });
    expect(key.handle).toBe('ALIGNED');
    // The other keys keep their derived handles.
    expect(flat.keys[2]!.handle).toBe('AUTO_CLAMPED');
  });

  it('snaps keys to whole frames, and refuses when two would share a frame', () => {
    const c = channelOf('TRANSLATE_X', [[0.4, 0], [9.6, 1], [10.2, 2]]);
    expect(snapKeys(c, new Set([1, 2])).keys.map((k) => k.frame)).toEqual([0, 10, 10.2]);
    expect(() => snapKeys(c, new Set([2, 3]))).toThrow(ChannelError);
    expect(() => snapKeys(c, new Set([2, 3]))).toThrow(/two keys on frame 10/);
  });

  it('sets frame and value of keys from the value panel', () => {
    const c = channelOf('TRANSLATE_X', [[0, 0], [10, 1], [20, 2]]);
    const edited = setKeyFields(c, new Set([1, 3]), { value: 7 });
    expect(edited.keys.map((k) => k.value)).toEqual([7, 1, 7]);
    expect(setKeyFields(c, new Set([2]), { frame: 25 }).keys.map((k) => k.id)).toEqual([1, 3, 2]);
    expect(() => setKeyFields(c, new Set([1, 3]), { frame: 5 })).toThrow(/two keys on frame 5/);
  });

  it('pastes keys at an offset with new ids, replacing keys on the same frames', () => {
    const c = channelOf('TRANSLATE_X', [[0, 0], [10, 1], [20, 2]]);
    let next = 100;
    const { channel, ids } = pasteKeys(c, [c.keys[0]!, c.keys[1]!], 20, () => next++);
    expect(ids).toEqual([100, 101]);
    expect(channel.keys.map((k) => [k.id, k.frame, k.value])).toEqual([
      [1, 0, 0],
      [2, 10, 1],
      [100, 20, 0],
      [101, 30, 1],
    ]);
  });

  it('limits a move so that no key reaches or passes a key that stays', () => {
    fc.assert(
      fc.property(
        fc.uniqueArray(fc.integer({ min: -100, max: 100 }), { minLength: 2, maxLength: 12 }),
        fc.array(fc.boolean(), { minLength: 12, maxLength: 12 }),
        fc.double({ min: -300, max: 300, noNaN: true }),
        (frames, selected, shift) => {
          const c = channelOf('TRANSLATE_X', frames.map((f) => [f, 0]));
          const ids = new Set(c.keys.filter((_, i) => selected[i]).map((k) => k.id));
          if (ids.size === 0) return;
          const { min, max } = frameShiftLimits(c, ids);
          const moved = (d: number) => moveKeys(c, ids, d, 0).keys.map((k) => k.id);
          const order = c.keys.map((k) => k.id);
          const inside = Math.min(Math.max(shift, min + 1e-6), max - 1e-6);
          // Inside the limits the keys keep their order; at a limit a selected key would land on a fixed one.
          expect(moved(inside)).toEqual(order);
          if (max !== Infinity) expect(() => moveKeys(c, ids, max, 0)).toThrow(ChannelError);
          if (min !== -Infinity) expect(() => moveKeys(c, ids, min, 0)).toThrow(ChannelError);
        },
      ),
    );
  });
});

describe('Euler filter', () => {
  it('removes a 350° jump: the curve takes the nearest equivalent angle of the key before', () => {
    const c = channelOf('ROTATE_Z', [[0, 170], [10, -180], [20, -170], [30, 900]]);
    const filtered = eulerFilter(c);
    expect(filtered.keys.map((k) => k.value)).toEqual([170, 180, 190, 180]);
    // Each key still stands for the same orientation.
    for (let i = 0; i < c.keys.length; i++) expect(((filtered.keys[i]!.value - c.keys[i]!.value) % 360 + 360) % 360).toBe(0);
    // The curve between the first two keys now moves by 10°, not 350°.
    const mid = evaluateChannelAt(filtered, 5);
    expect(mid).toBeGreaterThanOrEqual(170);
    expect(mid).toBeLessThanOrEqual(180);
  });

  it('refuses a channel that is not a rotation', () => {
    expect(() => eulerFilter(channelOf('TRANSLATE_X', [[0, 0]]))).toThrow(/not a rotation channel/);
  });
});

describe('placing keys by a linear map (the graph editor’s scale and rotation)', () => {
  it('maps the curve between FREE keys as it maps the keys: the new curve is the old one, scaled about the pivot', () => {
    fc.assert(
      fc.property(
        fc.array(fc.tuple(fc.double({ min: -20, max: 20, noNaN: true }), fc.double({ min: 0.1, max: 8, noNaN: true }), fc.double({ min: 0.1, max: 8, noNaN: true })), {
          minLength: 2,
          maxLength: 6,
        }),
        fc.double({ min: 0.2, max: 5, noNaN: true }),
        fc.double({ min: -4, max: 4, noNaN: true }),
        fc.double({ min: -30, max: 30, noNaN: true }),
        fc.double({ min: 0.05, max: 0.95, noNaN: true }),
        (spec, timeScale, valueScale, pivot, along) => {
          let frame = 0;
          const keys = spec.map(([value, gap, handle], i) => {
            frame += gap * 3;
            return createKeyframe(i + 1, frame, value, { handle: 'FREE', inTangent: { x: -handle, y: value / 4 }, outTangent: { x: handle, y: -value / 5 } });
          });
          const before = createChannel('TRANSLATE_Y', keys, 'CONSTANT');
          const placement = { frame: pivot, value: 1, ff: timeScale, fv: 0, vf: 0, vv: valueScale };
          const after = placeKeys(before, new Set(keys.map((k) => k.id)), placement);
          const f = keys[0]!.frame + along * (frame - keys[0]!.frame);
          const mapped = evaluateChannelAt(after, pivot + timeScale * (f - pivot));
          expect(mapped).toBeCloseTo(1 + valueScale * (evaluateChannelAt(before, f) - 1), 6);
        },
      ),
    );
  });

  it('a negative time scale mirrors the keys and swaps their handles, so that no handle points backwards in time', () => {
    const c = createChannel(
      'TRANSLATE_Y',
      [
        createKeyframe(1, 0, 0, { handle: 'FREE', inTangent: { x: -1, y: 0 }, outTangent: { x: 3, y: 2 } }),
        createKeyframe(2, 10, 5, { handle: 'FREE', inTangent: { x: -2, y: -1 }, outTangent: { x: 1, y: 0 } }),
      ],
      'CONSTANT',
    );
    const mirrored = placeKeys(c, new Set([1, 2]), { frame: 5, value: 0, ff: -1, fv: 0, vf: 0, vv: 1 });
    expect(mirrored.keys.map((k) => [k.id, k.frame])).toEqual([
      [2, 0],
      [1, 10],
    ]);
    // Key 1's out handle (3, 2), mirrored in time, is its in handle now.
    expect(mirrored.keys[1]!.inTangent).toEqual({ x: -3, y: 2 });
    expect(evaluateChannelAt(mirrored, 2.5)).toBeCloseTo(evaluateChannelAt(c, 7.5), 9);
  });
});
