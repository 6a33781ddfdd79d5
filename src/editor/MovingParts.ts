import type { Channel } from '../core/Channel.js';

/**
 * What of the curves a drag can change, per curve name: for each key index, 1 when the key's position or handles
 * may change. The editor draws the rest once when a drag begins and then redraws only the parts these keys touch,
 * so dragging a few keys of dense curves does not redraw thousands of segments at every pointer move.
 */
export type MovingParts = ReadonlyMap<string, Uint8Array>;

/**
 * The keys of a channel a drag of the given keys can change: the dragged keys, and their neighbours, whose auto
 * handles follow them; on a channel with cycles, every key, since the repetitions follow any key and the end keys'
 * handles take the other end into account. Key indices stay valid during the drag: dragged keys stop short of
 * their neighbours.
 */
export function movingKeys(channel: Channel, dragged: ReadonlySet<number>): Uint8Array {
  const keys = channel.keys;
  const changes = new Uint8Array(keys.length);
  if (channel.cycles !== null && keys.some((k) => dragged.has(k.id))) return changes.fill(1);
  for (let i = 0; i < keys.length; i++) {
    if (!dragged.has(keys[i]!.id)) continue;
    for (let j = Math.max(0, i - 1); j <= Math.min(keys.length - 1, i + 1); j++) changes[j] = 1;
  }
  return changes;
}

/** Whether the segment from key i to key i + 1 changes: one of its keys does. */
export function segmentChanges(changes: Uint8Array, i: number): boolean {
  return (changes[i]! | changes[i + 1]!) !== 0;
}

/** Whether key i is drawn with the moving parts: it ends a segment that changes, so it stays drawn on top of it. */
export function keyMoves(changes: Uint8Array, i: number): boolean {
  return (changes[i]! | (changes[i - 1] ?? 0) | (changes[i + 1] ?? 0)) !== 0;
}

/** Whether the extrapolated line before the first key (or after the last) changes: it follows the two end keys. */
export function extrapolationChanges(changes: Uint8Array, end: 'start' | 'end'): boolean {
  const [a, b] = end === 'start' ? [0, 1] : [changes.length - 1, changes.length - 2];
  return (changes[a]! | (changes[b] ?? 0)) !== 0;
}
