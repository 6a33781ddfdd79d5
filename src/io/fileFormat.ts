/** Facts of the scene file format shared by its reader and writer. */

/**
 * The version this program writes. Version 1 is the seed's format, which had no Version attribute; version 3 added
 * easing interpolations and cycles, which version 2 files do not have (they read as they are).
 */
export const FILE_VERSION = 3;

/** Files larger than this are refused unless the caller raises the limit. */
export const DEFAULT_MAX_BYTES = 512 * 1024 * 1024;

/** The element holding each static vector of an object, in file order. */
export const VECTOR_ELEMENTS = ['CurrentTransformation', 'CurrentRotation', 'CurrentScale', 'Pivot'] as const;
