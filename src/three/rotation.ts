import { type EulerOrder, Euler, type Quaternion } from 'three';
import { ROTATION_ORDERS, type RotationOrder } from '../core/types.js';

/**
 * Our order names say which axis turns first ('XYZ': X, then Y, then Z, the matrix Rz·Ry·Rx, as in Maya and
 * Blender); three.js names a matrix product left to right ('ZYX' is Rz·Ry·Rx). So the name is reversed.
 */
export function threeOrder(order: RotationOrder): EulerOrder {
  return THREE_ORDERS[order];
}

const THREE_ORDERS = Object.fromEntries(ROTATION_ORDERS.map((o) => [o, o.split('').reverse().join('')])) as Record<RotationOrder, EulerOrder>;

export const DEGREES = Math.PI / 180;

/** The rotation of Euler angles in degrees applied in `order`, as a quaternion (what an object's node turns by). */
export function eulerQuaternion(x: number, y: number, z: number, order: RotationOrder, out: Quaternion): Quaternion {
  return out.setFromEuler(EULER.set(x * DEGREES, y * DEGREES, z * DEGREES, threeOrder(order)));
}

/** Scratch, reused on every call. */
const EULER = new Euler();
