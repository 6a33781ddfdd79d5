import { curveBreaks, curveVerticals } from '../core/curveBreaks.js';
import type { Evaluator } from '../core/Evaluator.js';
import type { SceneObject } from '../core/SceneObject.js';

/**
 * The speed of a curve, as Rive's and After Effects' speed graphs show it: its rate of change in value per second
 * (the Evaluator's slope, per frame, times the scene's frames per second). A path follower's distance curve gives
 * its speed along the path in scene units per second. Without DOM: the graph editor draws and frames with it.
 */

/** A curve whose speed is sampled: one channel of one object, by its index in the object's channels. */
export interface SpeedCurve {
  readonly object: SceneObject;
  readonly channel: number;
}

/** One unbroken run of a speed curve: between two of them its slope jumps (or may), and the line is not joined. */
export interface SpeedPiece {
  /** Frames and speeds, alternately, left to right. */
  readonly points: number[];
  /** Whether it starts or ends where the value curve stands vertical (CIRC's ends): the speed there has no bound. */
  readonly steepStart: boolean;
  readonly steepEnd: boolean;
}

/**
 * How far inside a piece its ends are sampled, as a fraction of its length: at a break the Evaluator's slope is that
 * of either side, a little inside it that of the piece's own.
 */
const INSET = 1e-6;

/**
 * The speed of `curve` over the frames [start, end], sampled on the frames start + i·step and at both ends of every
 * piece: the curve's breaks (curveBreaks: its keys, the corners of eased segments, their images in cycles) cut it
 * into pieces within which its slope runs on smoothly, so that a jump of the speed (broken tangents, a LINEAR key
 * after a BEZIER segment) is drawn as two lines, not a vertical stroke. With more than `limit` breaks in the range
 * (more than there are pixels to show them) it is sampled on the frames alone, as one piece.
 */
export function speedPieces(
  evaluator: Evaluator,
  curve: SpeedCurve,
  framesPerSecond: number,
  start: number,
  end: number,
  step: number,
  limit: number,
): SpeedPiece[] {
  const channel = curve.object.channels[curve.channel]!;
  if (channel.keyCount === 0 || !(end > start) || !(step > 0)) return [];
  const breaks = curveBreaks(channel, start, end, limit) ?? [];
  const steep = new Set(curveVerticals(channel, start, end, limit) ?? []);
  const bounds = [start, ...breaks.filter((f) => f > start && f < end), end];
  const speed = slopeSampler(evaluator, curve, framesPerSecond);
  const pieces: SpeedPiece[] = [];
  for (let p = 0; p + 1 < bounds.length; p++) {
    const a = bounds[p]!;
    const b = bounds[p + 1]!;
    if (!(b > a)) continue;
    const inset = (b - a) * INSET;
    const points = [a, speed(a + inset)];
    // The frames of the grid inside the piece, counted by index (adding a step to a large frame may not change it).
    for (let i = Math.floor((a - start) / step) + 1; ; i++) {
      const frame = start + i * step;
      if (frame >= b) break;
      if (frame > a) points.push(frame, speed(frame));
    }
    points.push(b, speed(b - inset));
    pieces.push({ points, steepStart: steep.has(a), steepEnd: steep.has(b) });
  }
  return pieces;
}

/**
 * The lowest and highest speeds of the pieces, and 0: a speed is read against standing still, so that a constant
 * speed shows as a level above the ground rather than filling the view. The samples beside a vertical of the value
 * curve are left out: there the speed has no bound, and it would squash the rest to a line.
 */
export function speedRange(pieces: readonly SpeedPiece[]): [min: number, max: number] {
  let [min, max] = [0, 0];
  for (const { points, steepStart, steepEnd } of pieces) {
    const from = steepStart ? 2 : 0;
    const to = steepEnd ? points.length - 2 : points.length;
    for (let i = from + 1; i < to; i += 2) {
      const s = points[i]!;
      if (!Number.isFinite(s)) continue;
      min = Math.min(min, s);
      max = Math.max(max, s);
    }
  }
  return [min, max];
}

/** A function of the frame giving the curve's speed there, value per second, through the Evaluator's slopes. */
function slopeSampler(evaluator: Evaluator, curve: SpeedCurve, framesPerSecond: number): (frame: number) => number {
  const c = evaluator.offsetOf(curve.object.id) + curve.channel;
  const { values, slopes } = scratchFor(evaluator);
  const channels = [c];
  return (frame) => {
    evaluator.evaluateChannels(channels, 1, frame, values, slopes);
    return slopes[c]! * framesPerSecond;
  };
}

/**
 * The output arrays evaluateChannels writes a channel's value and slope into (at the channel's index in the whole
 * output), one pair per Evaluator, kept: a scene of many objects has a long output, and the speeds are sampled at
 * every redraw.
 */
function scratchFor(evaluator: Evaluator): { values: Float64Array; slopes: Float64Array } {
  const length = evaluator.outputLength;
  let scratch = scratches.get(evaluator);
  if (!scratch || scratch.values.length < length) {
    scratch = { values: new Float64Array(length), slopes: new Float64Array(length) };
    scratches.set(evaluator, scratch);
  }
  return scratch;
}

const scratches = new WeakMap<Evaluator, { values: Float64Array; slopes: Float64Array }>();
