import type { Keyframe } from './Keyframe.js';
import { recalculateHandles } from './handles.js';
import { MIN_SPAN, frameProblem, valueProblem } from './limits.js';
import {
  type ChannelType,
  type Cycles,
  EASINGS,
  type Easing,
  type Extrapolation,
  HANDLE_TYPES,
  type HandleType,
  INTERPOLATIONS,
  type Interpolation,
} from './types.js';

export class ChannelError extends Error {
  constructor(message: string, readonly frame?: number) {
    super(message);
    this.name = 'ChannelError';
  }
}

/**
 * How a channel stores its keys: KEY_STRIDE numbers a key in one Float64Array, in frame order. Scenes hold
 * millions of keys, and a key as a JavaScript object with two tangent objects costs about 260 bytes of heap; packed,
 * it costs 88. The Evaluator and the writer read this layout directly; everything else reads Keyframe objects.
 */
export const KEY_STRIDE = 11;
export const KeyField = {
  id: 0,
  frame: 1,
  value: 2,
  inX: 3,
  inY: 4,
  outX: 5,
  outY: 6,
  /** handle × 64 + easing × 16 + interpolation, indices into HANDLE_TYPES, EASINGS and INTERPOLATIONS. */
  kind: 7,
  back: 8,
  amplitude: 9,
  period: 10,
} as const;

/** Blender's new CYCLES modifier, and Make Cyclic: repeat on both sides without end. */
export const DEFAULT_CYCLES: Cycles = Object.freeze({ before: 'REPEAT', after: 'REPEAT', beforeCount: 0, afterCount: 0 });

/** A channel's extrapolation until it is set, as in Blender. */
export const DEFAULT_EXTRAPOLATION: Extrapolation = 'CONSTANT';

const HANDLE_INDEX = new Map(HANDLE_TYPES.map((h, i) => [h, i]));
const EASING_INDEX = new Map(EASINGS.map((e, i) => [e, i]));
const INTERPOLATION_INDEX = new Map(INTERPOLATIONS.map((m, i) => [m, i]));
const NO_KEYS = new Float64Array(0);

/**
 * One animatable scalar of an object: its keys, sorted by frame, no two on one frame, with consistent handles.
 * A channel without keys has its object's static value. Channels are immutable: the Scene replaces them.
 */
export class Channel {
  /** The keys as objects, made when first asked for: most channels of a large scene are never edited. */
  private objects: readonly Keyframe[] | null = null;

  /** @internal Use createChannel, which applies the channel's rules; `data` is in KEY_STRIDE layout and kept. */
  constructor(
    readonly type: ChannelType,
    readonly extrapolation: Extrapolation,
    /** The keys in KEY_STRIDE layout; read only. */
    readonly data: Float64Array,
    /** How the channel repeats beyond its keys, or null. */
    readonly cycles: Cycles | null = null,
  ) {}

  get keyCount(): number {
    return this.data.length / KEY_STRIDE;
  }

  /** The frame of key `i` (in frame order), without making key objects. */
  frame(i: number): number {
    return this.data[i * KEY_STRIDE + KeyField.frame]!;
  }

  keyId(i: number): number {
    return this.data[i * KEY_STRIDE + KeyField.id]!;
  }

  /** The keys in frame order. */
  get keys(): readonly Keyframe[] {
    if (this.objects === null) {
      const keys: Keyframe[] = new Array(this.keyCount);
      for (let i = 0; i < keys.length; i++) keys[i] = unpackKey(this.data, i * KEY_STRIDE);
      this.objects = keys;
    }
    return this.objects;
  }
}

/**
 * Builds a channel from keys in any order: sorts them, refuses two keys on one frame or a number beyond the model's
 * bounds (limits.ts), and applies the handle rules. Throws ChannelError and builds nothing when a rule is broken.
 */
export function createChannel(
  type: ChannelType,
  keys: readonly Keyframe[],
  extrapolation: Extrapolation,
  cycles: Cycles | null = null,
): Channel {
  if (cycles) checkCycles(type, cycles);
  if (keys.length === 0) return new Channel(type, extrapolation, NO_KEYS, cycles);
  let sorted = true;
  for (let i = 0; i < keys.length; i++) {
    const key = keys[i]!;
    const problem = keyProblem(key);
    if (problem !== null) throw new ChannelError(`${type}: key ${key.id}: ${problem}`, key.frame);
    if (i > 0 && keys[i - 1]!.frame >= key.frame) sorted = false;
  }
  const ordered = sorted ? keys : keys.slice().sort((a, b) => a.frame - b.frame);
  for (let i = 1; i < ordered.length; i++) {
    if (ordered[i - 1]!.frame === ordered[i]!.frame) {
      throw new ChannelError(`${type}: two keys on frame ${ordered[i]!.frame}`, ordered[i]!.frame);
    }
  }
  if (cycles && ordered.length > 1 && (cycles.before !== 'NONE' || cycles.after !== 'NONE')) {
    const span = ordered[ordered.length - 1]!.frame - ordered[0]!.frame;
    if (span < MIN_SPAN) {
      throw new ChannelError(`${type}: keys spanning ${span} frames cannot repeat; a cycle lasts at least ${MIN_SPAN} frames`, ordered[0]!.frame);
    }
  }
  const result = recalculateHandles(ordered, extrapolation, isCyclic(cycles));
  const data = new Float64Array(result.length * KEY_STRIDE);
  for (let i = 0; i < result.length; i++) {
    const key = result[i]!;
    if (key.handle === 'FREE' || key.handle === 'ALIGNED') {
      // The animator's tangents, checked as the handle rules leave them: that is what is saved and read back. The
      // derived ones lie within a few values of the keys and need no bound of their own.
      const { inTangent: a, outTangent: b } = key;
      const problem =
        valueProblem('InTangent x', a.x) ?? valueProblem('InTangent y', a.y) ?? valueProblem('OutTangent x', b.x) ?? valueProblem('OutTangent y', b.y);
      if (problem !== null) throw new ChannelError(`${type}: key ${key.id}: ${problem}`, key.frame);
    }
    packKey(key, data, i * KEY_STRIDE);
  }
  return new Channel(type, extrapolation, data, cycles);
}

/**
 * Why a key's frame, value or easing parameters break the bounds of limits.ts, or null (its tangents are checked
 * once the handle rules have been applied). Names its numbers as the file does.
 */
export function keyProblem(key: Keyframe): string | null {
  const problem =
    frameProblem('Frame', key.frame) ??
    valueProblem('Value', key.value) ??
    valueProblem('Back', key.back) ??
    valueProblem('Amplitude', key.amplitude) ??
    valueProblem('Period', key.period);
  if (problem !== null) return problem;
  // Only where they are used: a retiming scales every key's period, and a short one of a BEZIER key does no harm.
  if (key.interpolation === 'ELASTIC') {
    if (key.period !== 0 && Math.abs(key.period) < MIN_SPAN) return `ELASTIC's Period ${key.period} is neither 0 nor at least ${MIN_SPAN} frames`;
    // Blender's range: a negative amplitude would scale the oscillation by its ratio to the change, without bound.
    if (key.amplitude < 0) return `ELASTIC's Amplitude ${key.amplitude} is negative`;
  }
  return null;
}

/** The channel with other keys: its extrapolation and cycles kept, the channel's rules applied. */
export function withKeys(channel: Channel, keys: readonly Keyframe[]): Channel {
  return createChannel(channel.type, keys, channel.extrapolation, channel.cycles);
}

/** Counts are whole numbers from 0 (without end). */
function checkCycles(type: ChannelType, cycles: Cycles): void {
  for (const count of [cycles.beforeCount, cycles.afterCount]) {
    if (!Number.isSafeInteger(count) || count < 0) {
      throw new ChannelError(`${type}: a cycle count must be a whole number from 0 (without end), not ${count}`);
    }
  }
}

/**
 * Whether the channel repeats without end on both sides (REPEAT or REPEAT_OFFSET, counts 0): Blender then computes
 * the auto handles of its first and last keys as if their neighbours across the cycle were there
 * (BKE_fcurve_is_cyclic).
 */
export function isCyclic(cycles: Cycles | null): boolean {
  if (!cycles || cycles.beforeCount !== 0 || cycles.afterCount !== 0) return false;
  const repeats = (mode: Cycles['before']) => mode === 'REPEAT' || mode === 'REPEAT_OFFSET';
  return repeats(cycles.before) && repeats(cycles.after);
}

function packKey(key: Keyframe, out: Float64Array, at: number): void {
  out[at + KeyField.id] = key.id;
  out[at + KeyField.frame] = key.frame;
  out[at + KeyField.value] = key.value;
  out[at + KeyField.inX] = key.inTangent.x;
  out[at + KeyField.inY] = key.inTangent.y;
  out[at + KeyField.outX] = key.outTangent.x;
  out[at + KeyField.outY] = key.outTangent.y;
  out[at + KeyField.kind] = HANDLE_INDEX.get(key.handle)! * 64 + EASING_INDEX.get(key.easing)! * 16 + INTERPOLATION_INDEX.get(key.interpolation)!;
  out[at + KeyField.back] = key.back;
  out[at + KeyField.amplitude] = key.amplitude;
  out[at + KeyField.period] = key.period;
}

function unpackKey(data: Float64Array, at: number): Keyframe {
  const kind = data[at + KeyField.kind]!;
  return {
    id: data[at + KeyField.id]!,
    frame: data[at + KeyField.frame]!,
    value: data[at + KeyField.value]!,
    inTangent: { x: data[at + KeyField.inX]!, y: data[at + KeyField.inY]! },
    outTangent: { x: data[at + KeyField.outX]!, y: data[at + KeyField.outY]! },
    handle: handleOfKind(kind),
    interpolation: interpolationOfKind(kind),
    easing: easingOfKind(kind),
    back: data[at + KeyField.back]!,
    amplitude: data[at + KeyField.amplitude]!,
    period: data[at + KeyField.period]!,
  };
}

/** The handle type of key `i`, read from the packed layout. */
export function handleAt(data: Float64Array, i: number): HandleType {
  return handleOfKind(data[i * KEY_STRIDE + KeyField.kind]!);
}

/** The interpolation of key `i`'s segment, read from the packed layout. */
export function interpolationAt(data: Float64Array, i: number): Interpolation {
  return interpolationOfKind(data[i * KEY_STRIDE + KeyField.kind]!);
}

/** The easing mode of key `i`, read from the packed layout. */
export function easingAt(data: Float64Array, i: number): Easing {
  return easingOfKind(data[i * KEY_STRIDE + KeyField.kind]!);
}

const handleOfKind = (kind: number): HandleType => HANDLE_TYPES[kind >> 6]!;
const easingOfKind = (kind: number): Easing => EASINGS[(kind >> 4) & 3]!;
const interpolationOfKind = (kind: number): Interpolation => INTERPOLATIONS[kind & 15]!;

/** Index of the key on exactly this frame, or -1. Binary search: channels can hold many keys. */
export function keyIndexAtFrame(channel: Channel, frame: number): number {
  let lo = 0;
  let hi = channel.keyCount - 1;
  while (lo <= hi) {
    const mid = (lo + hi) >> 1;
    const f = channel.frame(mid);
    if (f === frame) return mid;
    if (f < frame) lo = mid + 1;
    else hi = mid - 1;
  }
  return -1;
}
