import { KEY_STRIDE, KeyField, easingAt, interpolationAt } from './Channel.js';
import { type Ease, easeFunction } from './easing.js';
import type { Keyframe } from './Keyframe.js';
import { EASINGS, EASING_INTERPOLATIONS, isEased } from './types.js';

/**
 * A segment is the piece of a channel's curve between two neighbouring keys. Its shape is compiled into a few
 * numbers stored in a flat Float64Array (SEGMENT_STRIDE numbers per segment) so the Evaluator can walk thousands
 * of them without touching objects.
 *
 * Layout at `offset`: duration L, start value y0, then the power-basis coefficients of the Bezier relative to the
 * start key: x(u) - x0 = ((cx3·u + cx2)·u + cx1)·u and y(u) - y0 = ((cy3·u + cy2)·u + cy1)·u, u in [0, 1].
 * An eased segment holds instead its easing (interpolation and mode), BACK's overshoot, ELASTIC's amplitude, the
 * change of value and ELASTIC's period.
 */
export const SEGMENT_STRIDE = 8;

export const SegmentKind = {
  /** Holds the start value (CONSTANT interpolation, or a Bezier whose four values are equal). */
  Constant: 0,
  Linear: 1,
  Bezier: 2,
  /** One of Blender's easing equations. */
  Eased: 3,
} as const;
export type SegmentKind = (typeof SegmentKind)[keyof typeof SegmentKind];

/** Stop Newton when x(u) is this close to t (frames): well below the 1e-9 frames the curves are specified to. */
export const SOLVE_TOLERANCE = 1e-11;
const MAX_SOLVE_STEPS = 80;

/** The inner control points of a segment relative to its start key: x1, y1, x2, y2. */
export type ControlPoints = [number, number, number, number];
const CONTROL_POINTS: ControlPoints = [0, 0, 0, 0];

/**
 * Compiles the segment from key `i` to key `i + 1` of a channel's packed keys (Channel's KEY_STRIDE layout) into
 * `out` at `offset` and returns its kind.
 */
export function compileSegment(keys: Float64Array, i: number, out: Float64Array, offset: number): SegmentKind {
  const a = i * KEY_STRIDE;
  const b = a + KEY_STRIDE;
  const duration = keys[b + KeyField.frame]! - keys[a + KeyField.frame]!;
  const y3 = keys[b + KeyField.value]! - keys[a + KeyField.value]!;
  out[offset] = duration;
  out[offset + 1] = keys[a + KeyField.value]!;
  for (let j = 2; j < SEGMENT_STRIDE; j++) out[offset + j] = 0;

  const interpolation = interpolationAt(keys, i);
  if (interpolation === 'CONSTANT') return SegmentKind.Constant;
  if (interpolation === 'LINEAR') {
    out[offset + 5] = y3;
    return SegmentKind.Linear;
  }
  if (isEased(interpolation)) {
    out[offset + 2] = EASING_INTERPOLATIONS.indexOf(interpolation) * EASINGS.length + EASINGS.indexOf(easingAt(keys, i));
    out[offset + 3] = keys[a + KeyField.back]!;
    out[offset + 4] = keys[a + KeyField.amplitude]!;
    out[offset + 5] = y3;
    out[offset + 6] = keys[a + KeyField.period]!;
    return SegmentKind.Eased;
  }

  const [x1, y1, x2, y2] = segmentControlPoints(keys, i, CONTROL_POINTS);
  if (y1 === 0 && y2 === 0 && y3 === 0) return SegmentKind.Constant;

  out[offset + 2] = 3 * x1;
  out[offset + 3] = 3 * (x2 - 2 * x1);
  out[offset + 4] = duration + 3 * (x1 - x2);
  out[offset + 5] = 3 * y1;
  out[offset + 6] = 3 * (y2 - 2 * y1);
  out[offset + 7] = y3 + 3 * (y1 - y2);
  return SegmentKind.Bezier;
}

/**
 * The inner control points of the Bezier from `start` to `end`, relative to the start key, as evaluation uses them:
 * a handle that reaches past the other key is shortened along its own direction until its time offset equals the
 * segment's duration (Blender's correction at evaluation time; the stored tangents stay as they are). Drawing a curve
 * with these points draws exactly what is evaluated. Written into `out` when given: compiling or drawing thousands
 * of segments then allocates nothing.
 */
export function bezierControlPoints(start: Keyframe, end: Keyframe, out: ControlPoints = [0, 0, 0, 0]): ControlPoints {
  const { outTangent: o } = start;
  const { inTangent: n } = end;
  return correctedControlPoints(end.frame - start.frame, end.value - start.value, o.x, o.y, n.x, n.y, out);
}

/** bezierControlPoints of the segment from key `i` to key `i + 1` of a channel's packed keys. */
export function segmentControlPoints(keys: Float64Array, i: number, out: ControlPoints = [0, 0, 0, 0]): ControlPoints {
  const a = i * KEY_STRIDE;
  const b = a + KEY_STRIDE;
  return correctedControlPoints(
    keys[b + KeyField.frame]! - keys[a + KeyField.frame]!,
    keys[b + KeyField.value]! - keys[a + KeyField.value]!,
    keys[a + KeyField.outX]!,
    keys[a + KeyField.outY]!,
    keys[b + KeyField.inX]!,
    keys[b + KeyField.inY]!,
    out,
  );
}

/** bezierControlPoints from numbers: a segment `duration` frames long rising by `rise`, and the two tangents. */
function correctedControlPoints(
  duration: number,
  rise: number,
  outX: number,
  outY: number,
  inX: number,
  inY: number,
  out: ControlPoints,
): ControlPoints {
  let x1 = outX;
  let y1 = outY;
  let x2 = duration + inX;
  let y2 = rise + inY;
  const outReach = Math.abs(outX);
  const inReach = Math.abs(inX);
  if (outReach > duration) {
    const f = duration / outReach;
    x1 *= f;
    y1 *= f;
  }
  if (inReach > duration) {
    const f = duration / inReach;
    x2 = duration + inX * f;
    y2 = rise + inY * f;
  }
  out[0] = x1;
  out[1] = y1;
  out[2] = x2;
  out[3] = y2;
  return out;
}

/**
 * The value of a compiled constant, linear or Bezier segment at `dt` frames after its start key (0 <= dt <=
 * duration). Eased segments take evaluateEased: one more kind here would slow every plain channel (see Evaluator).
 */
export function evaluateSegment(seg: Float64Array, offset: number, kind: SegmentKind, dt: number): number {
  const y0 = seg[offset + 1]!;
  if (kind === SegmentKind.Constant) return y0;
  const duration = seg[offset]!;
  if (kind === SegmentKind.Linear) return y0 + seg[offset + 5]! * (dt / duration);
  const u = solveBezierX(seg[offset + 2]!, seg[offset + 3]!, seg[offset + 4]!, dt, duration);
  return y0 + ((seg[offset + 7]! * u + seg[offset + 6]!) * u + seg[offset + 5]!) * u;
}

/**
 * The value of a compiled constant, linear or Bezier segment at `dt` frames after its start key, as evaluateSegment
 * gives it, with its slope (value per frame) in `slope[0]`, from one solve of the Bezier's time: y'(u) / x'(u).
 * Where x'(u) vanishes (a handle of no length in time, at its end) the slope is that of the chord over a millionth
 * of the segment into it, which stays finite where the curve stands vertical.
 */
export function evaluateSegmentWithSlope(seg: Float64Array, offset: number, kind: SegmentKind, dt: number, slope: Float64Array): number {
  const y0 = seg[offset + 1]!;
  const duration = seg[offset]!;
  if (kind === SegmentKind.Constant) {
    slope[0] = 0;
    return y0;
  }
  if (kind === SegmentKind.Linear) {
    slope[0] = seg[offset + 5]! / duration;
    return y0 + seg[offset + 5]! * (dt / duration);
  }
  const c1 = seg[offset + 2]!, c2 = seg[offset + 3]!, c3 = seg[offset + 4]!;
  const u = solveBezierX(c1, c2, c3, dt, duration);
  const d1 = seg[offset + 5]!, d2 = seg[offset + 6]!, d3 = seg[offset + 7]!;
  const dx = (3 * c3 * u + 2 * c2) * u + c1;
  if (Math.abs(dx) > 1e-9 * duration) {
    slope[0] = ((3 * d3 * u + 2 * d2) * u + d1) / dx;
  } else {
    const step = 1e-6 * duration;
    const from = dt + step > duration ? dt - step : dt;
    slope[0] = (evaluateSegment(seg, offset, kind, from + step) - evaluateSegment(seg, offset, kind, from)) / step;
  }
  return y0 + ((d3 * u + d2) * u + d1) * u;
}

/**
 * The slope of a compiled eased segment at `dt` frames after its start key: the chord over a millionth of the
 * segment about it, inside the segment (Blender's equations have no derivatives of their own).
 */
export function easedSlope(seg: Float64Array, offset: number, dt: number): number {
  const duration = seg[offset]!;
  const step = 1e-6 * duration;
  const from = Math.min(Math.max(dt - step / 2, 0), duration - step);
  return (evaluateEased(seg, offset, from + step) - evaluateEased(seg, offset, from)) / step;
}

/**
 * Solves x(u) = dt for u in [0, 1], where x(u) = ((c3·u + c2)·u + c1)·u. With both handles inside the segment
 * (guaranteed by the correction above) x is monotonic on [0, 1], so the root is unique: Newton's method from the
 * linear guess, kept inside a shrinking bracket and falling back to bisection whenever a step would leave it.
 */
export function solveBezierX(c1: number, c2: number, c3: number, dt: number, duration: number): number {
  if (dt <= 0) return 0;
  if (dt >= duration) return 1;
  let lo = 0;
  let hi = 1;
  let u = dt / duration;
  for (let step = 0; step < MAX_SOLVE_STEPS; step++) {
    const f = ((c3 * u + c2) * u + c1) * u - dt;
    if (Math.abs(f) <= SOLVE_TOLERANCE) return u;
    if (f < 0) lo = u;
    else hi = u;
    const slope = (3 * c3 * u + 2 * c2) * u + c1;
    let next = u - f / slope;
    // Also catches a zero slope (next is ±Infinity or NaN).
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (next === u) return u;
    u = next;
  }
  return u;
}

/** The easing equations by the code a compiled eased segment holds: interpolation × 4 + easing mode. */
const EASES: readonly Ease[] = EASING_INTERPOLATIONS.flatMap((interpolation) => EASINGS.map((easing) => easeFunction(interpolation, easing)));

/** The value of a compiled eased segment at `dt` frames after its start key. */
export function evaluateEased(seg: Float64Array, offset: number, dt: number): number {
  // On its start key every equation gives the key's value; said outright, since in a segment one denormal frame
  // long half the duration rounds to 0 and the equations that halve it would divide 0 by 0 there.
  if (dt === 0) return seg[offset + 1]!;
  const ease = EASES[seg[offset + 2]!]!;
  return ease(dt, seg[offset + 1]!, seg[offset + 5]!, seg[offset]!, seg[offset + 3]!, seg[offset + 4]!, seg[offset + 6]!);
}

/**
 * Samples per frame, and at least and at most per segment, of an eased segment whose values bound it for framing:
 * ELASTIC's period is measured in frames (4.1 by default), so its swings come a few frames apart however long
 * the segment; at eight samples a frame a swing's peak is missed by less than one percent.
 */
const EASED_RANGE_SAMPLING = { perFrame: 8, min: 64, max: 4096 } as const;

/** The lowest and highest of some values. */
export type ValueRange = [min: number, max: number];

const RANGE_SEGMENT = new Float64Array(SEGMENT_STRIDE);

/**
 * The lowest and highest values the curve takes from key `i` to key `i + 1` of a channel's packed keys, overshoot
 * included, written into `out`: exact for a Bezier (its ends and the turning points of y(u)), sampled for an
 * easing. A CONSTANT segment's range holds both keys' values, as the jump to the second is drawn. For framing a
 * view of the curve, and for drawing keys closer than a pixel as the strokes they make.
 */
export function segmentValueRange(keys: Float64Array, i: number, out: ValueRange = [0, 0]): ValueRange {
  const start = keys[i * KEY_STRIDE + KeyField.value]!;
  const end = keys[(i + 1) * KEY_STRIDE + KeyField.value]!;
  let min = Math.min(start, end);
  let max = Math.max(start, end);
  const kind = compileSegment(keys, i, RANGE_SEGMENT, 0);
  if (kind === SegmentKind.Bezier) {
    // y(u) - y0 = ((c3·u + c2)·u + c1)·u; its turning points solve 3·c3·u² + 2·c2·u + c1 = 0. Written out, without
    // arrays: the graph editor ranges every segment of a curve of a million keys when it changes.
    const c1 = RANGE_SEGMENT[5]!;
    const c2 = RANGE_SEGMENT[6]!;
    const c3 = RANGE_SEGMENT[7]!;
    const a = 3 * c3;
    const b = 2 * c2;
    let u1 = NaN;
    let u2 = NaN;
    if (Math.abs(a) < 1e-12) {
      if (b !== 0) u1 = -c1 / b;
    } else {
      const discriminant = b * b - 4 * a * c1;
      if (discriminant >= 0) {
        const root = Math.sqrt(discriminant);
        u1 = (-b - root) / (2 * a);
        u2 = (-b + root) / (2 * a);
      }
    }
    for (const u of [u1, u2]) {
      if (!(u > 0 && u < 1)) continue;
      const y = start + ((c3 * u + c2) * u + c1) * u;
      if (y < min) min = y;
      if (y > max) max = y;
    }
  } else if (kind === SegmentKind.Eased) {
    const duration = RANGE_SEGMENT[0]!;
    const { perFrame, min: fewest, max: most } = EASED_RANGE_SAMPLING;
    const samples = Math.min(most, Math.max(fewest, Math.ceil(duration * perFrame)));
    for (let s = 1; s < samples; s++) {
      const y = evaluateEased(RANGE_SEGMENT, 0, (duration * s) / samples);
      min = Math.min(min, y);
      max = Math.max(max, y);
    }
  }
  out[0] = min;
  out[1] = max;
  return out;
}

