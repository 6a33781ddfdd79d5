import fc from 'fast-check';
import { afterAll, describe, expect, it } from 'vitest';
import { ArcLength } from '../../src/core/path/ArcLength.js';
import { MAX_PATH_POINTS, PathError, type PathPoint, PathSpline } from '../../src/core/path/PathSpline.js';
import type { Vec3 } from '../../src/core/types.js';
import { mulberry32, type Random } from '../support/mutate.js';

// ---------------------------------------------------------------------------------------------------------------
// The reference: arc length by adaptive Simpson quadrature with Richardson's correction, on 32 equal pieces of each
// stretch where every coordinate is monotonic, each piece halved until its two Simpson estimates agree to 1e-15 of
// the segment's control polygon (in proportion to the piece's width). A kink in the speed (a cusp) forces the
// halving down to widths of 1e-15, where the error is of the order of the width squared. Positions by de
// Casteljau's construction. A different method, different cuts and different code from the implementation's
// (Gauss–Legendre, cut at the minima of the speed).
// ---------------------------------------------------------------------------------------------------------------

type Controls = readonly number[]; // P0, P1, P2, P3 (x, y, z each)

function controlsOf(points: readonly PathPoint[], closed: boolean, segment: number): Controls {
  const a = points[segment]!;
  const b = points[(segment + 1) % points.length]!;
  void closed;
  return [a.position, a.handleOut, b.handleIn, b.position].flatMap((v) => [v.x, v.y, v.z]);
}

function lerp(a: number, b: number, t: number): number {
  return a + (b - a) * t;
}

/** de Casteljau: the point at t, by repeated interpolation of the control polygon. */
function referencePosition(c: Controls, t: number): [number, number, number] {
  const out: [number, number, number] = [0, 0, 0];
  for (let k = 0; k < 3; k++) {
    const p0 = c[k]!, p1 = c[3 + k]!, p2 = c[6 + k]!, p3 = c[9 + k]!;
    const q0 = lerp(p0, p1, t), q1 = lerp(p1, p2, t), q2 = lerp(p2, p3, t);
    const r0 = lerp(q0, q1, t), r1 = lerp(q1, q2, t);
    out[k] = lerp(r0, r1, t);
  }
  return out;
}

/** |B'(t)|: the derivative is the quadratic Bezier of 3·(P1-P0), 3·(P2-P1), 3·(P3-P2), also by de Casteljau. */
function referenceSpeed(c: Controls, t: number): number {
  let sum = 0;
  for (let k = 0; k < 3; k++) {
    const h0 = 3 * (c[3 + k]! - c[k]!), h1 = 3 * (c[6 + k]! - c[3 + k]!), h2 = 3 * (c[9 + k]! - c[6 + k]!);
    const v = lerp(lerp(h0, h1, t), lerp(h1, h2, t), t);
    sum += v * v;
  }
  return Math.sqrt(sum);
}

function polygon(c: Controls): number {
  let sum = 0;
  for (let j = 0; j < 3; j++) sum += Math.hypot(c[3 * j + 3]! - c[3 * j]!, c[3 * j + 4]! - c[3 * j + 1]!, c[3 * j + 5]! - c[3 * j + 2]!);
  return sum;
}

function simpson(f: (t: number) => number, a: number, b: number, fa: number, fm: number, fb: number, whole: number, tolerance: number, depth: number): number {
  const m = 0.5 * (a + b);
  const lm = 0.5 * (a + m);
  const rm = 0.5 * (m + b);
  const flm = f(lm);
  const frm = f(rm);
  const left = ((m - a) / 6) * (fa + 4 * flm + fm);
  const right = ((b - m) / 6) * (fm + 4 * frm + fb);
  const delta = left + right - whole;
  if (depth >= 50 || Math.abs(delta) <= 15 * tolerance || Math.abs(delta) <= 4e-16 * Math.abs(left + right) || !(lm > a && rm < b)) {
    return left + right + delta / 15;
  }
  return simpson(f, a, m, fa, flm, fm, left, tolerance / 2, depth + 1) + simpson(f, m, b, fm, frm, fb, right, tolerance / 2, depth + 1);
}

/**
 * The interior roots of the quadratic (1-t)²·h0 + 2(1-t)t·h1 + t²·h2, one component of the derivative: between them
 * the coordinate runs one way. In the power basis a·t² + b·t + c; the stable form of the quadratic formula.
 */
function componentRoots(h0: number, h1: number, h2: number, out: number[]): void {
  const a = h0 - 2 * h1 + h2;
  const b = 2 * (h1 - h0);
  const c = h0;
  const roots: number[] = [];
  if (a === 0) {
    if (b !== 0) roots.push(-c / b);
  } else {
    const discriminant = b * b - 4 * a * c;
    if (discriminant >= 0) {
      const q = -0.5 * (b + (b >= 0 ? 1 : -1) * Math.sqrt(discriminant));
      roots.push(q / a);
      if (q !== 0) roots.push(c / q);
    }
  }
  for (const r of roots) if (r > 0 && r < 1) out.push(r);
}

/**
 * The length of the segment with controls `c` from t = a to t = b. Cut first where a coordinate turns back (the
 * roots of each component of the derivative): adaptive Simpson, like any rule that only samples, cannot see a
 * turn narrower than its first samples, where |B'| folds a polynomial's negative part up (the rule integrates the
 * polynomial, agreeing with itself, and misses the fold). Between the cuts every coordinate is monotonic.
 */
function referenceLength(c: Controls, a: number, b: number): number {
  if (b <= a) return 0;
  // A tiny segment is measured at size 1 and scaled back, so that the squares of its coordinates do not underflow.
  const size = Math.max(...c.map((x, i) => Math.abs(x - c[i % 3]!)));
  if (!(size > 0)) return 0;
  if (size < 1e-100) return referenceLength(c.map((x, i) => (x - c[i % 3]!) / size), a, b) * size;
  const cuts: number[] = [];
  for (let k = 0; k < 3; k++) componentRoots(3 * (c[3 + k]! - c[k]!), 3 * (c[6 + k]! - c[3 + k]!), 3 * (c[9 + k]! - c[6 + k]!), cuts);
  const bounds = [a, ...cuts.filter((t) => t > a && t < b).sort((x, y) => x - y), b];
  const f = (t: number) => referenceSpeed(c, t);
  const pieces = 32;
  const tolerance = (1e-15 * polygon(c)) / pieces;
  let sum = 0;
  let compensation = 0;
  for (let j = 0; j + 1 < bounds.length; j++) {
    const from = bounds[j]!;
    const to = bounds[j + 1]!;
    for (let i = 0; i < pieces; i++) {
      const x0 = from + ((to - from) * i) / pieces;
      const x1 = i === pieces - 1 ? to : from + ((to - from) * (i + 1)) / pieces;
      const f0 = f(x0), f1 = f(x1), fm = f(0.5 * (x0 + x1));
      const piece = simpson(f, x0, x1, f0, fm, f1, ((x1 - x0) / 6) * (f0 + 4 * fm + f1), tolerance * (to - from), 0);
      // Kahan's sum, for the reference's own digits.
      const y = piece - compensation;
      const s = sum + y;
      compensation = s - sum - y;
      sum = s;
    }
  }
  return sum;
}

class Reference {
  readonly controls: Controls[];
  readonly starts: number[];
  readonly length: number;
  constructor(points: readonly PathPoint[], closed: boolean) {
    const n = closed ? points.length : points.length - 1;
    this.controls = Array.from({ length: n }, (_, i) => controlsOf(points, closed, i));
    this.starts = [0];
    let sum = 0;
    let compensation = 0;
    for (const c of this.controls) {
      const y = referenceLength(c, 0, 1) - compensation;
      const s = sum + y;
      compensation = s - sum - y;
      sum = s;
      this.starts.push(sum);
    }
    this.length = sum;
  }
  distanceAt(segment: number, t: number): number {
    return this.starts[segment]! + referenceLength(this.controls[segment]!, 0, t);
  }
  positionAt(segment: number, t: number): [number, number, number] {
    return referencePosition(this.controls[segment]!, t);
  }
}

// ---------------------------------------------------------------------------------------------------------------
// Random paths with the features that break chord tables and fixed rules: cusps (the speed zero inside a segment),
// handles on their points, segments of no length, straight segments with bunched or crossing handles (the speed
// varying by orders of magnitude), near-straight ones, and plain smooth ones.
// ---------------------------------------------------------------------------------------------------------------

const v = (x: number, y = 0, z = 0): Vec3 => ({ x, y, z });
const add = (a: Vec3, b: Vec3, s = 1): Vec3 => v(a.x + b.x * s, a.y + b.y * s, a.z + b.z * s);
const sub = (a: Vec3, b: Vec3): Vec3 => v(a.x - b.x, a.y - b.y, a.z - b.z);
const point = (position: Vec3, handleIn: Vec3, handleOut: Vec3): PathPoint => ({ position, handleIn, handleOut });

type Kind = 'smooth' | 'cusp' | 'straight' | 'bunched' | 'nearStraight' | 'handleOnPoint' | 'still';
const KINDS: readonly Kind[] = ['smooth', 'smooth', 'smooth', 'cusp', 'straight', 'bunched', 'nearStraight', 'handleOnPoint', 'still'];

function randomVector(r: Random, scale: number): Vec3 {
  return v((r() * 2 - 1) * scale, (r() * 2 - 1) * scale, (r() * 2 - 1) * scale);
}

/** A path of `count` points whose segments are of random kinds, from a seed. */
function randomPath(seed: number, count: number, closed: boolean): PathPoint[] {
  const r = mulberry32(seed);
  const segments = closed ? count : count - 1;
  const kinds: Kind[] = Array.from({ length: segments }, () => KINDS[Math.floor(r() * KINDS.length)]!);
  // Positions: a random walk, standing still for segments of no length.
  const positions: Vec3[] = [randomVector(r, 50)];
  for (let i = 1; i < count; i++) {
    positions.push(kinds[i - 1] === 'still' ? positions[i - 1]! : add(positions[i - 1]!, randomVector(r, 1 + 9 * r())));
  }
  if (closed && kinds[count - 1] === 'still') kinds[count - 1] = 'smooth';
  const outs: Vec3[] = positions.map((p) => add(p, randomVector(r, 3)));
  const ins: Vec3[] = positions.map((p) => add(p, randomVector(r, 3)));
  for (let i = 0; i < segments; i++) {
    const j = (i + 1) % count;
    const p0 = positions[i]!;
    const p3 = positions[j]!;
    const chord = sub(p3, p0);
    switch (kinds[i]) {
      case 'cusp': {
        // Choose P1, then P2 so that B'(t0) = 0: (1-t)²(P1-P0) + 2(1-t)t(P2-P1) + t²(P3-P2) = 0 is linear in P2.
        const t = 0.1 + 0.5 * r();
        const p1 = outs[i]!;
        const k = 2 * (1 - t) * t - t * t;
        const solve = (a0: number, a1: number, a3: number) => (-(1 - t) * (1 - t) * (a1 - a0) + 2 * (1 - t) * t * a1 - t * t * a3) / k;
        ins[j] = v(solve(p0.x, p1.x, p3.x), solve(p0.y, p1.y, p3.y), solve(p0.z, p1.z, p3.z));
        break;
      }
      case 'straight':
      case 'bunched': {
        // Handles on the chord; bunched ones cross (the path runs back and forth) or crowd one end.
        const [a, b] = kinds[i] === 'straight' ? [r(), r()] : [[0.999999, 1e-6], [0.5, 0.5], [0, 0], [1, 1], [1.5, -0.5]][Math.floor(r() * 5)]!;
        outs[i] = add(p0, chord, a);
        ins[j] = add(p0, chord, b);
        break;
      }
      case 'nearStraight': {
        const n = Math.hypot(chord.x, chord.y, chord.z) * 1e-9;
        outs[i] = add(add(p0, chord, 0.7), randomVector(r, n));
        ins[j] = add(add(p0, chord, 0.3), randomVector(r, n));
        break;
      }
      case 'handleOnPoint':
        if (r() < 0.5) outs[i] = p0;
        else ins[j] = p3;
        break;
      case 'still':
        outs[i] = p0;
        ins[j] = p3;
        break;
      default:
        break;
    }
  }
  return positions.map((p, i) => point(p, ins[i]!, outs[i]!));
}

// The worst errors measured against the reference, as fractions of the path's length, reported at the end.
const worst = { length: 0, distance: 0, position: 0, roundTrip: 0, referenceRoundTrip: 0, tangentAngle: 0 };
afterAll(() => {
  console.info(
    'arc length against the reference, worst error / length: ' +
      Object.entries(worst)
        .map(([k, e]) => `${k} ${e.toExponential(2)}`)
        .join(', '),
  );
});

function distance3(a: ArrayLike<number>, b: ArrayLike<number>): number {
  return Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!);
}

/** Checks a path against the reference at `queries` random places; returns nothing, expects within 1e-9 × length. */
function checkAgainstReference(points: PathPoint[], closed: boolean, r: Random, queries: number): void {
  const spline = new PathSpline(points, closed);
  const arc = new ArcLength(spline);
  const ref = new Reference(points, closed);
  const length = ref.length;
  const bound = 1e-9 * length;
  const scale = length > 0 ? length : 1;
  const lengthError = Math.abs(arc.length - length);
  worst.length = Math.max(worst.length, lengthError / scale);
  expect(lengthError).toBeLessThanOrEqual(bound);
  const out = new Float64Array(3);
  const parameter = { segment: 0, t: 0 };
  for (let q = 0; q < queries; q++) {
    // A place on the path by (segment, t), the ends of segments among them; its distance by the reference.
    const segment = Math.floor(r() * spline.segmentCount);
    const u = r();
    const t = u < 0.05 ? 0 : u > 0.95 ? 1 : r();
    const d = ref.distanceAt(segment, t);
    const distanceError = Math.abs(arc.distanceAt(segment, t) - d);
    worst.distance = Math.max(worst.distance, distanceError / scale);
    expect(distanceError).toBeLessThanOrEqual(bound);
    const positionError = distance3(arc.pointAt(d, out), ref.positionAt(segment, t));
    worst.position = Math.max(worst.position, positionError / scale);
    expect(positionError).toBeLessThanOrEqual(bound);

    // A distance, to the implementation's parameter and back, by itself and by the reference.
    const e = r() * length;
    arc.parameterAt(e, parameter);
    const back = Math.abs(arc.distanceAt(parameter.segment, parameter.t) - e);
    worst.roundTrip = Math.max(worst.roundTrip, back / scale);
    expect(back).toBeLessThanOrEqual(bound);
    const referenceBack = Math.abs(ref.distanceAt(parameter.segment, parameter.t) - e);
    worst.referenceRoundTrip = Math.max(worst.referenceRoundTrip, referenceBack / scale);
    expect(referenceBack).toBeLessThanOrEqual(bound);
  }
}

describe('arc length against an independent reference', () => {
  it('paths of 2,000 points with cusps, straight, bunched, still and near-straight segments', () => {
    fc.assert(
      fc.property(fc.integer(), fc.boolean(), (seed, closed) => {
        const points = randomPath(seed, 2000, closed);
        checkAgainstReference(points, closed, mulberry32(seed ^ 0x5eed), 150);
        // Measuring stays cheap: cusps and kinks add intervals near them, not everywhere.
        const arc = arcOf(points, closed);
        expect(arc.intervalCount).toBeLessThan(32 * arc.spline.segmentCount);
      }),
      { numRuns: 4 },
    );
  });

  it('short paths of every mix', () => {
    fc.assert(
      fc.property(fc.integer(), fc.integer({ min: 2, max: 12 }), fc.boolean(), (seed, count, closed) => {
        checkAgainstReference(randomPath(seed, count, closed), closed, mulberry32(seed ^ 0x5eed), 40);
      }),
      { numRuns: 150 },
    );
  });

  it('paths of arbitrary points', () => {
    const coordinate = fc.double({ min: -1e3, max: 1e3, noNaN: true });
    const vec = fc.record({ x: coordinate, y: coordinate, z: coordinate });
    const pathPoint = fc.record({ position: vec, handleIn: vec, handleOut: vec });
    fc.assert(
      fc.property(fc.array(pathPoint, { minLength: 2, maxLength: 6 }), fc.boolean(), fc.integer(), (points, closed, seed) => {
        checkAgainstReference(points, closed, mulberry32(seed), 20);
      }),
      { numRuns: 100 },
    );
  });
});

// ---------------------------------------------------------------------------------------------------------------
// Cusps built on purpose, most with exact answers.
// ---------------------------------------------------------------------------------------------------------------

function arcOf(points: PathPoint[], closed = false): ArcLength {
  return new ArcLength(new PathSpline(points, closed));
}

function expectVector(actual: ArrayLike<number>, expected: readonly number[], tolerance: number): void {
  expect(distance3(actual, expected)).toBeLessThanOrEqual(tolerance);
}

describe('cusps and degenerate segments', () => {
  // x(t) = 3(1-t)²t·3 + 3(1-t)t²·(-2) + t³ runs 0 → 1 (t = 1/4) → 0 (t = 3/4) → 1: the speed is zero twice inside.
  const doublingBack = [point(v(0), v(0), v(3)), point(v(1), v(-2), v(1))];

  it('a straight segment that doubles back twice is 3 long, and its points lie where the distance says', () => {
    const arc = arcOf(doublingBack);
    expect(arc.length).toBeCloseTo(3, 14);
    const out = new Float64Array(3);
    for (let i = 0; i <= 3000; i++) {
      const d = (3 * i) / 3000;
      const x = d <= 1 ? d : d <= 2 ? 2 - d : d - 2;
      expectVector(arc.pointAt(d, out), [x, 0, 0], 1e-14);
    }
    expect(arc.distanceAt(0, 0.25)).toBeCloseTo(1, 14);
    expect(arc.distanceAt(0, 0.75)).toBeCloseTo(2, 14);
  });

  it('at a cusp the tangent is the direction the path leaves in', () => {
    const arc = arcOf(doublingBack);
    expectVector(arc.tangentAt(0.5), [1, 0, 0], 1e-12);
    expectVector(arc.tangentAt(1), [-1, 0, 0], 1e-12);
    expectVector(arc.tangentAt(1.5), [-1, 0, 0], 1e-12);
    expectVector(arc.tangentAt(2), [1, 0, 0], 1e-12);
    expectVector(arc.tangentAt(1 - 1e-9), [1, 0, 0], 1e-12);
    expectVector(arc.tangentAt(3), [1, 0, 0], 1e-12);
  });

  it('a curved cusp: the speed is zero at t = 1/2 and the direction flips there', () => {
    // B'(1/2) = 0 for P0 = (0,0), P1 = (1,1), P2 = (0,1), P3 = (1,0); the cusp point is (0.5, 0.75).
    const points = [point(v(0, 0), v(0, 0), v(1, 1)), point(v(1, 0), v(0, 1), v(1, 0))];
    const arc = arcOf(points);
    const ref = new Reference(points, false);
    expect(Math.abs(arc.length - ref.length)).toBeLessThan(1e-14);
    const cusp = arc.distanceAt(0, 0.5);
    expect(Math.abs(cusp - ref.length / 2)).toBeLessThan(1e-14);
    expectVector(arc.pointAt(cusp), [0.5, 0.75, 0], 1e-15);
    // Up before the cusp, straight down after it (B''(1/2) = (0, -6, 0)).
    expectVector(arc.tangentAt(cusp), [0, -1, 0], 1e-12);
    expectVector(arc.tangentAt(cusp - 1e-9), [0, 1, 0], 1e-3);
    expectVector(arc.tangentAt(cusp + 1e-9), [0, -1, 0], 1e-3);
    // The cut at the cusp is the root of B'·B'' to the last place.
    expect(Math.abs(arc.parameterAt(cusp).t - 0.5)).toBeLessThanOrEqual(2 ** -52);
  });

  it('a handle on its point: zero speed at the end of the segment', () => {
    // x = t³: both handles on the start point. Its tangent at the start comes from the third derivative.
    const cubed = arcOf([point(v(0), v(0), v(0)), point(v(1), v(0), v(1))]);
    expect(cubed.length).toBeCloseTo(1, 15);
    for (let i = 0; i <= 100; i++) expectVector(cubed.pointAt(i / 100), [i / 100, 0, 0], 1e-15);
    expectVector(cubed.tangentAt(0), [1, 0, 0], 1e-15);
    // Only the out handle on its point: the path leaves towards the next point's in handle.
    const leaving = arcOf([point(v(0), v(0), v(0)), point(v(4, 4), v(0, 3), v(4, 4))]);
    expectVector(leaving.tangentAt(0), [0, 1, 0], 1e-12);
    // The in handle on the end point: the path arrives along P1 → P3.
    const arriving = arcOf([point(v(0), v(0), v(3, 0)), point(v(3, 4), v(3, 4), v(3, 4))]);
    expectVector(arriving.tangentAt(arriving.length), [0, 1, 0], 1e-12);
    expectVector(arriving.tangentAt(arriving.length + 5), [0, 1, 0], 1e-12);
  });

  it('a segment whose four points are equal has no length and is skipped', () => {
    const p = v(2, 3, 4);
    const arc = arcOf([point(v(0), v(-1), v(1)), point(p, v(1, 3, 4), p), point(p, p, v(3, 3, 4)), point(v(5, 3, 4), v(4, 3, 4), v(6, 3, 4))]);
    expect(arc.segmentLength(1)).toBe(0);
    const at = arc.segmentStart(1);
    expect(arc.segmentStart(2)).toBe(at);
    expectVector(arc.pointAt(at), [2, 3, 4], 1e-13);
    // The side of increasing distance: the segment after the still one, at its start.
    expect(arc.parameterAt(at)).toEqual({ segment: 2, t: 0 });
    expectVector(arc.tangentAt(at), [1, 0, 0], 1e-12);
    expect(arc.distanceAt(1, 0.5)).toBe(at);
  });

  it('a path whose points are all equal has length 0, its point everywhere and no direction', () => {
    const p = v(1, 2, 3);
    for (const closed of [false, true]) {
      const arc = arcOf([point(p, p, p), point(p, p, p), point(p, p, p)], closed);
      expect(arc.length).toBe(0);
      expect(Array.from(arc.pointAt(5))).toEqual([1, 2, 3]);
      expect(Array.from(arc.tangentAt(-2))).toEqual([0, 0, 0]);
      expect(arc.parameterAt(1)).toEqual({ segment: 0, t: 0 });
    }
  });

  it('straight segments with bunched handles: the speed varies by six orders of magnitude', () => {
    const dir = [2 / 7, 3 / 7, 6 / 7];
    const along = (s: number) => v(dir[0]! * s, dir[1]! * s, dir[2]! * s);
    const out = new Float64Array(3);
    // Handles crowding the far ends (speed 3·7 at the ends, 1e-5 in the middle), meeting in the middle, or on the start.
    for (const [a, b] of [[0.999999, 0.000001], [0.5, 0.5], [0, 0], [1, 1], [0.9, 0.1]] as const) {
      const arc = arcOf([point(v(0), v(0), along(7 * a)), point(along(7), along(7 * b), along(7))]);
      expect(arc.length).toBeCloseTo(7, 13);
      for (let i = 0; i <= 700; i++) {
        const d = i / 100;
        expectVector(arc.pointAt(d, out), [dir[0]! * d, dir[1]! * d, dir[2]! * d], 1e-13);
        expect(Math.abs(arc.distanceAt(arc.parameterAt(d).segment, arc.parameterAt(d).t) - d)).toBeLessThan(1e-14);
      }
    }
  });

  it('a rounded kink far narrower than the quadrature nodes lie apart is measured, not missed', () => {
    // Near-cusps: the speed falls to a small minimum over a width of about sqrt(η) (x = -t³ with a sideways bump
    // of η) or η (a cusp with a handle moved by η). Each kink weighs about η^1.5 or η² of the length.
    for (let e = -14; e <= -1; e += 0.5) {
      const eta = 10 ** e;
      const cases = [
        [point(v(0), v(0), v(0, 0, eta)), point(v(-1), v(0), v(-1))],
        [point(v(0), v(0), v(0, 0, eta)), point(v(-1), v(0, 0.3 * eta, 0), v(-1))],
        [point(v(0, 0), v(0, 0), v(1, 1)), point(v(1, 0), v(eta, 1), v(1, 0))],
        [point(v(0, 0), v(0, 0), v(1, 1)), point(v(1, 0), v(0, 1, eta), v(1, 0))],
      ];
      for (const points of cases) {
        const ref = new Reference(points, false);
        const error = Math.abs(arcOf(points).length - ref.length) / ref.length;
        worst.length = Math.max(worst.length, error);
        expect(error).toBeLessThan(1e-14);
      }
    }
  });

  it('measures a path the same at any size, from 1e-300 to 1e14', () => {
    const points = randomPath(2024, 12, true);
    const unit = arcOf(points, true);
    const at = new Float64Array(3);
    const scaled = new Float64Array(3);
    for (let e = -300; e <= 14; e += 7) {
      const k = 10 ** e;
      const s = (p: Vec3) => v(p.x * k, p.y * k, p.z * k);
      const arc = arcOf(points.map((p) => point(s(p.position), s(p.handleIn), s(p.handleOut))), true);
      expect(Math.abs(arc.length / k - unit.length)).toBeLessThan(1e-14 * unit.length);
      for (const share of [0.1, 0.37, 0.5, 0.93]) {
        unit.pointAt(share * unit.length, at);
        arc.pointAt(share * arc.length, scaled);
        expectVector([scaled[0]! / k, scaled[1]! / k, scaled[2]! / k], Array.from(at), 1e-13 * unit.length);
      }
    }
  });

  it('handles that cross on a straight segment make it run back: its length is the distance travelled', () => {
    // x(t) with P1 = 1.5, P2 = -0.5 on [0, 1] overshoots both ends; the reference measures what it travels.
    const points = [point(v(0), v(0), v(1.5)), point(v(1), v(-0.5), v(1))];
    const arc = arcOf(points);
    const ref = new Reference(points, false);
    expect(arc.length).toBeGreaterThan(1);
    expect(Math.abs(arc.length - ref.length)).toBeLessThan(1e-14);
  });
});

describe('long paths and repeated questions', () => {
  it('a path of 100,000 points adds its segments up to the last place', () => {
    // Straight segments along one direction, their handles bunched differently on each: the length is exact, and so
    // is the point at any distance (d along the direction), however far along.
    const dir = [2 / 3, -1 / 3, 2 / 3];
    const at = (s: number) => v(dir[0]! * s, dir[1]! * s, dir[2]! * s);
    const r = mulberry32(100_000);
    const points = Array.from({ length: MAX_PATH_POINTS }, (_, i) => point(at(i), at(i - 0.5 * r()), at(i + 0.5 * r())));
    const arc = arcOf(points);
    expect(Math.abs(arc.length - (MAX_PATH_POINTS - 1))).toBeLessThan(1e-15 * MAX_PATH_POINTS);
    const out = new Float64Array(3);
    for (let q = 0; q < 2000; q++) {
      const d = r() * arc.length;
      // A few units of the last place of coordinates near 1e5 (1.5e-11 each): 1e-15 of the length.
      expectVector(arc.pointAt(d, out), [dir[0]! * d, dir[1]! * d, dir[2]! * d], 1e-15 * MAX_PATH_POINTS);
    }
  });

  it('gives the same answers whatever was asked before (the search cursor changes nothing)', () => {
    fc.assert(
      fc.property(fc.integer(), fc.boolean(), fc.array(fc.double({ min: -0.2, max: 1.2, noNaN: true }), { minLength: 1, maxLength: 50 }), (seed, closed, shares) => {
        const points = randomPath(seed, 20, closed);
        const warm = arcOf(points, closed);
        const a = new Float64Array(3), b = new Float64Array(3);
        for (const share of shares) {
          const d = share * warm.length;
          warm.pointAt(d, a);
          arcOf(points, closed).pointAt(d, b);
          expect(Array.from(a)).toEqual(Array.from(b));
        }
      }),
      { numRuns: 50 },
    );
  });
});

// ---------------------------------------------------------------------------------------------------------------
// Ends: open paths clamp, closed paths wrap.
// ---------------------------------------------------------------------------------------------------------------

describe('distances beyond the ends', () => {
  const points = randomPath(7, 9, false);
  const start = [points[0]!.position.x, points[0]!.position.y, points[0]!.position.z];
  const end = [points[8]!.position.x, points[8]!.position.y, points[8]!.position.z];

  it('an open path clamps: before the start is the start, beyond the end is the end', () => {
    const arc = arcOf(points);
    expect(Array.from(arc.pointAt(-1))).toEqual(start);
    expect(Array.from(arc.pointAt(-1e300))).toEqual(start);
    expect(Array.from(arc.pointAt(arc.length + 1))).toEqual(end);
    expect(Array.from(arc.pointAt(arc.length))).toEqual(end);
    expect(Array.from(arc.tangentAt(arc.length + 1))).toEqual(Array.from(arc.tangentAt(arc.length)));
    expect(arc.distanceOnPath(-3)).toBe(0);
    expect(arc.distanceOnPath(arc.length * 2)).toBe(arc.length);
  });

  it('a closed path wraps: a lap further is the same place, the length is the start again', () => {
    const arc = arcOf(points, true);
    expect(arc.spline.segmentCount).toBe(9);
    expectVector(arc.pointAt(arc.length), start, 0);
    expectVector(arc.pointAt(arc.length - 1e-12), start, 1e-11);
    const a = new Float64Array(3);
    const b = new Float64Array(3);
    fc.assert(
      fc.property(fc.double({ min: 0, max: 1, noNaN: true }), fc.integer({ min: -50, max: 50 }), (u, laps) => {
        const d = u * arc.length;
        arc.pointAt(d, a);
        arc.pointAt(d + laps * arc.length, b);
        // d + laps·length rounds by a unit of its last place, which moves the point by as much.
        expect(distance3(a, b)).toBeLessThanOrEqual(4e-16 * (Math.abs(laps) + 1) * arc.length + 1e-13);
        const w = arc.distanceOnPath(d + laps * arc.length);
        expect(w).toBeGreaterThanOrEqual(0);
        expect(w).toBeLessThan(arc.length);
      }),
    );
    expectVector(arc.pointAt(-1), Array.from(arc.pointAt(arc.length - 1)), 1e-13);
  });

  it('NaN and infinite distances name no place', () => {
    for (const closed of [false, true]) {
      const arc = arcOf(points, closed);
      for (const d of [NaN, Infinity, -Infinity]) {
        expect(() => arc.pointAt(d)).toThrow(PathError);
        expect(() => arc.pointAt(d)).toThrow(`distance ${d} is not a finite number`);
      }
    }
  });
});

// ---------------------------------------------------------------------------------------------------------------
// Tangents.
// ---------------------------------------------------------------------------------------------------------------

function angle(a: ArrayLike<number>, b: ArrayLike<number>): number {
  const dot = a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]!;
  const cross = Math.hypot(a[1]! * b[2]! - a[2]! * b[1]!, a[2]! * b[0]! - a[0]! * b[2]!, a[0]! * b[1]! - a[1]! * b[0]!);
  return Math.atan2(cross, dot);
}

describe('tangents', () => {
  it('are unit vectors that follow the finite-difference direction away from cusps', () => {
    fc.assert(
      fc.property(fc.integer(), fc.integer({ min: 2, max: 30 }), fc.boolean(), (seed, count, closed) => {
        const arc = arcOf(randomPath(seed, count, closed), closed);
        if (arc.length === 0) return;
        const r = mulberry32(seed);
        const h = 1e-5 * arc.length;
        const tangent = new Float64Array(3);
        const ahead = new Float64Array(3), behind = new Float64Array(3);
        /** The direction of the chord from d - step to d + step, which tends to the tangent as step². */
        const chord = (d: number, step: number) => {
          arc.pointAt(d + step, ahead);
          arc.pointAt(d - step, behind);
          return [ahead[0]! - behind[0]!, ahead[1]! - behind[1]!, ahead[2]! - behind[2]!];
        };
        for (let q = 0; q < 50; q++) {
          const d = 2 * h + r() * (arc.length - 4 * h);
          arc.tangentAt(d, tangent);
          expect(Math.abs(Math.hypot(tangent[0]!, tangent[1]!, tangent[2]!) - 1)).toBeLessThan(1e-14);
          const wide = chord(d, h);
          const narrow = chord(d, h / 2);
          // The narrower chord is about four times nearer the tangent than the wider one is, so no farther from it
          // than the two chords are apart, wherever the path is smooth on the scale of the step; where it is not
          // (a cusp or a tight kink within the step) the chords disagree, and the place is skipped.
          const apart = angle(wide, narrow);
          if (apart > 1e-3) continue;
          const error = angle(tangent, narrow);
          // Reported where the chords agree to a microradian: how near the tangent is to a fine difference.
          if (apart <= 1e-6) worst.tangentAngle = Math.max(worst.tangentAngle, error);
          expect(error).toBeLessThanOrEqual(apart + 1e-8);
        }
      }),
      { numRuns: 100 },
    );
  });
});

// ---------------------------------------------------------------------------------------------------------------
// The spline itself, and bad input.
// ---------------------------------------------------------------------------------------------------------------

describe('PathSpline', () => {
  const points = randomPath(3, 5, false);

  it('has a segment between neighbouring points, and one more when closed', () => {
    expect(new PathSpline(points).segmentCount).toBe(4);
    expect(new PathSpline(points, true).segmentCount).toBe(5);
  });

  it('runs from point to point through their handles, and gives its points back', () => {
    for (const closed of [false, true]) {
      const spline = new PathSpline(points, closed);
      expect(spline.points()).toEqual(points.map((p) => ({ ...p, handle: 'FREE' })));
      for (let i = 0; i < spline.segmentCount; i++) {
        const a = points[i]!;
        const b = points[(i + 1) % points.length]!;
        expect(Array.from(spline.positionAt(i, 0))).toEqual([a.position.x, a.position.y, a.position.z]);
        expect(Array.from(spline.positionAt(i, 1))).toEqual([b.position.x, b.position.y, b.position.z]);
        // The velocity at the ends is 3 × the handle vectors.
        expectVector(spline.derivativeAt(i, 0), [3 * (a.handleOut.x - a.position.x), 3 * (a.handleOut.y - a.position.y), 3 * (a.handleOut.z - a.position.z)], 1e-12);
        expectVector(spline.derivativeAt(i, 1), [3 * (b.position.x - b.handleIn.x), 3 * (b.position.y - b.handleIn.y), 3 * (b.position.z - b.handleIn.z)], 1e-12);
        for (const t of [0.1, 0.5, 0.83]) {
          const h = 1e-6;
          const ahead = spline.positionAt(i, t + h);
          const behind = spline.positionAt(i, t - h);
          const difference = [0, 1, 2].map((k) => (ahead[k]! - behind[k]!) / (2 * h));
          expectVector(spline.derivativeAt(i, t), difference, 1e-6);
          const va = spline.derivativeAt(i, t + h);
          const vb = spline.derivativeAt(i, t - h);
          expectVector(spline.secondDerivativeAt(i, t), [0, 1, 2].map((k) => (va[k]! - vb[k]!) / (2 * h)), 1e-6);
          expectVector(spline.positionAt(i, t), referencePosition(controlsOf(points, closed, i), t), 1e-12);
        }
      }
    }
  });

  it('is not changed by changes to the points it was built from', () => {
    const copy = points.map((p) => ({ ...p, position: { ...p.position } }));
    const spline = new PathSpline(copy);
    (copy[0]!.position as { x: number }).x = 1e6;
    expect(spline.positionAt(0, 0)[0]).toBe(points[0]!.position.x);
  });
});

describe('bad input says what and where', () => {
  const good = () => randomPath(11, 6, false).map((p) => ({ position: { ...p.position }, handleIn: { ...p.handleIn }, handleOut: { ...p.handleOut } }));

  it('refuses coordinates that are not finite, or too large, naming the point, the handle and the axis', () => {
    const cases: [string, 'position' | 'handleIn' | 'handleOut', 'x' | 'y' | 'z', unknown, string][] = [
      ['NaN', 'handleIn', 'x', NaN, 'point 3: handle in x is NaN'],
      ['Infinity', 'position', 'z', Infinity, 'point 3: position z is Infinity'],
      ['-Infinity', 'handleOut', 'y', -Infinity, 'point 3: handle out y is -Infinity'],
      ['too large', 'position', 'x', 2e15, 'point 3: position x 2000000000000000 lies beyond ±1e+15, the largest coordinate'],
      ['a string', 'handleOut', 'z', '1', 'point 3: handle out z is not a number'],
    ];
    for (const [, field, axis, value, message] of cases) {
      const points = good();
      (points[3]![field] as Record<string, unknown>)[axis] = value;
      expect(() => new PathSpline(points as PathPoint[])).toThrow(PathError);
      expect(() => new PathSpline(points as PathPoint[])).toThrow(message);
    }
    const missing = good() as unknown as Record<string, unknown>[];
    delete missing[4]!.handleIn;
    expect(() => new PathSpline(missing as unknown as PathPoint[])).toThrow('point 4: handle in is missing');
    expect(() => new PathSpline([...good(), null] as unknown as PathPoint[])).toThrow('point 6: is not a point');
  });

  it('refuses too few and too many points', () => {
    expect(() => new PathSpline([])).toThrow('a path needs at least 2 points, not 0');
    expect(() => new PathSpline(good().slice(0, 1), true)).toThrow(PathError);
    const p = good()[0]!;
    const many = new Array<PathPoint>(MAX_PATH_POINTS + 1).fill(p);
    expect(() => new PathSpline(many)).toThrow(`a path may have at most ${MAX_PATH_POINTS} points, not ${MAX_PATH_POINTS + 1}`);
    expect(new PathSpline(many.slice(1)).segmentCount).toBe(MAX_PATH_POINTS - 1);
  });

  it('refuses segments and curve parameters that name no place', () => {
    const spline = new PathSpline(good());
    const arc = new ArcLength(spline);
    for (const segment of [-1, 5, 1.5, NaN]) {
      expect(() => spline.positionAt(segment, 0)).toThrow(PathError);
      expect(() => arc.distanceAt(segment, 0)).toThrow(`segment ${segment} is not one of the path's 5 segments (0 to 4)`);
    }
    for (const t of [-0.1, 1.1, NaN]) expect(() => arc.distanceAt(2, t)).toThrow(`curve parameter ${t} on segment 2 lies outside [0, 1]`);
  });
});
