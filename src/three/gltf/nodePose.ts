import type { Vec3 } from '../../core/types.js';

/**
 * An object's glTF node from its world matrix W (worldPose.ts): the node carries T(t + p)·R·S, which is W·T(p), and
 * what the object shows (mesh, camera, light) sits in it, or in a child at T(−p) when the object has a pivot. So the
 * node's translation is where W puts the pivot, and its rotation and scale are W's columns split into lengths and
 * directions. The world pose has no shear (objects have no parents), so the split is exact.
 *
 * Matrices are 16 numbers column-major at offset `m` of `matrices`; results go into `out` at `o`.
 */

/** The node's translation: W·p. */
export function nodeTranslation(matrices: Float64Array, m: number, pivot: Vec3, out: Writable, o: number): void {
  const { x, y, z } = pivot;
  for (let r = 0; r < 3; r++) out[o + r] = matrices[m + r]! * x + matrices[m + 4 + r]! * y + matrices[m + 8 + r]! * z + matrices[m + 12 + r]!;
}

/**
 * The node's scale: the length of each of W's axes, negative where `signs` says so. A matrix cannot tell which axes
 * were mirrored (−1, −1, 1 is a half turn), so the caller gives the signs of the object's own scale: then the
 * node's scale is the object's, and a scale track written from the keys fits the rotation taken from W.
 */
export function nodeScale(matrices: Float64Array, m: number, signs: ArrayLike<number>, out: Writable, o: number): void {
  for (let axis = 0; axis < 3; axis++) out[o + axis] = axisLength(matrices, m + axis * 4) * signs[axis]!;
}

/**
 * The node's rotation as glTF's quaternion (x, y, z, w): W's axes divided by the node's scale (nodeScale, with the
 * same signs). An axis scaled to nothing is the cross product of the other two; with two or three such axes any
 * rotation gives the same matrix, and the node takes none.
 */
export function nodeRotation(matrices: Float64Array, m: number, signs: ArrayLike<number>, out: Writable, o: number): void {
  let flat = -1;
  let flats = 0;
  for (let axis = 0; axis < 3; axis++) {
    const length = axisLength(matrices, m + axis * 4);
    if (length === 0) {
      flat = axis;
      flats++;
    }
    for (let r = 0; r < 3; r++) AXES[axis * 3 + r] = length === 0 ? 0 : matrices[m + axis * 4 + r]! / (length * signs[axis]!);
  }
  if (flats > 1) {
    out[o] = 0; out[o + 1] = 0; out[o + 2] = 0; out[o + 3] = 1;
    return;
  }
  if (flat >= 0) {
    const a = ((flat + 1) % 3) * 3, b = ((flat + 2) % 3) * 3;
    AXES[flat * 3] = AXES[a + 1]! * AXES[b + 2]! - AXES[a + 2]! * AXES[b + 1]!;
    AXES[flat * 3 + 1] = AXES[a + 2]! * AXES[b]! - AXES[a]! * AXES[b + 2]!;
    AXES[flat * 3 + 2] = AXES[a]! * AXES[b + 1]! - AXES[a + 1]! * AXES[b]!;
  }
  rotationQuaternion(AXES, out, o);
}

function axisLength(matrices: Float64Array, at: number): number {
  return Math.hypot(matrices[at]!, matrices[at + 1]!, matrices[at + 2]!);
}

/** A 3×3 column-major rotation as a unit quaternion (x, y, z, w), by its largest component (Shepperd's method). */
function rotationQuaternion(r: Float64Array, out: Writable, o: number): void {
  const m11 = r[0]!, m21 = r[1]!, m31 = r[2]!;
  const m12 = r[3]!, m22 = r[4]!, m32 = r[5]!;
  const m13 = r[6]!, m23 = r[7]!, m33 = r[8]!;
  const trace = m11 + m22 + m33;
  let x: number, y: number, z: number, w: number;
  if (trace > 0) {
    const s = 0.5 / Math.sqrt(trace + 1);
    w = 0.25 / s; x = (m32 - m23) * s; y = (m13 - m31) * s; z = (m21 - m12) * s;
  } else if (m11 > m22 && m11 > m33) {
    const s = 2 * Math.sqrt(1 + m11 - m22 - m33);
    w = (m32 - m23) / s; x = 0.25 * s; y = (m12 + m21) / s; z = (m13 + m31) / s;
  } else if (m22 > m33) {
    const s = 2 * Math.sqrt(1 + m22 - m11 - m33);
    w = (m13 - m31) / s; x = (m12 + m21) / s; y = 0.25 * s; z = (m23 + m32) / s;
  } else {
    const s = 2 * Math.sqrt(1 + m33 - m11 - m22);
    w = (m21 - m12) / s; x = (m13 + m31) / s; y = (m23 + m32) / s; z = 0.25 * s;
  }
  // Rounding in the matrix leaves the quaternion a little off unit length; glTF asks for unit rotations.
  const length = Math.hypot(x, y, z, w);
  out[o] = x / length; out[o + 1] = y / length; out[o + 2] = z / length; out[o + 3] = w / length;
}

/** Where results go: a plain or typed array. */
type Writable = { [i: number]: number };

/** Scratch: the rotation's axes, reused on every call (sampling runs this per object and sample). */
const AXES = new Float64Array(9);
