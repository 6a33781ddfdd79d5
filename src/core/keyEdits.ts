import { type Channel, ChannelError, createChannel, keyIndexAtFrame } from './Channel.js';
import { type Keyframe, createKeyframe } from './Keyframe.js';
import type { Extrapolation, HandleType, Interpolation, Tangent } from './types.js';

/**
 * The keyframing policy: what each edit of the animator does to a channel's keys. Each function returns a new
 * channel (through createChannel, so the handle rules hold) or throws ChannelError and changes nothing.
 */

/** Sets a key at `frame`: a new AUTO_CLAMPED Bezier key, or the existing key on that frame takes the new value. */
export function insertKey(channel: Channel, id: number, frame: number, value: number): Channel {
  const index = keyIndexAtFrame(channel, frame);
  const keys = channel.keys.slice();
  if (index >= 0) keys[index] = { ...keys[index]!, value };
  else keys.push(createKeyframe(id, frame, value));
  return createChannel(channel.type, keys, channel.extrapolation);
}

export function deleteKeys(channel: Channel, ids: ReadonlySet<number>): Channel {
  requireKeys(channel, ids);
  return createChannel(
    channel.type,
    channel.keys.filter((key) => !ids.has(key.id)),
    channel.extrapolation,
  );
}

/** Moves keys by a frame and value offset; their tangents move with them. Two keys may not end on one frame. */
export function moveKeys(channel: Channel, ids: ReadonlySet<number>, frameOffset: number, valueOffset: number): Channel {
  requireKeys(channel, ids);
  return editKeys(channel, ids, (key) => ({
    ...key,
    frame: key.frame + frameOffset,
    value: key.value + valueOffset,
  }));
}

/** Sets frame and/or value of one key, as its numeric fields do. */
export function setKeyPosition(channel: Channel, id: number, position: { frame?: number; value?: number }): Channel {
  requireKeys(channel, new Set([id]));
  return editKeys(channel, new Set([id]), (key) => ({
    ...key,
    frame: position.frame ?? key.frame,
    value: position.value ?? key.value,
  }));
}

/**
 * Sets one tangent of a key, as dragging its handle does. An ALIGNED key turns its other tangent to stay
 * collinear, keeping that tangent's length. As in Blender, an edited AUTO or AUTO_CLAMPED key becomes ALIGNED and
 * an edited VECTOR key becomes FREE, so the edit is not recomputed away. A tangent never points backwards in time.
 */
export function setTangent(channel: Channel, id: number, side: 'in' | 'out', tangent: Tangent): Channel {
  requireKeys(channel, new Set([id]));
  return editKeys(channel, new Set([id]), (key) => {
    const handle: HandleType =
      key.handle === 'AUTO' || key.handle === 'AUTO_CLAMPED' ? 'ALIGNED' : key.handle === 'VECTOR' ? 'FREE' : key.handle;
    const own: Tangent = side === 'in' ? { x: Math.min(tangent.x, 0), y: tangent.y } : { x: Math.max(tangent.x, 0), y: tangent.y };
    let other = side === 'in' ? key.outTangent : key.inTangent;
    if (handle === 'ALIGNED') {
      const ownLength = Math.hypot(own.x, own.y);
      if (ownLength > 0) {
        const scale = -Math.hypot(other.x, other.y) / ownLength;
        other = { x: own.x * scale, y: own.y * scale };
      }
    }
    return side === 'in'
      ? { ...key, handle, inTangent: own, outTangent: other }
      : { ...key, handle, inTangent: other, outTangent: own };
  });
}

export function setHandleType(channel: Channel, ids: ReadonlySet<number>, handle: HandleType): Channel {
  requireKeys(channel, ids);
  return editKeys(channel, ids, (key) => ({ ...key, handle }));
}

export function setInterpolation(channel: Channel, ids: ReadonlySet<number>, interpolation: Interpolation): Channel {
  requireKeys(channel, ids);
  return editKeys(channel, ids, (key) => ({ ...key, interpolation }));
}

export function setExtrapolation(channel: Channel, extrapolation: Extrapolation): Channel {
  return createChannel(channel.type, channel.keys, extrapolation);
}

function editKeys(channel: Channel, ids: ReadonlySet<number>, edit: (key: Keyframe) => Keyframe): Channel {
  const keys = channel.keys.map((key) => (ids.has(key.id) ? edit(key) : key));
  return createChannel(channel.type, keys, channel.extrapolation);
}

function requireKeys(channel: Channel, ids: ReadonlySet<number>): void {
  const present = new Set(channel.keys.map((key) => key.id));
  for (const id of ids) {
    if (!present.has(id)) throw new ChannelError(`${channel.type} has no key with id ${id}`);
  }
}
