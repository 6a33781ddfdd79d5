import { type Channel, ChannelError, withKeys } from './Channel.js';
import type { Keyframe } from './Keyframe.js';

/**
 * The Euler filter for one rotation channel: each key's angle is replaced by the equivalent angle (± whole turns)
 * nearest to the key before it, so the curve no longer jumps by about 360° where an angle wrapped. The rotation
 * each key stands for is unchanged; tangents are offsets and move with their key.
 */
export function eulerFilter(channel: Channel): Channel {
  if (!channel.type.startsWith('ROTATE_')) throw new ChannelError(`${channel.type} is not a rotation channel`);
  const keys: Keyframe[] = [];
  for (const key of channel.keys) {
    const previous = keys.at(-1);
    if (!previous) {
      keys.push(key);
      continue;
    }
    const turns = Math.round((previous.value - key.value) / 360);
    keys.push(turns === 0 ? key : { ...key, value: key.value + turns * 360 });
  }
  return withKeys(channel, keys);
}
