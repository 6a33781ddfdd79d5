import { eulerRotation, quaternionRotation } from './matrix.js';
import type { PropertyName } from './properties.js';
import { type RotationMode, type RotationOrder, isEuler } from './types.js';

/**
 * Changing an object's rotation mode as Blender's rotation_mode does: the rotation stays and is said in the new
 * mode's values. Euler angles are in degrees about X, Y and Z ('XYZ' is the matrix Rz·Ry·Rx, matrix.ts), a quaternion
 * is W, X, Y, Z.
 */

/** The property whose channels rotate an object in `mode`: the Euler angles or the quaternion. */
export function rotationProperty(mode: RotationMode): Extract<PropertyName, 'rotation' | 'quaternion'> {
  return isEuler(mode) ? 'rotation' : 'quaternion';
}

/**
 * The values in mode `to` of the rotation `values` has in mode `from`. Of the values that say it, those nearest
 * `reference` (the new mode's values before the change) are taken, as Blender takes compatible Euler angles and
 * quaternions, so that curves keyed afterwards do not jump by a turn or flip sign.
 */
export function convertRotation(from: RotationMode, values: readonly number[], to: RotationMode, reference: readonly number[]): number[] {
  const m = isEuler(from)
    ? eulerRotation(values[0]!, values[1]!, values[2]!, from, MATRIX)
    : quaternionRotation(values[0]!, values[1]!, values[2]!, values[3]!, MATRIX);
  return isEuler(to) ? eulerFromMatrix(m, to, reference) : quaternionFromMatrix(m, reference);
}

const DEG = 180 / Math.PI;
const AXIS = { X: 0, Y: 1, Z: 2 } as const;

/**
 * The Euler angles of order `order` of the rotation matrix `m` (3×3, column-major), near `reference`. With axes
 * i, j, k applied in that order, m = Rk·Rj·Ri; the signs follow the order's parity (Shoemake's method).
 */
export function eulerFromMatrix(m: Float64Array, order: RotationOrder, reference: readonly number[]): number[] {
  const [i, j, k] = [...order].map((axis) => AXIS[axis as keyof typeof AXIS]) as [number, number, number];
  const at = (row: number, col: number) => m[col * 3 + row]!;
  const parity = (j - i + 3) % 3 === 1 ? 1 : -1;
  const cosB = Math.hypot(at(i, i), at(j, i));
  const b = Math.atan2(-parity * at(k, i), cosB);
  let a: number, c: number;
  if (cosB > 1e-9) {
    a = Math.atan2(parity * at(k, j), at(k, k));
    c = Math.atan2(parity * at(j, i), at(i, i));
  } else {
    // Gimbal lock: the first and third axes line up, and only their sum (or difference) is known.
    a = Math.atan2(-parity * at(j, k), at(j, j));
    c = 0;
  }
  // The second solution of the same rotation: (a + π, π − b, c + π).
  const solutions = [
    [a, b, c],
    [a + Math.PI, Math.PI - b, c + Math.PI],
  ].map((s) => {
    const byAxis = [0, 0, 0];
    byAxis[i] = s[0]! * DEG;
    byAxis[j] = s[1]! * DEG;
    byAxis[k] = s[2]! * DEG;
    return byAxis.map((angle, axis) => nearestTurn(angle, reference[axis]!));
  });
  const distance = (s: number[]) => s.reduce((sum, angle, axis) => sum + Math.abs(angle - reference[axis]!), 0);
  return distance(solutions[1]!) < distance(solutions[0]!) ? solutions[1]! : solutions[0]!;
}

/** `angle` plus the whole turns that bring it nearest `reference`, in degrees. */
function nearestTurn(angle: number, reference: number): number {
  return angle + 360 * Math.round((reference - angle) / 360);
}

/** The unit quaternion (w, x, y, z) of the rotation matrix `m`, of the same sign as `reference` (Shepperd's method). */
export function quaternionFromMatrix(m: Float64Array, reference: readonly number[]): number[] {
  const m00 = m[0]!, m10 = m[1]!, m20 = m[2]!, m01 = m[3]!, m11 = m[4]!, m21 = m[5]!, m02 = m[6]!, m12 = m[7]!, m22 = m[8]!;
  const trace = m00 + m11 + m22;
  let q: number[];
  // The largest of w, x, y, z is found first and divides the rest, so that no small number is divided by.
  if (trace > 0) {
    const s = 2 * Math.sqrt(trace + 1);
    q = [s / 4, (m21 - m12) / s, (m02 - m20) / s, (m10 - m01) / s];
  } else if (m00 > m11 && m00 > m22) {
    const s = 2 * Math.sqrt(1 + m00 - m11 - m22);
    q = [(m21 - m12) / s, s / 4, (m01 + m10) / s, (m02 + m20) / s];
  } else if (m11 > m22) {
    const s = 2 * Math.sqrt(1 + m11 - m00 - m22);
    q = [(m02 - m20) / s, (m01 + m10) / s, s / 4, (m12 + m21) / s];
  } else {
    const s = 2 * Math.sqrt(1 + m22 - m00 - m11);
    q = [(m10 - m01) / s, (m02 + m20) / s, (m12 + m21) / s, s / 4];
  }
  const dot = q.reduce((sum, v, n) => sum + v * reference[n]!, 0);
  return dot < 0 ? q.map((v) => -v) : q;
}

/** Scratch for the matrix of a conversion. */
const MATRIX = new Float64Array(9);
