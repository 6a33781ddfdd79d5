import type { PropertyName } from '../core/properties.js';

/** Facts of the scene file format shared by its reader and writer. */

/**
 * The version this program writes. Version 1 is the seed's format, which had no Version attribute; version 3 added
 * easing interpolations and cycles, which version 2 files do not have (they read as they are); version 4 added the
 * render settings (<Render>), whose absence in older files means the defaults; version 5 names channels by the
 * property registry (COLOR_R, LENS, QUATERNION_W …), holds lights, and an object's RotationMode (an Euler order or
 * QUATERNION) instead of its RotationOrder, with static values beyond the seed's as <Value Channel="…" Value="…"/>;
 * version 6 adds an object's parent (Parent="ID") and parent inverse (<ParentInverse m="…"/>, 16 numbers
 * column-major, left out when it is the identity), whose absence in older files means objects without parents;
 * version 7 adds paths (<Spline>) and objects that follow them (<FollowPath>), which older files do not have.
 */
export const FILE_VERSION = 7;

/**
 * The limits of a file, one consistent set: a file within them reads, and the scene read writes back as a file
 * within them, whatever its numbers and names. The writer spends at most WORST_KEY_BYTES on a key or a path's point
 * and WORST_OBJECT_BYTES on an object with its channels (names of at most MAX_NAME_LENGTH characters), so
 * DEFAULT_MAX_KEYS keys and path points together and DEFAULT_MAX_OBJECTS objects take at most 450 MB + 148 MB,
 * within DEFAULT_MAX_BYTES (test/io/writeSize.test.ts checks the worst cases and the sum). A key costs about 64 bytes
 * in the model and 80 in the Evaluator, so a browser tab holds the most keys with room for its undo history; a point
 * costs about as much, in its spline and its path's measurement.
 */
export const DEFAULT_MAX_BYTES = 640 * 1024 * 1024;
export const DEFAULT_MAX_OBJECTS = 20_000;
export const DEFAULT_MAX_KEYS = 1_000_000;
/**
 * The most bytes the writer spends on a key (every number at its longest, an ALIGNED handle, every easing
 * parameter) or on a path's <Point> (its nine numbers at their longest and its handle type, about 320).
 */
export const WORST_KEY_BYTES = 450;
/**
 * The most bytes the writer spends on an object and its empty channels (keys and path points apart), name and
 * numbers at their longest: a spot light, with eighteen channels and six static values of its own, a parent and a
 * parent inverse, and the path it follows (<FollowPath>, about 110).
 */
export const WORST_OBJECT_BYTES = 7_400;

/** The element holding each static vector of an object, in file order: the seed's. */
export const VECTOR_ELEMENTS = ['CurrentTransformation', 'CurrentRotation', 'CurrentScale', 'Pivot'] as const;

/**
 * The properties whose static values have elements of the seed's own (<Color>, and the vectors above but the
 * pivot, which is no channel); every other property's static values are <Value> elements, one per channel.
 */
export const SEED_ELEMENTS: Partial<Record<PropertyName, string>> = {
  color: 'Color',
  translation: 'CurrentTransformation',
  rotation: 'CurrentRotation',
  scale: 'CurrentScale',
};
