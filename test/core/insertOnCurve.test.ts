import { readFileSync } from 'node:fs';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createChannel } from '../../src/core/Channel.js';
import { Evaluator } from '../../src/core/Evaluator.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import { insertKeyOnCurve } from '../../src/core/keyEdits.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import { HANDLE_TYPES } from '../../src/core/types.js';
import { readScene } from '../../src/io/readScene.js';

/** Animation magnitudes: denormal tangents (1e-320) are a different story, checked by the handle tests. */
const tidy = (x: number) => (Math.abs(x) < 1e-6 ? 0 : x);
const key = fc.record({
  value: fc.double({ min: -50, max: 50, noNaN: true }).map(tidy),
  handle: fc.constantFrom(...HANDLE_TYPES),
  // An eased segment is one easing from key to key: a key inserted in it changes the curve, as in Blender.
  interpolation: fc.constantFrom('BEZIER' as const, 'LINEAR' as const, 'CONSTANT' as const),
  t: fc
    .tuple(fc.double({ min: -30, max: 0, noNaN: true }), fc.double({ min: -30, max: 30, noNaN: true }), fc.double({ min: 0, max: 30, noNaN: true }), fc.double({ min: -30, max: 30, noNaN: true }))
    .map((t) => t.map(tidy) as [number, number, number, number]),
});

function sceneOf(channel: ReturnType<typeof createChannel>): { scene: Scene; evaluator: Evaluator } {
  const scene = new Scene();
  const object = new SceneObject(1, 'Cube');
  object.channels[0] = channel;
  scene.insertObject(object);
  return { scene, evaluator: new Evaluator(scene) };
}

describe('inserting a key on a curve', () => {
  it('puts the key exactly on the frame asked for, a whole frame or a fraction', () => {
    fc.assert(
      fc.property(fc.array(key, { minLength: 2, maxLength: 5 }), fc.integer({ min: 1, max: 999 }), fc.boolean(), (specs, at, whole) => {
        const keys = specs.map((s, i) =>
          createKeyframe(i + 1, i * 10, s.value, {
            handle: s.handle,
            interpolation: 'BEZIER',
            inTangent: { x: s.t[0], y: s.t[1] },
            outTangent: { x: s.t[2], y: s.t[3] },
          }),
        );
        const channel = createChannel('TRANSLATE_X', keys, 'CONSTANT');
        const span = (keys.length - 1) * 10;
        const frame = whole ? 1 + (at % (span - 1)) : Math.round(((at / 1000) * span) * 1000) / 1000;
        if (frame % 10 === 0) return;
        const before = sceneOf(channel).evaluator;
        const inserted = insertKeyOnCurve(channel, 99, frame, (f) => before.evaluateChannel(1, 'TRANSLATE_X', f));
        expect(inserted.keys.find((k) => k.id === 99)!.frame).toBe(frame);
      }),
      { numRuns: 500 },
    );
    // The bouncing ball's height, which the solve alone put at 9.000000000004562, 16.000000000000014 and so on.
    const scene = readScene(readFileSync('examples/bouncing-ball.apg.xml', 'utf8'));
    const evaluator = new Evaluator(scene);
    const height = scene.requireObject(2).channel('TRANSLATE_Y');
    for (let frame = 1; frame < 48; frame++) {
      const inserted = insertKeyOnCurve(height, 999, frame, (f) => evaluator.evaluateChannel(2, 'TRANSLATE_Y', f));
      expect(inserted.keys.map((k) => k.frame)).toContain(frame);
    }
  });

  it('keeps the curve: values at 50 frames between the keys are unchanged, for every handle type and overshooting tangents', () => {
    fc.assert(
      fc.property(fc.array(key, { minLength: 2, maxLength: 5 }), fc.double({ min: 0.01, max: 0.99, noNaN: true }), fc.nat(), (specs, where, pickSegment) => {
        const keys = specs.map((s, i) =>
          createKeyframe(i + 1, i * 10, s.value, {
            handle: s.handle,
            interpolation: s.interpolation,
            inTangent: { x: s.t[0], y: s.t[1] },
            outTangent: { x: s.t[2], y: s.t[3] },
          }),
        );
        const channel = createChannel('TRANSLATE_X', keys, 'LINEAR');
        const segment = pickSegment % (keys.length - 1);
        const frame = segment * 10 + where * 10;
        const before = sceneOf(channel).evaluator;
        const after = sceneOf(insertKeyOnCurve(channel, 99, frame, (f) => before.evaluateChannel(1, 'TRANSLATE_X', f))).evaluator;
        const scale = Math.max(1, ...specs.map((s) => Math.abs(s.value)), ...specs.flatMap((s) => s.t.map(Math.abs)));
        // Between the first and the last key. (Beyond them a LINEAR end key follows the chord to its neighbour, as in
        // Blender, and a new neighbour changes that chord.)
        // Both curves are evaluated to about 1e-9 frames, which on a steep part is the slope times that in value; each
        // of the two may be off by that, so they differ by up to twice it.
        for (let i = 0; i <= 50; i++) {
          const f = (i / 50) * (keys.length - 1) * 10;
          const value = before.evaluateChannel(1, 'TRANSLATE_X', f);
          // The steeper one-sided slope: at a key, or where a segment turns sharply, the central one is too flat.
          const at = (g: number) => before.evaluateChannel(1, 'TRANSLATE_X', g);
          const slope = Math.max(Math.abs(at(f + 1e-4) - value), Math.abs(value - at(f - 1e-4))) / 1e-4;
          expect(Math.abs(after.evaluateChannel(1, 'TRANSLATE_X', f) - value)).toBeLessThan(2e-9 * scale * (1 + slope));
        }
      }),
      { numRuns: 500 },
    );
  });
});
