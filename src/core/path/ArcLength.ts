import { PATH_SEGMENT_STRIDE, PathError, type PathSpline } from './PathSpline.js';

/**
 * The arc-length parametrisation of a PathSpline: distance along the path (scene units) to curve parameter and back,
 * exact to rounding rather than read from a chord table. Constant steps of a segment's parameter t are not constant
 * steps along it (handles bunch points up), so an object that follows a path at a distance animated by a
 * distance-time curve needs this to move as the curve says.
 *
 * How:
 * - A segment's length is the integral of its speed |B'(t)| over [0, 1], by Gauss–Legendre quadrature on intervals
 *   halved until a rule on an interval and the same rule on its two halves agree to REL_TOLERANCE. The accepted
 *   halves are kept as the segment's *intervals*, with the distance at each one's start.
 * - The speed is the square root of a quartic, smooth but near its zeros: where it drops to (near) zero inside a
 *   segment (a cusp, a handle doubling back) it has a kink that no polynomial rule resolves. Those points are the
 *   minima of |B'|², found exactly (the roots of the cubic d|B'|²/dt), and the segment is cut there before
 *   integrating, so that the interval after a cusp starts at the cusp. A minimum that is not quite zero rounds the
 *   kink off over a width that may be far narrower than the rule's nodes lie apart, where no comparison of rules
 *   can see it (both integrate the smooth speed around it and agree); the cuts are therefore graded towards such a
 *   minimum, halving the distance, down to that width. Every interval is then smooth on the scale of its width.
 * - Distance d to (segment, t): binary search of the segments' start distances, then of the segment's intervals
 *   (or none, when d lies in the interval of the previous call), then Newton's method on s(t) - d with s' = |B'|
 *   (in Halley's form, which also uses s'' = B'·B''/|B'|), from the guess of a cubic model of s on the interval.
 *   s(t) comes from the same rule, from the interval's start, then from step to step. The steps are kept inside a
 *   shrinking bracket, bisecting when one would leave it or the speed vanishes, until s(t) is d to the rounding.
 * - Distances beyond the ends: an open path clamps them to [0, length]; a closed path wraps them modulo its length
 *   (distanceOnPath).
 *
 * - Each segment's speed table is divided by a power of two (exactly) that brings it near 1, so that a segment
 *   1e-300 long measures as well as one of 1e14.
 *
 * Measured against an independent adaptive Simpson reference (test/core/arcLength.test.ts), lengths and distances
 * agree to about 1e-15 of the path's length, and positions at a distance to the rounding of the coordinates.
 * pointAt, tangentAt, pointAndTangentAt and parameterAt with an `out` allocate nothing.
 */

/** Where on a path: a segment and the curve parameter on it. */
export interface PathParameter {
  segment: number;
  t: number;
}

/** Points of the Gauss–Legendre rule: exact for polynomials of degree 31; a smooth segment is measured in 4 to 16 intervals. */
const ORDER = 16;
const HALF_ORDER = ORDER / 2;
/** The rule's positive nodes on [-1, 1] and their weights (each node x pairs with -x). */
const NODES = new Float64Array(HALF_ORDER);
const WEIGHTS = new Float64Array(HALF_ORDER);
legendreRule(ORDER, NODES, WEIGHTS);
/**
 * The 4-point rule, for Newton's short steps: on a step this share of an interval (on which the 16-point rule has
 * converged, so the speed is smooth on the interval's scale) its error is of the order of (1/64)^8 of the step's
 * own length.
 */
const NODES_4 = new Float64Array(2);
const WEIGHTS_4 = new Float64Array(2);
legendreRule(4, NODES_4, WEIGHTS_4);
const SHORT_STEP = 1 / 64;

/**
 * An interval's rule and its halves' agree to this, relative to the segment's control polygon (an upper bound of its
 * length) and in proportion to the interval's share of the segment, so that the errors of a segment's intervals
 * add up to less than this of its length. The accepted halves are far closer than their disagreement.
 */
const REL_TOLERANCE = 1e-14;
/** A disagreement this small relative to the value is rounding, not error: accepted, or intervals would halve forever. */
const ROUNDING = 8 * Number.EPSILON;
/** Halvings of an interval at most: 2^-50 is a few units of the last place of t. */
const MAX_DEPTH = 50;
/** Intervals one segment may have at most: a guard against a pathological speed, never reached by a cubic's. */
const MAX_INTERVALS_PER_SEGMENT = 4096;
/**
 * A minimum of the speed below this share of the faster end is cut at. Exact cusps (speed 0) always are; shallower
 * minima leave the speed smooth enough for the rule and would only add intervals.
 */
const SHARP_MINIMUM = 0.25;
/**
 * A rounded kink at a minimum of the speed weighs about the length of path across it; the rule may miss it whole.
 * Cuts are graded towards a minimum until what lies nearer it weighs less than this share of the segment's control
 * polygon; lighter kinks (an exact cusp's, as wide as rounding) cannot move the length.
 */
const FEATURE_WEIGHT = 1e-17;
/**
 * A kink no nearer the end of an interval than this share of its width lies among the rule's nodes (the outermost
 * of the 16 is half a percent of the width from the end), where a rule and its halves see it differently and the
 * halving goes on; grading towards a minimum stops there.
 */
const VISIBLE = 1 / 16;
/**
 * Below this share of the segment's size (3 × the sum of the magnitudes of its control polygon legs' coordinates,
 * the scale of its velocities) a velocity is rounding noise in direction, and the tangent is the one-sided limit
 * taken from the higher derivatives instead.
 */
const STILL = 1e-12;
/** Newton stops when s(t) - d is within this share of d: a few units of the last place of the distance. */
const DISTANCE_ROUNDING = 4 * Number.EPSILON;
const MAX_NEWTON_STEPS = 64;

/**
 * Numbers per segment in the speed table: the derivative B'(t) = (a·t + b)·t + c in the power basis, c then b then
 * a (x, y, z each): c = 3·(P1-P0), b = 6·(P2 - 2·P1 + P0), a = 3·(P3 - 3·P2 + 3·P1 - P0). The power basis costs the
 * fewest operations in the rule's loop, which is where measuring and following a path spend their time; its
 * rounding (of the order of the coefficients' size times the unit roundoff) is no larger than the Bernstein form's
 * in absolute terms, and the length is a sum of absolute terms.
 */
const HODOGRAPH_STRIDE = 9;

export class ArcLength {
  readonly spline: PathSpline;
  /** The length of the whole path, closing segment included. */
  readonly length: number;

  /** The derivative per segment in the power basis (HODOGRAPH_STRIDE), divided by the segment's #scale. */
  readonly #hodograph: Float64Array;
  /** The power of two each segment's speed table is divided by: its lengths come out of the rule in these units. */
  readonly #scale: Float64Array;
  /** The distance at each segment's start, and the length last: segmentCount + 1 numbers, nondecreasing. */
  readonly #segmentStart: Float64Array;
  /** Each segment's length, summed on its own (its start distances' difference loses digits far along a long path). */
  readonly #segmentLength: Float64Array;
  /** The index of each segment's first interval, and the interval count last. */
  readonly #firstInterval: Int32Array;
  /** Each interval's start parameter; it ends where the next in its segment starts, or at t = 1. */
  readonly #intervalStart: Float64Array;
  /** The distance at each interval's start, and the length last: the intervals' lengths summed along the path. */
  readonly #intervalDistance: Float64Array;
  /** The speed at each interval's start and end (two numbers an interval), for Newton's first guess. */
  readonly #intervalSpeed: Float64Array;
  /** The last segment with a length, where an open path's end distance lies (trailing segments may have none). */
  readonly #lastSegment: number;

  // Scratch of the hot path: where the last distance was found (playback asks for nearby distances in turn, and the
  // cursor saves the searches), the result of #locate, and a segment's control points for the tangent.
  #cursorSegment = 0;
  #cursorInterval = 0;
  #segment = 0;
  #t = 0;
  #atEnd = false;
  readonly #controls = new Float64Array(PATH_SEGMENT_STRIDE);

  constructor(spline: PathSpline) {
    this.spline = spline;
    const n = spline.segmentCount;
    const hodograph = new Float64Array(n * HODOGRAPH_STRIDE);
    // Each segment's control polygon length (in its scaled units): an upper bound of its length, the scale of its
    // tolerances.
    const sizes = new Float64Array(n);
    const scales = new Float64Array(n);
    const p = new Float64Array(PATH_SEGMENT_STRIDE);
    for (let i = 0; i < n; i++) {
      spline.controlPoints(i, p);
      const o = i * HODOGRAPH_STRIDE;
      let largest = 0;
      for (let k = 0; k < 3; k++) {
        const d0 = p[k + 3]! - p[k]!, d1 = p[k + 6]! - p[k + 3]!, d2 = p[k + 9]! - p[k + 6]!;
        hodograph[o + k] = 3 * d0;
        hodograph[o + 3 + k] = 6 * (d1 - d0);
        hodograph[o + 6 + k] = 3 * (d2 - 2 * d1 + d0);
        largest = Math.max(largest, Math.abs(hodograph[o + k]!), Math.abs(hodograph[o + 3 + k]!), Math.abs(hodograph[o + 6 + k]!));
      }
      // Scaled by a power of two (exactly) to coefficients below 1 in magnitude, so that squaring them neither
      // underflows (a segment 1e-160 long would measure as nothing, or as noise) nor overflows.
      const scale = largest > 0 ? 2 ** Math.ceil(Math.log2(largest)) : 1;
      scales[i] = scale;
      for (let k = 0; k < HODOGRAPH_STRIDE; k++) hodograph[o + k] = hodograph[o + k]! / scale;
      let size = 0;
      for (let j = 0; j < 9; j += 3) size += Math.hypot(p[j + 3]! - p[j]!, p[j + 4]! - p[j + 1]!, p[j + 5]! - p[j + 2]!);
      sizes[i] = size / scale;
    }
    this.#hodograph = hodograph;
    this.#scale = scales;

    const starts: number[] = [];
    const lengths: number[] = [];
    const firstInterval = new Int32Array(n + 1);
    const segmentLength = new Float64Array(n);
    const cuts: number[] = [];
    let lastSegment = 0;
    for (let i = 0; i < n; i++) {
      firstInterval[i] = starts.length;
      const o = i * HODOGRAPH_STRIDE;
      const size = sizes[i]!;
      segmentCuts(hodograph, o, size, cuts);
      const budget = { left: MAX_INTERVALS_PER_SEGMENT };
      let from = 0;
      for (let c = 0; c <= cuts.length; c++) {
        const to = c < cuts.length ? cuts[c]! : 1;
        const whole = gaussLegendre(hodograph, o, from, to);
        integrate(hodograph, o, from, to, whole, REL_TOLERANCE * size * (to - from), 0, starts, lengths, budget);
        from = to;
      }
      let sum = 0;
      for (let j = firstInterval[i]!; j < starts.length; j++) {
        lengths[j] = lengths[j]! * scales[i]!;
        sum += lengths[j]!;
      }
      segmentLength[i] = sum;
      if (sum > 0) lastSegment = i;
    }
    const intervals = starts.length;
    firstInterval[n] = intervals;

    // Neumaier's compensated sum: a path of 100,000 segments has hundreds of thousands of intervals, whose plain sum
    // would drift by up to 1e-11 of the length; compensated it stays within a unit or two of the last place.
    const intervalDistance = new Float64Array(intervals + 1);
    let sum = 0;
    let compensation = 0;
    let previous = 0;
    for (let j = 0; j < intervals; j++) {
      // Kept nondecreasing outright: the searches rely on it, and rounding of sum + compensation need not.
      previous = Math.max(previous, sum + compensation);
      intervalDistance[j] = previous;
      const x = lengths[j]!;
      const s = sum + x;
      compensation += Math.abs(sum) >= Math.abs(x) ? sum - s + x : x - s + sum;
      sum = s;
    }
    const length = Math.max(previous, sum + compensation);
    intervalDistance[intervals] = length;
    const segmentStart = new Float64Array(n + 1);
    for (let i = 0; i <= n; i++) segmentStart[i] = intervalDistance[firstInterval[i]!]!;
    const intervalSpeed = new Float64Array(2 * intervals);
    for (let i = 0; i < n; i++) {
      const o = i * HODOGRAPH_STRIDE;
      const last = firstInterval[i + 1]! - 1;
      for (let j = firstInterval[i]!; j <= last; j++) {
        intervalSpeed[2 * j] = speed(hodograph, o, starts[j]!) * scales[i]!;
        intervalSpeed[2 * j + 1] = speed(hodograph, o, j < last ? starts[j + 1]! : 1) * scales[i]!;
      }
    }

    this.length = length;
    this.#segmentStart = segmentStart;
    this.#segmentLength = segmentLength;
    this.#firstInterval = firstInterval;
    this.#intervalStart = Float64Array.from(starts);
    this.#intervalDistance = intervalDistance;
    this.#intervalSpeed = intervalSpeed;
    this.#lastSegment = lastSegment;
  }

  /** The number of quadrature intervals the path was measured in (for diagnostics and benchmarks). */
  get intervalCount(): number {
    return this.#intervalStart.length;
  }

  /** The length of one segment. */
  segmentLength(segment: number): number {
    this.#checkSegment(segment);
    return this.#segmentLength[segment]!;
  }

  /** The distance along the path at the start of `segment`; `segmentStart(segmentCount)` is the length. */
  segmentStart(segment: number): number {
    if (segment !== this.spline.segmentCount) this.#checkSegment(segment);
    return this.#segmentStart[segment]!;
  }

  /**
   * The distance on the path that `distance` stands for: clamped to [0, length] on an open path; wrapped into
   * [0, length) on a closed one, so that an object keeps going round (the length itself is the start again).
   * A PathError for NaN and infinities, which name no place.
   */
  distanceOnPath(distance: number): number {
    if (!Number.isFinite(distance)) throw new PathError(`distance ${distance} is not a finite number`);
    const length = this.length;
    if (!this.spline.closed) return distance < 0 ? 0 : distance > length ? length : distance;
    if (length === 0) return 0;
    // The remainder is exact; adding the length to a small negative one can round up to the length itself.
    let d = distance % length;
    if (d < 0) d += length;
    return d < length ? d : 0;
  }

  /**
   * The segment and curve parameter at `distance` along the path (see distanceOnPath), into `out`. Where segments
   * meet, the later one at t = 0: the side of increasing distance, which is also the side that skips segments of no
   * length. At the end of an open path, the last segment with a length at t = 1.
   */
  parameterAt(distance: number, out: PathParameter = { segment: 0, t: 0 }): PathParameter {
    this.#locate(distance);
    out.segment = this.#segment;
    out.t = this.#t;
    return out;
  }

  /**
   * The distance along the path of the point at `t` on `segment` (0 ≤ t ≤ 1): at t = 1 the next segment's start,
   * and for a closed path's last segment the length (not 0).
   */
  distanceAt(segment: number, t: number): number {
    this.#checkSegment(segment);
    if (!(t >= 0 && t <= 1)) throw new PathError(`curve parameter ${t} on segment ${segment} lies outside [0, 1]`);
    if (t === 1) return this.#segmentStart[segment + 1]!;
    const starts = this.#intervalStart;
    // The last interval of the segment that starts at or before t.
    let lo = this.#firstInterval[segment]!;
    let hi = this.#firstInterval[segment + 1]! - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (starts[mid]! <= t) lo = mid;
      else hi = mid - 1;
    }
    const from = starts[lo]!;
    const d = this.#intervalDistance[lo]!;
    return from === t ? d : d + gaussLegendre(this.#hodograph, segment * HODOGRAPH_STRIDE, from, t) * this.#scale[segment]!;
  }

  /** The position at `distance` along the path (see distanceOnPath), into `out` at `offset`. */
  pointAt(distance: number, out: Float64Array = new Float64Array(3), offset = 0): Float64Array {
    this.#locate(distance);
    return this.spline.positionAt(this.#segment, this.#t, out, offset);
  }

  /**
   * The unit tangent at `distance` along the path (see distanceOnPath), the direction of increasing distance, into
   * `out` at `offset`. At a cusp, where the velocity vanishes and the direction flips, it is the direction the path
   * leaves in (the limit from the side of increasing distance); at the end of an open path, the direction it
   * arrives in. A path of no length has no direction: the zero vector.
   */
  tangentAt(distance: number, out: Float64Array = new Float64Array(3), offset = 0): Float64Array {
    this.#locate(distance);
    return this.#tangent(out, offset);
  }

  /**
   * pointAt and tangentAt of one distance at once, the distance found once (an object that follows the path turned
   * along it needs both, and finding the distance is most of the cost): the position into `point` at
   * `pointOffset`, the unit tangent into `tangent` at `tangentOffset`. Allocates nothing.
   */
  pointAndTangentAt(distance: number, point: Float64Array, tangent: Float64Array, pointOffset = 0, tangentOffset = 0): void {
    this.#locate(distance);
    this.spline.positionAt(this.#segment, this.#t, point, pointOffset);
    this.#tangent(tangent, tangentOffset);
  }

  /** The unit tangent at the place #locate found (see tangentAt), into `out` at `offset`. */
  #tangent(out: Float64Array, offset: number): Float64Array {
    const p = this.spline.controlPoints(this.#segment, this.#controls);
    const t = this.#t;
    const mt = 1 - t;
    // Near t the velocity is B'(t) + σh·B''(t) + h²·J with J = B'''/2 and h ≥ 0 the step away from t on the side σ:
    // where B' vanishes, σ·B'' gives the direction, and J where both do.
    const side = this.#atEnd ? -1 : 1;
    let vx = 0, vy = 0, vz = 0;
    let ax = 0, ay = 0, az = 0;
    let jx = 0, jy = 0, jz = 0;
    let size = 0;
    for (let k = 0; k < 3; k++) {
      const d0 = p[k + 3]! - p[k]!;
      const d1 = p[k + 6]! - p[k + 3]!;
      const d2 = p[k + 9]! - p[k + 6]!;
      const v = 3 * (mt * mt * d0 + 2 * mt * t * d1 + t * t * d2);
      const a = side * 6 * (mt * (d1 - d0) + t * (d2 - d1));
      const j = 3 * (d2 - 2 * d1 + d0);
      size += Math.abs(d0) + Math.abs(d1) + Math.abs(d2);
      if (k === 0) { vx = v; ax = a; jx = j; }
      else if (k === 1) { vy = v; ay = a; jy = j; }
      else { vz = v; az = a; jz = j; }
    }
    const still = STILL * 3 * size;
    let length = norm(vx, vy, vz);
    if (!(length > still)) {
      vx = ax; vy = ay; vz = az;
      length = norm(vx, vy, vz);
      if (!(length > still)) {
        vx = jx; vy = jy; vz = jz;
        length = norm(vx, vy, vz);
      }
    }
    if (length > 0) {
      out[offset] = vx / length;
      out[offset + 1] = vy / length;
      out[offset + 2] = vz / length;
    } else {
      out[offset] = out[offset + 1] = out[offset + 2] = 0;
    }
    return out;
  }

  /** Finds the segment and parameter at `distance` into #segment and #t (and #atEnd). Allocates nothing. */
  #locate(distance: number): void {
    const d = this.distanceOnPath(distance);
    this.#atEnd = false;
    if (this.length === 0) {
      this.#segment = 0;
      this.#t = 0;
      return;
    }
    if (d >= this.length) {
      // Only an open path's end: a closed path wraps the length to 0.
      this.#segment = this.#lastSegment;
      this.#t = 1;
      this.#atEnd = true;
      return;
    }
    const distances = this.#intervalDistance;
    let segment = this.#cursorSegment;
    let j = this.#cursorInterval;
    // The interval is the last one starting at or before d; an interval of no length never holds the cursor.
    if (!(distances[j]! <= d && d < distances[j + 1]!)) {
      const starts = this.#segmentStart;
      let lo = 0;
      let hi = this.spline.segmentCount - 1;
      while (lo < hi) {
        const mid = (lo + hi + 1) >> 1;
        if (starts[mid]! <= d) lo = mid;
        else hi = mid - 1;
      }
      segment = lo;
      lo = this.#firstInterval[segment]!;
      hi = this.#firstInterval[segment + 1]! - 1;
      while (lo < hi) {
        const mid = (lo + hi + 1) >> 1;
        if (distances[mid]! <= d) lo = mid;
        else hi = mid - 1;
      }
      j = lo;
      this.#cursorSegment = segment;
      this.#cursorInterval = j;
    }
    this.#segment = segment;
    this.#t = this.#solve(segment, j, d);
  }

  /** The parameter in interval `j` of `segment` where the distance is d (which the interval holds). */
  #solve(segment: number, j: number, d: number): number {
    const h = this.#hodograph;
    const o = segment * HODOGRAPH_STRIDE;
    const from = this.#intervalStart[j]!;
    const to = j + 1 < this.#firstInterval[segment + 1]! ? this.#intervalStart[j + 1]! : 1;
    const start = this.#intervalDistance[j]!;
    if (d <= start) return from;
    const width = to - from;
    const scale = this.#scale[segment]!;
    let t = from + width * hermiteGuess(d - start, this.#intervalDistance[j + 1]! - start, this.#intervalSpeed[2 * j]! * width, this.#intervalSpeed[2 * j + 1]! * width);
    // From here in the segment's scaled units, in which the rule gives its distances.
    const target = (d - start) / scale;
    const tolerance = (DISTANCE_ROUNDING * d) / scale;
    let lo = from;
    let hi = to;
    // s(t) - s(from): by the full rule once, then by each step's integral, which for the short steps near the root
    // the 4-point rule gives to the last place.
    let s = gaussLegendre(h, o, from, t);
    const short = SHORT_STEP * width;
    const cx = h[o]!, cy = h[o + 1]!, cz = h[o + 2]!;
    const bx = h[o + 3]!, by = h[o + 4]!, bz = h[o + 5]!;
    const ax = h[o + 6]!, ay = h[o + 7]!, az = h[o + 8]!;
    for (let step = 0; step < MAX_NEWTON_STEPS; step++) {
      const f = s - target;
      if (Math.abs(f) <= tolerance) return t;
      if (f < 0) lo = t;
      else hi = t;
      // Halley's step, from s' = |B'| and s'' = B'·B''/|B'|: the Hermite guess leaves an error of about 1e-5 of
      // the interval, which one cubically convergent step takes below the rounding, where Newton's takes two.
      const vx = (ax * t + bx) * t + cx, vy = (ay * t + by) * t + cy, vz = (az * t + bz) * t + cz;
      const v = Math.sqrt(vx * vx + vy * vy + vz * vz);
      const newton = -f / v;
      const bend = (newton * (vx * (2 * ax * t + bx) + vy * (2 * ay * t + by) + vz * (2 * az * t + bz))) / (2 * v * v);
      let next = t + (bend > -0.5 && bend < 1 ? newton / (1 + bend) : newton);
      // Also catches a speed of zero (next is ±Infinity or NaN).
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      if (next === t) return t;
      s += Math.abs(next - t) <= short ? gaussLegendre(h, o, t, next, NODES_4, WEIGHTS_4) : gaussLegendre(h, o, t, next);
      t = next;
    }
    return t;
  }

  #checkSegment(segment: number): void {
    const n = this.spline.segmentCount;
    if (!(segment >= 0 && segment < n) || segment !== Math.floor(segment)) {
      throw new PathError(`segment ${segment} is not one of the path's ${n} segments (0 to ${n - 1})`);
    }
  }
}

/** The length of (x, y, z), without squares that underflow (a segment 1e-200 long still has a direction). */
function norm(x: number, y: number, z: number): number {
  const largest = Math.max(Math.abs(x), Math.abs(y), Math.abs(z));
  if (!(largest > 0)) return 0;
  x /= largest;
  y /= largest;
  z /= largest;
  return largest * Math.sqrt(x * x + y * y + z * z);
}

/** |B'(t)| of the segment whose derivative is at `o` of `h`. */
function speed(h: Float64Array, o: number, t: number): number {
  const x = (h[o + 6]! * t + h[o + 3]!) * t + h[o]!;
  const y = (h[o + 7]! * t + h[o + 4]!) * t + h[o + 1]!;
  const z = (h[o + 8]! * t + h[o + 5]!) * t + h[o + 2]!;
  return Math.sqrt(x * x + y * y + z * z);
}

/**
 * The Gauss–Legendre rule's value (the 16-point rule's unless told) for the integral of the speed over [a, b]; for
 * b < a, minus the one over [b, a].
 */
function gaussLegendre(h: Float64Array, o: number, a: number, b: number, nodes = NODES, weights = WEIGHTS): number {
  const cx = h[o]!, cy = h[o + 1]!, cz = h[o + 2]!;
  const bx = h[o + 3]!, by = h[o + 4]!, bz = h[o + 5]!;
  const ax = h[o + 6]!, ay = h[o + 7]!, az = h[o + 8]!;
  const half = 0.5 * (b - a);
  const mid = 0.5 * (a + b);
  let sum = 0;
  for (let k = 0; k < nodes.length; k++) {
    const dt = half * nodes[k]!;
    let t = mid - dt;
    let x = (ax * t + bx) * t + cx;
    let y = (ay * t + by) * t + cy;
    let z = (az * t + bz) * t + cz;
    const left = Math.sqrt(x * x + y * y + z * z);
    t = mid + dt;
    x = (ax * t + bx) * t + cx;
    y = (ay * t + by) * t + cy;
    z = (az * t + bz) * t + cz;
    sum += weights[k]! * (left + Math.sqrt(x * x + y * y + z * z));
  }
  return sum * half;
}

/**
 * Where in an interval (as a share τ of its width) the distance from its start reaches `target`, by the cubic
 * Hermite model of the distance from the interval's length `span` and the speeds at its ends (per unit τ, `v0` and
 * `v1`): close enough that one of Halley's steps on the true distance reaches the rounding. A few Newton steps on
 * the model (polynomial, so cheap), kept in [0, 1], from the straight-line guess.
 */
function hermiteGuess(target: number, span: number, v0: number, v1: number): number {
  if (!(span > 0)) return 0;
  // s(τ) = ((c3·τ + c2)·τ + v0)·τ with s(0) = 0, s(1) = span, s'(0) = v0, s'(1) = v1.
  const c3 = v0 + v1 - 2 * span;
  const c2 = 3 * span - 2 * v0 - v1;
  let tau = Math.min(1, target / span);
  for (let step = 0; step < 3; step++) {
    const slope = (3 * c3 * tau + 2 * c2) * tau + v0;
    if (!(slope > 0)) break;
    const next = tau - (((c3 * tau + c2) * tau + v0) * tau - target) / slope;
    if (!(next >= 0 && next <= 1)) break;
    tau = next;
  }
  return tau;
}

/**
 * Integrates the speed over [a, b], whose rule gave `whole`, halving until the halves agree with the whole to
 * `tolerance`; the accepted halves are appended to `starts` (their start parameters) and `lengths`.
 */
function integrate(
  h: Float64Array,
  o: number,
  a: number,
  b: number,
  whole: number,
  tolerance: number,
  depth: number,
  starts: number[],
  lengths: number[],
  budget: { left: number },
): void {
  const m = 0.5 * (a + b);
  const left = gaussLegendre(h, o, a, m);
  const right = gaussLegendre(h, o, m, b);
  const halves = left + right;
  const disagreement = Math.abs(halves - whole);
  if (disagreement <= tolerance || disagreement <= ROUNDING * halves || depth >= MAX_DEPTH || budget.left <= 2 || !(m > a && m < b)) {
    starts.push(a, m);
    lengths.push(left, right);
    budget.left -= 2;
    return;
  }
  integrate(h, o, a, m, left, tolerance / 2, depth + 1, starts, lengths, budget);
  integrate(h, o, m, b, right, tolerance / 2, depth + 1, starts, lengths, budget);
}

// Construction scratch of segmentCuts, reused for every segment: the bounds 0, the interior minima of the speed, 1,
// and which of them are minima of the speed on [0, 1].
const BOUNDS = new Float64Array(4);
const IS_MINIMUM = [false, false, false, false];
const TURNS = new Float64Array(4);

/**
 * Where to cut the segment at `o` of `h` (whose control polygon is `size` long) before integrating, ascending and
 * inside (0, 1), into `cuts`: at its sharp minima of the speed, and graded towards every minimum (an end of the
 * segment where the speed rises inwards is one too) whose rounded kink is narrower than the distance to its
 * neighbours and heavy enough to matter (FEATURE_WEIGHT). A kink lies at a minimum: |B'|² = c·|t - z1|²·|t - z2|²
 * on the real line, and a root z near it makes |B'|² small, and so a minimum, near Re z.
 */
function segmentCuts(h: Float64Array, o: number, size: number, cuts: number[]): void {
  cuts.length = 0;
  const count = speedMinima(h, o, BOUNDS, IS_MINIMUM);
  const endSpeed = Math.max(speed(h, o, 0), speed(h, o, 1));
  for (let i = 0; i < count; i++) {
    if (!IS_MINIMUM[i]) continue;
    const m = BOUNDS[i]!;
    if (i > 0 && i < count - 1 && speed(h, o, m) < SHARP_MINIMUM * endSpeed) cuts.push(m);
    // Up to the neighbour on either side, or halfway to it when it is a minimum too and grades towards itself.
    if (i > 0) gradeTowards(h, o, m, -1, (m - BOUNDS[i - 1]!) * (IS_MINIMUM[i - 1] ? 0.5 : 1), size, cuts);
    if (i < count - 1) gradeTowards(h, o, m, 1, (BOUNDS[i + 1]! - m) * (IS_MINIMUM[i + 1] ? 0.5 : 1), size, cuts);
  }
  if (cuts.length > 1) cuts.sort((a, b) => a - b);
  let kept = 0;
  for (let k = 0; k < cuts.length; k++) {
    const c = cuts[k]!;
    if (c > 0 && c < 1 && (kept === 0 || c > cuts[kept - 1]!)) cuts[kept++] = c;
  }
  cuts.length = kept;
}

/**
 * Appends cuts at m + side·width/2, /4, ... towards the minimum of the speed at m, down to about the distance from
 * m of the nearest complex root of |B'|² (its square root is analytic but at those roots, and a root near the real
 * line is a rounded kink as wide as the root is far from it), or until what lies nearer m weighs too little to
 * matter.
 *
 * With u the step from m, |B'(m+u)|² = |v|² + 2v·a·u + (|a|² + 2v·j)·u² + 2a·j·u³ + |j|²·u⁴ (v, a the velocity and
 * acceleration at m, j the derivative's coefficient of t²), and Fujiwara's bound puts every root at least
 * 1 / (2·max |c_k / c_0|^(1/k)) from m. A root cluster at m that weighs nothing (an exact cusp's, as wide as the
 * rounding of v) is looked past: the bound is then the one of |B'|² / u² with v taken as zero.
 */
function gradeTowards(h: Float64Array, o: number, m: number, side: number, width: number, size: number, cuts: number[]): void {
  const weightless = FEATURE_WEIGHT * size;
  if (!(width > 0) || !(weightless > 0)) return;
  let vv = 0, va = 0, vj = 0, aa = 0, aj = 0, jj = 0;
  for (let k = 0; k < 3; k++) {
    const j = h[o + 6 + k]!;
    const v = (j * m + h[o + 3 + k]!) * m + h[o + k]!;
    const a = 2 * j * m + h[o + 3 + k]!;
    vv += v * v; va += v * a; vj += v * j; aa += a * a; aj += a * j; jj += j * j;
  }
  let nearest = rootBound(vv, 2 * Math.abs(va), Math.abs(aa + 2 * vj), 2 * Math.abs(aj), jj);
  if (nearest >= VISIBLE * 0.5 * width) return;
  // The cluster's weight, generously: Fujiwara's bound may lie short of the roots by a factor of up to 4 or so.
  const reach = Math.min(8 * nearest, width);
  if (reach * speed(h, o, m + side * reach) <= weightless) nearest = rootBound(aa, 2 * Math.abs(aj), jj, 0, 0);
  for (let u = 0.5 * width; VISIBLE * u > nearest; u *= 0.5) {
    // Nearer m than u the speed is at most about speed(m + u): the rest of the way weighs nothing.
    if (u * speed(h, o, m + side * u) <= weightless) break;
    cuts.push(m + side * u);
  }
}

/**
 * A lower bound of the moduli of the roots of c0 + c1·u + c2·u² + c3·u³ + c4·u⁴ (coefficients' magnitudes, c0 the
 * value at u = 0), by Fujiwara's bound on its reversal: 0 when c0 is (a root at u = 0), Infinity for a constant.
 */
function rootBound(c0: number, c1: number, c2: number, c3: number, c4: number): number {
  if (!(c0 > 0)) return 0;
  // Fujiwara's bound halves the constant term of the monic reversal, which is the last nonzero coefficient here.
  let largest: number;
  if (c4 > 0) largest = Math.max(c1 / c0, Math.sqrt(c2 / c0), Math.cbrt(c3 / c0), Math.sqrt(Math.sqrt((0.5 * c4) / c0)));
  else if (c3 > 0) largest = Math.max(c1 / c0, Math.sqrt(c2 / c0), Math.cbrt((0.5 * c3) / c0));
  else if (c2 > 0) largest = Math.max(c1 / c0, Math.sqrt((0.5 * c2) / c0));
  else largest = (0.5 * c1) / c0;
  return largest > 0 ? 1 / (2 * largest) : Infinity;
}

/**
 * The bounds 0, the interior minima of the speed of the segment at `o` of `h` (ascending), 1, into `bounds`, with
 * whether each is a minimum of the speed on [0, 1] in `isMinimum` (an end is when the speed rises from it inwards,
 * or vanishes there); returns how many bounds. |B'|² is a quartic; its turning points are the roots of the cubic
 * B'·B''. Those roots are bracketed between the turning points of the cubic itself (a quadratic's roots) and found
 * by Newton's method inside the bracket, bisecting when a step leaves it: a double or triple root (a straight
 * segment's stop) is found as surely as a simple one, if more slowly.
 */
function speedMinima(h: Float64Array, o: number, bounds: Float64Array, isMinimum: boolean[]): number {
  // B'(t) = a·t² + b·t + c.
  let aa = 0, ab = 0, ac = 0, bb = 0, bc = 0;
  for (let k = 0; k < 3; k++) {
    const c = h[o + k]!, b = h[o + 3 + k]!, a = h[o + 6 + k]!;
    aa += a * a; ab += a * b; ac += a * c; bb += b * b; bc += b * c;
  }
  // (1/2)·d|B'|²/dt = B'·B'' = 2aa·t³ + 3ab·t² + (bb + 2ac)·t + bc.
  const c3 = 2 * aa, c2 = 3 * ab, c1 = bb + 2 * ac, c0 = bc;
  // Its turning points, where 3·c3·t² + 2·c2·t + c1 = 0, cut [0, 1] into pieces on which it is monotonic.
  let turns = 0;
  TURNS[turns++] = 0;
  const qa = 3 * c3, qb = 2 * c2, qc = c1;
  if (qa !== 0) {
    const discriminant = qb * qb - 4 * qa * qc;
    if (discriminant > 0) {
      // The form that avoids cancellation between -qb and the root.
      const q = -0.5 * (qb + (qb < 0 ? -1 : 1) * Math.sqrt(discriminant));
      let r1 = q / qa;
      let r2 = q !== 0 ? qc / q : r1;
      if (r2 < r1) [r1, r2] = [r2, r1];
      if (r1 > 0 && r1 < 1) TURNS[turns++] = r1;
      if (r2 > 0 && r2 < 1 && r2 > r1) TURNS[turns++] = r2;
    }
  } else if (qb !== 0) {
    const r = -qc / qb;
    if (r > 0 && r < 1) TURNS[turns++] = r;
  }
  TURNS[turns++] = 1;

  const atStart = c0 >= 0;
  const atEnd = ((c3 + c2) + c1) + c0 <= 0;
  let count = 0;
  bounds[count] = 0;
  isMinimum[count++] = atStart;
  for (let p = 0; p + 1 < turns; p++) {
    let lo = TURNS[p]!;
    let hi = TURNS[p + 1]!;
    const fl = ((c3 * lo + c2) * lo + c1) * lo + c0;
    const fh = ((c3 * hi + c2) * hi + c1) * hi + c0;
    // A minimum of |B'|²: its derivative rises through zero.
    if (!((fl < 0 && fh >= 0) || (fl <= 0 && fh > 0))) continue;
    let t = fl - fh !== 0 ? lo + (hi - lo) * (fl / (fl - fh)) : 0.5 * (lo + hi);
    for (let step = 0; step < 100; step++) {
      const f = ((c3 * t + c2) * t + c1) * t + c0;
      if (f < 0) lo = t;
      else if (f > 0) hi = t;
      else break;
      let next = t - f / ((3 * c3 * t + 2 * c2) * t + c1);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      if (next === t || !(next > lo && next < hi)) break;
      t = next;
    }
    if (t > 0 && t < 1 && t > bounds[count - 1]!) {
      bounds[count] = t;
      isMinimum[count++] = true;
    }
  }
  bounds[count] = 1;
  isMinimum[count++] = atEnd;
  return count;
}

/**
 * The Gauss–Legendre rule of `order` points on [-1, 1]: its positive nodes (descending) and their weights. The
 * nodes are the roots of the Legendre polynomial P_n, found by Newton's method from Tricomi's estimate; the weight
 * of a node x is 2 / ((1 - x²)·P_n'(x)²). Computed once, to the last place, rather than copied from a table.
 */
function legendreRule(order: number, nodes: Float64Array, weights: Float64Array): void {
  // P_n(x) and P_n'(x) by the three-term recurrence k·P_k = (2k-1)·x·P_{k-1} - (k-1)·P_{k-2}.
  const legendre = (x: number): [number, number] => {
    let p0 = 1;
    let p1 = x;
    for (let k = 2; k <= order; k++) {
      const p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
      p0 = p1;
      p1 = p2;
    }
    return [p1, (order * (x * p1 - p0)) / (x * x - 1)];
  };
  for (let i = 0; i < order / 2; i++) {
    let x = Math.cos((Math.PI * (i + 0.75)) / (order + 0.5));
    for (let step = 0; step < 100; step++) {
      const [p, derivative] = legendre(x);
      const dx = p / derivative;
      x -= dx;
      if (Math.abs(dx) <= 1e-17) break;
    }
    const derivative = legendre(x)[1];
    nodes[i] = x;
    weights[i] = 2 / ((1 - x * x) * derivative * derivative);
  }
}
