import { type Keyframe, createKeyframe } from './Keyframe.js';

/**
 * Keys from samples: the fewest LINEAR keys, taken from the samples themselves, whose lines pass every sample
 * within its bound. What a bake (a path animation into translation and rotation keys) and Path from Motion (motion
 * into a distance curve) key.
 */

/** How many samples a frame is checked at, its whole frame first: every eighth of a frame. */
export const BAKE_SUBSTEPS = 8;

/** What a sample at a whole frame may differ by, relative to its value: rounding, no more. */
const EXACT = 1e-12;

/**
 * The bounds of samples at `times`: at whole frames (and where `exact` says) to rounding, between them `tolerance`.
 */
export function sampleBounds(times: Float64Array, values: Float64Array, tolerance: number, exact: (time: number) => boolean = () => false): (j: number) => number {
  return (j) => (Number.isInteger(times[j]!) || exact(times[j]!) ? EXACT * Math.max(1, Math.abs(values[j]!)) : tolerance);
}

/** The fewest LINEAR keys through the samples within their bounds (fewestLinearKeys), with ids from `allocateId`. */
export function linearKeys(times: Float64Array, values: Float64Array, bound: (j: number) => number, allocateId: () => number): Keyframe[] {
  return fewestLinearKeys(times, values, bound).map((j) => createKeyframe(allocateId(), times[j]!, values[j]!, { interpolation: 'LINEAR' }));
}

/**
 * The indices of the samples to key, first and last included: greedy, from each kept key the next is the farthest
 * whose line from it holds every sample between within `bound`.
 */
export function fewestLinearKeys(times: Float64Array, values: Float64Array, bound: (j: number) => number): number[] {
  const n = values.length;
  const kept = [0];
  let from = 0;
  while (from < n - 1) {
    let reach = from + 1;
    for (let to = from + 2; to < n && holds(times, values, from, to, bound); to++) reach = to;
    kept.push(reach);
    from = reach;
  }
  return kept;
}

/** Whether the line from sample `from` to sample `to` passes every sample between within its bound. */
function holds(times: Float64Array, values: Float64Array, from: number, to: number, bound: (j: number) => number): boolean {
  const t0 = times[from]!, v0 = values[from]!;
  const slope = (values[to]! - v0) / (times[to]! - t0);
  for (let j = from + 1; j < to; j++) if (Math.abs(v0 + slope * (times[j]! - t0) - values[j]!) > bound(j)) return false;
  return true;
}
