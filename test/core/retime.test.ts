import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { type Channel, ChannelError, createChannel } from '../../src/core/Channel.js';
import type { Command } from '../../src/core/commands/Command.js';
import { ConvertFrameRateCommand } from '../../src/core/commands/ConvertFrameRateCommand.js';
import {
  ALL_OBJECTS,
  InsertTimeCommand,
  MoveKeysInTimeCommand,
  ScaleKeysInTimeCommand,
} from '../../src/core/commands/RetimeCommand.js';
import { easeVerticals } from '../../src/core/easing.js';
import { Evaluator } from '../../src/core/Evaluator.js';
import { SOLVE_TOLERANCE } from '../../src/core/Segment.js';
import { History } from '../../src/core/History.js';
import { type Keyframe, createKeyframe } from '../../src/core/Keyframe.js';
import { MAX_FRAME, insertTime, moveKeysInTime, scaleKeysInTime, scaledFrame } from '../../src/core/retime.js';
import { Scene, SceneError } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import {
  CHANNEL_TYPES,
  type Cycles,
  EASINGS,
  type Easing,
  EXTRAPOLATIONS,
  type Extrapolation,
  type HandleType,
  INTERPOLATIONS,
  type Interpolation,
  isEased,
} from '../../src/core/types.js';
import { writeScene } from '../../src/io/writeScene.js';
import { blenderReference, float32Tolerance, illConditionedInFloat32, type ReferenceKey, referenceKeyframe } from '../support/blender.js';
import { randomScene } from '../support/randomScene.js';
import { anyCycles } from '../support/animatedScene.js';

/** A scene of one Cube holding `channel`, and an Evaluator of it. */
function evaluatorOf(channel: Channel): (frame: number) => number {
  const scene = new Scene();
  const object = new SceneObject(1, 'Cube');
  object.channels[CHANNEL_TYPES.indexOf(channel.type)] = channel;
  scene.insertObject(object);
  const evaluator = new Evaluator(scene);
  return (frame) => evaluator.evaluateChannel(1, channel.type, frame);
}

const keysOf = (keys: [number, number][], handle: HandleType = 'AUTO_CLAMPED') =>
  keys.map(([frame, value], i) => createKeyframe(i + 1, frame, value, { handle }));

/**
 * Random channels whose curves are functions of time without vertical pieces: neighbouring keys at least a frame
 * apart and tangents at least 5 % of the neighbour distance long in time, so that the evaluation's solve is as exact
 * in the scaled timing as in the original. Every handle type, interpolation and easing mode; BACK, ELASTIC amplitude
 * and period away from their defaults; both extrapolations, and cycles.
 */
const randomChannel = fc
  .record({
    first: fc.double({ min: -300, max: 300, noNaN: true }),
    gaps: fc.array(fc.double({ min: 1, max: 40, noNaN: true }), { maxLength: 5 }),
    keys: fc.array(
      fc.record({
        value: fc.double({ min: -10, max: 10, noNaN: true }),
        handle: fc.constantFrom<HandleType>('FREE', 'ALIGNED', 'VECTOR'),
        interpolation: fc.constantFrom(...INTERPOLATIONS),
        easing: fc.constantFrom(...EASINGS),
        back: fc.double({ min: 0, max: 5, noNaN: true }),
        amplitude: fc.oneof(fc.constant(0), fc.double({ min: 0, max: 30, noNaN: true })),
        period: fc.oneof(fc.constant(0), fc.double({ min: 0.5, max: 10, noNaN: true })),
        inX: fc.double({ min: 0.05, max: 1.5, noNaN: true }),
        inY: fc.double({ min: -10, max: 10, noNaN: true }),
        outX: fc.double({ min: 0.05, max: 1.5, noNaN: true }),
        outY: fc.double({ min: -10, max: 10, noNaN: true }),
      }),
      { minLength: 6, maxLength: 6 },
    ),
    extrapolation: fc.constantFrom(...EXTRAPOLATIONS),
    cycles: fc.option(anyCycles),
  })
  .map(({ first, gaps, keys, extrapolation, cycles }) => {
    const frames = [first];
    for (const gap of gaps) frames.push(frames.at(-1)! + gap);
    const keyframes = frames.map((frame, i) => {
      const k = keys[i]!;
      // Tangent lengths in time relative to the neighbour distances (the end keys mirror their one neighbour).
      const before = gaps[i - 1] ?? gaps[i] ?? 3;
      const after = gaps[i] ?? gaps[i - 1] ?? 3;
      return createKeyframe(i + 1, frame, k.value, {
        handle: k.handle,
        interpolation: k.interpolation,
        easing: k.easing,
        back: k.back,
        amplitude: k.amplitude,
        period: k.period,
        inTangent: { x: -k.inX * before, y: k.inY },
        outTangent: { x: k.outX * after, y: k.outY },
      });
    });
    return createChannel('TRANSLATE_X', keyframes, extrapolation, cycles);
  });

/**
 * The frames where a curve may jump (CONSTANT segments, cycle boundaries, the ends of a limited cycle) or stand
 * vertical (CIRC's quarter circles): its key frames and those points, and their images under the cycles, ± n spans.
 * Within rounding of one of them, the two timings may legitimately give values apart by more than the tolerance.
 */
function jumpFrames(channel: Channel, reach: number): number[] {
  const keys = channel.keys;
  const frames = keys.map((k) => k.frame);
  keys.slice(0, -1).forEach((key, i) => {
    if (!isEased(key.interpolation)) return;
    const next = keys[i + 1]!;
    for (const at of easeVerticals(key.interpolation, key.easing)) frames.push(key.frame + at * (next.frame - key.frame));
  });
  const first = frames[0]!;
  const span = frames.at(-1)! - first;
  if (channel.cycles === null || span === 0) return frames;
  const images: number[] = [];
  const cycles = Math.ceil(reach / span) + 1;
  for (const frame of frames) {
    for (let n = -cycles; n <= cycles; n++) images.push(frame + n * span, 2 * first - frame + n * span);
  }
  return images;
}

describe('scaling keys in time keeps every curve’s shape in its new timing', () => {
  it('value after at f equals value before at f0 + (f - f0) / k, within 1e-9, over and beyond the keys', () => {
    fc.assert(
      fc.property(
        randomChannel,
        fc.double({ min: 0.2, max: 5, noNaN: true }),
        fc.double({ min: -400, max: 400, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (channel, k, f0, phase) => {
          const before = evaluatorOf(channel);
          const scaled = scaleKeysInTime(channel, 'all', k, f0);
          const after = evaluatorOf(scaled);
          const first = scaled.frame(0);
          const span = Math.max(scaled.frame(scaled.keyCount - 1) - first, 1);
          const start = first - 2 * span - 5;
          const samples = 400;
          const step = (5 * span + 10) / samples;
          const jumps = jumpFrames(scaled, 3 * span + 10);
          for (let i = 0; i < samples; i++) {
            const f = start + (i + phase) * step;
            if (jumps.some((j) => Math.abs(f - j) < 1e-7 * Math.max(1, Math.abs(j)))) continue;
            const expected = before(f0 + (f - f0) / k);
            const actual = after(f);
            // Relative to the values' size (a cycle that adds its rise each repeat carries values far from the keys'),
            // and as exact as the solve of x(u) = t, to SOLVE_TOLERANCE in time, lets a steep curve be.
            const t = f0 + (f - f0) / k;
            const slope = Math.abs(before(t + 1e-6) - before(t - 1e-6)) / 2e-6;
            const tolerance = 1e-9 * Math.max(1, Math.abs(expected)) + 2 * SOLVE_TOLERANCE * slope * (1 + 1 / k);
            if (!(Math.abs(actual - expected) <= tolerance)) {
              throw new Error(`at frame ${f}: after ${actual}, before at ${f0 + (f - f0) / k} ${expected}`);
            }
          }
        },
      ),
      { numRuns: 300 },
    );
  });

  it('scales tangent x and ELASTIC’s period with the keys; tangent y, BACK and amplitude stay', () => {
    const channel = createChannel(
      'TRANSLATE_X',
      [
        createKeyframe(1, 10, 0, { handle: 'FREE', interpolation: 'ELASTIC', inTangent: { x: -2, y: 1 }, outTangent: { x: 3, y: -1 }, back: 2.5, amplitude: 4, period: 3 }),
        createKeyframe(2, 20, 5, { handle: 'ALIGNED', inTangent: { x: -4, y: -2 }, outTangent: { x: 2, y: 1 }, period: 0 }),
      ],
      'CONSTANT',
    );
    const [a, b] = scaleKeysInTime(channel, 'all', 2.5, 12).keys;
    expect(a).toMatchObject({ frame: 7, inTangent: { x: -5, y: 1 }, outTangent: { x: 7.5, y: -1 }, back: 2.5, amplitude: 4, period: 7.5 });
    // A period of 0 is derived from the segment's duration and so scales by itself.
    expect(b).toMatchObject({ frame: 32, inTangent: { x: -10, y: -2 }, outTangent: { x: 5, y: 1 }, period: 0 });
  });

  it('derives AUTO, AUTO_CLAMPED and VECTOR handles anew from the new timing', () => {
    const channel = createChannel('TRANSLATE_X', keysOf([[0, 0], [10, 5], [30, 2], [35, 8]], 'AUTO'), 'CONSTANT');
    const scaled = scaleKeysInTime(channel, 'all', 2, 0);
    const expected = createChannel('TRANSLATE_X', keysOf([[0, 0], [20, 5], [60, 2], [70, 8]], 'AUTO'), 'CONSTANT');
    expect(scaled.keys.map((k) => [k.frame, k.inTangent, k.outTangent])).toEqual(expected.keys.map((k) => [k.frame, k.inTangent, k.outTangent]));
  });

  it('scales only the chosen keys, and keeps the cycles', () => {
    const cycles: Cycles = { before: 'MIRROR', after: 'REPEAT', beforeCount: 2, afterCount: 0 };
    const channel = createChannel('TRANSLATE_X', keysOf([[0, 0], [10, 5], [20, 2]]), 'LINEAR', cycles);
    const scaled = scaleKeysInTime(channel, new Set([2, 3]), 0.5, 10);
    expect(scaled.keys.map((k) => k.frame)).toEqual([0, 10, 15]);
    expect(scaled.cycles).toBe(cycles);
    expect(scaled.extrapolation).toBe('LINEAR');
  });

  it('refuses a factor that is not positive and finite, two keys on one frame, and frames beyond ±1,048,574', () => {
    const channel = createChannel('TRANSLATE_Y', keysOf([[0, 0], [10, 5], [20, 2]]), 'CONSTANT');
    for (const k of [0, -1, Number.NaN, Number.POSITIVE_INFINITY]) {
      expect(() => scaleKeysInTime(channel, 'all', k, 0)).toThrow(/a time scale must be a positive finite number/);
    }
    expect(() => scaleKeysInTime(channel, new Set([3]), 0.5, 0)).toThrow(/TRANSLATE_Y: two keys on frame 10/);
    expect(() => scaleKeysInTime(channel, 'all', 60_000, 0)).toThrow(/key 3 would move from frame 20 to 1200000, beyond Blender's frame range ±1048574/);
    expect(() => scaleKeysInTime(channel, new Set([9]), 2, 0)).toThrow(/TRANSLATE_Y has no key with id 9/);
    expect(scaleKeysInTime(channel, 'all', 1, 0).keys.map((k) => k.frame)).toEqual([0, 10, 20]);
  });
});

describe('moving keys and inserting time', () => {
  const channel = createChannel('TRANSLATE_X', keysOf([[0, 0], [10, 5], [20, 2], [30, 7]]), 'CONSTANT');

  it('moves keys in time, values kept; refuses a collision and frames beyond Blender’s range', () => {
    expect(moveKeysInTime(channel, new Set([2, 3]), 2.5).keys.map((k) => [k.frame, k.value])).toEqual([[0, 0], [12.5, 5], [22.5, 2], [30, 7]]);
    expect(moveKeysInTime(channel, 'all', -100).keys.map((k) => k.frame)).toEqual([-100, -90, -80, -70]);
    expect(() => moveKeysInTime(channel, new Set([2]), 10)).toThrow(/TRANSLATE_X: two keys on frame 20/);
    expect(() => moveKeysInTime(channel, new Set([4]), MAX_FRAME)).toThrow(/beyond Blender's frame range/);
    expect(moveKeysInTime(channel, new Set([4]), MAX_FRAME - 30).frame(3)).toBe(MAX_FRAME);
    expect(() => moveKeysInTime(channel, 'all', Number.NaN)).toThrow(/a time offset must be a finite number of frames/);
  });

  it('inserts time: keys on or after the frame move, keys before it stay', () => {
    expect(insertTime(channel, 10, 6).keys.map((k) => k.frame)).toEqual([0, 16, 26, 36]);
    expect(insertTime(channel, 10.5, 6).keys.map((k) => k.frame)).toEqual([0, 10, 26, 36]);
    expect(insertTime(channel, 31, 6)).toBe(channel);
    // The keys that move keep their segments: the curve from the frame on is the old one, later.
    const moved = insertTime(createChannel('TRANSLATE_X', keysOf([[0, 0], [10, 5], [20, 2], [30, 7]], 'FREE'), 'CONSTANT'), 10, 6);
    const before = evaluatorOf(createChannel('TRANSLATE_X', keysOf([[0, 0], [10, 5], [20, 2], [30, 7]], 'FREE'), 'CONSTANT'));
    const after = evaluatorOf(moved);
    for (let f = 10; f <= 40; f += 0.25) expect(after(f + 6)).toBe(before(f));
  });

  it('removes time with negative frames, refusing where a key would reach or pass a key that stays', () => {
    expect(insertTime(channel, 20, -9.5).keys.map((k) => k.frame)).toEqual([0, 10, 10.5, 20.5]);
    expect(() => insertTime(channel, 20, -10)).toThrow(
      /TRANSLATE_X: removing 10 frames at frame 20 would move key 3 from frame 20 to 10, onto or past the key on frame 10/,
    );
    expect(() => insertTime(channel, 20, -15)).toThrow(ChannelError);
    // Nothing before the frame: all keys move, as far as they like.
    expect(insertTime(channel, -5, -50).keys.map((k) => k.frame)).toEqual([-50, -40, -30, -20]);
  });
});

/** Two objects with keys in several channels, a camera without keys, a fractional current frame. */
function keyedScene(): Scene {
  const scene = new Scene();
  scene.setTime({ frameStart: 1, frameEnd: 48, framesPerSecond: 24 });
  scene.setFrameCurrent(13);
  const channel = (type: Channel['type'], keys: Keyframe[], extrapolation: Extrapolation = 'CONSTANT') =>
    createChannel(type, keys, extrapolation);
  let id = 100;
  const key = (frame: number, value: number, handle: HandleType, interpolation: Interpolation = 'BEZIER', easing: Easing = 'AUTO') =>
    createKeyframe(id++, frame, value, {
      handle,
      interpolation,
      easing,
      inTangent: { x: -3, y: 1 },
      outTangent: { x: 2.5, y: 2 },
      period: 3,
      amplitude: 6,
    });
  const ball = new SceneObject(1, 'Sphere', { name: 'Ball' }, [
    channel('TRANSLATE_X', [key(1, 0, 'AUTO_CLAMPED'), key(13, 4, 'FREE', 'ELASTIC', 'EASE_OUT'), key(25, -1, 'ALIGNED', 'BACK'), key(48, 3, 'VECTOR')], 'LINEAR'),
    null,
    channel('TRANSLATE_Z', [key(0, 1, 'AUTO', 'BOUNCE', 'EASE_IN_OUT'), key(24, 0, 'AUTO'), key(36, 2, 'FREE', 'CONSTANT'), key(40, 2, 'AUTO')]),
  ]);
  const box = new SceneObject(2, 'Cube', { name: 'Box' }, [
    null,
    channel('TRANSLATE_Y', [key(5, 0, 'FREE', 'LINEAR'), key(20, 10, 'ALIGNED', 'SINE', 'EASE_IN_OUT'), key(30, 3, 'AUTO_CLAMPED')]),
    null,
    channel('ROTATE_X', [key(10, 90, 'AUTO'), key(30, 0, 'FREE', 'QUART')]),
  ]);
  scene.insertObject(ball);
  scene.insertObject(box);
  scene.insertObject(new SceneObject(3, 'Camera', { name: 'Camera' }));
  return scene;
}

/** Executes `command` on a history of `scene`; checks that undo restores the scene exactly and redo repeats it. */
function checkUndoRedo(scene: Scene, command: Command): string {
  const history = new History(scene);
  const before = writeScene(scene);
  history.execute(command);
  const after = writeScene(scene);
  expect(after).not.toBe(before);
  history.undo();
  expect(writeScene(scene)).toBe(before);
  history.redo();
  expect(writeScene(scene)).toBe(after);
  history.undo();
  return after;
}

/** Executes `command` and expects it refused with `message`, the scene and history unchanged. */
function expectRefused(scene: Scene, command: Command, message: RegExp): void {
  const history = new History(scene);
  const before = writeScene(scene);
  expect(() => history.execute(command)).toThrow(message);
  expect(writeScene(scene)).toBe(before);
  expect(history.canUndo).toBe(false);
}

describe('retime commands', () => {
  it('move, scale and insert time are each one undo step across objects and channels', () => {
    const scene = keyedScene();
    checkUndoRedo(scene, new MoveKeysInTimeCommand({ keys: [{ objectId: 1, channel: 'TRANSLATE_X', keyIds: new Set([101, 102]) }, { objectId: 2, channel: 3, keyIds: new Set([111]) }] }, 3));
    checkUndoRedo(scene, new MoveKeysInTimeCommand(ALL_OBJECTS, -7.25));
    checkUndoRedo(scene, new ScaleKeysInTimeCommand(ALL_OBJECTS, 0.5, 12));
    checkUndoRedo(scene, new ScaleKeysInTimeCommand({ objects: [2] }, 3, 0));
    checkUndoRedo(scene, new InsertTimeCommand(20, 10));
    checkUndoRedo(scene, new InsertTimeCommand(20, -3, [1]));
    checkUndoRedo(scene, new ConvertFrameRateCommand(30));
  });

  it('moves the chosen keys of several objects, the others stay; merges a channel chosen twice', () => {
    const scene = keyedScene();
    new MoveKeysInTimeCommand(
      {
        keys: [
          { objectId: 1, channel: 'TRANSLATE_X', keyIds: new Set([101]) },
          { objectId: 1, channel: 0, keyIds: new Set([102]) },
          { objectId: 2, channel: 'ROTATE_X', keyIds: new Set([112]) },
        ],
      },
      2,
    ).apply(scene);
    expect(scene.object(1)!.channels[0]!.keys.map((k) => k.frame)).toEqual([1, 15, 27, 48]);
    expect(scene.object(1)!.channels[2]!.keys.map((k) => k.frame)).toEqual([0, 24, 36, 40]);
    expect(scene.object(2)!.channels[3]!.keys.map((k) => k.frame)).toEqual([10, 32]);
  });

  it('scales only the given objects', () => {
    const scene = keyedScene();
    new ScaleKeysInTimeCommand({ objects: [2] }, 2, 10).apply(scene);
    expect(scene.object(1)!.channels[0]!.keys.map((k) => k.frame)).toEqual([1, 13, 25, 48]);
    expect(scene.object(2)!.channels[1]!.keys.map((k) => k.frame)).toEqual([0, 30, 50]);
  });

  it('refuses, changing nothing, and says which object and channel', () => {
    const scene = keyedScene();
    for (const k of [0, -2, Number.NaN, Number.POSITIVE_INFINITY]) {
      expectRefused(scene, new ScaleKeysInTimeCommand(ALL_OBJECTS, k, 0), /a time scale must be a positive finite number/);
    }
    // Even a scene without keys refuses a bad factor.
    expectRefused(new Scene(), new ScaleKeysInTimeCommand(ALL_OBJECTS, -1, 0), /a time scale must be a positive finite number/);
    // Box's channels are retimed after Ball's: Ball's must not have changed when Box's are refused.
    expectRefused(
      scene,
      new MoveKeysInTimeCommand({ keys: [{ objectId: 1, channel: 0, keyIds: new Set([101]) }, { objectId: 2, channel: 'TRANSLATE_Y', keyIds: new Set([108]) }] }, 15),
      /^object 2 "Box", TRANSLATE_Y: two keys on frame 20$/,
    );
    expectRefused(scene, new ScaleKeysInTimeCommand(ALL_OBJECTS, 30_000, 0), /^object 1 "Ball", TRANSLATE_X: key 103 would move from frame 48 to 1440000, beyond Blender's frame range ±1048574$/);
    expectRefused(scene, new InsertTimeCommand(24, -30), /^object 1 "Ball", TRANSLATE_X: removing 30 frames at frame 24 would move key 102/);
    expectRefused(scene, new ScaleKeysInTimeCommand({ objects: [1, 9] }, 2, 0), /no object with id 9/);
    expectRefused(scene, new MoveKeysInTimeCommand({ keys: [{ objectId: 1, channel: 0, keyIds: new Set([999]) }] }, 1), /TRANSLATE_X has no key with id 999/);
    expectRefused(scene, new ConvertFrameRateCommand(0), /frames per second must be a positive number, not 0/);
    expectRefused(scene, new ConvertFrameRateCommand(24 * 40_000), /at 960000 fps the end frame would be 1920000, beyond Blender.s frame range ±1048574/);
  });

  it('on random scenes: a retiming is refused without a change, or undone and redone exactly', () => {
    const retiming = fc.oneof(
      fc.record({ kind: fc.constant('scale' as const), k: fc.oneof(fc.double({ min: 0.2, max: 5, noNaN: true }), fc.constantFrom(0, -1, 1e6)), about: fc.integer({ min: -100, max: 100 }) }),
      fc.record({ kind: fc.constant('move' as const), offset: fc.double({ min: -50, max: 50, noNaN: true }), pick: fc.integer({ min: 0, max: 100 }) }),
      fc.record({ kind: fc.constant('insert' as const), frame: fc.integer({ min: -100, max: 100 }), frames: fc.integer({ min: -50, max: 50 }) }),
      fc.record({ kind: fc.constant('fps' as const), fps: fc.constantFrom(12, 25, 30, 60, 23.976) }),
    );
    fc.assert(
      fc.property(randomScene, retiming, (scene, r) => {
        let command: Command;
        if (r.kind === 'scale') command = new ScaleKeysInTimeCommand(ALL_OBJECTS, r.k, r.about);
        else if (r.kind === 'insert') command = new InsertTimeCommand(r.frame, r.frames);
        else if (r.kind === 'fps') command = new ConvertFrameRateCommand(r.fps);
        else {
          // Every second key of every keyed channel.
          const keys = scene.objects.flatMap((o) =>
            o.channels.flatMap((c, channel) => (c.keyCount > 0 ? [{ objectId: o.id, channel, keyIds: new Set(c.keys.filter((_, i) => (i + r.pick) % 2 === 0).map((k) => k.id)) }] : [])),
          );
          command = new MoveKeysInTimeCommand({ keys }, r.offset);
        }
        const history = new History(scene);
        const before = writeScene(scene);
        try {
          history.execute(command);
        } catch (error) {
          if (!(error instanceof ChannelError || error instanceof SceneError)) throw error;
          expect(writeScene(scene)).toBe(before);
          return;
        }
        const after = writeScene(scene);
        history.undo();
        expect(writeScene(scene)).toBe(before);
        history.redo();
        expect(writeScene(scene)).toBe(after);
      }),
      { numRuns: 150 },
    );
  });
});

describe('converting the frame rate', () => {
  it('24 → 30 fps scales keys, range and current frame by 1.25 about frame 0: it plays the same in seconds', () => {
    const scene = keyedScene();
    const before = new Scene();
    before.setTime(scene.time);
    for (const o of scene.objects) before.insertObject(new SceneObject(o.id, o.type, o.properties(), o.channels));
    const history = new History(scene);
    history.execute(new ConvertFrameRateCommand(30));
    expect(scene.time).toEqual({ frameStart: 1.25, frameEnd: 60, framesPerSecond: 30 });
    expect(scene.frameCurrent).toBe(16.25);
    const was = new Evaluator(before);
    const now = new Evaluator(scene);
    const a = new Float64Array(was.outputLength);
    const b = new Float64Array(now.outputLength);
    for (let t = -1; t <= 3; t += 1 / 96) {
      was.evaluate(24 * t, a);
      now.evaluate(30 * t, b);
      a.forEach((value, i) => expect(Math.abs(b[i]! - value)).toBeLessThan(1e-9));
    }
    history.undo();
    expect(scene.time).toEqual({ frameStart: 1, frameEnd: 48, framesPerSecond: 24 });
    expect(scene.frameCurrent).toBe(13);
  });

  it('keeps a fractional range exact rather than rounding it', () => {
    const scene = keyedScene();
    new ConvertFrameRateCommand(25).apply(scene);
    expect(scene.time).toEqual({ frameStart: 25 / 24, frameEnd: 50, framesPerSecond: 25 });
  });
});

interface ReferenceChannel {
  extrapolation: Extrapolation;
  cycles: Cycles | null;
  factor: number;
  about: number;
  keys: ReferenceKey[];
  blenderHandles: [number, number, number, number][];
  blenderShapeError: number;
  sampleStart: number;
  sampleStep: number;
  values: number[];
}

describe('scaling in time matches Blender 3.4 (keys and handles scaled, fcurve.update())', () => {
  const { source, data } = blenderReference<{ channels: ReferenceChannel[]; elasticUnscaledPeriodShapeErrors: number[] }>(
    'scripts/blender-retime-reference.py',
    'test/reference/blender-retime.json',
  );
  const channels = data.channels;
  let id = 1;
  const scaled = channels.map((channel) => {
    const keys = channel.keys.map((k) =>
      referenceKeyframe(id++, k),
    );
    return scaleKeysInTime(createChannel('TRANSLATE_X', keys, channel.extrapolation, channel.cycles), 'all', channel.factor, channel.about);
  });

  it(`covers every handle type and interpolation, cycles and factors below and above 1 (${source})`, () => {
    expect(channels.length).toBeGreaterThanOrEqual(150);
    const keys = channels.flatMap((c) => c.keys);
    expect(new Set(keys.map((k) => k.handle)).size).toBe(5);
    expect(new Set(keys.map((k) => k.interpolation)).size).toBe(13);
    expect(channels.some((c) => c.cycles !== null) && channels.some((c) => c.factor < 1) && channels.some((c) => c.factor > 1)).toBe(true);
  });

  it('Blender keeps each curve’s shape when ELASTIC’s period scales with the keys, and not when it stays', () => {
    // Blender's ELASTIC measures its period in frames: left as it is, the oscillation keeps its length in frames.
    for (const channel of channels) expect(channel.blenderShapeError).toBeLessThan(1e-5);
    const unscaled = data.elasticUnscaledPeriodShapeErrors;
    expect(unscaled.length).toBeGreaterThan(20);
    expect(unscaled.filter((e) => e > 1e-3).length).toBeGreaterThan(unscaled.length / 2);
  });

  it('derives the handles Blender derives after the scale', () => {
    let compared = 0;
    channels.forEach((channel, i) => {
      const tol = float32Tolerance(scaled[i]!.keys);
      scaled[i]!.keys.forEach((key, k) => {
        if (key.handle === 'ALIGNED' && illConditionedInFloat32(channel.keys[k]!)) return;
        const ours = [key.frame + key.inTangent.x, key.value + key.inTangent.y, key.frame + key.outTangent.x, key.value + key.outTangent.y];
        channel.blenderHandles[k]!.forEach((theirs, j) => {
          if (Math.abs(ours[j]! - theirs) > tol) throw new Error(`channel ${i} key ${k} (${key.handle}) handle ${j}: ours ${ours[j]}, Blender ${theirs}`);
          compared++;
        });
      });
    });
    expect(compared).toBeGreaterThan(2000);
  });

  it('evaluates the scaled curves as Blender does, within 1e-5 relative', () => {
    let compared = 0;
    channels.forEach((channel, i) => {
      const channelTol = float32Tolerance(scaled[i]!.keys);
      const evaluate = evaluatorOf(scaled[i]!);
      const first = scaled[i]!.frame(0);
      const last = scaled[i]!.frame(scaled[i]!.keyCount - 1);
      channel.values.forEach((theirs, s) => {
        const frame = channel.sampleStart + s * channel.sampleStep;
        const ours = evaluate(frame);
        // Beyond the keys a linear extrapolation carries the float32 error of Blender's end handle along.
        const beyond = Math.max(first - frame, frame - last, 0) / (last - first);
        const tol = Math.max(channelTol, 1e-5 * Math.abs(theirs)) * (1 + beyond);
        if (!(Math.abs(ours - theirs) <= tol)) throw new Error(`channel ${i} at frame ${frame}: ours ${ours}, Blender ${theirs}`);
        compared++;
      });
    });
    expect(compared).toBeGreaterThan(15_000);
  });
});

describe('scaling about a frame is exact (issue 27, finding 15)', () => {
  /** A double of at least 2^-148 (or 0) as an exact fraction: its numerator over 2^200. */
  const exact = (x: number): bigint => {
    const view = new DataView(new ArrayBuffer(8));
    view.setFloat64(0, x);
    const bits = view.getBigUint64(0);
    const exponent = Number((bits >> 52n) & 0x7ffn);
    const mantissa = (bits & ((1n << 52n) - 1n)) | (exponent === 0 ? 0n : 1n << 52n);
    const shift = BigInt(Math.max(exponent, 1) - 1075 + 200);
    return (x < 0 ? -1n : 1n) * (mantissa << shift);
  };
  const SCALE = 1n << 200n;
  const ulp = (x: number) => {
    const view = new DataView(new ArrayBuffer(8));
    view.setFloat64(0, Math.abs(x));
    view.setBigUint64(0, view.getBigUint64(0) + 1n);
    return view.getFloat64(0) - Math.abs(x);
  };

  it('gives about + (frame − about) · factor within an ulp of its exact value, where three roundings gave thousands', () => {
    // Frames in 1/1024ths, as a mouse places them: far from the smallest doubles, where every sum rounds anyway.
    const frame = fc.integer({ min: -MAX_FRAME * 1024, max: MAX_FRAME * 1024 }).map((k) => k / 1024);
    fc.assert(
      fc.property(frame, frame, fc.double({ min: 0.5, max: 2, noNaN: true }), (f, about, factor) => {
        // The exact result times 2^400, then rounded once to a double.
        const value = exact(about) * SCALE + (exact(f) - exact(about)) * exact(factor);
        const expected = Number(value / SCALE) / 2 ** 200;
        const ours = scaledFrame(f, about, factor);
        expect(Math.abs(ours - expected)).toBeLessThanOrEqual(ulp(expected));
      }),
      { numRuns: 2000 },
    );
  });

  it('moves nothing at a scale of 1, about any frame, and refuses to scale about one beyond Blender’s range', () => {
    const channel = createChannel('TRANSLATE_X', [createKeyframe(1, 10.3, 0), createKeyframe(2, 37, 1), createKeyframe(3, 1000, 2)], 'CONSTANT');
    expect(scaleKeysInTime(channel, 'all', 1, 1_048_574).keys.map((k) => k.frame)).toEqual([10.3, 37, 1000]);
    expect(scaleKeysInTime(channel, 'all', 1.0000001, 1_048_574).keys[0]!.frame).toBeCloseTo(10.3 + (10.3 - 1_048_574) * 1e-7, 9);
    expect(() => scaleKeysInTime(channel, 'all', 1, 1e17)).toThrow(/the frame to scale about 100000000000000000 lies beyond Blender's frame range/);
  });
});
