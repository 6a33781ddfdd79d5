import { type Channel, ChannelError, withKeys } from './Channel.js';
import type { Keyframe } from './Keyframe.js';
import { MAX_FRAME, frameProblem } from './limits.js';

/**
 * Retiming: edits that move keys in time only, keeping their values, so that an animation plays later, faster or
 * slower. Each function returns a new channel (through withKeys, so the handle rules hold and two keys may not share
 * a frame) or throws ChannelError and changes nothing. Extrapolation and cycles stay as they are.
 */

/** A retimed key may not leave Blender's frame range, [-MAX_FRAME, MAX_FRAME]. */
export { MAX_FRAME };

/** The keys a retiming moves: those with the given ids, or all of the channel's. */
export type RetimedKeys = ReadonlySet<number> | 'all';

/** Moves keys in time by `offset` frames; their tangents move with them. */
export function moveKeysInTime(channel: Channel, ids: RetimedKeys, offset: number): Channel {
  checkFrames('a time offset', offset);
  return retimeKeys(channel, ids, (key) => ({ ...key, frame: key.frame + offset }));
}

/**
 * Scales keys in time by `factor` about the frame `about`: frame' = about + (frame - about) · factor. Everything of
 * a key that is measured in frames scales with it, so that each curve keeps its shape in its new timing: the x of
 * its tangents (their y stay) and ELASTIC's period (a length in frames in Blender's equation; 0, a period from the
 * segment's duration, stays). BACK's overshoot is a ratio and ELASTIC's amplitude a value: they stay. AUTO,
 * AUTO_CLAMPED and VECTOR handles are derived anew from the new timing, as Blender's fcurve.update() does.
 */
export function scaleKeysInTime(channel: Channel, ids: RetimedKeys, factor: number, about: number): Channel {
  checkTimeScale(factor);
  checkFrames('the frame to scale about', about);
  // About a frame beyond Blender's range, frame − about leaves the key's own digits behind.
  const problem = frameProblem('the frame to scale about', about);
  if (problem !== null) throw new ChannelError(problem);
  // A scale of 1 moves nothing, exactly.
  if (factor === 1) return channel;
  return retimeKeys(channel, ids, (key) => ({
    ...key,
    frame: scaledFrame(key.frame, about, factor),
    inTangent: { x: key.inTangent.x * factor, y: key.inTangent.y },
    outTangent: { x: key.outTangent.x * factor, y: key.outTangent.y },
    period: key.period * factor,
  }));
}

/**
 * about + (frame − about) · factor, rounded once rather than three times: the difference and the product are taken
 * with their rounding errors (Knuth's two-sum, Dekker's two-product), which are added back at the end.
 */
export function scaledFrame(frame: number, about: number, factor: number): number {
  // frame − about = d + e exactly.
  const d = frame - about;
  const z = d - frame;
  const e = frame - (d - z) + (-about - z);
  // d · factor = p + q exactly.
  const p = d * factor;
  const [dh, dl] = split(d);
  const [fh, fl] = split(factor);
  const q = dh * fh - p + dh * fl + dl * fh + dl * fl;
  return about + p + (q + e * factor);
}

/** A double as two halves of 26 bits whose products are exact (Veltkamp's split). */
function split(x: number): [number, number] {
  const c = 134217729 * x; // 2^27 + 1
  const high = c - (c - x);
  return [high, x - high];
}

/** Refuses a time scale that is not a positive finite number (0 would put all keys on one frame). */
export function checkTimeScale(factor: number): void {
  if (!(factor > 0) || !Number.isFinite(factor)) {
    throw new ChannelError(`a time scale must be a positive finite number, not ${factor}`);
  }
}

/** Refuses a frame, or a number of frames, that is not finite. */
export function checkFrames(what: string, frames: number): void {
  if (!Number.isFinite(frames)) throw new ChannelError(`${what} must be a finite number of frames, not ${frames}`);
}

/**
 * Inserts `frames` frames of time at `frame`: the keys on or after it move by `frames`, those before it stay.
 * Negative `frames` removes time; the moving keys may then not reach or pass a key that stays.
 */
export function insertTime(channel: Channel, frame: number, frames: number): Channel {
  checkFrames('the frame to insert time at', frame);
  checkFrames('the time to insert', frames);
  const keys = channel.keys;
  const firstMoving = keys.findIndex((key) => key.frame >= frame);
  if (firstMoving < 0 || frames === 0) return channel;
  if (firstMoving > 0) {
    const kept = keys[firstMoving - 1]!;
    const moving = keys[firstMoving]!;
    if (moving.frame + frames <= kept.frame) {
      throw new ChannelError(
        `${channel.type}: removing ${-frames} frames at frame ${frame} would move key ${moving.id} from frame ${moving.frame} ` +
          `to ${moving.frame + frames}, onto or past the key on frame ${kept.frame}`,
        moving.frame + frames,
      );
    }
  }
  const ids = new Set(keys.slice(firstMoving).map((key) => key.id));
  return retimeKeys(channel, ids, (key) => ({ ...key, frame: key.frame + frames }));
}

/** Applies `retime` to the keys `ids`, refusing ids the channel lacks and frames beyond Blender's range. */
function retimeKeys(channel: Channel, ids: RetimedKeys, retime: (key: Keyframe) => Keyframe): Channel {
  if (ids !== 'all') {
    const present = new Set(channel.keys.map((key) => key.id));
    for (const id of ids) {
      if (!present.has(id)) throw new ChannelError(`${channel.type} has no key with id ${id}`);
    }
  }
  const keys = channel.keys.map((key) => {
    if (ids !== 'all' && !ids.has(key.id)) return key;
    const retimed = retime(key);
    if (Math.abs(retimed.frame) > MAX_FRAME) {
      throw new ChannelError(
        `${channel.type}: key ${key.id} would move from frame ${key.frame} to ${retimed.frame}, beyond Blender's frame range ±${MAX_FRAME}`,
        retimed.frame,
      );
    }
    return retimed;
  });
  return withKeys(channel, keys);
}
