import type { ValueRange } from '../core/Segment.js';

/** Entries a level of the index sums up into one of the next: few levels, and few entries read per level. */
const BRANCHING = 8;

/**
 * The lowest and highest of a long list of ranges over any run of them, in a number of steps that grows with the
 * logarithm of the list: each level holds the ranges of BRANCHING entries of the level below (a node). The key
 * editors draw a curve of a million keys a pixel column at a time: they walk the nodes (`runs`), taking a node
 * whole where its keys fall within a pixel, which reads a few thousand nodes in order instead of searching the
 * million keys for the ones on each pixel.
 */
export class RangeIndex {
  private readonly levels: { readonly min: Float64Array; readonly max: Float64Array }[];

  /** Over the ranges min[i]..max[i] (the same array twice for single values). Both are kept, not copied. */
  constructor(min: Float64Array, max: Float64Array) {
    this.levels = [{ min, max }];
    for (let below = this.levels[0]!; below.min.length > BRANCHING; ) {
      const n = Math.ceil(below.min.length / BRANCHING);
      const level = { min: new Float64Array(n), max: new Float64Array(n) };
      for (let j = 0; j < n; j++) {
        let lo = Infinity;
        let hi = -Infinity;
        for (let i = j * BRANCHING, end = Math.min(i + BRANCHING, below.min.length); i < end; i++) {
          if (below.min[i]! < lo) lo = below.min[i]!;
          if (below.max[i]! > hi) hi = below.max[i]!;
        }
        level.min[j] = lo;
        level.max[j] = hi;
      }
      this.levels.push(level);
      below = level;
    }
  }

  get length(): number {
    return this.levels[0]!.min.length;
  }

  /**
   * Splits the entries from..to - 1 into runs, left to right (see alignedRuns), and calls `visit(start, end, min,
   * max)` for each with its range, read from the node the index keeps for it.
   */
  runs(from: number, to: number, whole: (start: number, end: number) => boolean, visit: (start: number, end: number, min: number, max: number) => void): void {
    alignedRuns(from, to, this.length, whole, (start, end, level, node) => visit(start, end, this.levels[level]!.min[node]!, this.levels[level]!.max[node]!));
  }

  /** The lowest and highest over entries from..to - 1, into `out`; [Infinity, -Infinity] for none. */
  range(from: number, to: number, out: ValueRange = [0, 0]): ValueRange {
    let lo = Infinity;
    let hi = -Infinity;
    let a = Math.max(0, from);
    let b = Math.min(this.length, to);
    for (let l = 0; l < this.levels.length && a < b; l++) {
      const { min, max } = this.levels[l]!;
      const top = l === this.levels.length - 1;
      // The entries of this level not whole blocks of the next (all of them at the top), from both ends.
      while (a < b && (top || a % BRANCHING !== 0)) {
        if (min[a]! < lo) lo = min[a]!;
        if (max[a]! > hi) hi = max[a]!;
        a++;
      }
      while (a < b && b % BRANCHING !== 0) {
        b--;
        if (min[b]! < lo) lo = min[b]!;
        if (max[b]! > hi) hi = max[b]!;
      }
      a /= BRANCHING;
      b /= BRANCHING;
    }
    out[0] = lo;
    out[1] = hi;
    return out;
  }
}

/**
 * Splits the indices from..to - 1 of a list of `length` into runs, left to right, and calls `visit(start, end,
 * level, node)` for each: a run is a node of a RangeIndex over the list (BRANCHING^level indices from a multiple of
 * that length, the index's entry `node` on `level`) where `whole(start, end)` accepts it, and a single index where
 * no node around it is accepted. Reading the nodes in order touches a few places of a long list, not all of it.
 */
export function alignedRuns(
  from: number,
  to: number,
  length: number,
  whole: (start: number, end: number) => boolean,
  visit: (start: number, end: number, level: number, node: number) => void,
): void {
  let top = 0;
  while (BRANCHING ** (top + 1) < length) top++;
  const descend = (level: number, node: number, size: number): void => {
    const start = node * size;
    const end = Math.min(start + size, length);
    if (end <= from || start >= to) return;
    if (start >= from && end <= to && (level === 0 || whole(start, end))) {
      visit(start, end, level, node);
      return;
    }
    const below = size / BRANCHING;
    const children = Math.min((node + 1) * BRANCHING, Math.ceil(end / below));
    if (level === 1) {
      // Single entries, in a loop of its own: a sparse curve is walked to its entries nearly everywhere.
      for (let i = Math.max(start, from); i < Math.min(end, to); i++) visit(i, i + 1, 0, i);
    } else {
      for (let child = node * BRANCHING; child < children; child++) descend(level - 1, child, below);
    }
  };
  const size = BRANCHING ** top;
  for (let node = 0; node * size < length; node++) descend(top, node, size);
}
