import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createChannel } from '../../src/core/Channel.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import type { HandleType } from '../../src/core/types.js';

function channel(handle: HandleType, points: [number, number][], extrapolation: 'CONSTANT' | 'LINEAR' = 'CONSTANT') {
  return createChannel(
    'TRANSLATE_X',
    points.map(([f, v], i) => createKeyframe(i + 1, f, v, { handle })),
    extrapolation,
  );
}

/** Absolute handle positions [left x, left y, right x, right y] per key. */
function handles(c: ReturnType<typeof channel>): number[][] {
  return c.keys.map((k) => [k.frame + k.inTangent.x, k.value + k.inTangent.y, k.frame + k.outTangent.x, k.value + k.outTangent.y]);
}

const POINTS: [number, number][] = [
  [0, 0],
  [10, 5],
  [30, 2],
  [35, 8],
];

describe('auto handles (Blender 3.4, smoothing None)', () => {
  it('AUTO gives the handles Blender gives for keys (0,0) (10,5) (30,2) (35,8)', () => {
    const expected = [
      [-3.9041, 0, 3.9041, 0],
      [6.0959, 4.3168, 17.8082, 6.3664],
      [22.1918, -2.0993, 31.9521, 3.0248],
      [33.0479, 8, 36.9521, 8],
    ];
    handles(channel('AUTO', POINTS)).forEach((h, i) => h.forEach((v, j) => expect(v).toBeCloseTo(expected[i]![j]!, 3)));
  });

  it('AUTO_CLAMPED flattens the two middle keys, which are extremes', () => {
    const h = handles(channel('AUTO_CLAMPED', POINTS));
    expect(h[1]).toEqual([expect.closeTo(6.0959, 3), 5, expect.closeTo(17.8082, 3), 5]);
    expect(h[2]).toEqual([expect.closeTo(22.1918, 3), 2, expect.closeTo(31.9521, 3), 2]);
  });

  it('AUTO_CLAMPED keeps a handle from passing the neighbour value, and the pair collinear', () => {
    // Key 2 is barely above key 1 but far below key 3: its steep left handle would dip under key 1.
    const h = handles(channel('AUTO_CLAMPED', [[0, 8.9], [10, 9], [11, 20], [20, 30]]));
    const [lx, ly, rx, ry] = h[1]! as [number, number, number, number];
    expect(ly).toBe(8.9);
    expect((ry - 9) / (rx - 10)).toBeCloseTo((9 - ly) / (10 - lx), 12);
  });

  it('flat end handles only with constant extrapolation', () => {
    expect(handles(channel('AUTO', POINTS, 'LINEAR'))[0]![3]).not.toBe(0);
    expect(handles(channel('AUTO', POINTS, 'CONSTANT'))[0]![3]).toBe(0);
  });

  it('VECTOR points a third of the way to each neighbour', () => {
    const h = handles(channel('VECTOR', POINTS));
    expect(h[1]).toEqual([10 - 10 / 3, 5 - 5 / 3, 10 + 20 / 3, 5 - 1]);
  });
});

describe('user handles', () => {
  it('ALIGNED turns the in-tangent opposite the out-tangent, keeping its length', () => {
    const c = createChannel(
      'TRANSLATE_X',
      [createKeyframe(1, 0, 0, { handle: 'ALIGNED', inTangent: { x: -3, y: 4 }, outTangent: { x: 2, y: 2 } })],
      'CONSTANT',
    );
    const { inTangent } = c.keys[0]!;
    expect(Math.hypot(inTangent.x, inTangent.y)).toBeCloseTo(5, 12);
    expect(inTangent.x).toBeCloseTo(-5 / Math.SQRT2, 12);
    expect(inTangent.y).toBeCloseTo(-5 / Math.SQRT2, 12);
  });

  it('a tangent pointing backwards in time gets dx = 0; two that switched sides are swapped', () => {
    const clamp = createChannel(
      'TRANSLATE_X',
      [createKeyframe(1, 0, 0, { handle: 'FREE', inTangent: { x: 2, y: 1 }, outTangent: { x: 3, y: 1 } })],
      'CONSTANT',
    ).keys[0]!;
    expect(clamp.inTangent).toEqual({ x: 0, y: 1 });
    const swap = createChannel(
      'TRANSLATE_X',
      [createKeyframe(1, 0, 0, { handle: 'FREE', inTangent: { x: 2, y: 1 }, outTangent: { x: -3, y: 5 } })],
      'CONSTANT',
    ).keys[0]!;
    expect(swap.inTangent).toEqual({ x: -3, y: 5 });
    expect(swap.outTangent).toEqual({ x: 2, y: 1 });
  });

  it('FREE tangents stay as they are', () => {
    const key = createKeyframe(1, 0, 0, { handle: 'FREE', inTangent: { x: -1, y: 7 }, outTangent: { x: 9, y: -2 } });
    const c = createChannel('TRANSLATE_X', [key, createKeyframe(2, 5, 1, { handle: 'FREE' })], 'CONSTANT');
    expect(c.keys[0]).toEqual(key);
  });
});

describe('channel rules', () => {
  it('sorts keys by frame and refuses two keys on one frame', () => {
    const c = channel('AUTO', [[10, 1], [0, 2], [5, 3]]);
    expect(c.keys.map((k) => k.frame)).toEqual([0, 5, 10]);
    expect(() => channel('AUTO', [[1, 1], [1, 2]])).toThrow(/two keys on frame 1/);
  });

  it('refuses numbers that are not finite', () => {
    expect(() => channel('AUTO', [[0, Number.NaN]])).toThrow(/not a finite number/);
  });
});

describe('the handle rules are idempotent, so files read back to the same numbers', () => {
  it('holds for random keys of every handle type, including tiny and huge tangents', () => {
    const num = fc.oneof(
      fc.double({ min: -1e9, max: 1e9, noNaN: true }),
      fc.double({ min: -1e-6, max: 1e-6, noNaN: true }),
      fc.constant(0),
    );
    const key = fc.record({
      frame: fc.double({ min: -1e6, max: 1e6, noNaN: true }),
      value: num,
      handle: fc.constantFrom('FREE', 'ALIGNED', 'VECTOR', 'AUTO', 'AUTO_CLAMPED' as const),
      t: fc.tuple(num, num, num, num),
    });
    fc.assert(
      fc.property(fc.uniqueArray(key, { minLength: 1, maxLength: 5, selector: (k) => k.frame, comparator: 'SameValueZero' }), fc.boolean(), (specs, linear) => {
        const keys = specs.map((s, i) =>
          createKeyframe(i + 1, s.frame, s.value, {
            handle: s.handle,
            inTangent: { x: s.t[0], y: s.t[1] },
            outTangent: { x: s.t[2], y: s.t[3] },
          }),
        );
        const once = createChannel('TRANSLATE_X', keys, linear ? 'LINEAR' : 'CONSTANT');
        const twice = createChannel('TRANSLATE_X', once.keys, once.extrapolation);
        expect(twice.keys).toEqual(once.keys);
      }),
      { numRuns: 20_000 },
    );
  });
});
