import { valueProblem } from '../limits.js';
import { ArcLength } from './ArcLength.js';
import type { PathSpline } from './PathSpline.js';

/**
 * Follow Path: an object placed on a path by its distance along it, the explicit approach of the seed's 4.3.1, as
 * Blender's Follow Path constraint places it. Where the object's own transform (with its parent's) would put it, W,
 * the path's frame at the distance is put before it: world = P · T(point) · O · W, where P is the path's world
 * matrix, point the position at the distance on the spline (in the path's own units), and O the orientation along
 * the tangent (or none). So an object with no translation of its own sits on the path, and its own translation and
 * rotation are an offset in the path's frame, as in Blender. The axes keep the lengths W gives them: a scaled path
 * carries the object along without stretching it.
 *
 * The orientation turns the object's forward axis along the tangent and its up axis as near the path's own +Y
 * (the scene's up) as the tangent lets it, then banks it about the tangent by the bank angle. Where the tangent is
 * upright, the up axis leans towards the path's +Z instead.
 */

/** The axes an object may point along the path: its forward axis, either way. */
export const FORWARD_AXES = ['X', 'Y', 'Z', '-X', '-Y', '-Z'] as const;
export type ForwardAxis = (typeof FORWARD_AXES)[number];
/** The axes an object may hold up. */
export const UP_AXES = ['X', 'Y', 'Z'] as const;
export type UpAxis = (typeof UP_AXES)[number];

/** How an object follows a path; its distance and bank are properties of its own, animatable (properties.ts). */
export interface FollowPath {
  /** The id of the Path object followed. */
  readonly path: number;
  /** Added to the distance: several objects on one path, each a fixed distance from the next. */
  readonly offset: number;
  /** Whether the object turns along the path (else only its place follows). */
  readonly orient: boolean;
  readonly forward: ForwardAxis;
  readonly up: UpAxis;
}

/**
 * Blender's defaults for a camera or a light of ours, which look along −Z with +Y up: made to follow a path, they
 * look where it goes.
 */
export const DEFAULT_FOLLOW: Omit<FollowPath, 'path'> = { offset: 0, orient: true, forward: '-Z', up: 'Y' };

/** Why settings cannot be an object's Follow Path (the path itself is checked by the scene), or null when they can. */
export function followProblem(follow: FollowPath): string | null {
  if (typeof follow !== 'object' || follow === null) return 'a follow path must be an object';
  if (!Number.isSafeInteger(follow.path) || follow.path < 1) return `a follow path names its path by id, not ${String(follow.path)}`;
  const offset = valueProblem('the path offset', follow.offset);
  if (offset !== null) return offset;
  if (typeof follow.orient !== 'boolean') return `a follow path's orient is true or false, not ${String(follow.orient)}`;
  if (!(FORWARD_AXES as readonly string[]).includes(follow.forward)) return `the forward axis is one of ${FORWARD_AXES.join(', ')}, not ${String(follow.forward)}`;
  if (!(UP_AXES as readonly string[]).includes(follow.up)) return `the up axis is one of ${UP_AXES.join(', ')}, not ${String(follow.up)}`;
  if (sameAxis(follow.forward, follow.up)) return `the up axis ${follow.up} cannot be the forward axis ${follow.forward}`;
  return null;
}

/** Whether a forward and an up axis are one axis (either way): they cannot both be held. */
export function sameAxis(forward: ForwardAxis, up: UpAxis): boolean {
  return AXIS[forward] === AXIS[up];
}

/**
 * The arc length of a spline, measured once: splines never change (an edit makes a new one), so every follower of
 * a path and every frame share one measurement.
 */
export function arcLengthOf(spline: PathSpline): ArcLength {
  let arc = MEASURED.get(spline);
  if (arc === undefined) {
    arc = new ArcLength(spline);
    MEASURED.set(spline, arc);
  }
  return arc;
}

const MEASURED = new WeakMap<PathSpline, ArcLength>();

/**
 * The path's frame at a distance, T(point) · O (see above), into `out` at `o` (16 numbers, column-major): in the
 * path's own space, before its world matrix. `bank` in degrees.
 */
export function followFrame(arc: ArcLength, follow: FollowPath, distance: number, bank: number, out: Float64Array, o: number): Float64Array {
  const along = distance + follow.offset;
  if (!follow.orient) {
    arc.pointAt(along, POINT);
    for (let k = 0; k < 16; k++) out[o + k] = k % 5 === 0 ? 1 : 0;
  } else {
    // The distance found once for both (it is most of the cost).
    arc.pointAndTangentAt(along, POINT, TANGENT);
    orientation(TANGENT, follow, bank, out, o);
  }
  out[o + 12] = POINT[0]!;
  out[o + 13] = POINT[1]!;
  out[o + 14] = POINT[2]!;
  out[o + 15] = 1;
  return out;
}

/**
 * The rotation (its columns at `o`, `o + 4`, `o + 8` of `out`, the rest of the 4×4 zero) that turns the forward
 * axis along `tangent` (a unit vector, or zero on a path of no length, which leaves the object unturned) and the up
 * axis towards +Y, banked by `bank` degrees about the tangent.
 */
function orientation(tangent: Float64Array, follow: FollowPath, bank: number, out: Float64Array, o: number): void {
  const fx = tangent[0]!, fy = tangent[1]!, fz = tangent[2]!;
  for (let k = 0; k < 16; k++) out[o + k] = 0;
  if (fx === 0 && fy === 0 && fz === 0) {
    out[o] = out[o + 5] = out[o + 10] = 1;
    return;
  }
  // Up: +Y less its part along the tangent, f × (Y × f), whose Y is fx² + fz² rather than 1 − fy² (no cancellation
  // near upright, and at right angles to f however near unit f is); where the tangent is (nearly) upright, +Z.
  let ux = -fy * fx, uy = fx * fx + fz * fz, uz = -fy * fz;
  let length = Math.sqrt(ux * ux + uy * uy + uz * uz);
  if (length < UPRIGHT) {
    ux = -fz * fx;
    uy = -fz * fy;
    uz = fx * fx + fy * fy;
    length = Math.sqrt(ux * ux + uy * uy + uz * uz);
  }
  ux /= length;
  uy /= length;
  uz /= length;
  // Bank: turn the up vector about the tangent (Rodrigues; the up vector is perpendicular to the tangent).
  if (bank !== 0) {
    const angle = bank * DEGREES;
    const c = Math.cos(angle), s = Math.sin(angle);
    const sx = fy * uz - fz * uy, sy = fz * ux - fx * uz, sz = fx * uy - fy * ux;
    ux = c * ux + s * sx;
    uy = c * uy + s * sy;
    uz = c * uz + s * sz;
  }
  const forwardAxis = AXIS[follow.forward];
  const sign = SIGN[follow.forward];
  const upAxis = AXIS[follow.up];
  const f = o + forwardAxis * 4;
  out[f] = sign * fx;
  out[f + 1] = sign * fy;
  out[f + 2] = sign * fz;
  const u = o + upAxis * 4;
  out[u] = ux;
  out[u + 1] = uy;
  out[u + 2] = uz;
  // The third axis makes the frame right-handed: column k = column (k + 1) × column (k + 2), indices mod 3.
  const third = 3 - forwardAxis - upAxis;
  const a = o + ((third + 1) % 3) * 4, b = o + ((third + 2) % 3) * 4, t = o + third * 4;
  out[t] = out[a + 1]! * out[b + 2]! - out[a + 2]! * out[b + 1]!;
  out[t + 1] = out[a + 2]! * out[b]! - out[a]! * out[b + 2]!;
  out[t + 2] = out[a]! * out[b + 1]! - out[a + 1]! * out[b]!;
}

/** Each axis's index (X 0, Y 1, Z 2) and which way along it, without string tests on the hot path. */
const AXIS: Readonly<Record<ForwardAxis | UpAxis, number>> = { X: 0, Y: 1, Z: 2, '-X': 0, '-Y': 1, '-Z': 2 };
const SIGN: Readonly<Record<ForwardAxis, number>> = { X: 1, Y: 1, Z: 1, '-X': -1, '-Y': -1, '-Z': -1 };

/** Below this length of the tangent's part across +Y, the tangent is upright and +Z gives the up direction. */
const UPRIGHT = 1e-6;
const DEGREES = Math.PI / 180;
const POINT = new Float64Array(3);
const TANGENT = new Float64Array(3);
