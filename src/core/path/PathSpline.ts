import { MAX_VALUE } from '../limits.js';
import { AUTO_HANDLE_FACTOR } from '../handles.js';
import { HANDLE_TYPES, type HandleType, type Vec3 } from '../types.js';

/**
 * A path in space for objects to follow (the explicit approach of the seed's 4.3.1): a 3D cubic Bezier spline
 * through control points, each with an in and an out handle, as Blender's bezier points are (absolute positions,
 * not offsets). Segment i runs from point i through its out handle and the next point's in handle to point i + 1; a
 * closed spline has one more segment, from the last point back to the first.
 *
 * The curve parameter t in [0, 1] of a segment is not distance along it: ArcLength measures that.
 */

/**
 * How a point's handles are set, as Blender's curve handles, the curves' keys' types but the clamped one (a path has
 * no value axis to clamp to): FREE and ALIGNED as the animator puts them (an ALIGNED point keeps its handles in line
 * when one is moved, pathEdits.ts); VECTOR handles point a third of the way to the neighbouring points; AUTO ones
 * along the bisector of the directions to the neighbours, each the distance to its neighbour over Blender's
 * AUTO_HANDLE_FACTOR long, so that the path runs smoothly through the point. VECTOR and AUTO handles are derived:
 * whatever a point gives for them is replaced.
 */
export type PathHandleType = Exclude<HandleType, 'AUTO_CLAMPED'>;
export const PATH_HANDLE_TYPES: readonly PathHandleType[] = HANDLE_TYPES.filter((h): h is PathHandleType => h !== 'AUTO_CLAMPED');

/** One control point of a path: where it lies, its two handles (absolute positions) and how they are set (FREE when not said). */
export interface PathPoint {
  readonly position: Vec3;
  readonly handleIn: Vec3;
  readonly handleOut: Vec3;
  readonly handle?: PathHandleType;
}

/** A point as a spline gives it back: its handle type said. */
export type SplinePoint = Required<PathPoint>;

/**
 * The most points a path may have. A path is drawn, measured and followed in full whenever it changes, and a
 * hundred thousand segments are measured in tens of milliseconds; far more than a hand-drawn path needs.
 */
export const MAX_PATH_POINTS = 100_000;

/**
 * The largest magnitude of a coordinate: the model's largest value. Squared speeds (sums of squares of a few
 * coordinate differences, times 9) then stay below 1e33, far from overflowing a double.
 */
export const MAX_PATH_COORDINATE = MAX_VALUE;

/**
 * How a spline stores its segments: SEGMENT_STRIDE numbers each in one Float64Array, the four Bezier control points
 * P0, P1, P2, P3 (x, y, z each) in order. P1 is the start point's out handle, P2 the end point's in handle.
 */
export const PATH_SEGMENT_STRIDE = 12;

/** A path that cannot be built or asked for, with what is wrong and where. */
export class PathError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'PathError';
  }
}

const FIELDS = [
  ['position', 'position'],
  ['handleIn', 'handle in'],
  ['handleOut', 'handle out'],
] as const;
const AXES = ['x', 'y', 'z'] as const;

/** Why `points` cannot make a path, or null when they can. Points are named by their index, from 0. */
export function pathPointsProblem(points: readonly PathPoint[]): string | null {
  if (!Array.isArray(points)) return 'the points of a path must be an array';
  if (points.length < 2) return `a path needs at least 2 points, not ${points.length}`;
  if (points.length > MAX_PATH_POINTS) return `a path may have at most ${MAX_PATH_POINTS} points, not ${points.length}`;
  for (let i = 0; i < points.length; i++) {
    const point = points[i] as PathPoint | undefined;
    if (typeof point !== 'object' || point === null) return `point ${i}: is not a point`;
    for (const [field, label] of FIELDS) {
      const v = point[field] as Vec3 | undefined;
      if (typeof v !== 'object' || v === null) return `point ${i}: ${label} is missing`;
      for (const axis of AXES) {
        const c = v[axis];
        if (typeof c !== 'number') return `point ${i}: ${label} ${axis} is not a number`;
        if (Number.isNaN(c)) return `point ${i}: ${label} ${axis} is NaN`;
        if (!Number.isFinite(c)) return `point ${i}: ${label} ${axis} is ${c}`;
        if (Math.abs(c) > MAX_PATH_COORDINATE) {
          return `point ${i}: ${label} ${axis} ${c} lies beyond ±${MAX_PATH_COORDINATE.toExponential()}, the largest coordinate`;
        }
      }
    }
  }
  return null;
}

export class PathSpline {
  /** Whether a segment joins the last point back to the first. */
  readonly closed: boolean;
  readonly pointCount: number;
  readonly segmentCount: number;
  /** The segments' control points, PATH_SEGMENT_STRIDE numbers a segment. Never written after construction. */
  readonly #segments: Float64Array;
  // An open path's first in handle and last out handle shape no segment; kept only so that points() gives back
  // what was given.
  readonly #firstHandleIn: Vec3;
  readonly #lastHandleOut: Vec3;
  /** Each point's handle type, as an index of PATH_HANDLE_TYPES. */
  readonly #handles: Uint8Array;

  /** Throws a PathError naming the point and the coordinate when the points cannot make a path. */
  constructor(given: readonly PathPoint[], closed = false) {
    const problem = pathPointsProblem(given);
    if (problem !== null) throw new PathError(problem);
    const points = withDerivedHandles(given, closed);
    this.#handles = Uint8Array.from(points, (p) => PATH_HANDLE_TYPES.indexOf(p.handle ?? 'FREE'));
    this.closed = closed;
    this.pointCount = points.length;
    this.segmentCount = closed ? points.length : points.length - 1;
    const s = new Float64Array(this.segmentCount * PATH_SEGMENT_STRIDE);
    for (let i = 0; i < this.segmentCount; i++) {
      const start = points[i]!;
      const end = points[(i + 1) % points.length]!;
      const o = i * PATH_SEGMENT_STRIDE;
      put(s, o, start.position);
      put(s, o + 3, start.handleOut);
      put(s, o + 6, end.handleIn);
      put(s, o + 9, end.position);
    }
    this.#segments = s;
    const first = points[0]!.handleIn;
    const last = points[points.length - 1]!.handleOut;
    this.#firstHandleIn = { x: first.x, y: first.y, z: first.z };
    this.#lastHandleOut = { x: last.x, y: last.y, z: last.z };
  }

  /** The control points P0, P1, P2, P3 of a segment (x, y, z each), copied into `out`. */
  controlPoints(segment: number, out: Float64Array = new Float64Array(PATH_SEGMENT_STRIDE)): Float64Array {
    const o = this.#offset(segment);
    for (let k = 0; k < PATH_SEGMENT_STRIDE; k++) out[k] = this.#segments[o + k]!;
    return out;
  }

  /** The points of the path, as they were given with the derived handles (VECTOR, AUTO) set (a copy: the spline itself stays as it is). */
  points(): SplinePoint[] {
    const s = this.#segments;
    const vec = (o: number): Vec3 => ({ x: s[o]!, y: s[o + 1]!, z: s[o + 2]! });
    const points: SplinePoint[] = [];
    for (let i = 0; i < this.pointCount; i++) {
      // Point i starts segment i; the last point of an open path only ends the last segment.
      const o = Math.min(i, this.segmentCount - 1) * PATH_SEGMENT_STRIDE;
      const atEnd = i === this.segmentCount;
      // Its in handle is the previous segment's P2; the first point of an open path has it nowhere but in its own.
      const inSegment = i === 0 ? (this.closed ? this.segmentCount - 1 : -1) : i - 1;
      const handleIn = inSegment < 0 ? { ...this.#firstHandleIn } : vec(inSegment * PATH_SEGMENT_STRIDE + 6);
      points.push({
        position: vec(atEnd ? o + 9 : o),
        handleIn,
        handleOut: atEnd ? { ...this.#lastHandleOut } : vec(o + 3),
        handle: PATH_HANDLE_TYPES[this.#handles[i]!]!,
      });
    }
    return points;
  }

  /**
   * The position on `segment` at curve parameter `t` (0 ≤ t ≤ 1; beyond, the segment's cubic continues), into `out`
   * at `offset`. In Bernstein form from the control points, which is as accurate as the points themselves near both
   * ends of a segment far from the origin.
   */
  positionAt(segment: number, t: number, out: Float64Array = new Float64Array(3), offset = 0): Float64Array {
    const s = this.#segments;
    const o = this.#offset(segment);
    const mt = 1 - t;
    const b0 = mt * mt * mt;
    const b1 = 3 * mt * mt * t;
    const b2 = 3 * mt * t * t;
    const b3 = t * t * t;
    for (let k = 0; k < 3; k++) {
      out[offset + k] = b0 * s[o + k]! + b1 * s[o + 3 + k]! + b2 * s[o + 6 + k]! + b3 * s[o + 9 + k]!;
    }
    return out;
  }

  /** The velocity dB/dt on `segment` at `t`, into `out` at `offset`: 3·((1-t)²·(P1-P0) + 2(1-t)t·(P2-P1) + t²·(P3-P2)). */
  derivativeAt(segment: number, t: number, out: Float64Array = new Float64Array(3), offset = 0): Float64Array {
    const s = this.#segments;
    const o = this.#offset(segment);
    const mt = 1 - t;
    const d0 = 3 * mt * mt;
    const d1 = 6 * mt * t;
    const d2 = 3 * t * t;
    for (let k = 0; k < 3; k++) {
      const p0 = s[o + k]!, p1 = s[o + 3 + k]!, p2 = s[o + 6 + k]!, p3 = s[o + 9 + k]!;
      out[offset + k] = d0 * (p1 - p0) + d1 * (p2 - p1) + d2 * (p3 - p2);
    }
    return out;
  }

  /** The acceleration d²B/dt² on `segment` at `t`, into `out` at `offset`: 6·((1-t)·(P2-2P1+P0) + t·(P3-2P2+P1)). */
  secondDerivativeAt(segment: number, t: number, out: Float64Array = new Float64Array(3), offset = 0): Float64Array {
    const s = this.#segments;
    const o = this.#offset(segment);
    const mt = 1 - t;
    for (let k = 0; k < 3; k++) {
      const p0 = s[o + k]!, p1 = s[o + 3 + k]!, p2 = s[o + 6 + k]!, p3 = s[o + 9 + k]!;
      out[offset + k] = 6 * (mt * (p2 - 2 * p1 + p0) + t * (p3 - 2 * p2 + p1));
    }
    return out;
  }

  /** The offset of a segment's control points; a PathError for an index that names no segment. */
  #offset(segment: number): number {
    // One comparison pair on the hot path; it also refuses NaN and fractions' neighbours beyond the ends.
    if (!(segment >= 0 && segment < this.segmentCount) || segment !== Math.floor(segment)) {
      throw new PathError(`segment ${segment} is not one of the path's ${this.segmentCount} segments (0 to ${this.segmentCount - 1})`);
    }
    return segment * PATH_SEGMENT_STRIDE;
  }
}

/**
 * The points with their VECTOR and AUTO handles set from their neighbours (an open path's end mirrors its one
 * neighbour), as Blender's BKE_nurb_handle_calc sets them; FREE and ALIGNED points as they are.
 */
function withDerivedHandles(points: readonly PathPoint[], closed: boolean): PathPoint[] {
  const n = points.length;
  return points.map((p, i) => {
    if (p.handle !== 'VECTOR' && p.handle !== 'AUTO') return p;
    const here = p.position;
    const next = i + 1 < n ? points[i + 1]!.position : closed ? points[0]!.position : mirror(here, points[i - 1]!.position);
    const prev = i > 0 ? points[i - 1]!.position : closed ? points[n - 1]!.position : mirror(here, points[1]!.position);
    if (p.handle === 'VECTOR') return { ...p, handleIn: toward(here, prev, 1 / 3), handleOut: toward(here, next, 1 / 3) };
    const a = { x: here.x - prev.x, y: here.y - prev.y, z: here.z - prev.z };
    const b = { x: next.x - here.x, y: next.y - here.y, z: next.z - here.z };
    const lengthA = Math.hypot(a.x, a.y, a.z) || 1;
    const lengthB = Math.hypot(b.x, b.y, b.z) || 1;
    const t = { x: a.x / lengthA + b.x / lengthB, y: a.y / lengthA + b.y / lengthB, z: a.z / lengthA + b.z / lengthB };
    // A point whose neighbours lie either way along one line has no direction to set its handles in: as Blender,
    // they stay as given.
    const length = Math.hypot(t.x, t.y, t.z);
    if (length === 0) return p;
    const kIn = lengthA / length / AUTO_HANDLE_FACTOR, kOut = lengthB / length / AUTO_HANDLE_FACTOR;
    return {
      ...p,
      handleIn: { x: here.x - t.x * kIn, y: here.y - t.y * kIn, z: here.z - t.z * kIn },
      handleOut: { x: here.x + t.x * kOut, y: here.y + t.y * kOut, z: here.z + t.z * kOut },
    };
  });
}

/** The point as far beyond `at` as `from` lies before it: the neighbour an open path's end does not have. */
function mirror(at: Vec3, from: Vec3): Vec3 {
  return { x: 2 * at.x - from.x, y: 2 * at.y - from.y, z: 2 * at.z - from.z };
}

function toward(from: Vec3, to: Vec3, share: number): Vec3 {
  return { x: from.x + (to.x - from.x) * share, y: from.y + (to.y - from.y) * share, z: from.z + (to.z - from.z) * share };
}

function put(out: Float64Array, o: number, v: Vec3): void {
  out[o] = v.x;
  out[o + 1] = v.y;
  out[o + 2] = v.z;
}
