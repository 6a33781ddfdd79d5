import { type Channel, easingAt, interpolationAt } from './Channel.js';
import { easeCorners, easeVerticals } from './easing.js';
import { type Easing, type EasingInterpolation, isEased } from './types.js';

/**
 * The frames in [start, end] where a channel's curve may break, in its value or its slope: its keys, the corners
 * of its eased segments (BOUNCE's landings) and where they stand vertical (CIRC), and where the curve repeats
 * (Blender's CYCLES modifier, Evaluator.cycle) the image of each of these in every cycle, so the cycles'
 * boundaries and the end of a counted run of cycles too. Between two of these frames the curve is smooth. Sorted,
 * each frame once; null when there are more than `limit` (a cycle of a frame repeated over a long range), which
 * the caller refuses rather than waits for.
 */
export function curveBreaks(channel: Channel, start: number, end: number, limit: number): number[] | null {
  const points: number[] = [];
  for (let k = 0; k < channel.keyCount; k++) points.push(channel.frame(k));
  points.push(...easedPoints(channel, (i, e) => [...easeCorners(i, e), ...easeVerticals(i, e)]));
  return images(channel, points, start, end, limit);
}

/** The frames in [start, end] where a channel's curve stands vertical (CIRC's ends), with their images in cycles. */
export function curveVerticals(channel: Channel, start: number, end: number, limit: number): number[] | null {
  return images(channel, easedPoints(channel, easeVerticals), start, end, limit);
}

/** The frames of the points `at` finds in a channel's eased segments, as fractions of their durations. */
function easedPoints(channel: Channel, at: (i: EasingInterpolation, e: Easing) => readonly number[]): number[] {
  const frames: number[] = [];
  const data = channel.data;
  for (let k = 0; k + 1 < channel.keyCount; k++) {
    const interpolation = interpolationAt(data, k);
    if (!isEased(interpolation)) continue;
    const from = channel.frame(k);
    const duration = channel.frame(k + 1) - from;
    for (const fraction of at(interpolation, easingAt(data, k))) frames.push(from + fraction * duration);
  }
  return frames;
}

/** Points of the key range and their images in the channel's cycles, within [start, end], sorted and unique. */
function images(channel: Channel, points: readonly number[], start: number, end: number, limit: number): number[] | null {
  const n = channel.keyCount;
  if (n === 0) return [];
  const first = channel.frame(0);
  const last = channel.frame(n - 1);
  const span = last - first;
  const frames: number[] = [];
  const add = (frame: number) => {
    if (frame >= start && frame <= end) frames.push(frame);
    return frames.length <= limit;
  };
  for (const frame of points) if (!add(frame)) return null;
  const cycles = channel.cycles;
  if (cycles !== null && span > 0) {
    // The points at their distances from a cycle's first frame: as they are, and for MIRROR also mirrored. The
    // cycle's ends are among them: its boundaries.
    const ahead = [0, span, ...points.map((f) => f - first)];
    const mirrored = points.map((f) => last - f);
    for (const side of [-1, 1] as const) {
      const mode = side < 0 ? cycles.before : cycles.after;
      if (mode === 'NONE') continue;
      const count = side < 0 ? cycles.beforeCount : cycles.afterCount;
      for (let m = 1; count === 0 || m <= count; m++) {
        // Cycle m before the keys covers [first − m·span, first − (m − 1)·span]; after them, [last + (m − 1)·span,
        // last + m·span].
        const from = side < 0 ? first - m * span : last + (m - 1) * span;
        if (side < 0 ? from + span < start : from > end) break;
        for (const d of ahead) if (!add(from + d)) return null;
        if (mode === 'MIRROR') for (const d of mirrored) if (!add(from + d)) return null;
      }
    }
  }
  frames.sort((a, b) => a - b);
  return frames.filter((f, i) => i === 0 || f !== frames[i - 1]);
}
