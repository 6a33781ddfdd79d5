import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { type Channel, createChannel } from '../../src/core/Channel.js';
import { Evaluator } from '../../src/core/Evaluator.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import type { Interpolation } from '../../src/core/types.js';
import { type CurveMapping, type Pen, forEachKeyColumn, traceCurve } from '../../src/editor/curveDrawing.js';
import { RangeIndex } from '../../src/editor/RangeIndex.js';

/** A cube whose Translate X has keys at the given frames and values, each segment with the given interpolation. */
function curve(keys: readonly { frame: number; value: number; interpolation: Interpolation }[]): { channel: Channel; evaluator: Evaluator; id: number } {
  const scene = new Scene();
  const id = scene.allocateId();
  const channel = createChannel(
    'TRANSLATE_X',
    keys.map((k) => createKeyframe(scene.allocateId(), k.frame, k.value, { interpolation: k.interpolation })),
    'CONSTANT',
  );
  scene.insertObject(new SceneObject(id, 'Cube', {}, [channel]));
  return { channel: scene.requireObject(id).channel('TRANSLATE_X'), evaluator: new Evaluator(scene), id };
}

/** A view of frames f0..f0 + span on a canvas `width` pixels wide, values scaled by `scale` pixels a unit. */
function mapping(f0: number, span: number, width: number, scale: number): CurveMapping {
  return { x: (f) => ((f - f0) / span) * width, frameAt: (x) => f0 + (x / width) * span, y: (v) => 200 - v * scale, width };
}

/**
 * The heights a traced path covers in each pixel column: every piece sampled finely enough that no column it
 * crosses is missed (a pen stroke of one pixel covers the columns its centre line crosses).
 */
function coverage(width: number, trace: (pen: Pen) => void): { low: number[]; high: number[]; calls: number } {
  const low = new Array<number>(width).fill(Infinity);
  const high = new Array<number>(width).fill(-Infinity);
  const mark = (x: number, y: number) => {
    const c = Math.floor(x);
    if (c < 0 || c >= width) return;
    low[c] = Math.min(low[c]!, y);
    high[c] = Math.max(high[c]!, y);
  };
  let [px, py] = [0, 0];
  let calls = 0;
  const along = (point: (t: number) => [number, number], length: number) => {
    const steps = Math.min(100_000, Math.ceil(length / 0.05) + 1);
    for (let s = 0; s <= steps; s++) mark(...point(s / steps));
  };
  trace({
    moveTo(x, y) {
      calls++;
      [px, py] = [x, y];
      mark(x, y);
    },
    lineTo(x, y) {
      calls++;
      const [x0, y0] = [px, py];
      along((t) => [x0 + (x - x0) * t, y0 + (y - y0) * t], Math.min(Math.abs(x - x0) + Math.abs(y - y0), 4 * width));
      [px, py] = [x, y];
    },
    bezierCurveTo(x1, y1, x2, y2, x, y) {
      calls++;
      const [x0, y0] = [px, py];
      const b = (a: number, p: number, q: number, r: number, t: number) => (1 - t) ** 3 * a + 3 * (1 - t) ** 2 * t * p + 3 * (1 - t) * t * t * q + t ** 3 * r;
      along((t) => [b(x0, x1, x2, x, t), b(y0, y1, y2, y, t)], Math.min(Math.abs(x - x0) + Math.abs(y1 - y0) + Math.abs(y2 - y1) + Math.abs(y - y2), 4 * width));
      [px, py] = [x, y];
    },
  });
  return { low, high, calls };
}

/**
 * The heights the curve takes between its first and last key in each pixel column, from the Evaluator: at its keys,
 * within its segments, and across each column.
 */
function truth(channel: Channel, evaluator: Evaluator, id: number, map: CurveMapping): { low: number[]; high: number[] } {
  const low = new Array<number>(map.width).fill(Infinity);
  const high = new Array<number>(map.width).fill(-Infinity);
  const at = (frame: number) => {
    const c = Math.floor(map.x(frame));
    if (c < 0 || c >= map.width || frame < channel.frame(0) || frame > channel.frame(channel.keyCount - 1)) return;
    const y = map.y(evaluator.evaluateChannel(id, 0, frame));
    low[c] = Math.min(low[c]!, y);
    high[c] = Math.max(high[c]!, y);
  };
  for (let i = 0; i < channel.keyCount; i++) {
    at(channel.frame(i));
    // A CONSTANT segment jumps at its end: just before the next key it still has this key's value.
    if (i + 1 < channel.keyCount) for (let s = 1; s < 32; s++) at(channel.frame(i) + ((channel.frame(i + 1) - channel.frame(i)) * s) / 32);
    if (i + 1 < channel.keyCount) at(channel.frame(i + 1) - 1e-9 * (channel.frame(i + 1) - channel.frame(i)));
  }
  for (let x = 0; x < map.width; x += 1 / 16) at(map.frameAt(x));
  return { low, high };
}

const keyList = fc
  .array(
    fc.record({
      gap: fc.oneof(fc.double({ min: 0.0005, max: 0.05, noNaN: true }), fc.double({ min: 0.05, max: 3, noNaN: true })),
      value: fc.double({ min: -3, max: 3, noNaN: true }),
      interpolation: fc.constantFrom<Interpolation>('BEZIER', 'BEZIER', 'LINEAR', 'CONSTANT', 'SINE', 'QUAD'),
    }),
    { minLength: 2, maxLength: 400 },
  )
  .map((list) => {
    let frame = 0;
    return list.map((k) => ({ ...k, frame: (frame += k.gap) }));
  });

describe('drawing a curve with the work its pixels show', () => {
  it('covers every value the curve takes within a pixel of where it takes it, and nothing it does not take there', () => {
    fc.assert(
      fc.property(keyList, fc.double({ min: -0.3, max: 0.5, noNaN: true }), fc.double({ min: 0.05, max: 1.2, noNaN: true }), (keys, start, zoom) => {
        const { channel, evaluator, id } = curve(keys);
        const last = channel.frame(channel.keyCount - 1);
        const width = 120;
        const map = mapping(start * last, zoom * last + 1e-6, width, 20);
        const drawn = coverage(width, (pen) => traceCurve(pen, channel, map));
        const real = truth(channel, evaluator, id, map);
        // Half a pixel of slack for the sampling of both. A stroke stands at the first of the keys within a pixel
        // of it, so a value is drawn at most a pixel left of where the curve takes it; from one stroke to the next,
        // the pen passes through the values between them, which the curve takes up to two pixels on.
        const slack = 0.5;
        const within = (side: { low: number[]; high: number[] }, from: number, to: number) => {
          const columns = Array.from({ length: to - from + 1 }, (_, k) => from + k);
          return [Math.min(...columns.map((k) => side.low[k]!)), Math.max(...columns.map((k) => side.high[k]!))] as const;
        };
        for (let c = 2; c < width - 3; c++) {
          if (real.low[c]! <= real.high[c]!) {
            const [lo, hi] = within(drawn, c - 1, c + 1);
            expect(real.low[c]!).toBeGreaterThanOrEqual(lo - slack);
            expect(real.high[c]!).toBeLessThanOrEqual(hi + slack);
          }
          if (drawn.low[c]! <= drawn.high[c]!) {
            const [lo, hi] = within(real, c - 1, c + 2);
            expect(drawn.low[c]!).toBeGreaterThanOrEqual(lo - slack);
            expect(drawn.high[c]!).toBeLessThanOrEqual(hi + slack);
          }
        }
      }),
      { numRuns: 150 },
    );
  });

  it('draws a curve of 200,000 keys with a few calls per pixel column, not one per key', () => {
    const keys = Array.from({ length: 200_000 }, (_, k) => ({ frame: k, value: Math.sin(k / 3000) * 2 + Math.sin(k * 7.1) * 0.3, interpolation: 'BEZIER' as const }));
    const { channel } = curve(keys);
    const width = 800;
    const map = mapping(0, 200_000, width, 20);
    let calls = 0;
    const counted = (f: (frame: number) => number) => (v: number) => (calls++, f(v));
    const measured: CurveMapping = { ...map, x: counted(map.x) };
    const drawn = coverage(width, (pen) => traceCurve(pen, channel, measured));
    expect(drawn.calls).toBeLessThanOrEqual(4 * width);
    let columns = 0;
    forEachKeyColumn(channel, measured, 10, () => columns++);
    expect(columns).toBeLessThanOrEqual(3 * width);
    // The keys looked at (each a place in memory): a few per pixel column, for the curve and its keys together.
    expect(calls).toBeLessThanOrEqual(40 * width);
  });

  it('gathers the keys on a pixel column with the exact lowest and highest of their values, every key in view once', () => {
    fc.assert(
      fc.property(keyList, fc.double({ min: -0.3, max: 0.5, noNaN: true }), fc.double({ min: 0.05, max: 1.2, noNaN: true }), (keys, start, zoom) => {
        const { channel } = curve(keys);
        const last = channel.frame(channel.keyCount - 1);
        const map = mapping(start * last, zoom * last + 1e-6, 120, 20);
        const seen: number[] = [];
        let previous = -Infinity;
        forEachKeyColumn(channel, map, 5, (column, from, to, min, max) => {
          expect(column).toBeGreaterThanOrEqual(previous);
          previous = column;
          const values = Array.from({ length: to - from }, (_, k) => channel.keys[from + k]!.value);
          expect([min, max]).toEqual([Math.min(...values), Math.max(...values)]);
          for (let i = from; i < to; i++) {
            seen.push(i);
            // Each key's mark stands within a pixel and a half of its centre.
            expect(Math.abs(map.x(channel.frame(i)) - column)).toBeLessThanOrEqual(1.5);
          }
        });
        // The keys in view, and the nearest beyond it on either side, whose handles may reach into it.
        const atOrRight = (x: number) => {
          const i = channel.keys.findIndex((k) => map.x(k.frame) >= x);
          return i < 0 ? channel.keyCount : i;
        };
        const [from, to] = [Math.max(0, atOrRight(-5) - 1), Math.min(channel.keyCount, atOrRight(125) + 1)];
        expect(seen).toEqual(Array.from({ length: to - from }, (_, k) => from + k));
      }),
      { numRuns: 150 },
    );
  });
});

describe('RangeIndex', () => {
  const values = fc.array(fc.double({ min: -1e6, max: 1e6, noNaN: true }), { minLength: 1, maxLength: 700 });

  it('gives the lowest and highest over any run of entries', () => {
    fc.assert(
      fc.property(values, fc.nat(), fc.nat(), (list, a, b) => {
        const index = new RangeIndex(Float64Array.from(list), Float64Array.from(list));
        const [from, to] = [a % (list.length + 1), b % (list.length + 1)].sort((p, q) => p - q) as [number, number];
        const run = list.slice(from, to);
        expect(index.range(from, to)).toEqual(run.length ? [Math.min(...run), Math.max(...run)] : [Infinity, -Infinity]);
      }),
      { numRuns: 300 },
    );
  });

  it('splits a span into runs in order, whole nodes where accepted and single entries otherwise, each with its range', () => {
    fc.assert(
      fc.property(values, fc.nat(), fc.nat(), fc.integer({ min: 1, max: 600 }), (list, a, b, longest) => {
        const index = new RangeIndex(Float64Array.from(list), Float64Array.from(list));
        const [from, to] = [a % (list.length + 1), b % (list.length + 1)].sort((p, q) => p - q) as [number, number];
        let next = from;
        index.runs(
          from,
          to,
          (start, end) => end - start <= longest,
          (start, end, min, max) => {
            expect(start).toBe(next);
            expect(end - start === 1 || end - start <= longest).toBe(true);
            const run = list.slice(start, end);
            expect([min, max]).toEqual([Math.min(...run), Math.max(...run)]);
            next = end;
          },
        );
        expect(next).toBe(to);
      }),
      { numRuns: 300 },
    );
  });
});
