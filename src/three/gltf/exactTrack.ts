import { type Channel, KEY_STRIDE, KeyField } from '../../core/Channel.js';
import { endSlope } from '../../core/Evaluator.js';
import { SEGMENT_STRIDE, SegmentKind, compileSegment } from '../../core/Segment.js';

/**
 * How a channel's curve runs over an interval between two neighbouring times of a track: holding its value
 * ('flat'), holding it and jumping at the interval's end ('step'), straight, a Bezier whose time handles sit at 1/3
 * and 2/3 ('cubic': exactly a cubic Hermite in time), or anything else ('other': eased, cyclic or a Bezier whose
 * time runs unevenly, which only sampling can write).
 */
type PieceKind = 'flat' | 'step' | 'linear' | 'cubic' | 'other';

/** glTF's samplers, and which kinds of piece each one writes exactly. */
export type Interpolation = 'STEP' | 'LINEAR' | 'CUBICSPLINE';
const WRITES: Record<Interpolation, readonly PieceKind[]> = {
  STEP: ['flat', 'step'],
  LINEAR: ['flat', 'linear'],
  CUBICSPLINE: ['flat', 'linear', 'cubic'],
};

/** A track written from the keys: the frames of its times, and per time three values (nine for CUBICSPLINE). */
export interface KeyTrack {
  interpolation: Interpolation;
  frames: number[];
  /** STEP and LINEAR: x, y, z per time; CUBICSPLINE: in-tangents, values, out-tangents per time (units per second). */
  values: Float32Array;
}

/** The components of the vectors a track writes (translation, scale), and the numbers of a CUBICSPLINE key of one. */
const WIDTH = 3;
const SPLINE_KEY = 3 * WIDTH;

/** How far a Bezier's time handles may sit from 1/3 and 2/3 of its duration, relative to it, and still be exact. */
const TIME_LINEAR_TOLERANCE = 1e-9;

/**
 * The exact glTF track of three channels (X, Y, Z of one property) over the frames start..end, or 'static' when
 * they hold one value all along, or null when no sampler writes them exactly (then they are sampled).
 * `value(c, frame)` is the editor's value of channel c at a frame; the track's times are start, end and every key
 * in between, where a Bezier or straight piece may be cut exactly (its time runs evenly).
 */
export function exactTrack(
  channels: readonly Channel[],
  value: (c: number, frame: number) => number,
  start: number,
  end: number,
  framesPerSecond: number,
): KeyTrack | 'static' | null {
  // Cycles repeat the keys beyond them, counted or without end: only sampling writes that.
  if (channels.some((c) => c.keyCount > 0 && c.cycles !== null && (c.cycles.before !== 'NONE' || c.cycles.after !== 'NONE'))) return null;
  const frames = trackFrames(channels, start, end);
  const intervals = frames.length - 1;
  const kinds: PieceKind[] = [];
  // Slopes in value per frame at the start and the end of each interval, channel by channel.
  const slopes = new Float64Array(intervals * 2 * WIDTH);
  const piece: Piece = { kind: 'flat', startSlope: 0, endSlope: 0 };
  for (let i = 0; i < intervals; i++) {
    for (let c = 0; c < WIDTH; c++) {
      describe(channels[c]!, frames[i]!, frames[i + 1]!, piece);
      if (piece.kind === 'other') return null;
      kinds.push(piece.kind);
      slopes[i * 2 * WIDTH + c] = piece.startSlope;
      slopes[i * 2 * WIDTH + WIDTH + c] = piece.endSlope;
    }
  }
  if (kinds.every((k) => k === 'flat')) return 'static';
  const interpolation = (['STEP', 'LINEAR', 'CUBICSPLINE'] as const).find((s) => kinds.every((k) => WRITES[s].includes(k)));
  if (!interpolation) return null;

  const n = frames.length;
  if (interpolation !== 'CUBICSPLINE') {
    const values = new Float32Array(n * WIDTH);
    for (let i = 0; i < n; i++) for (let c = 0; c < WIDTH; c++) values[i * WIDTH + c] = value(c, frames[i]!);
    return { interpolation, frames, values };
  }
  const values = new Float32Array(n * SPLINE_KEY);
  for (let i = 0; i < n; i++) {
    for (let c = 0; c < WIDTH; c++) {
      // The first in-tangent and the last out-tangent lie outside the track: glTF ignores them.
      values[i * SPLINE_KEY + c] = i > 0 ? slopes[(i - 1) * 2 * WIDTH + WIDTH + c]! * framesPerSecond : 0;
      values[i * SPLINE_KEY + WIDTH + c] = value(c, frames[i]!);
      values[i * SPLINE_KEY + 2 * WIDTH + c] = i < n - 1 ? slopes[i * 2 * WIDTH + c]! * framesPerSecond : 0;
    }
  }
  return { interpolation, frames, values };
}

/** start, end and the frames of the channels' keys strictly between them, in order, each once. */
function trackFrames(channels: readonly Channel[], start: number, end: number): number[] {
  const frames = new Set<number>([start, end]);
  for (const channel of channels) {
    for (let i = 0; i < channel.keyCount; i++) {
      const f = channel.frame(i);
      if (f > start && f < end) frames.add(f);
    }
  }
  return [...frames].sort((a, b) => a - b);
}

interface Piece {
  kind: PieceKind;
  startSlope: number;
  endSlope: number;
}

const SEGMENT = new Float64Array(SEGMENT_STRIDE);

/** What the channel does over [a, b], an interval that no key of the channel lies strictly inside. */
function describe(channel: Channel, a: number, b: number, out: Piece): void {
  const n = channel.keyCount;
  if (n === 0) return straight(out, 0);
  if (b <= channel.frame(0)) return straight(out, endSlope(channel, 'start'));
  if (a >= channel.frame(n - 1)) return straight(out, endSlope(channel, 'end'));
  const k = lastKeyAtOrBefore(channel, a);
  const data = channel.data;
  const kind = compileSegment(data, k, SEGMENT, 0);
  const duration = SEGMENT[0]!;
  const keyFrame = channel.frame(k);
  switch (kind) {
    case SegmentKind.Constant: {
      const rise = data[(k + 1) * KEY_STRIDE + KeyField.value]! - data[k * KEY_STRIDE + KeyField.value]!;
      out.kind = rise !== 0 && b === channel.frame(k + 1) ? 'step' : 'flat';
      out.startSlope = 0;
      out.endSlope = 0;
      return;
    }
    case SegmentKind.Linear:
      return straight(out, SEGMENT[5]! / duration);
    case SegmentKind.Bezier: {
      const [c1, c2, c3] = [SEGMENT[2]!, SEGMENT[3]!, SEGMENT[4]!];
      const tolerance = TIME_LINEAR_TOLERANCE * duration;
      if (Math.abs(c1 - duration) > tolerance || Math.abs(c2) > tolerance || Math.abs(c3) > tolerance) {
        out.kind = 'other';
        return;
      }
      // x(u) = duration·u, so dy/dframe = y'(u) / duration.
      const slope = (u: number) => ((3 * SEGMENT[7]! * u + 2 * SEGMENT[6]!) * u + SEGMENT[5]!) / duration;
      out.kind = 'cubic';
      out.startSlope = slope((a - keyFrame) / duration);
      out.endSlope = slope((b - keyFrame) / duration);
      return;
    }
    default:
      out.kind = 'other';
  }
}

function straight(out: Piece, slope: number): void {
  out.kind = slope === 0 ? 'flat' : 'linear';
  out.startSlope = slope;
  out.endSlope = slope;
}

function lastKeyAtOrBefore(channel: Channel, frame: number): number {
  let lo = 0;
  let hi = channel.keyCount - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >>> 1;
    if (channel.frame(mid) <= frame) lo = mid;
    else hi = mid;
  }
  return channel.frame(hi) <= frame ? hi : lo;
}
