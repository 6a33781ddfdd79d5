import type { Keyframe } from './Keyframe.js';
import type { Extrapolation, HandleType, Tangent } from './types.js';

/**
 * Blender's handle rules for an F-curve (blenkernel calchandles_fcurve with auto smoothing "None"), applied to a
 * channel's sorted keys. Stored tangents of AUTO, AUTO_CLAMPED and VECTOR keys are only a record: they are derived
 * here from the neighbouring keys. FREE and ALIGNED tangents are the user's, only kept from pointing backwards in
 * time, and ALIGNED pairs are made collinear.
 *
 * The rules are idempotent (applying them to their own result changes nothing), which keeps save → load → save
 * byte-identical. That is why everything is computed on offsets from the key, never on absolute positions, whose
 * sums with a large frame or value would lose digits.
 */

/** Blender's auto-handle length constant: an x offset of about 0.39 of the neighbour distance (curves' and paths' alike). */
export const AUTO_HANDLE_FACTOR = 2.5614;

/** The handle type an edited handle keeps: derived handles become the animator's, as in Blender (keys and path points). */
export function userHandle<H extends HandleType>(handle: H): H | 'ALIGNED' | 'FREE' {
  return handle === 'AUTO' || handle === 'AUTO_CLAMPED' ? 'ALIGNED' : handle === 'VECTOR' ? 'FREE' : handle;
}
/** Auto handles never reach further than five times the other side's distance. */
const AUTO_HANDLE_MAX_RATIO = 5;
const ALIGN_EPSILON = 1e-5;

/** The two tangents of a key being worked on, as offsets from the key. */
interface TangentPair {
  inX: number;
  inY: number;
  outX: number;
  outY: number;
}

/** Where a neighbouring key is: all the handle rules read of it. */
interface KeyPoint {
  readonly frame: number;
  readonly value: number;
}

/**
 * Returns the keys with their tangents made consistent; keys whose tangents did not change are reused. On a
 * `cyclic` channel (repeating without end on both sides) whose end keys are both auto, the end keys take their
 * neighbours across the cycle, as Blender does: the first key's previous one is the second-last key one cycle
 * earlier, the last key's next one the second key one cycle later.
 */
export function recalculateHandles(keys: readonly Keyframe[], extrapolation: Extrapolation, cyclic = false): Keyframe[] {
  const result = keys.slice();
  const count = keys.length;
  const first = keys[0];
  const last = keys[count - 1];
  const cycle = cyclic && count >= 2 && isAuto(first!) && isAuto(last!);
  // The shift from one cycle to the next.
  const period = cycle ? { frame: last!.frame - first!.frame, value: last!.value - first!.value } : null;
  let endsFlattened = false;
  for (let i = 0; i < count; i++) {
    const key = keys[i]!;
    // As Blender does: tangents that both point the wrong way have switched sides and are swapped back; a single
    // tangent pointing backwards in time is clamped to zero length in time.
    const swapped = key.inTangent.x > 0 && key.outTangent.x < 0;
    const left = swapped ? key.outTangent : key.inTangent;
    const right = swapped ? key.inTangent : key.outTangent;
    const t: TangentPair = { inX: Math.min(left.x, 0), inY: left.y, outX: Math.max(right.x, 0), outY: right.y };
    let prev: KeyPoint | null = i > 0 ? keys[i - 1]! : null;
    let next: KeyPoint | null = i < count - 1 ? keys[i + 1]! : null;
    if (period && i === 0) prev = shifted(keys[count - 2]!, -1, period);
    if (period && i === count - 1) next = shifted(keys[1]!, 1, period);
    const flattened = computeKeyHandles(key, prev, next, t);
    if (period && (i === 0 || i === count - 1)) endsFlattened ||= flattened;

    if (!period && isAuto(key) && (i === 0 || i === count - 1) && extrapolation === 'CONSTANT') {
      // Ease in and out at the ends of a curve that holds its end values.
      t.inY = 0;
      t.outY = 0;
    }
    result[i] = withTangents(key, t);
  }
  if (endsFlattened) {
    // An end key of a cycle flattened as an extreme: both ends flat, so the cycle joins smoothly (Blender's rule).
    for (const i of [0, count - 1]) {
      const key = result[i]!;
      result[i] = withTangents(key, { inX: key.inTangent.x, inY: 0, outX: key.outTangent.x, outY: 0 });
    }
  }
  return result;
}

const isAuto = (key: Keyframe) => key.handle === 'AUTO' || key.handle === 'AUTO_CLAMPED';

const shifted = (key: Keyframe, cycles: number, period: KeyPoint): KeyPoint => ({
  frame: key.frame + cycles * period.frame,
  value: key.value + cycles * period.value,
});

/** Computes the key's derived tangents; returns whether AUTO_CLAMPED flattened them at an extreme. */
function computeKeyHandles(key: Keyframe, prev: KeyPoint | null, next: KeyPoint | null, t: TangentPair): boolean {
  if (key.handle === 'FREE') return false;
  if (key.handle === 'ALIGNED') {
    // Repeat until nothing changes: in degenerate cases (a denormal tangent rounds to zero length) one pass of
    // Blender's rule yields a pair that a second pass would change again.
    for (let pass = 0; pass < 4; pass++) {
      const { inX, inY, outX, outY } = t;
      alignInToOut(t);
      if (t.inX === inX && t.inY === inY && t.outX === outX && t.outY === outY) break;
    }
    return false;
  }
  if (prev === null && next === null) {
    // A lone key has no neighbour to derive a direction from: flat handles one frame long, as Blender inserts them.
    t.inX = -1;
    t.outX = 1;
    t.inY = t.outY = 0;
    return false;
  }
  // Distances to the neighbours; a missing neighbour at an end is mirrored through the key.
  const ax = prev ? key.frame - prev.frame : next!.frame - key.frame;
  const ay = prev ? key.value - prev.value : next!.value - key.value;
  const bx = next ? next.frame - key.frame : ax;
  const by = next ? next.value - key.value : ay;

  if (key.handle === 'VECTOR') {
    t.inX = -ax / 3;
    t.inY = -ay / 3;
    t.outX = bx / 3;
    t.outY = by / 3;
    return false;
  }

  // AUTO and AUTO_CLAMPED: the direction is the sum of the unit-time slopes of both sides.
  let slope = ay / ax + by / bx;
  // Keys a denormal distance apart would give an infinite slope; keep the handles flat (and finite) instead.
  if (!Number.isFinite(slope)) slope = 0;
  const length = 2 * AUTO_HANDLE_FACTOR;
  const leftReach = Math.min(ax, AUTO_HANDLE_MAX_RATIO * bx) / length;
  const rightReach = Math.min(bx, AUTO_HANDLE_MAX_RATIO * ax) / length;
  t.inX = -2 * leftReach;
  t.inY = -slope * leftReach;
  t.outX = 2 * rightReach;
  t.outY = slope * rightReach;

  return key.handle === 'AUTO_CLAMPED' && prev !== null && next !== null && clampAutoHandles(key, prev, next, t);
}

/**
 * AUTO_CLAMPED: flat at an extreme, and otherwise no handle passes the value of the neighbour on its side. Returns
 * whether the key is an extreme.
 */
function clampAutoHandles(key: Keyframe, prev: KeyPoint, next: KeyPoint, t: TangentPair): boolean {
  const prevDiff = prev.value - key.value;
  const nextDiff = next.value - key.value;
  if ((prevDiff <= 0 && nextDiff <= 0) || (prevDiff >= 0 && nextDiff >= 0)) {
    t.inY = 0;
    t.outY = 0;
    return true;
  }
  let leftViolates = false;
  let rightViolates = false;
  if (prevDiff <= 0 ? prevDiff > t.inY : prevDiff < t.inY) {
    t.inY = prevDiff;
    leftViolates = true;
  }
  if (prevDiff <= 0 ? nextDiff < t.outY : nextDiff > t.outY) {
    t.outY = nextDiff;
    rightViolates = true;
  }
  // Keep the pair collinear: the clamped side wins (the left one if both were clamped, as in Blender).
  if (leftViolates) t.outY = (t.inY / t.inX) * t.outX;
  else if (rightViolates) t.inY = (t.outY / t.outX) * t.inX;
  return false;
}

/** ALIGNED: the in-tangent turns to point opposite the out-tangent, keeping its own length (Blender's order). */
function alignInToOut(t: TangentPair): void {
  // A pair that is already opposite is left alone, so that the rule is idempotent: re-aligning an aligned pair
  // would change its last digits each time.
  const cross = t.inX * t.outY - t.inY * t.outX;
  const dot = t.inX * t.outX + t.inY * t.outY;
  if (dot < 0 && Math.abs(cross) <= 1e-12 * -dot) return;
  let inLength = Math.hypot(t.inX, t.inY);
  let outLength = Math.hypot(t.outX, t.outY);
  // Blender's guard against zero lengths: a zero-length out-tangent collapses the in-tangent onto the key.
  if (inLength === 0) inLength = 1;
  if (outLength === 0) outLength = 1;
  const ratio = inLength / outLength;
  if (outLength > ALIGN_EPSILON) {
    t.inX = -ratio * t.outX;
    t.inY = -ratio * t.outY;
  }
  if (inLength > ALIGN_EPSILON) {
    t.outX = -t.inX / ratio;
    t.outY = -t.inY / ratio;
  }
}

function withTangents(key: Keyframe, t: TangentPair): Keyframe {
  const inTangent = tangent(key.inTangent, t.inX, t.inY);
  const outTangent = tangent(key.outTangent, t.outX, t.outY);
  if (inTangent === key.inTangent && outTangent === key.outTangent) return key;
  return { ...key, inTangent, outTangent };
}

function tangent(old: Tangent, x: number, y: number): Tangent {
  // Normalise -0 so that a file written after an edit does not depend on how a zero was reached.
  x = x === 0 ? 0 : x;
  y = y === 0 ? 0 : y;
  return old.x === x && old.y === y ? old : { x, y };
}
