import { type Channel, KEY_STRIDE, KeyField, interpolationAt } from '../core/Channel.js';
import { type ControlPoints, SEGMENT_STRIDE, type ValueRange, compileSegment, evaluateEased, segmentControlPoints, segmentValueRange } from '../core/Segment.js';
import { RangeIndex } from './RangeIndex.js';

/**
 * How the graph editor draws a curve with the work the pixels can show, however many keys it has: only the keys in
 * view, and where keys are closer than a pixel, one vertical stroke per pixel column spanning exactly the values the
 * curve takes there (from a RangeIndex of its segments), and one mark per pixel column for the keys on it. A
 * channel is immutable, so its indexes are made once, when it is first drawn, and dropped with it.
 */

/** What a curve is traced with: a Canvas 2D context, or a recorder in tests. */
export interface Pen {
  moveTo(x: number, y: number): void;
  lineTo(x: number, y: number): void;
  bezierCurveTo(x1: number, y1: number, x2: number, y2: number, x: number, y: number): void;
}

/** Where a curve's frames and values fall on the canvas (an increasing x), and how wide the canvas is. */
export interface CurveMapping {
  x(frame: number): number;
  frameAt(x: number): number;
  y(value: number): number;
  readonly width: number;
}

/** Pixels between samples of an easing equation drawn point by point: at the screen's resolution. */
const EASED_STEP = 2;

const segmentIndexes = new WeakMap<Channel, RangeIndex>();
const keyIndexes = new WeakMap<Channel, RangeIndex>();
const selectedIndexes = new WeakMap<Channel, { selection: ReadonlySet<number>; version: number; index: RangeIndex | null }>();

/** The values each segment of the channel passes through (entry i: from key i to key i + 1). */
export function segmentRanges(channel: Channel): RangeIndex {
  let index = segmentIndexes.get(channel);
  if (!index) {
    const n = Math.max(0, channel.keyCount - 1);
    const min = new Float64Array(n);
    const max = new Float64Array(n);
    const range: ValueRange = [0, 0];
    for (let i = 0; i < n; i++) {
      segmentValueRange(channel.data, i, range);
      min[i] = range[0];
      max[i] = range[1];
    }
    index = new RangeIndex(min, max);
    segmentIndexes.set(channel, index);
  }
  return index;
}

/** The values of the channel's keys. */
export function keyValueRanges(channel: Channel): RangeIndex {
  let index = keyIndexes.get(channel);
  if (!index) {
    const values = new Float64Array(channel.keyCount);
    for (let i = 0; i < values.length; i++) values[i] = channel.data[i * KEY_STRIDE + KeyField.value]!;
    index = new RangeIndex(values, values);
    keyIndexes.set(channel, index);
  }
  return index;
}

/**
 * The values of the channel's selected keys (an unselected key is an empty range), or null when none is selected.
 * Kept until the selection changes, which `version` counts.
 */
export function selectedKeyRanges(channel: Channel, selection: ReadonlySet<number>, version: number): RangeIndex | null {
  const cached = selectedIndexes.get(channel);
  if (cached && cached.selection === selection && cached.version === version) return cached.index;
  let index: RangeIndex | null = null;
  if (selection.size > 0) {
    const n = channel.keyCount;
    const min = new Float64Array(n).fill(Infinity);
    const max = new Float64Array(n).fill(-Infinity);
    let any = false;
    for (let i = 0; i < n; i++) {
      if (!selection.has(channel.keyId(i))) continue;
      min[i] = max[i] = channel.data[i * KEY_STRIDE + KeyField.value]!;
      any = true;
    }
    if (any) index = new RangeIndex(min, max);
  }
  selectedIndexes.set(channel, { selection, version, index });
  return index;
}

/** The first index in from..to (to if none) whose key is at or right of `x` on the canvas. */
function firstAtOrRight(channel: Channel, map: CurveMapping, x: number, from: number, to: number): number {
  let lo = from;
  let hi = to;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (map.x(channel.frame(mid)) < x) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

const SEGMENT = new Float64Array(SEGMENT_STRIDE);
const CONTROL_POINTS: ControlPoints = [0, 0, 0, 0];

/**
 * Traces the channel's curve between its keys, as far as it reaches into view: each segment wider than a pixel
 * exactly (a Bezier as the control points evaluation uses, an easing sampled every EASED_STEP pixels), and keys
 * within a pixel of the first of them as one stroke up and down through the values their segments take. `wanted`
 * leaves segments out (a drag draws the moving ones apart from the others); the pen lifts over them.
 */
export function traceCurve(pen: Pen, channel: Channel, map: CurveMapping, wanted?: (segment: number) => boolean): void {
  const n = channel.keyCount;
  if (n < 2) return;
  const data = channel.data;
  const value = (i: number) => data[i * KEY_STRIDE + KeyField.value]!;
  const x = (i: number) => map.x(data[i * KEY_STRIDE + KeyField.frame]!);
  // From the last key at or left of the canvas's left edge to the first at or right of its right edge.
  const first = Math.max(0, firstAtOrRight(channel, map, 0, 0, n) - 1);
  const last = Math.max(first + 1, Math.min(n - 1, firstAtOrRight(channel, map, map.width, first, n)));
  let down = false;
  // The height a stroke left the pen at, and the key it has yet to go to (the stroke's last), if it has.
  let penY: number | null = null;
  let behind: number | null = null;
  // Keys within a pixel of the first of them, gathered into one stroke at its x.
  let stroke: { x: number; start: number; end: number; min: number; max: number } | null = null;
  // Puts the pen on key i: the stroke before ended at it, or the segment before did, or the pen is lifted.
  const penAt = (i: number) => {
    if (behind !== null) pen.lineTo(x(i), map.y(value(i)));
    else if (!down) pen.moveTo(x(i), map.y(value(i)));
    behind = null;
    down = true;
  };
  const finishStroke = () => {
    if (!stroke) return;
    // From the stroke before (or the start key) to the nearer of the two ends first; from one stroke to the next
    // the line passes through values the curve takes between them, so it needs no stop at the keys.
    if (behind === null) {
      penAt(stroke.start);
      penY = map.y(value(stroke.start));
    }
    const [low, high] = [map.y(stroke.min), map.y(stroke.max)];
    const [near, far] = Math.abs(penY! - low) < Math.abs(penY! - high) ? [low, high] : [high, low];
    pen.lineTo(stroke.x, near);
    pen.lineTo(stroke.x, far);
    penY = far;
    behind = stroke.end;
    stroke = null;
  };
  const narrow = (start: number, end: number) => x(end) - x(start) < 1;
  const whole = wanted ? (start: number, end: number) => narrow(start, end) && alike(start, end, wanted) : narrow;
  // Runs come in order: each starts where the one before ended, whose x is known.
  let endX = x(first);
  segmentRanges(channel).runs(first, last, whole, (start, end, min, max) => {
    const startX = endX;
    endX = x(end);
    if (wanted && !wanted(start)) {
      finishStroke();
      if (behind !== null) penAt(behind);
      down = false;
    } else if (end === start + 1 && endX - startX >= 1) {
      finishStroke();
      penAt(start);
      traceSegment(pen, channel, map, start, startX, endX);
    } else if (stroke && endX < stroke.x + 1) {
      stroke.end = end;
      stroke.min = Math.min(stroke.min, min);
      stroke.max = Math.max(stroke.max, max);
    } else {
      finishStroke();
      stroke = { x: startX, start, end, min, max };
    }
  });
  finishStroke();
  if (behind !== null) penAt(behind);
}

/** Whether `test` gives one answer for every index from start to end - 1. */
function alike(start: number, end: number, test: (i: number) => boolean): boolean {
  const first = test(start);
  for (let i = start + 1; i < end; i++) if (test(i) !== first) return false;
  return true;
}

/** One segment, the pen at its start key; its keys are at x0 and x1 on the canvas. */
function traceSegment(pen: Pen, channel: Channel, map: CurveMapping, i: number, x0: number, x1: number): void {
  const data = channel.data;
  const a = i * KEY_STRIDE;
  const b = a + KEY_STRIDE;
  const fa = data[a + KeyField.frame]!;
  const [va, vb] = [data[a + KeyField.value]!, data[b + KeyField.value]!];
  // Read from the key's kind, not compiled: most segments are Bezier, and a redraw draws thousands.
  const interpolation = interpolationAt(data, i);
  if (interpolation === 'CONSTANT') {
    pen.lineTo(x1, map.y(va));
    pen.lineTo(x1, map.y(vb));
  } else if (interpolation === 'LINEAR') {
    pen.lineTo(x1, map.y(vb));
  } else if (interpolation !== 'BEZIER') {
    // An easing equation. Only across the visible width: a segment may reach far past the view when zoomed in.
    const left = Math.max(x0, -EASED_STEP);
    const right = Math.min(x1, map.width + EASED_STEP);
    compileSegment(data, i, SEGMENT, 0);
    const at = (x: number) => map.y(evaluateEased(SEGMENT, 0, map.frameAt(x) - fa));
    if (left > x0) pen.lineTo(left, at(left));
    for (let x = left + EASED_STEP; x < right; x += EASED_STEP) pen.lineTo(x, at(x));
    pen.lineTo(x1, map.y(vb));
  } else {
    const [cx1, cy1, cx2, cy2] = segmentControlPoints(data, i, CONTROL_POINTS);
    pen.bezierCurveTo(map.x(fa + cx1), map.y(va + cy1), map.x(fa + cx2), map.y(va + cy2), x1, map.y(vb));
  }
}

/**
 * The keys in view (their centres within `margin` pixels of the canvas, and the nearest key beyond on either
 * side), gathered by pixel: `visit(column, from, to,
 * min, max)` for the keys from..to - 1, left to right, with the lowest and highest of their values. A key on its own
 * has the column its centre rounds to; keys within a pixel of the first of them are gathered into its column.
 * `wanted` leaves out the keys it refuses and never gathers them with others.
 */
export function forEachKeyColumn(
  channel: Channel,
  map: CurveMapping,
  margin: number,
  visit: (column: number, from: number, to: number, min: number, max: number) => void,
  wanted?: (key: number) => boolean,
): void {
  const n = channel.keyCount;
  const x = (i: number) => map.x(channel.frame(i));
  // One key more on each side: a selected key just out of view still shows the handles that reach into it.
  const first = Math.max(0, firstAtOrRight(channel, map, -margin, 0, n) - 1);
  const end = Math.min(n, firstAtOrRight(channel, map, map.width + margin, first, n) + 1);
  let open: { x: number; from: number; to: number; min: number; max: number } | null = null;
  const close = () => {
    if (open) visit(Math.round(open.x), open.from, open.to, open.min, open.max);
    open = null;
  };
  const narrow = (start: number, stop: number) => x(stop - 1) - x(start) < 1;
  const whole = wanted ? (start: number, stop: number) => narrow(start, stop) && alike(start, stop, wanted) : narrow;
  keyValueRanges(channel).runs(first, end, whole, (start, stop, min, max) => {
    if (wanted && !wanted(start)) {
      close();
      return;
    }
    const at = x(start);
    if (open && (stop === start + 1 ? at : x(stop - 1)) < open.x + 1) {
      open.to = stop;
      open.min = Math.min(open.min, min);
      open.max = Math.max(open.max, max);
    } else {
      close();
      open = { x: at, from: start, to: stop, min, max };
    }
  });
  close();
}
