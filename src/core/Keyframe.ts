import { DEFAULT_AMPLITUDE, DEFAULT_BACK, DEFAULT_PERIOD } from './easing.js';
import type { Easing, HandleType, Interpolation, Tangent } from './types.js';

/**
 * One key of a channel: a value at a frame, its two tangents, its handle type and the interpolation of the segment
 * to its right. Keyframes are immutable values: an edit replaces the key, so a command can keep the old one for undo.
 */
export interface Keyframe {
  readonly id: number;
  /** Fractional and negative frames are allowed, and keys may lie outside the scene's frame range. */
  readonly frame: number;
  readonly value: number;
  /** Offset to the left control point; x <= 0. */
  readonly inTangent: Tangent;
  /** Offset to the right control point; x >= 0. */
  readonly outTangent: Tangent;
  readonly handle: HandleType;
  readonly interpolation: Interpolation;
  /** For an eased interpolation: which end of the segment eases. */
  readonly easing: Easing;
  /** BACK's overshoot. */
  readonly back: number;
  /** ELASTIC's amplitude and period (0: from the segment's change and duration). */
  readonly amplitude: number;
  readonly period: number;
}

export const DEFAULT_HANDLE: HandleType = 'AUTO_CLAMPED';
export const DEFAULT_INTERPOLATION: Interpolation = 'BEZIER';
export const DEFAULT_EASING: Easing = 'AUTO';
/** The tangents of a new key until its handles are computed, and of a key whose file gives none. */
export const FLAT_TANGENT: Tangent = Object.freeze({ x: 0, y: 0 });

/** A new key with Blender's defaults for inserted keys; its auto handles are computed when it joins a channel. */
export function createKeyframe(
  id: number,
  frame: number,
  value: number,
  fields: Partial<Omit<Keyframe, 'id' | 'frame' | 'value'>> = {},
): Keyframe {
  return {
    id,
    frame,
    value,
    inTangent: fields.inTangent ?? FLAT_TANGENT,
    outTangent: fields.outTangent ?? FLAT_TANGENT,
    handle: fields.handle ?? DEFAULT_HANDLE,
    interpolation: fields.interpolation ?? DEFAULT_INTERPOLATION,
    easing: fields.easing ?? DEFAULT_EASING,
    back: fields.back ?? DEFAULT_BACK,
    amplitude: fields.amplitude ?? DEFAULT_AMPLITUDE,
    period: fields.period ?? DEFAULT_PERIOD,
  };
}
