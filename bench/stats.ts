/** Small helpers shared by the benchmarks: medians of repeated timings and a fixed-seed random source. */

export function median(values: readonly number[]): number {
  const sorted = values.slice().sort((a, b) => a - b);
  const mid = sorted.length >> 1;
  return sorted.length % 2 ? sorted[mid]! : (sorted[mid - 1]! + sorted[mid]!) / 2;
}

/** A deterministic generator, so every run measures the same scene. */
export { mulberry32 as random } from '../test/support/mutate.js';

export function format(ms: number): string {
  return ms < 10 ? ms.toFixed(3) : ms.toFixed(1);
}
