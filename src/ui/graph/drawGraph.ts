import type { Box } from '../../editor/tools/PointerTool.js';
import { KEY_STRIDE, KeyField } from '../../core/Channel.js';
import { endSlope } from '../../core/Evaluator.js';
import type { ChannelSlot } from '../../core/kinds.js';
import type { ValueRange } from '../../core/Segment.js';
import { type CurveMapping, forEachKeyColumn, selectedKeyRanges, traceCurve } from '../../editor/curveDrawing.js';
import { crispCanvas } from '../components/crispCanvas.js';
import { type CurveRef, type GraphSession, screenValue } from '../../editor/GraphSession.js';
import { tickStep } from '../../editor/GraphView.js';
import { extrapolationChanges, keyMoves, segmentChanges } from '../../editor/MovingParts.js';
import { speedPieces } from '../../editor/speedCurves.js';

/** Curve colours by component, as Blender's: X and R red, Y and G green, Z and B blue. */
const COMPONENT_COLOURS: Readonly<Record<string, string>> = { X: '#e5534b', R: '#e5534b', Y: '#57ab5a', G: '#57ab5a', Z: '#539bf5', B: '#539bf5' };
/** A quaternion's W and the properties of one component (Focal Length, Intensity). */
const OTHER_COLOUR = '#c69026';

/** The colour of a channel's curve, and of its mark in the lists. */
export function channelColour(slot: ChannelSlot): string {
  return COMPONENT_COLOURS[slot.property.components[slot.component]!] ?? OTHER_COLOUR;
}
const KEY_SIZE = 7;
const HALF_KEY = 3;
const HANDLE_RADIUS = 4;
/** Measured in headless Chromium's software rasteriser: 256 squares a path fill about 10% faster than 64 or 512. */
const SQUARES_PER_PATH = 256;
const LEFT_MARGIN = 44;
/** Marks at most this many pixels apart are filled as one band (see fillSquares). */
const BAND_STEP = 2;
/** Pixels between samples of a cyclic curve's repetitions, drawn point by point from the Evaluator. */
const EASED_STEP = 2;
/** Pixels between samples of a speed curve. */
const SPEED_STEP = 2;
/**
 * Pixels beyond the canvas at which speeds are cut: a speed without bound (CIRC's vertical ends) would otherwise
 * give coordinates the rasteriser handles badly.
 */
const SPEED_OVERSHOOT = 10_000;


/**
 * What a drawing shows: everything, or during a drag the parts that stay (drawn once, when the drag begins, with the
 * background and grid) or those that move (on a transparent canvas above, at every pointer move).
 */
export type GraphLayer = 'all' | 'still' | 'moving';

/**
 * Draws the graph editor's curves: the scene's frame range, grid and labels, each curve exactly from its Bezier
 * segments (the control points evaluation uses) with its extrapolation, keys and the handles of selected keys; in the
 * speed view each curve's speed instead, without keys or handles.
 */
export function drawGraph(canvas: HTMLCanvasElement, graph: GraphSession, curves: readonly CurveRef[], layer: GraphLayer = 'all'): void {
  const { g, width, height } = crispCanvas(canvas);
  const v = graph.view;
  v.width = Math.max(1, width);
  v.height = Math.max(1, height);
  if (layer === 'moving') {
    g.clearRect(0, 0, width, height);
  } else {
    // The window shown, for scripts and tests that need to find a key on screen.
    // Set only when it changes: a new attribute value makes the browser recalculate styles on the next frame.
    const shown = [v.frameStart, v.frameEnd, v.valueMin, v.valueMax].join(',');
    if (canvas.dataset.view !== shown) canvas.dataset.view = shown;
    g.fillStyle = '#1f2125';
    g.fillRect(0, 0, width, height);
    const { frameStart, frameEnd } = graph.session.scene.time;
    g.fillStyle = '#262a30';
    g.fillRect(v.x(frameStart), 0, v.x(frameEnd) - v.x(frameStart), height);
    drawGrid(g, graph, width, height);
  }

  const selection = graph.selection;
  // Key marks' corners on whole pixels (no antialiasing to do), drawn after all curves: (x, y, height) each.
  const keys: number[] = [];
  const selectedKeys: number[] = [];
  const handles: number[] = [];
  const handleLines = new Path2D();
  const third = graph.thirds ? 1 / 3 : 1;
  const range: ValueRange = [0, 0];
  for (const curve of curves) {
    const flags = layer === 'all' ? undefined : graph.moving?.get(curve.name);
    if (layer === 'moving' && !flags) continue;
    // Whether a part of this curve, moving in the drag or not, belongs in this drawing.
    const wanted = (moving: boolean) => !flags || moving === (layer === 'moving');
    const channel = curve.object.channels[curve.channel]!;
    const locked = curve.locked;
    const map: CurveMapping = { x: (frame) => v.x(frame), frameAt: (x) => v.frameAt(x), y: (value) => v.y(screenValue(curve, value)), width };
    const y = map.y;
    g.strokeStyle = channelColour(curve.object.slots[curve.channel]!);
    if (locked) g.globalAlpha = 0.45;
    // One CSS pixel: software rasterisers draw such hairlines many times faster than wider lines.
    g.lineWidth = 1;
    if (graph.speed) {
      drawSpeed(g, graph, curve, width, height);
      g.globalAlpha = 1;
      continue;
    }
    g.beginPath();
    const data = channel.data;
    const n = channel.keyCount;
    const value = (i: number) => data[i * KEY_STRIDE + KeyField.value]!;
    const cycled = channel.cycles !== null;
    if (!cycled && wanted(!!flags && extrapolationChanges(flags, 'start'))) {
      g.moveTo(0, y(value(0) - endSlope(channel, 'start') * (channel.frame(0) - v.frameAt(0))));
      g.lineTo(v.x(channel.frame(0)), y(value(0)));
    }
    traceCurve(g, channel, map, flags && ((i) => wanted(segmentChanges(flags, i))));
    if (!cycled && wanted(!!flags && extrapolationChanges(flags, 'end'))) {
      g.moveTo(v.x(channel.frame(n - 1)), y(value(n - 1)));
      g.lineTo(width, y(value(n - 1) + endSlope(channel, 'end') * (v.frameAt(width) - channel.frame(n - 1))));
    }
    g.stroke();
    // A cyclic curve's repetitions beyond its keys, lighter: the keys of the first cycle are the ones edited.
    if (cycled && wanted(!!flags)) drawRepetitions(g, graph, curve, y, width);
    if (locked) {
      g.globalAlpha = 1;
      continue;
    }

    // One mark per pixel column: a key's square, or where keys are closer than a pixel, the squares of all of them
    // at once, from the lowest to the highest; the selected ones over them.
    const selected = selectedKeyRanges(channel, selection, graph.keys.selectionVersion);
    const mark = (list: number[], column: number, low: number, high: number) => {
      const a = Math.round(y(low));
      const b = low === high ? a : Math.round(y(high));
      list.push(column - HALF_KEY, Math.min(a, b) - HALF_KEY, Math.abs(a - b) + KEY_SIZE);
    };
    forEachKeyColumn(
      channel,
      map,
      HANDLE_RADIUS + KEY_SIZE,
      (column, from, to, low, high) => {
        if (to - from > 1) {
          mark(keys, column, low, high);
          const [lowest, highest] = selected?.range(from, to, range) ?? [Infinity, -Infinity];
          if (lowest <= highest) mark(selectedKeys, column, lowest, highest);
          return;
        }
        const at = from * KEY_STRIDE;
        const [frame, keyValue] = [data[at + KeyField.frame]!, data[at + KeyField.value]!];
        if (!selection.has(data[at + KeyField.id]!)) {
          mark(keys, column, keyValue, keyValue);
          return;
        }
        mark(selectedKeys, column, keyValue, keyValue);
        // Its handles, when it has a pixel column of its own.
        const kx = v.x(frame);
        const ky = y(keyValue);
        const ix = v.x(frame + data[at + KeyField.inX]! * third);
        const iy = y(keyValue + data[at + KeyField.inY]! * third);
        const ox = v.x(frame + data[at + KeyField.outX]! * third);
        const oy = y(keyValue + data[at + KeyField.outY]! * third);
        handleLines.moveTo(ix, iy);
        handleLines.lineTo(kx, ky);
        handleLines.lineTo(ox, oy);
        handles.push(ix, iy, ox, oy);
      },
      flags && ((i) => wanted(keyMoves(flags, i))),
    );
  }
  g.strokeStyle = '#c9cdd2';
  g.lineWidth = 1;
  g.stroke(handleLines);
  fillDots(g, handles, '#c9cdd2');
  fillSquares(g, keys, '#e8eaed');
  fillSquares(g, selectedKeys, '#ffb347');
}

/** The corners of a handle's dot: an octagon, within a third of a pixel of a circle of HANDLE_RADIUS. */
const DOT = Array.from({ length: 8 }, (_, i) => {
  const angle = ((i + 0.5) * Math.PI) / 4;
  return [Math.cos(angle) * HANDLE_RADIUS, Math.sin(angle) * HANDLE_RADIUS] as const;
});

/**
 * Handle dots at the given centres, 16 to a path. Measured in headless Chromium's software rasteriser, 2,000 such
 * octagons fill in less than half the time of as many arcs, and more to a path fill slower (edges are sorted).
 */
function fillDots(g: CanvasRenderingContext2D, centres: readonly number[], colour: string): void {
  g.fillStyle = colour;
  g.beginPath();
  for (let i = 0, n = 0; i < centres.length; i += 2) {
    const x = centres[i]!;
    const y = centres[i + 1]!;
    g.moveTo(x + DOT[0]![0], y + DOT[0]![1]);
    for (let j = 1; j < DOT.length; j++) g.lineTo(x + DOT[j]![0], y + DOT[j]![1]);
    g.closePath();
    if (++n === 16) {
      g.fill();
      g.beginPath();
      n = 0;
    }
  }
  g.fill();
}

/**
 * Key marks KEY_SIZE wide, given as (x, y, height) of their top left corners, left to right per curve. A mark on its
 * own is a square (or a taller mark where keys closer than a pixel were gathered); marks on neighbouring pixels, as
 * dense keys make them, are filled as one band through their tops and bottoms instead of squares overlapping seven
 * times over, which a software rasteriser fills several times faster. SQUARES_PER_PATH marks to a path: fewer
 * calls than a fill each, and paths small enough to fill fast (a path of thousands of shapes fills slower).
 */
function fillSquares(g: CanvasRenderingContext2D, marks: readonly number[], colour: string): void {
  g.fillStyle = colour;
  g.beginPath();
  let n = 0;
  for (let i = 0; i < marks.length; ) {
    // The marks i..j - 1 stand on neighbouring pixels.
    let j = i + 3;
    while (j < marks.length && marks[j]! - marks[j - 3]! >= 0 && marks[j]! - marks[j - 3]! <= BAND_STEP) j += 3;
    if (j === i + 3) {
      g.rect(marks[i]!, marks[i + 1]!, KEY_SIZE, marks[i + 2]!);
    } else {
      g.moveTo(marks[i]!, marks[i + 1]!);
      for (let k = i; k < j; k += 3) g.lineTo(marks[k]! + HALF_KEY + 0.5, marks[k + 1]!);
      g.lineTo(marks[j - 3]! + KEY_SIZE, marks[j - 2]!);
      g.lineTo(marks[j - 3]! + KEY_SIZE, marks[j - 2]! + marks[j - 1]!);
      for (let k = j - 3; k >= i; k -= 3) g.lineTo(marks[k]! + HALF_KEY + 0.5, marks[k + 1]! + marks[k + 2]!);
      g.lineTo(marks[i]!, marks[i + 1]! + marks[i + 2]!);
      g.closePath();
    }
    n += (j - i) / 3;
    if (n >= SQUARES_PER_PATH) {
      g.fill();
      g.beginPath();
      n = 0;
    }
    i = j;
  }
  g.fill();
}

const overlayShown = new WeakMap<HTMLCanvasElement, string>();

/** Empties the canvas the moving parts of a drag were drawn on, once the drag has ended. */
export function clearLayer(canvas: HTMLCanvasElement): void {
  const { g, width, height } = crispCanvas(canvas);
  g.clearRect(0, 0, width, height);
}

/**
 * Draws what moves without the curves changing, on a transparent canvas over them: the current frame (with a grip
 * at the top to drag it) and the selection box. Playback and scrubbing redraw only this.
 */
export function drawOverlay(canvas: HTMLCanvasElement, graph: GraphSession, box: Box | null): void {
  const { g, width, height } = crispCanvas(canvas);
  const x = Math.round(graph.view.x(graph.session.frame));
  // Left alone when nothing on it moved, as during a key drag: a canvas not drawn on is not composited again.
  const shown = `${width},${height},${canvas.width},${x},${box ? [box.x0, box.y0, box.x1, box.y1].join(',') : ''}`;
  if (overlayShown.get(canvas) === shown) return;
  overlayShown.set(canvas, shown);
  g.clearRect(0, 0, width, height);
  g.fillStyle = '#4c9aff';
  g.fillRect(x - 1, 0, 2, height);
  g.fillRect(x - 5, 0, 10, 8);
  if (box) {
    g.strokeStyle = '#4c9aff';
    g.setLineDash([4, 3]);
    g.strokeRect(Math.min(box.x0, box.x1), Math.min(box.y0, box.y1), Math.abs(box.x1 - box.x0), Math.abs(box.y1 - box.y0));
    g.setLineDash([]);
  }
}

/**
 * The multiples of `step` from `from` to `to`, counted by index (adding a step to a large number may not change it)
 * and at most one per pixel of `pixels`, however the view is zoomed.
 */
function gridLines(from: number, to: number, step: number, pixels: number): number[] {
  const lines: number[] = [];
  for (let i = Math.ceil(from / step); i * step <= to && lines.length <= pixels; i++) lines.push(i * step);
  return lines;
}

/** Grid lines and labels: frames along the bottom, values at the left, at steps that suit the zoom. */
function drawGrid(g: CanvasRenderingContext2D, graph: GraphSession, width: number, height: number): void {
  const v = graph.view;
  const frameStep = Math.max(1, tickStep(v.scale.frames, 60));
  const valueStep = tickStep(v.scale.values, 36);
  const frames: number[] = [];
  const values: number[] = [];
  frames.push(...gridLines(v.frameStart, v.frameEnd, frameStep, width));
  values.push(...gridLines(v.valueMin, v.valueMax, valueStep, height));
  const grid = new Path2D();
  for (const f of frames) {
    const x = Math.round(v.x(f)) + 0.5;
    grid.moveTo(x, 0);
    grid.lineTo(x, height);
  }
  for (const value of values) {
    const y = Math.round(v.y(value)) + 0.5;
    grid.moveTo(LEFT_MARGIN, y);
    grid.lineTo(width, y);
  }
  g.lineWidth = 1;
  g.strokeStyle = '#30343b';
  g.stroke(grid);

  g.font = '11px system-ui, sans-serif';
  g.fillStyle = '#8c939c';
  g.textAlign = 'center';
  for (const f of frames) g.fillText(String(Math.round(f * 1000) / 1000), Math.round(v.x(f)) + 0.5, height - 4);
  g.textAlign = 'left';
  for (const value of values) g.fillText(String(Math.round(value * 1e4) / 1e4), 4, Math.round(v.y(value)) + 4.5);
  if (graph.normalised || graph.speed) {
    g.textAlign = 'right';
    g.fillText(graph.speed ? 'speed (per second)' : 'normalised', width - 6, 14);
  }
}

/**
 * A curve's speed across the canvas, value per second, from the Evaluator's slopes (speedCurves), each unbroken
 * piece a line of its own. As with the values, a cyclic curve's repetitions beyond its keys are drawn lighter.
 */
function drawSpeed(g: CanvasRenderingContext2D, graph: GraphSession, curve: CurveRef, width: number, height: number): void {
  const v = graph.view;
  const channel = curve.object.channels[curve.channel]!;
  const fps = graph.session.scene.time.framesPerSecond;
  const columns = Math.ceil(width / SPEED_STEP);
  const pieces = speedPieces(graph.session.evaluator, curve, fps, v.frameAt(0), v.frameAt(width), v.scale.frames * SPEED_STEP, columns);
  const y = (speed: number) => Math.min(Math.max(v.y(speed), -SPEED_OVERSHOOT), height + SPEED_OVERSHOOT);
  const [first, last] = [channel.frame(0), channel.frame(channel.keyCount - 1)];
  const own = new Path2D();
  const repeated = new Path2D();
  for (const { points } of pieces) {
    // Pieces end at the keys: a piece is the keys' own or a repetition's as a whole.
    const middle = (points[0]! + points[points.length - 2]!) / 2;
    const path = channel.cycles !== null && (middle < first || middle > last) ? repeated : own;
    path.moveTo(v.x(points[0]!), y(points[1]!));
    for (let i = 2; i < points.length; i += 2) path.lineTo(v.x(points[i]!), y(points[i + 1]!));
  }
  g.stroke(own);
  const alpha = g.globalAlpha;
  g.globalAlpha = alpha * 0.45;
  g.stroke(repeated);
  g.globalAlpha = alpha;
}

/** The curve beyond its keys as its cycles make it, sampled from the Evaluator, faded. */
function drawRepetitions(
  g: CanvasRenderingContext2D,
  graph: GraphSession,
  curve: CurveRef,
  y: (value: number) => number,
  width: number,
): void {
  const v = graph.view;
  const channel = curve.object.channels[curve.channel]!;
  const first = v.x(channel.frame(0));
  const last = v.x(channel.frame(channel.keyCount - 1));
  const value = (x: number) => y(graph.session.evaluator.evaluateChannel(curve.object.id, curve.channel, v.frameAt(x)));
  const alpha = g.globalAlpha;
  g.globalAlpha = alpha * 0.45;
  g.beginPath();
  for (const [from, to] of [
    [0, Math.min(first, width)],
    [Math.max(last, 0), width],
  ] as const) {
    if (to <= from) continue;
    g.moveTo(from, value(from));
    for (let x = from + EASED_STEP; x < to; x += EASED_STEP) g.lineTo(x, value(x));
    g.lineTo(to, value(to));
  }
  g.stroke();
  g.globalAlpha = alpha;
}
