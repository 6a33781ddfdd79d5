import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createChannel } from '../../src/core/Channel.js';
import { Evaluator } from '../../src/core/Evaluator.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import { segmentValueRange } from '../../src/core/Segment.js';
import { HANDLE_TYPES, INTERPOLATIONS } from '../../src/core/types.js';

const segment = fc.record({
  duration: fc.double({ min: 0.5, max: 40, noNaN: true }),
  values: fc.tuple(fc.double({ min: -20, max: 20, noNaN: true }), fc.double({ min: -20, max: 20, noNaN: true })),
  handles: fc.tuple(fc.constantFrom(...HANDLE_TYPES), fc.constantFrom(...HANDLE_TYPES)),
  interpolation: fc.constantFrom(...INTERPOLATIONS),
  // Tangents that may reach past the other key: evaluation shortens them, and so must the range.
  tangents: fc.tuple(fc.double({ min: 0, max: 60, noNaN: true }), fc.double({ min: -60, max: 60, noNaN: true }), fc.double({ min: -60, max: 0, noNaN: true }), fc.double({ min: -60, max: 60, noNaN: true })),
});

describe('the values a segment passes through', () => {
  it('hold every value the curve takes between its keys, and a Bezier reaches its bounds', () => {
    fc.assert(
      fc.property(segment, ({ duration, values, handles, interpolation, tangents: [ox, oy, ix, iy] }) => {
        const start = createKeyframe(1, 0, values[0], { handle: handles[0], interpolation, outTangent: { x: ox, y: oy } });
        const end = createKeyframe(2, duration, values[1], { handle: handles[1], inTangent: { x: ix, y: iy } });
        const channel = createChannel('TRANSLATE_X', [start, end], 'CONSTANT');
        const scene = new Scene();
        const object = new SceneObject(10, 'Cube');
        object.channels[0] = channel;
        scene.insertObject(object);
        const evaluator = new Evaluator(scene);
        const [min, max] = segmentValueRange(channel.data, 0);
        const tolerance = 1e-9 * (1 + Math.abs(min) + Math.abs(max));
        let [lowest, highest] = [Infinity, -Infinity];
        for (let i = 0; i <= 400; i++) {
          const y = evaluator.evaluateChannel(10, 'TRANSLATE_X', (duration * i) / 400);
          lowest = Math.min(lowest, y);
          highest = Math.max(highest, y);
        }
        // An easing's range is sampled, at other frames than here: its bounds may be a little inside.
        const slack = interpolation === 'BEZIER' || interpolation === 'LINEAR' || interpolation === 'CONSTANT' ? tolerance : 0.01 * (highest - lowest) + tolerance;
        expect(lowest).toBeGreaterThanOrEqual(min - slack);
        expect(highest).toBeLessThanOrEqual(max + slack);
        if (interpolation === 'BEZIER') {
          expect(min).toBeGreaterThanOrEqual(lowest - 1e-3 * (1 + highest - lowest));
          expect(max).toBeLessThanOrEqual(highest + 1e-3 * (1 + highest - lowest));
        }
      }),
      { numRuns: 500 },
    );
  });
});
