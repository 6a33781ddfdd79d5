import type { KeyDrag } from './KeyEditing.js';

/**
 * The transforms of keys that follow the pointer after a key, as Blender's key editors have them: G moves, S scales,
 * R turns (in the graph editor), E extends (the keys on the pointer's side of the current frame move), Shift+D
 * duplicates and moves the copies.
 */
export type KeyTransformKind = 'move' | 'scale' | 'rotate' | 'extend' | 'duplicate';

/**
 * How far a transform has gone: for the moves, offsets in frames and in values as drawn; for a scale, factors in
 * time and in value; for a rotation, the angle on screen, counter-clockwise.
 */
export type TransformAmount =
  | { readonly kind: 'offset'; readonly frames: number; readonly values: number }
  | { readonly kind: 'factor'; readonly frames: number; readonly values: number }
  | { readonly kind: 'angle'; readonly radians: number };

/** What a key editor's view tells a transform, in its canvas pixels. */
export interface TransformSpace {
  /** Frames a pixel to the right. */
  readonly framesPerPixel: number;
  /** Values a pixel up; 0 where the editor shows no values (the dope sheet): a transform there is in time alone. */
  readonly valuesPerPixel: number;
  /** Where a scale and a rotation are about. */
  readonly pivot: { readonly x: number; readonly y: number };
  /** Whether offsets in time land on whole frames (unless the pointer moves finely). */
  readonly snap: boolean;
}

/** A transform of a key editor's selected keys, begun: the space it reads the pointer in and the edit it drives. */
export interface BegunKeyTransform {
  readonly kind: KeyTransformKind;
  readonly space: TransformSpace;
  /** `fine`: Shift held, the keys go where the pointer puts them instead of on whole frames. */
  readonly drag: KeyDrag<[amount: TransformAmount, fine: boolean]>;
}

/** The kinds of amount each transform takes. */
export const AMOUNT_OF: Readonly<Record<KeyTransformKind, TransformAmount['kind']>> = {
  move: 'offset',
  extend: 'offset',
  duplicate: 'offset',
  scale: 'factor',
  rotate: 'angle',
};
