/** The vocabulary of the scene model, as string unions so files and code read the same words. */

export const OBJECT_TYPES = ['Cube', 'Sphere', 'Teapot', 'Plane', 'Camera', 'Locator'] as const;
export type ObjectType = (typeof OBJECT_TYPES)[number];

/** The nine animatable channels of every object (seed 5.3), in the order the Evaluator writes them. */
export const CHANNEL_TYPES = [
  'TRANSLATE_X',
  'TRANSLATE_Y',
  'TRANSLATE_Z',
  'ROTATE_X',
  'ROTATE_Y',
  'ROTATE_Z',
  'SCALE_X',
  'SCALE_Y',
  'SCALE_Z',
] as const;
export type ChannelType = (typeof CHANNEL_TYPES)[number];
export const CHANNEL_COUNT = CHANNEL_TYPES.length;
/**
 * A channel as the public API takes it: by name, as people and files say it, or by its index in CHANNEL_TYPES, as
 * the editor and the Evaluator address channels. channelIndex resolves it.
 */
export type ChannelRef = ChannelType | number;

/** Blender's handle types; ALIGNED is the seed's "locked tangents". */
export const HANDLE_TYPES = ['FREE', 'ALIGNED', 'VECTOR', 'AUTO', 'AUTO_CLAMPED'] as const;
export type HandleType = (typeof HANDLE_TYPES)[number];

/** Interpolation of the segment to the right of a key. */
export const INTERPOLATIONS = ['BEZIER', 'LINEAR', 'CONSTANT'] as const;
export type Interpolation = (typeof INTERPOLATIONS)[number];

export const EXTRAPOLATIONS = ['CONSTANT', 'LINEAR'] as const;
export type Extrapolation = (typeof EXTRAPOLATIONS)[number];

/** Maya/Blender naming: 'XYZ' rotates about X first, then Y, then Z (matrix Rz·Ry·Rx). */
export const ROTATION_ORDERS = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'] as const;
export type RotationOrder = (typeof ROTATION_ORDERS)[number];

export interface Vec3 {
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
