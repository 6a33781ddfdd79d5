import { endSlope } from '../../core/Evaluator.js';
import { easedSegmentValue } from '../../core/easing.js';
import type { ChannelSlot } from '../../core/kinds.js';
import { isEased } from '../../core/types.js';
import { type ControlPoints, bezierControlPoints } from '../../core/Segment.js';
import { crispCanvas } from '../components/crispCanvas.js';
import { type CurveRef, type GraphSession, screenValue } from '../../editor/GraphSession.js';
import { tickStep } from '../../editor/GraphView.js';
import { extrapolationChanges, keyMoves, segmentChanges } from '../../editor/MovingParts.js';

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
const controlPoints: ControlPoints = [0, 0, 0, 0];
/** Pixels between samples of a curve drawn point by point. */
const EASED_STEP = 2;

export interface Box {
  x0: number;
  y0: number;
  x1: number;
  y1: number;
}

/**
 * What a drawing shows: everything, or during a drag the parts that stay (drawn once, when the drag begins, with the
 * background and grid) or those that move (on a transparent canvas above, at every pointer move).
 */
export type GraphLayer = 'all' | 'still' | 'moving';

/**
 * Draws the graph editor's curves: the scene's frame range, grid and labels, each curve exactly from its Bezier
 * segments (the control points evaluation uses) with its extrapolation, keys and the handles of selected keys.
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
  // Key squares' corners on whole pixels (no antialiasing to do), drawn after all curves.
  const keys: number[] = [];
  const selectedKeys: number[] = [];
  const handles: number[] = [];
  const handleLines = new Path2D();
  const third = graph.thirds ? 1 / 3 : 1;
  for (const curve of curves) {
    const flags = layer === 'all' ? undefined : graph.moving?.get(curve.name);
    if (layer === 'moving' && !flags) continue;
    // Whether a part of this curve, moving in the drag or not, belongs in this drawing.
    const wanted = (moving: boolean) => !flags || moving === (layer === 'moving');
    const channel = curve.object.channels[curve.channel]!;
    const locked = curve.locked;
    const y = (value: number) => v.y(screenValue(curve, value));
    g.strokeStyle = channelColour(curve.object.slots[curve.channel]!);
    if (locked) g.globalAlpha = 0.45;
    // One CSS pixel: software rasterisers draw such hairlines many times faster than wider lines.
    g.lineWidth = 1;
    g.beginPath();
    const list = channel.keys;
    const first = list[0]!;
    const last = list[list.length - 1]!;
    // Whether the path's pen is at the start of the next segment, so that it can go on without a moveTo.
    let joined = false;
    const cycled = channel.cycles !== null;
    if (!cycled && wanted(!!flags && extrapolationChanges(flags, 'start'))) {
      g.moveTo(0, y(first.value - endSlope(channel, 'start') * (first.frame - v.frameAt(0))));
      g.lineTo(v.x(first.frame), y(first.value));
      joined = true;
    }
    for (let i = 0; i < list.length - 1; i++) {
      if (!wanted(!!flags && segmentChanges(flags, i))) {
        joined = false;
        continue;
      }
      const a = list[i]!;
      const b = list[i + 1]!;
      if (!joined) g.moveTo(v.x(a.frame), y(a.value));
      joined = true;
      if (a.interpolation === 'CONSTANT') {
        g.lineTo(v.x(b.frame), y(a.value));
        g.lineTo(v.x(b.frame), y(b.value));
      } else if (a.interpolation === 'LINEAR') {
        g.lineTo(v.x(b.frame), y(b.value));
      } else if (isEased(a.interpolation)) {
        // An easing equation: sampled every other pixel, which draws it exactly at the screen's resolution.
        const x0 = v.x(a.frame);
        const x1 = v.x(b.frame);
        // Only across the visible width: a segment may reach far past the view when zoomed in.
        const left = Math.max(x0, -EASED_STEP);
        const right = Math.min(x1, v.width + EASED_STEP);
        if (left > x0) g.lineTo(left, y(easedSegmentValue(a, b, v.frameAt(left))));
        for (let x = left + EASED_STEP; x < right; x += EASED_STEP) g.lineTo(x, y(easedSegmentValue(a, b, v.frameAt(x))));
        g.lineTo(x1, y(b.value));
      } else {
        const [x1, y1, x2, y2] = bezierControlPoints(a, b, controlPoints);
        g.bezierCurveTo(v.x(a.frame + x1), y(a.value + y1), v.x(a.frame + x2), y(a.value + y2), v.x(b.frame), y(b.value));
      }
    }
    if (!cycled && wanted(!!flags && extrapolationChanges(flags, 'end'))) {
      if (!joined) g.moveTo(v.x(last.frame), y(last.value));
      g.lineTo(width, y(last.value + endSlope(channel, 'end') * (v.frameAt(width) - last.frame)));
    }
    g.stroke();
    // A cyclic curve's repetitions beyond its keys, lighter: the keys of the first cycle are the ones edited.
    if (cycled && wanted(!!flags)) drawRepetitions(g, graph, curve, y, width);
    if (locked) {
      g.globalAlpha = 1;
      continue;
    }

    for (let i = 0; i < list.length; i++) {
      if (!wanted(!!flags && keyMoves(flags, i))) continue;
      const key = list[i]!;
      const kx = v.x(key.frame);
      const ky = y(key.value);
      if (!selection.has(key.id)) {
        keys.push(Math.round(kx) - HALF_KEY, Math.round(ky) - HALF_KEY);
        continue;
      }
      selectedKeys.push(Math.round(kx) - HALF_KEY, Math.round(ky) - HALF_KEY);
      const ix = v.x(key.frame + key.inTangent.x * third);
      const iy = y(key.value + key.inTangent.y * third);
      const ox = v.x(key.frame + key.outTangent.x * third);
      const oy = y(key.value + key.outTangent.y * third);
      handleLines.moveTo(ix, iy);
      handleLines.lineTo(kx, ky);
      handleLines.lineTo(ox, oy);
      handles.push(ix, iy, ox, oy);
    }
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
 * Key squares at the given corners, filled SQUARES_PER_PATH to a path: fewer calls than a fillRect each, and paths
 * small enough that a software rasteriser fills them fast (a path of thousands of shapes fills slower).
 */
function fillSquares(g: CanvasRenderingContext2D, corners: readonly number[], colour: string): void {
  g.fillStyle = colour;
  g.beginPath();
  for (let i = 0, n = 0; i < corners.length; i += 2) {
    g.rect(corners[i]!, corners[i + 1]!, KEY_SIZE, KEY_SIZE);
    if (++n === SQUARES_PER_PATH) {
      g.fill();
      g.beginPath();
      n = 0;
    }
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
  if (graph.normalised) {
    g.textAlign = 'right';
    g.fillText('normalised', width - 6, 14);
  }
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
