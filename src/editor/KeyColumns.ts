import { type Channel, KEY_STRIDE, KeyField, interpolationAt } from '../core/Channel.js';

/** Numbers per column in KeyColumns' data: see its fields. */
const STRIDE = 5;
const FRAME = 0;
const KEYS = 1;
const SPANS = 2;
const HOLDS = 3;
const NON_BEZIER = 4;

/**
 * The keys of a dope sheet row by frame: one column (one diamond) per frame on which the row's channels have keys,
 * and, for the gap to the next column, what the channels' segments do there. A channel's columns come from its
 * keys; a row above channels (group, object, summary) merges its children's, so that nine keys on a frame draw as
 * one diamond. The gaps hold counts, not flags, so that a merged row can tell "all" from "some" (Blender's key
 * blocks). Which keys are selected is apart (SelectedColumns): selecting keys recounts only the rows drawn.
 */
export class KeyColumns {
  static readonly NONE = new KeyColumns([]);

  /** Per column, in frame order: frame, keys on it, and of the gap after it the segments spanning it, holding, not Bezier. */
  private constructor(private readonly data: readonly number[]) {}

  /** One column per key of the channel; read from its packed keys, without making key objects. */
  static ofChannel(channel: Channel): KeyColumns {
    const n = channel.keyCount;
    if (n === 0) return KeyColumns.NONE;
    const keys = channel.data;
    const data: number[] = new Array(n * STRIDE);
    for (let i = 0; i < n; i++) {
      const at = i * STRIDE;
      const last = i === n - 1;
      data[at + FRAME] = keys[i * KEY_STRIDE + KeyField.frame]!;
      data[at + KEYS] = 1;
      data[at + SPANS] = last ? 0 : 1;
      data[at + HOLDS] = !last && segmentHolds(keys, i) ? 1 : 0;
      data[at + NON_BEZIER] = !last && interpolationAt(keys, i) !== 'BEZIER' ? 1 : 0;
    }
    return new KeyColumns(data);
  }

  /** The columns of a row above `parts`: the union of their frames, their counts added up. */
  static merge(parts: readonly KeyColumns[]): KeyColumns {
    const filled = parts.filter((p) => p.length > 0);
    if (filled.length < 2) return filled[0] ?? KeyColumns.NONE;
    let frames = filled[0]!.frames();
    for (let p = 1; p < filled.length; p++) frames = unionOfSorted(frames, filled[p]!);
    const n = frames.length;
    const data: number[] = new Array<number>(n * STRIDE).fill(0);
    for (let j = 0; j < n; j++) data[j * STRIDE + FRAME] = frames[j]!;
    for (const part of filled) {
      // Both frame lists are sorted: walk them together. Each of the part's gaps covers the merged gaps between
      // the merged columns of its two ends.
      let j = 0;
      let previous = 0;
      for (let i = 0; i < part.length; i++) {
        const frame = part.frame(i);
        while (frames[j] !== frame) j++;
        data[j * STRIDE + KEYS] = data[j * STRIDE + KEYS]! + part.keys(i);
        if (i > 0 && part.spans(i - 1) > 0) {
          const from = (i - 1) * STRIDE;
          const [spans, holds, nonBezier] = [part.data[from + SPANS]!, part.data[from + HOLDS]!, part.data[from + NON_BEZIER]!];
          for (let at = previous * STRIDE; at < j * STRIDE; at += STRIDE) {
            data[at + SPANS] = data[at + SPANS]! + spans;
            data[at + HOLDS] = data[at + HOLDS]! + holds;
            data[at + NON_BEZIER] = data[at + NON_BEZIER]! + nonBezier;
          }
        }
        previous = j;
      }
    }
    return new KeyColumns(data);
  }

  get length(): number {
    return this.data.length / STRIDE;
  }

  frame(i: number): number {
    return this.data[i * STRIDE + FRAME]!;
  }

  /** How many keys are on column i's frame. */
  keys(i: number): number {
    return this.data[i * STRIDE + KEYS]!;
  }

  /** How many of the channels' segments span the gap after column i. */
  spans(i: number): number {
    return this.data[i * STRIDE + SPANS] ?? 0;
  }

  /** Whether the segments across the gap after column i all hold their value (the dope sheet draws a bar there). */
  holdsAfter(i: number): boolean {
    const spans = this.spans(i);
    return spans > 0 && this.data[i * STRIDE + HOLDS] === spans;
  }

  /** Whether the segments across the gap after column i are all other than Bezier (drawn as a line). */
  nonBezierAfter(i: number): boolean {
    const spans = this.spans(i);
    return spans > 0 && this.data[i * STRIDE + NON_BEZIER] === spans;
  }

  frames(): number[] {
    const frames: number[] = new Array(this.length);
    for (let i = 0; i < frames.length; i++) frames[i] = this.frame(i);
    return frames;
  }

  /** The index of the column on `frame`, or of the first after it (the column count when there is none). */
  firstFrom(frame: number): number {
    let lo = 0;
    let hi = this.length;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (this.frame(mid) < frame) lo = mid + 1;
      else hi = mid;
    }
    return lo;
  }

  /** The index of the column nearest `frame`, or -1 when there are none. */
  nearest(frame: number): number {
    if (this.length === 0) return -1;
    const i = this.firstFrom(frame);
    if (i === this.length) return i - 1;
    return i > 0 && frame - this.frame(i - 1) < this.frame(i) - frame ? i - 1 : i;
  }
}

/**
 * Of a row's columns, how many keys are selected on each, and how many of the segments across each gap have both
 * keys selected (a bar drawn selected), counted from the row's channels.
 */
export class SelectedColumns {
  static readonly NONE = new SelectedColumns([], []);

  /** Selected keys on the columns before each column (one more entry than columns): any selected in a run at once. */
  private readonly before: Float64Array;

  private constructor(
    private readonly selectedKeys: readonly number[],
    private readonly selectedSpans: readonly number[],
  ) {
    this.before = new Float64Array(selectedKeys.length + 1);
    for (let i = 0; i < selectedKeys.length; i++) this.before[i + 1] = this.before[i]! + selectedKeys[i]!;
  }

  static count(columns: KeyColumns, channels: readonly Channel[], selection: ReadonlySet<number>): SelectedColumns {
    if (selection.size === 0 || columns.length === 0) return SelectedColumns.NONE;
    const keys = new Array<number>(columns.length).fill(0);
    const spans = new Array<number>(columns.length).fill(0);
    for (const channel of channels) {
      let previous = -1;
      for (let i = 0; i < channel.keyCount; i++) {
        if (!selection.has(channel.keyId(i))) {
          previous = -1;
          continue;
        }
        const j = columns.firstFrom(channel.frame(i));
        keys[j] = keys[j]! + 1;
        if (previous >= 0) for (let m = previous; m < j; m++) spans[m] = spans[m]! + 1;
        previous = j;
      }
    }
    return new SelectedColumns(keys, spans);
  }

  /** How many keys on column i are selected. */
  selected(i: number): number {
    return this.selectedKeys[i] ?? 0;
  }

  /** Whether a key is selected on one of the columns from..to - 1. */
  anySelectedIn(from: number, to: number): boolean {
    const last = this.selectedKeys.length;
    return this.before[Math.min(to, last)]! > this.before[Math.min(from, last)]!;
  }

  /** Whether every segment across the gap after column i has both keys selected. */
  allSelectedAfter(columns: KeyColumns, i: number): boolean {
    return (this.selectedSpans[i] ?? 0) === columns.spans(i);
  }

  /** Whether any key is selected. */
  get any(): boolean {
    return this.selectedKeys.some((n) => n > 0);
  }
}

/**
 * Whether the segment from key i to key i + 1 holds its value: CONSTANT, or both keys on one value with nothing
 * between them that leaves it (a Bezier segment whose inner handles are level; linear and eased segments between
 * equal values are flat, since their overshoots scale with the change).
 */
function segmentHolds(data: Float64Array, i: number): boolean {
  const interpolation = interpolationAt(data, i);
  if (interpolation === 'CONSTANT') return true;
  const a = i * KEY_STRIDE;
  const b = a + KEY_STRIDE;
  if (data[a + KeyField.value] !== data[b + KeyField.value]) return false;
  return interpolation !== 'BEZIER' || (data[a + KeyField.outY] === 0 && data[b + KeyField.inY] === 0);
}

/** The sorted frames of `a` and `b` together, each once. */
function unionOfSorted(a: readonly number[], b: KeyColumns): number[] {
  const union: number[] = [];
  let i = 0;
  let j = 0;
  while (i < a.length || j < b.length) {
    const x = i < a.length ? a[i]! : Infinity;
    const y = j < b.length ? b.frame(j) : Infinity;
    union.push(Math.min(x, y));
    if (x <= y) i++;
    if (y <= x) j++;
  }
  return union;
}
