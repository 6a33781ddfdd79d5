import { type Channel, ChannelError, createChannel, keyIndexAtFrame, withKeys } from './Channel.js';
import { userHandle } from './handles.js';
import { type Keyframe, createKeyframe } from './Keyframe.js';
import { bezierControlPoints, solveBezierX } from './Segment.js';
import type { Cycles, Extrapolation, HandleType, Interpolation, Tangent } from './types.js';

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
  return withKeys(channel, keys);
}

export function deleteKeys(channel: Channel, ids: ReadonlySet<number>): Channel {
  requireKeys(channel, ids);
  return withKeys(
    channel,
    channel.keys.filter((key) => !ids.has(key.id)),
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

/**
 * Sets one tangent of a key, as dragging its handle does. An ALIGNED key turns its other tangent to stay
 * collinear, keeping that tangent's length. As in Blender, an edited AUTO or AUTO_CLAMPED key becomes ALIGNED and
 * an edited VECTOR key becomes FREE, so the edit is not recomputed away. A tangent never points backwards in time.
 */
export function setTangent(channel: Channel, id: number, side: 'in' | 'out', tangent: Tangent): Channel {
  requireKeys(channel, new Set([id]));
  return editKeys(channel, new Set([id]), (key) => {
    const handle = userHandle(key.handle);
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

/** Sets the frame and/or the value of keys, as the value panel does; two keys of the channel may not end on one frame. */
export function setKeyFields(channel: Channel, ids: ReadonlySet<number>, fields: { frame?: number; value?: number }): Channel {
  requireKeys(channel, ids);
  return editKeys(channel, ids, (key) => ({ ...key, frame: fields.frame ?? key.frame, value: fields.value ?? key.value }));
}

/**
 * Flat tangents: both handles level with their key, each keeping its length in time. Derived handles become user
 * handles (AUTO and AUTO_CLAMPED turn ALIGNED, VECTOR turns FREE), or the handle rules would recompute them.
 */
export function flattenTangents(channel: Channel, ids: ReadonlySet<number>): Channel {
  requireKeys(channel, ids);
  return editKeys(channel, ids, (key) => ({
    ...key,
    handle: userHandle(key.handle),
    inTangent: { x: key.inTangent.x, y: 0 },
    outTangent: { x: key.outTangent.x, y: 0 },
  }));
}

/** Moves keys to the nearest whole frame. Two keys that would land on one frame refuse the edit. */
export function snapKeys(channel: Channel, ids: ReadonlySet<number>): Channel {
  requireKeys(channel, ids);
  return editKeys(channel, ids, (key) => ({ ...key, frame: Math.round(key.frame) }));
}

/**
 * Pastes copies of keys, shifted by `frameOffset`, with fresh ids from `allocateId`; a key already on a pasted frame
 * is replaced, as pasting over keys does in Blender and Maya. Returns the channel and the new keys' ids.
 */
export function pasteKeys(
  channel: Channel,
  keys: readonly Keyframe[],
  frameOffset: number,
  allocateId: () => number,
): { channel: Channel; ids: number[] } {
  const pasted = keys.map((key) => ({ ...key, id: allocateId(), frame: key.frame + frameOffset }));
  const frames = new Set(pasted.map((key) => key.frame));
  const kept = channel.keys.filter((key) => !frames.has(key.frame));
  return { channel: withKeys(channel, [...kept, ...pasted]), ids: pasted.map((k) => k.id) };
}

/**
 * Adds copies of the keys named in `copyIds` (key id → the copy's id), shifted by `frameOffset` (and `valueOffset`).
 * Unlike a paste, a copy replaces nothing: one landing on the frame of a key refuses the edit, since duplicating means
 * adding keys.
 */
export function duplicateKeys(channel: Channel, copyIds: ReadonlyMap<number, number>, frameOffset: number, valueOffset = 0): Channel {
  requireKeys(channel, new Set(copyIds.keys()));
  const copies = channel.keys
    .filter((key) => copyIds.has(key.id))
    .map((key) => ({ ...key, id: copyIds.get(key.id)!, frame: key.frame + frameOffset, value: key.value + valueOffset }));
  return withKeys(channel, [...channel.keys, ...copies]);
}

/** A linear map of the (frame, value) plane about a pivot, as the graph editor's scale and rotation make one. */
export interface KeyPlacement {
  readonly frame: number;
  readonly value: number;
  /** frame' - frame₀ = ff·(frame - frame₀) + fv·(value - value₀); value' - value₀ = vf·(frame - frame₀) + vv·(value - value₀). */
  readonly ff: number;
  readonly fv: number;
  readonly vf: number;
  readonly vv: number;
}

/**
 * Moves keys by a linear map about a pivot (scaling or turning them, as the graph editor's S and R do), their
 * tangents by the same map, so that a Bezier curve between moved keys is the same curve mapped. A map that
 * turns a key's handles round in time (a negative time scale) swaps them, and a tangent never points backwards in
 * time. Two keys may not end on one frame.
 */
export function placeKeys(channel: Channel, ids: ReadonlySet<number>, placement: KeyPlacement): Channel {
  requireKeys(channel, ids);
  const { frame: f0, value: v0, ff, fv, vf, vv } = placement;
  const map = (t: Tangent): Tangent => ({ x: ff * t.x + fv * t.y, y: vf * t.x + vv * t.y });
  return editKeys(channel, ids, (key) => {
    let inTangent = map(key.inTangent);
    let outTangent = map(key.outTangent);
    if (inTangent.x > 0 && outTangent.x < 0) [inTangent, outTangent] = [outTangent, inTangent];
    return {
      ...key,
      frame: f0 + ff * (key.frame - f0) + fv * (key.value - v0),
      value: v0 + vf * (key.frame - f0) + vv * (key.value - v0),
      inTangent: { x: Math.min(inTangent.x, 0), y: inTangent.y },
      outTangent: { x: Math.max(outTangent.x, 0), y: outTangent.y },
    };
  });
}

/**
 * How far the keys `ids` may move in time together without reaching or passing a key that stays: the open interval
 * (min, max) of frame offsets. Unbounded sides are infinite.
 */
export function frameShiftLimits(channel: Channel, ids: ReadonlySet<number>): { min: number; max: number } {
  let min = -Infinity;
  let max = Infinity;
  const keys = channel.keys;
  let lastFixed: Keyframe | null = null;
  for (const key of keys) {
    if (!ids.has(key.id)) lastFixed = key;
    else if (lastFixed) min = Math.max(min, lastFixed.frame - key.frame);
  }
  let nextFixed: Keyframe | null = null;
  for (let i = keys.length - 1; i >= 0; i--) {
    const key = keys[i]!;
    if (!ids.has(key.id)) nextFixed = key;
    else if (nextFixed) max = Math.min(max, nextFixed.frame - key.frame);
  }
  return { min, max };
}

/**
 * Constant speed over the selected keys, as After Effects' Rove Across Time: from the first selected key to the last,
 * the keys between (selected or not) keep their values and move in time to where a value changing at one rate
 * reaches them, and the segments between become LINEAR. On a path's distance curve the object then covers the same
 * distance every frame. The values must go one way across the span (an object that turns back or stops cannot keep
 * one speed); the first and last keys stay where they are.
 */
export function constantSpeed(channel: Channel, ids: ReadonlySet<number>): Channel {
  requireKeys(channel, ids);
  const keys = channel.keys;
  const first = keys.findIndex((key) => ids.has(key.id));
  const last = keys.findLastIndex((key) => ids.has(key.id));
  if (first < 0 || first === last) throw new ChannelError(`${channel.type}: constant speed needs two keys or more, the first and the last of the span`);
  const from = keys[first]!;
  const to = keys[last]!;
  const rise = to.value - from.value;
  if (rise === 0) throw new ChannelError(`${channel.type} has the same value at frames ${from.frame} and ${to.frame}: nothing moves at any speed between them`);
  for (let i = first + 1; i <= last; i++) {
    const step = keys[i]!.value - keys[i - 1]!.value;
    if (step === 0 || Math.sign(step) !== Math.sign(rise)) {
      throw new ChannelError(`${channel.type} ${step === 0 ? 'stays' : 'turns back'} between frames ${keys[i - 1]!.frame} and ${keys[i]!.frame}: one speed cannot do that`);
    }
  }
  const span = to.frame - from.frame;
  const retimed = keys.map((key, i) => {
    if (i < first || i > last) return key;
    const frame = i === first ? from.frame : i === last ? to.frame : from.frame + ((key.value - from.value) / rise) * span;
    return { ...key, frame, interpolation: i < last ? ('LINEAR' as const) : key.interpolation };
  });
  return withKeys(channel, retimed);
}

export function setHandleType(channel: Channel, ids: ReadonlySet<number>, handle: HandleType): Channel {
  requireKeys(channel, ids);
  return editKeys(channel, ids, (key) => ({ ...key, handle }));
}

export function setInterpolation(channel: Channel, ids: ReadonlySet<number>, interpolation: Interpolation): Channel {
  requireKeys(channel, ids);
  return editKeys(channel, ids, (key) => ({ ...key, interpolation }));
}

/** The easing mode or shape (BACK's overshoot, ELASTIC's amplitude and period) of keys' eased segments. */
export function setEasing(
  channel: Channel,
  ids: ReadonlySet<number>,
  fields: Partial<Pick<Keyframe, 'easing' | 'back' | 'amplitude' | 'period'>>,
): Channel {
  requireKeys(channel, ids);
  return editKeys(channel, ids, (key) => ({ ...key, ...fields }));
}

export function setExtrapolation(channel: Channel, extrapolation: Extrapolation): Channel {
  return createChannel(channel.type, channel.keys, extrapolation, channel.cycles);
}

function editKeys(channel: Channel, ids: ReadonlySet<number>, edit: (key: Keyframe) => Keyframe): Channel {
  const keys = channel.keys.map((key) => (ids.has(key.id) ? edit(key) : key));
  return withKeys(channel, keys);
}

function requireKeys(channel: Channel, ids: ReadonlySet<number>): void {
  const present = new Set(channel.keys.map((key) => key.id));
  for (const id of ids) {
    if (!present.has(id)) throw new ChannelError(`${channel.type} has no key with id ${id}`);
  }
}

/**
 * Inserts a key on the curve at `frame` without changing its shape: the Bezier segment there is split exactly (de
 * Casteljau at the parameter whose x is the frame). The new key and its two neighbours become ALIGNED (FREE where
 * they were FREE or VECTOR), so the split handles stay as computed instead of being re-derived. On a linear or
 * constant segment, or outside the keys, the key takes the curve's value there and its left neighbour's segment kind.
 * Between the first and the last key the curve is unchanged; beyond them a LINEAR end key follows the chord to its
 * new neighbour, as in Blender. An eased segment is one easing from key to key, so a key inserted in it takes the
 * curve's value and the easing, and the two halves ease anew (as in Blender).
 */
export function insertKeyOnCurve(channel: Channel, id: number, frame: number, valueAt: (frame: number) => number): Channel {
  const keys = channel.keys;
  const index = keys.findIndex((k) => k.frame > frame);
  if (keyIndexAtFrame(channel, frame) >= 0) return channel;
  const start = index > 0 ? keys[index - 1]! : null;
  const end = index > 0 ? keys[index]! : null;
  if (!start || !end || start.interpolation !== 'BEZIER') {
    const key = createKeyframe(id, frame, valueAt(frame), {
      interpolation: start?.interpolation ?? 'BEZIER',
      handle: start?.interpolation === 'BEZIER' || !start ? 'AUTO_CLAMPED' : 'VECTOR',
    });
    // The neighbours keep their handles as they are, so the segments beside them keep their shape.
    const next = keys.map((k) => (k === start || k === end ? { ...k, handle: alignedOrFree(k.handle) } : k));
    return withKeys(channel, [...next, key]);
  }
  const [x1, y1, x2, y2] = bezierControlPoints(start, end);
  const duration = end.frame - start.frame;
  const y3 = end.value - start.value;
  const u = solveBezierX(3 * x1, 3 * (x2 - 2 * x1), duration + 3 * (x1 - x2), frame - start.frame, duration);
  const lerp = (a: number, b: number) => a + (b - a) * u;
  // de Casteljau in coordinates relative to the start key.
  const [ax, ay] = [lerp(0, x1), lerp(0, y1)];
  const [bx, by] = [lerp(x1, x2), lerp(y1, y2)];
  const [cx, cy] = [lerp(x2, duration), lerp(y2, y3)];
  const [dx, dy] = [lerp(ax, bx), lerp(ay, by)];
  const [ex, ey] = [lerp(bx, cx), lerp(by, cy)];
  const [px, py] = [lerp(dx, ex), lerp(dy, ey)];
  const inTangent = { x: dx - px, y: dy - py };
  const outTangent = { x: ex - px, y: ey - py };
  // On the frame asked for, exactly: the solve finds x(u) within SOLVE_TOLERANCE of it, and a snapped key on frame
  // 16 must not be stored at 16.000000000000004. The curve moves by no more than that tolerance.
  const split = createKeyframe(id, frame, start.value + py, {
    handle: keepsShapeAligned(inTangent, outTangent) ? 'ALIGNED' : 'FREE',
    interpolation: 'BEZIER',
    inTangent,
    outTangent,
  });
  const leftOut = { x: ax, y: ay };
  const rightIn = { x: cx - duration, y: cy - y3 };
  const left = { ...start, handle: splitNeighbourHandle(start.handle, start.inTangent, leftOut), outTangent: leftOut };
  const right = { ...end, handle: splitNeighbourHandle(end.handle, rightIn, end.outTangent), inTangent: rightIn };
  const next = keys.map((k) => (k === start ? left : k === end ? right : k));
  return withKeys(channel, [...next, split]);
}

/** A neighbour of an inserted key keeps its tangents as they are: derived handles become user handles. */
function alignedOrFree(handle: HandleType): HandleType {
  return handle === 'FREE' || handle === 'VECTOR' ? 'FREE' : 'ALIGNED';
}

/**
 * ALIGNED keeps a pair as it is only when both tangents are clearly longer than the aligning rule's guard (1e-5):
 * below it the rule turns or lengthens a tangent (a zero-length one gets unit length, as in Blender), which would
 * bend the curve. Such a pair stays FREE.
 */
function keepsShapeAligned(inTangent: Tangent, outTangent: Tangent): boolean {
  return Math.hypot(inTangent.x, inTangent.y) > 1e-4 && Math.hypot(outTangent.x, outTangent.y) > 1e-4;
}

function splitNeighbourHandle(handle: HandleType, inTangent: Tangent, outTangent: Tangent): HandleType {
  const kept = alignedOrFree(handle);
  return kept === 'ALIGNED' && !keepsShapeAligned(inTangent, outTangent) ? 'FREE' : kept;
}

/** The channel with other cycles, or none; auto handles of a channel that becomes cyclic follow the cycle. */
export function setCycles(channel: Channel, cycles: Cycles | null): Channel {
  return createChannel(channel.type, channel.keys, channel.extrapolation, cycles);
}
