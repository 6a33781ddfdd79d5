import type { Channel } from '../../core/Channel.js';

/**
 * What of the curves a drag can change, per curve name: for each key index, whether the key's position or handles
 * may change (CHANGES), and whether it is drawn with the moving parts (MOVES: an end of a segment that changes).
 * The editor draws the rest once when a drag begins and then redraws only these parts, so dragging a few keys of
 * dense curves does not redraw thousands of segments at every pointer move.
 */
export type MovingParts = ReadonlyMap<string, Uint8Array>;

export const CHANGES = 1;
export const MOVES = 2;

/**
 * The parts a drag of the given keys of a channel can change. A dragged key changes, and so do the handles of its
 * neighbours, since auto handles follow the neighbouring keys. A segment changes when one of its keys does.
 * Key indices stay valid during the drag: dragged keys stop short of their neighbours and never pass them.
 */
export function movingKeys(channel: Channel, dragged: ReadonlySet<number>): Uint8Array {
  const keys = channel.keys;
  const flags = new Uint8Array(keys.length);
  for (let i = 0; i < keys.length; i++) {
    if (!dragged.has(keys[i]!.id)) continue;
    for (let j = Math.max(0, i - 1); j <= Math.min(keys.length - 1, i + 1); j++) flags[j]! |= CHANGES;
  }
  for (let i = 0; i < keys.length; i++) {
    if (flags[i]! & CHANGES) {
      flags[i]! |= MOVES;
      if (i > 0) flags[i - 1]! |= MOVES;
      if (i < keys.length - 1) flags[i + 1]! |= MOVES;
    }
  }
  return flags;
}

/** Whether the segment from key i to key i + 1 changes. */
export function segmentChanges(flags: Uint8Array, i: number): boolean {
  return ((flags[i]! | flags[i + 1]!) & CHANGES) !== 0;
}

/** Whether the extrapolated line before the first key (or after the last) changes: it follows the two end keys. */
export function extrapolationChanges(flags: Uint8Array, end: 'start' | 'end'): boolean {
  const n = flags.length;
  return end === 'start' ? ((flags[0]! | (flags[1] ?? 0)) & CHANGES) !== 0 : ((flags[n - 1]! | (flags[n - 2] ?? 0)) & CHANGES) !== 0;
}
