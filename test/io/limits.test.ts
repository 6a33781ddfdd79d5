import fc from 'fast-check';
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { ChannelError, createChannel } from '../../src/core/Channel.js';
import { ChannelCommand } from '../../src/core/commands/ChannelCommand.js';
import type { Command } from '../../src/core/commands/Command.js';
import { CreateObjectCommand, SetObjectPropertiesCommand } from '../../src/core/commands/ObjectCommands.js';
import { SetTimeCommand } from '../../src/core/commands/SetTimeCommand.js';
import { Evaluator } from '../../src/core/Evaluator.js';
import { History } from '../../src/core/History.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import * as keyEdits from '../../src/core/keyEdits.js';
import { MAX_FRAME, MAX_VALUE, MIN_SPAN } from '../../src/core/limits.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import { CYCLE_MODES, EASINGS, EXTRAPOLATIONS, HANDLE_TYPES, INTERPOLATIONS } from '../../src/core/types.js';
import { readScene } from '../../src/io/readScene.js';
import { SceneFileError } from '../../src/io/SceneFileError.js';
import { writeScene } from '../../src/io/writeScene.js';

const BALL = readFileSync('examples/bouncing-ball.apg.xml', 'utf8');

/** The error reading `text` gives, checked to be a SceneFileError on the line of `needle`. */
function refusal(text: string, needle: string): SceneFileError {
  expect(text).toContain(needle);
  try {
    readScene(text);
  } catch (error) {
    expect(error).toBeInstanceOf(SceneFileError);
    const e = error as SceneFileError;
    expect(e.line, e.message).toBe(text.slice(0, text.indexOf(needle)).split('\n').length);
    return e;
  }
  throw new Error(`the file with ${needle} was read`);
}

/** Runs `command` on the ball and expects it refused with `message`, the scene and history unchanged. */
function expectRefused(command: (scene: Scene) => Command, message: RegExp): void {
  const scene = readScene(BALL);
  const history = new History(scene);
  const before = writeScene(scene);
  expect(() => history.execute(command(scene))).toThrow(message);
  expect(writeScene(scene)).toBe(before);
  expect(history.canUndo).toBe(false);
}

const ballKeys = (scene: Scene) => scene.requireObject(2).channel('TRANSLATE_Y').keys;
const editBallHeight = (edit: ConstructorParameters<typeof ChannelCommand>[3]) => () => new ChannelCommand('Edit', 2, 'TRANSLATE_Y', edit);

describe("frames stay within Blender's range (finding 6)", () => {
  it('the reader refuses a frame range, current frame or key beyond it, with the line', () => {
    const beyond = /lies beyond Blender's frame range ±1048574/;
    expect(refusal(BALL.replace('FrameEnd="48"', 'FrameEnd="1e300"'), 'FrameEnd="1e300"').message).toMatch(beyond);
    expect(refusal(BALL.replace('FrameStart="0" FrameEnd="48"', 'FrameStart="1e20" FrameEnd="1.0000000000001e20"'), 'FrameStart="1e20"').message).toMatch(beyond);
    expect(refusal(BALL.replace('FrameEnd="48"', 'FrameEnd="1000000000"'), 'FrameEnd="1000000000"').message).toMatch(beyond);
    expect(refusal(BALL.replace('FrameCurrent="0"', 'FrameCurrent="-2000000"'), 'FrameCurrent="-2000000"').message).toMatch(beyond);
    const key = refusal(BALL.replace('Frame="12" Value="0.5"', 'Frame="1048575" Value="0.5"'), 'Frame="1048575"');
    expect([key.element, key.message]).toEqual(['Keyframe', `line ${key.line}, <Keyframe>: Frame 1048575 lies beyond Blender's frame range ±1048574`]);
    // The range's own ends are allowed.
    expect(readScene(BALL.replace('FrameStart="0" FrameEnd="48"', `FrameStart="${-MAX_FRAME}" FrameEnd="${MAX_FRAME}"`)).time.frameEnd).toBe(MAX_FRAME);
  });

  it('the commands refuse it, changing nothing: the frame range, the current frame, key edits', () => {
    const beyond = /beyond Blender's frame range ±1048574/;
    expectRefused(() => new SetTimeCommand({ frameEnd: 1e9 }), beyond);
    expectRefused(() => new SetTimeCommand({ frameStart: -1e20 }), beyond);
    expectRefused(editBallHeight((c, s) => keyEdits.insertKey(c, s.allocateId(), MAX_FRAME + 1, 0)), beyond);
    expectRefused(editBallHeight((c) => keyEdits.setKeyFields(c, new Set([ballKeys(readScene(BALL))[0]!.id]), { frame: -1e7 })), beyond);
    expectRefused(editBallHeight((c) => keyEdits.moveKeys(c, new Set(c.keys.map((k) => k.id)), MAX_FRAME, 0)), beyond);
    expectRefused(editBallHeight((c, s) => keyEdits.pasteKeys(c, c.keys, 2e6, () => s.allocateId()).channel), beyond);
    const scene = new Scene();
    expect(() => scene.setFrameCurrent(MAX_FRAME + 0.5)).toThrow(beyond);
    expect(scene.frameCurrent).toBe(0);
    expect(() => createChannel('TRANSLATE_X', [createKeyframe(1, -1e300, 0)], 'CONSTANT')).toThrow(ChannelError);
  });
});

describe('values stay within ±MAX_VALUE, and a curve evaluates to finite numbers everywhere (finding 7)', () => {
  it('the reader refuses a value, tangent, easing parameter or static vector beyond it, with the line', () => {
    const beyond = /lies beyond ±1e\+15, the largest value/;
    expect(refusal(BALL.replace('Value="4"', 'Value="1e308"'), 'Value="1e308"').message).toMatch(beyond);
    expect(refusal(BALL.replace('Value="4"', 'Value="-1.0000000000000002e15"'), 'Value="-1.0000000000000002e15"').message).toMatch(beyond);
    expect(refusal(BALL.replace('<OutTangent x="4" y="1"/>', '<OutTangent x="4" y="1e16"/>'), 'y="1e16"').message).toMatch(/OutTangent y 10000000000000000 lies beyond/);
    expect(refusal(BALL.replace('Frame="12" Value="0.5" Handle="FREE"', 'Frame="12" Value="0.5" Handle="FREE" Back="1e300"'), 'Back="1e300"').message).toMatch(beyond);
    const elastic = 'Frame="12" Value="0.5" Handle="FREE" Interpolation="ELASTIC" Period="1e-300"';
    expect(refusal(BALL.replace('Frame="12" Value="0.5" Handle="FREE" Interpolation="BEZIER"', elastic), elastic).message).toMatch(/Period 1e-300 is neither 0 nor at least/);
    expect(refusal(BALL.replace('<Vector3D x="16"', '<Vector3D x="1e300"'), 'x="1e300"').message).toMatch(/the scale x 1e\+300 lies beyond/);
    // The bound itself reads, and evaluates on the key to itself.
    const scene = readScene(BALL.replace('Value="4"', 'Value="1e15"'));
    expect(new Evaluator(scene).evaluateChannel(2, 'TRANSLATE_Y', 0)).toBe(1e15);
  });

  it('createChannel and the commands refuse them, changing nothing', () => {
    const beyond = /lies beyond ±1e\+15/;
    expect(() => createChannel('TRANSLATE_X', [createKeyframe(1, 0, 1e308)], 'CONSTANT')).toThrow(beyond);
    expect(() => createChannel('TRANSLATE_X', [createKeyframe(1, 0, 0, { handle: 'FREE', outTangent: { x: 1, y: -1e300 } })], 'CONSTANT')).toThrow(beyond);
    expectRefused(editBallHeight((c, s) => keyEdits.insertKey(c, s.allocateId(), 5, -1e308)), beyond);
    expectRefused(editBallHeight((c) => keyEdits.setKeyFields(c, new Set([c.keys[0]!.id]), { value: 2e15 })), beyond);
    expectRefused(editBallHeight((c) => keyEdits.setTangent(c, c.keys[1]!.id, 'out', { x: 1, y: 1e200 })), beyond);
    expectRefused(editBallHeight((c) => keyEdits.setEasing(c, new Set([c.keys[0]!.id]), { amplitude: 1e16 })), beyond);
    expectRefused(editBallHeight((c) => keyEdits.moveKeys(c, new Set([c.keys[0]!.id]), 0, MAX_VALUE)), beyond);
    expectRefused(() => new SetObjectPropertiesCommand(2, { translation: { x: 0, y: 1e300, z: 0 } }), /the translation y 1e\+300 lies beyond/);
    const scene = new Scene();
    expect(() => new History(scene).execute(new CreateObjectCommand(scene, 'Cube', { pivot: { x: -1e16, y: 0, z: 0 } }))).toThrow(beyond);
    expect(scene.objects).toEqual([]);
  });

  it('a channel the rules accept evaluates to finite numbers on its keys and anywhere in the frame range', () => {
    // Extreme but allowed numbers: frames anywhere in the range, close together or far apart; values, tangents and
    // easing parameters up to the bound; every handle, interpolation, extrapolation and cycle.
    const frame = fc.oneof(fc.double({ min: -MAX_FRAME, max: MAX_FRAME, noNaN: true }), fc.constantFrom(-MAX_FRAME, MAX_FRAME, 0, 5e-324, MIN_SPAN));
    const value = fc.oneof(fc.double({ min: -MAX_VALUE, max: MAX_VALUE, noNaN: true }), fc.constantFrom(-MAX_VALUE, MAX_VALUE));
    const key = fc.record({
      frame,
      value,
      handle: fc.constantFrom(...HANDLE_TYPES),
      interpolation: fc.constantFrom(...INTERPOLATIONS),
      easing: fc.constantFrom(...EASINGS),
      back: value,
      amplitude: value,
      period: fc.oneof(value, fc.constant(0), fc.double({ min: MIN_SPAN, max: 1, noNaN: true })),
      tangents: fc.tuple(value, value, value, value),
    });
    const cycles = fc.option(
      fc.record({
        before: fc.constantFrom(...CYCLE_MODES),
        after: fc.constantFrom(...CYCLE_MODES),
        beforeCount: fc.integer({ min: 0, max: 3 }),
        afterCount: fc.integer({ min: 0, max: 3 }),
      }),
    );
    let accepted = 0;
    fc.assert(
      fc.property(
        fc.uniqueArray(key, { minLength: 1, maxLength: 5, selector: (k) => k.frame, comparator: 'SameValueZero' }),
        fc.constantFrom(...EXTRAPOLATIONS),
        cycles,
        fc.array(frame, { maxLength: 20 }),
        (specs, extrapolation, cycle, frames) => {
          const keys = specs.map((k, i) =>
            createKeyframe(i + 1, k.frame, k.value, {
              ...k,
              inTangent: { x: k.tangents[0], y: k.tangents[1] },
              outTangent: { x: k.tangents[2], y: k.tangents[3] },
            }),
          );
          let channel;
          try {
            channel = createChannel('TRANSLATE_Y', keys, extrapolation, cycle);
          } catch (error) {
            if (error instanceof ChannelError) return;
            throw error;
          }
          accepted++;
          const scene = new Scene();
          scene.insertObject(new SceneObject(100, 'Cube', {}, [null, channel]));
          const evaluator = new Evaluator(scene);
          for (const f of [...channel.keys.map((k) => k.frame), -MAX_FRAME, MAX_FRAME, ...frames]) {
            const y = evaluator.evaluateChannel(100, 'TRANSLATE_Y', f);
            expect(Number.isFinite(y), `value ${y} at frame ${f}`).toBe(true);
          }
        },
      ),
      { numRuns: 3000 },
    );
    // Most channels are accepted, so the property is not vacuous.
    expect(accepted).toBeGreaterThan(1500);
  });
});
