import type { Keyframe } from './Keyframe.js';
import { recalculateHandles } from './handles.js';
import type { ChannelType, Extrapolation } from './types.js';

/**
 * One animatable scalar of an object: its keys, sorted by frame, no two on one frame, with consistent handles.
 * A channel without keys has its object's static value. Channels are replaced, not changed in place, by the Scene.
 */
export interface Channel {
  readonly type: ChannelType;
  readonly extrapolation: Extrapolation;
  readonly keys: readonly Keyframe[];
}

export class ChannelError extends Error {
  constructor(message: string, readonly frame?: number) {
    super(message);
    this.name = 'ChannelError';
  }
}

/**
 * Builds a channel from keys in any order: sorts them, refuses two keys on one frame or a number that is not
 * finite, and applies the handle rules. Throws ChannelError and builds nothing when a rule is broken.
 */
export function createChannel(type: ChannelType, keys: readonly Keyframe[], extrapolation: Extrapolation): Channel {
  let sorted = true;
  for (let i = 0; i < keys.length; i++) {
    const key = keys[i]!;
    if (!Number.isFinite(key.frame) || !Number.isFinite(key.value)) {
      throw new ChannelError(`${type}: key ${key.id} has a frame or value that is not a finite number`);
    }
    if (i > 0 && keys[i - 1]!.frame >= key.frame) sorted = false;
  }
  const ordered = sorted ? keys : keys.slice().sort((a, b) => a.frame - b.frame);
  for (let i = 1; i < ordered.length; i++) {
    if (ordered[i - 1]!.frame === ordered[i]!.frame) {
      throw new ChannelError(`${type}: two keys on frame ${ordered[i]!.frame}`, ordered[i]!.frame);
    }
  }
  const result = recalculateHandles(ordered, extrapolation);
  // Checked after the handle rules, which replace derived tangents and could overflow on absurd magnitudes.
  for (const key of result) {
    const { inTangent: a, outTangent: b } = key;
    if (!Number.isFinite(a.x + a.y + b.x + b.y)) {
      throw new ChannelError(`${type}: key ${key.id} has a tangent that is not a finite number`, key.frame);
    }
  }
  return { type, extrapolation, keys: result };
}

/** Index of the key on exactly this frame, or -1. Binary search: channels can hold many keys. */
export function keyIndexAtFrame(channel: Channel, frame: number): number {
  const keys = channel.keys;
  let lo = 0;
  let hi = keys.length - 1;
  while (lo <= hi) {
    const mid = (lo + hi) >> 1;
    const f = keys[mid]!.frame;
    if (f === frame) return mid;
    if (f < frame) lo = mid + 1;
    else hi = mid - 1;
  }
  return -1;
}
