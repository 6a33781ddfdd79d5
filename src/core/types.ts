/** The vocabulary of the scene model, as string unions so files and code read the same words. */

export { OBJECT_TYPES, type ObjectType } from './kinds.js';
export { CHANNEL_TYPES, type ChannelType } from './properties.js';
import type { ChannelType } from './properties.js';

/**
 * A channel as the public API takes it: by name, as people and files say it (TRANSLATE_X, COLOR_R, LENS), or by its
 * index in its object's channels (the kind's layout, kinds.ts), as the editor addresses channels.
 */
export type ChannelRef = ChannelType | number;

/** Blender's handle types; ALIGNED is the seed's "locked tangents". */
export const HANDLE_TYPES = ['FREE', 'ALIGNED', 'VECTOR', 'AUTO', 'AUTO_CLAMPED'] as const;
export type HandleType = (typeof HANDLE_TYPES)[number];

/** Blender's easing equations (Robert Penner's), as interpolations of a segment. */
export const EASING_INTERPOLATIONS = ['SINE', 'QUAD', 'CUBIC', 'QUART', 'QUINT', 'EXPO', 'CIRC', 'BACK', 'BOUNCE', 'ELASTIC'] as const;
export type EasingInterpolation = (typeof EASING_INTERPOLATIONS)[number];

/** Whether an interpolation is one of the easing equations (not BEZIER, LINEAR or CONSTANT). */
export function isEased(interpolation: Interpolation): interpolation is EasingInterpolation {
  return (EASING_INTERPOLATIONS as readonly string[]).includes(interpolation);
}

/** Interpolation of the segment to the right of a key. */
export const INTERPOLATIONS = ['BEZIER', 'LINEAR', 'CONSTANT', ...EASING_INTERPOLATIONS] as const;
export type Interpolation = (typeof INTERPOLATIONS)[number];

/** Which end of an eased segment eases; AUTO is Blender's: out for BACK, BOUNCE and ELASTIC, in for the rest. */
export const EASINGS = ['AUTO', 'EASE_IN', 'EASE_OUT', 'EASE_IN_OUT'] as const;
export type Easing = (typeof EASINGS)[number];

/** How a channel repeats before its first key and after its last (Blender's CYCLES F-modifier). */
export const CYCLE_MODES = ['NONE', 'REPEAT', 'REPEAT_OFFSET', 'MIRROR'] as const;
export type CycleMode = (typeof CYCLE_MODES)[number];

/** A channel's cycles; a count of 0 repeats without end. */
export interface Cycles {
  readonly before: CycleMode;
  readonly after: CycleMode;
  readonly beforeCount: number;
  readonly afterCount: number;
}

export const EXTRAPOLATIONS = ['CONSTANT', 'LINEAR'] as const;
export type Extrapolation = (typeof EXTRAPOLATIONS)[number];

/** Maya/Blender naming: 'XYZ' rotates about X first, then Y, then Z (matrix Rz·Ry·Rx). */
export const ROTATION_ORDERS = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'] as const;
export type RotationOrder = (typeof ROTATION_ORDERS)[number];

/** Blender's rotation modes: an Euler order (the rotation channels) or QUATERNION (the quaternion channels). */
export const ROTATION_MODES = [...ROTATION_ORDERS, 'QUATERNION'] as const;
export type RotationMode = (typeof ROTATION_MODES)[number];

/** Whether a rotation mode is one of the Euler orders. */
export function isEuler(mode: RotationMode): mode is RotationOrder {
  return mode !== 'QUATERNION';
}

/** A 4×4 affine matrix as 16 numbers, column-major (three.js's Matrix4.elements order). */
export type Matrix4 = readonly number[];

export interface Vec3 {
  readonly x: number;
  readonly y: number;
  readonly z: number;
}

/** A rotation as Blender's rotation_quaternion holds it: W first. */
export interface Quaternion {
  readonly w: number;
  readonly x: number;
  readonly y: number;
  readonly z: number;
}

export interface Color {
  readonly r: number;
  readonly g: number;
  readonly b: number;
}

/** A tangent as the offset (dx frames, dy value) from its key to the Bezier control point (seed equation 7). */
export interface Tangent {
  readonly x: number;
  readonly y: number;
}
