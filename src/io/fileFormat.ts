/** Facts of the scene file format shared by its reader and writer. */

/**
 * The version this program writes. Version 1 is the seed's format, which had no Version attribute; version 3 added
 * easing interpolations and cycles, which version 2 files do not have (they read as they are); version 4 added the
 * render settings (<Render>), whose absence in older files means the defaults.
 */
export const FILE_VERSION = 4;

/**
 * The limits of a file, one consistent set: a file within them reads, and the scene read writes back as a file
 * within them, whatever its numbers and names. The writer spends at most WORST_KEY_BYTES on a key and
 * WORST_OBJECT_BYTES on an object with its nine channels (names of at most MAX_NAME_LENGTH characters), so
 * DEFAULT_MAX_KEYS keys and DEFAULT_MAX_OBJECTS objects take at most 450 MB + 86 MB, within DEFAULT_MAX_BYTES
 * (test/io/writeSize.test.ts checks both the worst cases and the sum). A key costs about 64 bytes in the model and 80
 * in the Evaluator, so a browser tab holds the most keys with room for its undo history.
 */
export const DEFAULT_MAX_BYTES = 512 * 1024 * 1024;
export const DEFAULT_MAX_OBJECTS = 20_000;
export const DEFAULT_MAX_KEYS = 1_000_000;
/** The most bytes the writer spends on a key: every number at its longest, an ALIGNED handle, every easing parameter. */
export const WORST_KEY_BYTES = 450;
/** The most bytes the writer spends on an object and its empty channels (keys apart), name and numbers at their longest. */
export const WORST_OBJECT_BYTES = 4_300;

/** The element holding each static vector of an object, in file order. */
export const VECTOR_ELEMENTS = ['CurrentTransformation', 'CurrentRotation', 'CurrentScale', 'Pivot'] as const;
