import type { EulerOrder } from 'three';
import type { RotationOrder } from '../core/types.js';

/**
 * Our order names say which axis turns first ('XYZ': X, then Y, then Z, the matrix Rz·Ry·Rx, as in Maya and
 * Blender); three.js names a matrix product left to right ('ZYX' is Rz·Ry·Rx). So the name is reversed.
 */
export function threeOrder(order: RotationOrder): EulerOrder {
  return order.split('').reverse().join('') as EulerOrder;
}

export const DEGREES = Math.PI / 180;
