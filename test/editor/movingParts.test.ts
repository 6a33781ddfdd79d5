import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createChannel } from '../../src/core/Channel.js';
import { endSlope } from '../../src/core/Evaluator.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import { frameShiftLimits, moveKeys, setTangent } from '../../src/core/keyEdits.js';
import { HANDLE_TYPES, INTERPOLATIONS } from '../../src/core/types.js';
import { extrapolationChanges, keyMoves, movingKeys, segmentChanges } from '../../src/editor/MovingParts.js';
import type { Channel } from '../../src/core/Channel.js';

/** A channel of 2 to 12 keys one to four frames apart, with any handle type and interpolation. */
const channel = fc
  .array(
    fc.record({
      gap: fc.integer({ min: 1, max: 4 }),
      value: fc.double({ min: -10, max: 10, noNaN: true }),
      handle: fc.constantFrom(...HANDLE_TYPES),
      interpolation: fc.constantFrom(...INTERPOLATIONS),
      tangent: fc.double({ min: -3, max: 3, noNaN: true }),
    }),
    { minLength: 2, maxLength: 12 },
  )
  .chain((specs) =>
    fc.tuple(
      fc.constant(specs),
      fc.subarray(specs.map((_, i) => i + 1), { minLength: 1 }),
      fc.constantFrom('CONSTANT' as const, 'LINEAR' as const),
    ),
  )
  .map(([specs, dragged, extrapolation]) => {
    let frame = 0;
    const keys = specs.map((s, i) => {
      frame += s.gap;
      return createKeyframe(i + 1, frame, s.value, {
        handle: s.handle,
        interpolation: s.interpolation,
        inTangent: { x: -1, y: s.tangent },
        outTangent: { x: 1, y: -s.tangent },
      });
    });
    return { before: createChannel('TRANSLATE_X', keys, extrapolation), dragged: new Set(dragged) };
  });

/** What the drawing of a segment, and of each end's extrapolation, depends on. */
const segmentShape = (c: Channel, i: number) => JSON.stringify([c.keys[i], c.keys[i + 1]]);
const endShape = (c: Channel, end: 'start' | 'end') => {
  const key = end === 'start' ? c.keys[0] : c.keys[c.keys.length - 1];
  return JSON.stringify([key!.frame, key!.value, endSlope(c, end)]);
};

describe('MovingParts', () => {
  it('marks every part a key drag changes, so the parts left unmarked can stay drawn', () => {
    fc.assert(
      fc.property(channel, fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -5, max: 5, noNaN: true }), ({ before, dragged }, t, dValue) => {
        const limits = frameShiftLimits(before, dragged);
        const dFrame = Math.max(limits.min, Math.min(limits.max, t * 3)) * 0.99;
        const after = moveKeys(before, dragged, dFrame, dValue);
        const flags = movingKeys(before, dragged);
        for (let i = 0; i < before.keys.length; i++) {
          if (JSON.stringify(before.keys[i]) !== JSON.stringify(after.keys[i])) expect(flags[i]).toBe(1);
          if (i < before.keys.length - 1 && segmentShape(before, i) !== segmentShape(after, i)) {
            expect(segmentChanges(flags, i)).toBe(true);
            // Both its keys are drawn over it, as in a full drawing.
            expect(keyMoves(flags, i) && keyMoves(flags, i + 1)).toBe(true);
          }
        }
        for (const end of ['start', 'end'] as const) {
          if (endShape(before, end) !== endShape(after, end)) expect(extrapolationChanges(flags, end)).toBe(true);
        }
      }),
      { numRuns: 500 },
    );
  });

  it('marks what a handle drag changes', () => {
    fc.assert(
      fc.property(channel, fc.double({ min: -4, max: 4, noNaN: true }), fc.double({ min: -4, max: 4, noNaN: true }), ({ before, dragged }, x, y) => {
        const id = [...dragged][0]!;
        let after: Channel;
        try {
          after = setTangent(before, id, x < 0 ? 'in' : 'out', { x, y });
        } catch {
          return; // A tangent the rules refuse: the drag keeps its last position.
        }
        const flags = movingKeys(before, new Set([id]));
        for (let i = 0; i < before.keys.length - 1; i++) {
          if (segmentShape(before, i) !== segmentShape(after, i)) expect(segmentChanges(flags, i)).toBe(true);
        }
        for (const end of ['start', 'end'] as const) {
          if (endShape(before, end) !== endShape(after, end)) expect(extrapolationChanges(flags, end)).toBe(true);
        }
      }),
      { numRuns: 300 },
    );
  });

  it('leaves the far parts of a long curve unmarked', () => {
    const keys = Array.from({ length: 20 }, (_, i) => createKeyframe(i + 1, i * 2, Math.sin(i)));
    // Key id 10 is at index 9: it and its neighbours change; the keys beside those end changed segments.
    const flags = movingKeys(createChannel('ROTATE_Y', keys, 'CONSTANT'), new Set([10]));
    expect([...flags].map((f, i) => (f ? i : -1)).filter((i) => i >= 0)).toEqual([8, 9, 10]);
    expect([...flags.keys()].filter((i) => keyMoves(flags, i))).toEqual([7, 8, 9, 10, 11]);
    expect([...flags.keys()].filter((i) => i < 19 && segmentChanges(flags, i))).toEqual([7, 8, 9, 10]);
    expect(extrapolationChanges(flags, 'start') || extrapolationChanges(flags, 'end')).toBe(false);
  });
});
