import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createChannel } from '../../src/core/Channel.js';
import { curveBreaks } from '../../src/core/curveBreaks.js';
import { Evaluator } from '../../src/core/Evaluator.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import { EASINGS, EXTRAPOLATIONS, HANDLE_TYPES, INTERPOLATIONS } from '../../src/core/types.js';
import '../support/fastCheckSetup.js';
import { anyCycles } from '../support/animatedScene.js';

/** Curves as animators make them (keys 2 to 12 frames apart, moderate handles), any interpolation, and cycles. */
const curve = fc.record({
  extrapolation: fc.constantFrom(...EXTRAPOLATIONS),
  cycles: fc.option(anyCycles),
  first: fc.integer({ min: -10, max: 10 }),
  keys: fc.array(
    fc.record({
      gap: fc.double({ min: 2, max: 12, noNaN: true }),
      value: fc.double({ min: -5, max: 5, noNaN: true }),
      handle: fc.constantFrom(...HANDLE_TYPES),
      interpolation: fc.constantFrom(...INTERPOLATIONS),
      easing: fc.constantFrom(...EASINGS),
      inY: fc.double({ min: -3, max: 3, noNaN: true }),
      outY: fc.double({ min: -3, max: 3, noNaN: true }),
    }),
    { minLength: 1, maxLength: 5 },
  ),
});

function sceneOf(spec: typeof curve extends fc.Arbitrary<infer T> ? T : never) {
  const scene = new Scene();
  let frame = spec.first;
  const keys = spec.keys.map((k) => {
    const key = createKeyframe(scene.allocateId(), frame, k.value, {
      handle: k.handle,
      interpolation: k.interpolation,
      easing: k.easing,
      inTangent: { x: -k.gap * 0.4, y: k.inY },
      outTangent: { x: k.gap * 0.4, y: k.outY },
    });
    frame += k.gap;
    return key;
  });
  const channel = createChannel('TRANSLATE_X', keys, spec.extrapolation, spec.cycles);
  const object = new SceneObject(scene.allocateId(), 'Cube', {}, [channel]);
  scene.insertObject(object);
  return { scene, object, channel };
}

describe('slopes from the Evaluator', () => {
  it('are the curve\'s own slope, on one side or the other of a key, with cycles, easings and extrapolation', () => {
    fc.assert(
      fc.property(curve, fc.array(fc.double({ min: -60, max: 80, noNaN: true }), { minLength: 1, maxLength: 20 }), (spec, frames) => {
        const { scene, object } = sceneOf(spec);
        const evaluator = new Evaluator(scene);
        const values = new Float64Array(evaluator.outputLength);
        const slopes = new Float64Array(evaluator.outputLength);
        const c = evaluator.offsetOf(object.id);
        const h = 1e-6;
        // Beside a break the differences would straddle it (an eased segment may jump just after its key).
        const breaks = curveBreaks(sceneOf(spec).channel, -100, 100, 10_000)!;
        for (const frame of frames.filter((f) => breaks.every((b) => Math.abs(f - b) > 1e-4))) {
          evaluator.evaluateChannels([c], 1, frame, values, slopes);
          const value = evaluator.evaluateChannel(object.id, 0, frame);
          expect(values[c]).toBe(value);
          const before = (value - evaluator.evaluateChannel(object.id, 0, frame - h)) / h;
          const after = (evaluator.evaluateChannel(object.id, 0, frame + h) - value) / h;
          const near = (d: number) => Math.abs(slopes[c]! - d) <= 1e-3 * (1 + Math.abs(d));
          expect(near(before) || near(after), `frame ${frame}: ${slopes[c]} against ${before} and ${after}`).toBe(true);
        }
        evaluator.dispose();
      }),
      { numRuns: 300 },
    );
  });

  it('break only where curveBreaks says: between two of its frames value and slope run on smoothly', () => {
    fc.assert(
      fc.property(curve, (spec) => {
        const { scene, object, channel } = sceneOf(spec);
        const evaluator = new Evaluator(scene);
        const breaks = curveBreaks(channel, -60, 80, 10_000)!;
        // Between neighbouring breaks, slopes from the Evaluator agree with the chord of the values they integrate.
        const bounds = [-60, ...breaks, 80];
        for (let i = 0; i + 1 < bounds.length; i++) {
          const a = bounds[i]!;
          const b = bounds[i + 1]!;
          if (b - a < 1e-3) continue;
          const [u, v] = [a + (b - a) * 0.25, a + (b - a) * 0.75];
          const values = new Float64Array(evaluator.outputLength);
          const slopes = new Float64Array(evaluator.outputLength);
          const c = evaluator.offsetOf(object.id);
          // The integral of the slope over [u, v] by Simpson's rule on 256 pieces (ELASTIC's swings are a few frames
          // apart) is the change of value.
          const pieces = 256;
          let integral = 0;
          for (let k = 0; k <= pieces; k++) {
            evaluator.evaluateChannels([c], 1, u + ((v - u) * k) / pieces, values, slopes);
            integral += slopes[c]! * (k === 0 || k === pieces ? 1 : k % 2 === 1 ? 4 : 2);
          }
          integral *= (v - u) / (3 * pieces);
          const change = evaluator.evaluateChannel(object.id, 0, v) - evaluator.evaluateChannel(object.id, 0, u);
          expect(Math.abs(integral - change), `piece ${a}..${b}`).toBeLessThan(2e-3 * (1 + Math.abs(change)));
        }
        evaluator.dispose();
      }),
      { numRuns: 200 },
    );
  });
});
