import type { Keyframe } from './Keyframe.js';
import type { Extrapolation, Tangent } from './types.js';

/**
 * Blender's handle rules for an F-curve (blenkernel calchandles_fcurve with auto smoothing "None"), applied to a
 * channel's sorted keys. Stored tangents of AUTO, AUTO_CLAMPED and VECTOR keys are only a record: they are derived
 * here from the neighbouring keys. FREE and ALIGNED tangents are the user's, only kept from pointing backwards in
 * time, and ALIGNED pairs are made collinear.
 */

/** Blender's auto-handle length constant: an x offset of about 0.39 of the neighbour distance. */
const AUTO_HANDLE_FACTOR = 2.5614;
/** Auto handles never reach further than five times the other side's distance. */
const AUTO_HANDLE_MAX_RATIO = 5;
const ALIGN_EPSILON = 1e-5;

interface MutableHandles {
  leftX: number;
  leftY: number;
  rightX: number;
  rightY: number;
}

/** Returns the keys with their tangents made consistent; keys whose tangents did not change are reused. */
export function recalculateHandles(keys: readonly Keyframe[], extrapolation: Extrapolation): Keyframe[] {
  const result = keys.slice();
  const count = keys.length;
  for (let i = 0; i < count; i++) {
    const key = keys[i]!;
    // As Blender does: tangents that both point the wrong way have switched sides and are swapped back; a single
    // tangent pointing backwards in time is clamped to zero length in time.
    const swapped = key.inTangent.x > 0 && key.outTangent.x < 0;
    const left = swapped ? key.outTangent : key.inTangent;
    const right = swapped ? key.inTangent : key.outTangent;
    const h: MutableHandles = {
      leftX: key.frame + Math.min(left.x, 0),
      leftY: key.value + left.y,
      rightX: key.frame + Math.max(right.x, 0),
      rightY: key.value + right.y,
    };
    computeKeyHandles(key, i > 0 ? keys[i - 1]! : null, i < count - 1 ? keys[i + 1]! : null, h);

    const isAuto = key.handle === 'AUTO' || key.handle === 'AUTO_CLAMPED';
    if (isAuto && (i === 0 || i === count - 1) && extrapolation === 'CONSTANT') {
      // Ease in and out at the ends of a curve that holds its end values.
      h.leftY = key.value;
      h.rightY = key.value;
    }
    result[i] = withHandles(key, h);
  }
  return result;
}

function computeKeyHandles(key: Keyframe, prev: Keyframe | null, next: Keyframe | null, h: MutableHandles): void {
  if (key.handle === 'FREE') return;
  if (key.handle === 'ALIGNED') {
    alignInToOut(key, h);
    return;
  }
  if (prev === null && next === null) {
    // A lone key has no neighbour to derive a direction from: flat handles one frame long, as Blender inserts them.
    h.leftX = key.frame - 1;
    h.rightX = key.frame + 1;
    h.leftY = h.rightY = key.value;
    return;
  }
  // A missing neighbour at an end is mirrored through the key.
  const prevFrame = prev ? prev.frame : 2 * key.frame - next!.frame;
  const prevValue = prev ? prev.value : 2 * key.value - next!.value;
  const nextFrame = next ? next.frame : 2 * key.frame - prevFrame;
  const nextValue = next ? next.value : 2 * key.value - prevValue;
  const ax = key.frame - prevFrame;
  const ay = key.value - prevValue;
  const bx = nextFrame - key.frame;
  const by = nextValue - key.value;

  if (key.handle === 'VECTOR') {
    h.leftX = key.frame - ax / 3;
    h.leftY = key.value - ay / 3;
    h.rightX = key.frame + bx / 3;
    h.rightY = key.value + by / 3;
    return;
  }

  // AUTO and AUTO_CLAMPED: the direction is the sum of the unit-time slopes of both sides.
  const slope = ay / ax + by / bx;
  const length = 2 * AUTO_HANDLE_FACTOR;
  const leftReach = Math.min(ax, AUTO_HANDLE_MAX_RATIO * bx) / length;
  const rightReach = Math.min(bx, AUTO_HANDLE_MAX_RATIO * ax) / length;
  h.leftX = key.frame - 2 * leftReach;
  h.leftY = key.value - slope * leftReach;
  h.rightX = key.frame + 2 * rightReach;
  h.rightY = key.value + slope * rightReach;

  if (key.handle === 'AUTO_CLAMPED' && prev && next) clampAutoHandles(key, prev, next, h);
}

/** AUTO_CLAMPED: flat at an extreme, and otherwise no handle passes the value of the neighbour on its side. */
function clampAutoHandles(key: Keyframe, prev: Keyframe, next: Keyframe, h: MutableHandles): void {
  const prevDiff = prev.value - key.value;
  const nextDiff = next.value - key.value;
  if ((prevDiff <= 0 && nextDiff <= 0) || (prevDiff >= 0 && nextDiff >= 0)) {
    h.leftY = key.value;
    h.rightY = key.value;
    return;
  }
  let leftViolates = false;
  let rightViolates = false;
  if (prevDiff <= 0 ? prev.value > h.leftY : prev.value < h.leftY) {
    h.leftY = prev.value;
    leftViolates = true;
  }
  if (prevDiff <= 0 ? next.value < h.rightY : next.value > h.rightY) {
    h.rightY = next.value;
    rightViolates = true;
  }
  // Keep the pair collinear: the clamped side wins (the left one if both were clamped, as in Blender).
  if (leftViolates) {
    h.rightY = key.value + ((key.value - h.leftY) / (h.leftX - key.frame)) * (key.frame - h.rightX);
  } else if (rightViolates) {
    h.leftY = key.value + ((key.value - h.rightY) / (key.frame - h.rightX)) * (h.leftX - key.frame);
  }
}

/** ALIGNED: the in-tangent turns to point opposite the out-tangent, keeping its own length. */
function alignInToOut(key: Keyframe, h: MutableHandles): void {
  let inLength = Math.hypot(h.leftX - key.frame, h.leftY - key.value);
  let outLength = Math.hypot(h.rightX - key.frame, h.rightY - key.value);
  if (inLength === 0) inLength = 1;
  if (outLength === 0) outLength = 1;
  const ratio = inLength / outLength;
  if (outLength > ALIGN_EPSILON) {
    h.leftX = key.frame + ratio * (key.frame - h.rightX);
    h.leftY = key.value + ratio * (key.value - h.rightY);
  }
  if (inLength > ALIGN_EPSILON) {
    h.rightX = key.frame + (1 / ratio) * (key.frame - h.leftX);
    h.rightY = key.value + (1 / ratio) * (key.value - h.leftY);
  }
}

function withHandles(key: Keyframe, h: MutableHandles): Keyframe {
  const inTangent = tangent(key.inTangent, h.leftX - key.frame, h.leftY - key.value);
  const outTangent = tangent(key.outTangent, h.rightX - key.frame, h.rightY - key.value);
  if (inTangent === key.inTangent && outTangent === key.outTangent) return key;
  return { ...key, inTangent, outTangent };
}

function tangent(old: Tangent, x: number, y: number): Tangent {
  // Normalise -0 so that a file written after an edit does not depend on how a zero was reached.
  x = x === 0 ? 0 : x;
  y = y === 0 ? 0 : y;
  return old.x === x && old.y === y ? old : { x, y };
}
