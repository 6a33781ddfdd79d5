import type { Box } from '../../editor/tools/PointerTool.js';
import { channelColour } from '../graph/drawGraph.js';
import type { DopeSheetRow, DopeSheetSession, RowKind } from '../../editor/DopeSheetSession.js';
import { tickStep } from '../../editor/GraphView.js';
import type { KeyColumns, SelectedColumns } from '../../editor/KeyColumns.js';
import { alignedRuns } from '../../editor/RangeIndex.js';
import { crispCanvas } from '../components/crispCanvas.js';

/** Half a diamond's diagonal, in CSS pixels: 11 pixels tall in a row of 20, as Blender proportions them. */
export const DIAMOND = 5.5;
/**
 * Diamonds filled this many to a path. Measured in headless Chromium's software rasteriser on 945 diamonds: 16 to 64
 * to a path fill in half the time of a fill each, 256 a third slower than 32 (a path's edges are sorted).
 */
const DIAMONDS_PER_PATH = 32;
/** Pixels between a bar's end and a diamond, so that the two stay apart without an outline round each diamond. */
const BAR_GAP = 2;
const HOLD_HEIGHT = 6;
const LINE_HEIGHT = 2;
const INDENT = 12;
const FONT = '12px system-ui, sans-serif';
const BOLD = '600 12px system-ui, sans-serif';

/** The graph editor's colours (drawGraph.ts), so the two editors of the dock look alike. */
const COLOURS = {
  background: '#1f2125',
  inRange: '#262a30',
  grid: '#30343b',
  list: '#25282d',
  line: '#3a3f46',
  text: '#dde1e6',
  muted: '#8c939c',
  key: '#e8eaed',
  selected: '#ffb347',
  hold: '#7a8089',
  selectedHold: '#c88a3e',
};

/** Each kind of row tinted over the background, so that the frame range still shows through. */
const ROW_TINT: Record<RowKind, string | null> = {
  summary: 'rgba(76, 154, 255, 0.13)',
  object: 'rgba(255, 255, 255, 0.06)',
  group: 'rgba(255, 255, 255, 0.03)',
  channel: null,
};


/** Diamonds, bars and lines of the rows on screen, collected so that each colour is filled in a few paths. */
interface Marks {
  keys: number[];
  selectedKeys: number[];
  holds: number[];
  selectedHolds: number[];
  lines: number[];
  selectedLines: number[];
}

/**
 * Draws the dope sheet: the rows on screen, each with a diamond per frame on which it has keys (white, or orange
 * when selected) and between two diamonds a bar where the value holds or a line where the curve is not a Bezier
 * (as Blender draws them); the channel names at the left, the frame ruler at the top, the scene's frame range.
 */
export function drawDopeSheet(canvas: HTMLCanvasElement, dopeSheet: DopeSheetSession): void {
  const { g, width, height } = crispCanvas(canvas);
  const v = dopeSheet.view;
  v.width = Math.max(1, width);
  v.height = Math.max(1, height);
  const rows = dopeSheet.rows();
  v.scrollTop = v.clampScroll(v.scrollTop, rows.length);
  // The window shown, for scripts and tests; set only when it changes (a new value restyles the page).
  const shown = [v.frameStart, v.frameEnd, v.scrollTop].join(',');
  if (canvas.dataset.view !== shown) canvas.dataset.view = shown;
  const [first, last] = v.visibleRows(rows.length);
  const { listWidth: left, headerHeight: top, rowHeight } = v;

  // Each pixel filled once: the names' column, the ruler, the keys' area outside and inside the scene's frame range.
  g.fillStyle = COLOURS.list;
  g.fillRect(0, 0, left, height);
  g.fillRect(left, 0, width - left, top);
  const { frameStart, frameEnd } = dopeSheet.session.scene.time;
  const rangeStart = Math.min(width, Math.max(left, v.x(frameStart)));
  const rangeEnd = Math.max(rangeStart, Math.min(width, v.x(frameEnd)));
  g.fillStyle = COLOURS.background;
  g.fillRect(left, top, rangeStart - left, height - top);
  g.fillRect(rangeEnd, top, width - rangeEnd, height - top);
  g.fillStyle = COLOURS.inRange;
  g.fillRect(rangeStart, top, rangeEnd - rangeStart, height - top);
  // The rows: a row scrolled partly under the ruler is hidden there.
  g.save();
  clipTo(g, 0, top, width, height - top);
  // Across the names and the keys at once.
  for (let r = first; r < last; r++) {
    const tint = ROW_TINT[rows[r]!.kind];
    if (tint === null) continue;
    g.fillStyle = tint;
    g.fillRect(0, v.rowTop(r), width, rowHeight - 1);
  }

  const ticks = frameTicks(dopeSheet, width);
  const grid = new Path2D();
  for (const f of ticks) {
    const x = Math.round(v.x(f)) + 0.5;
    grid.moveTo(x, top);
    grid.lineTo(x, height);
  }
  g.lineWidth = 1;
  g.strokeStyle = COLOURS.grid;
  g.stroke(grid);

  // Keys passing under the names' column are hidden there.
  g.save();
  clipTo(g, left, top, width - left, height - top);
  const marks: Marks = { keys: [], selectedKeys: [], holds: [], selectedHolds: [], lines: [], selectedLines: [] };
  const firstFrame = v.frameAt(left - DIAMOND);
  for (let r = first; r < last; r++) {
    const row = rows[r]!;
    collectMarks(marks, dopeSheet.columns(row), dopeSheet.selected(row), firstFrame, v.x.bind(v), v.frameAt.bind(v), Math.round(v.rowTop(r) + rowHeight / 2), width);
  }
  fillBars(g, marks.holds, HOLD_HEIGHT, COLOURS.hold);
  fillBars(g, marks.selectedHolds, HOLD_HEIGHT, COLOURS.selectedHold);
  fillBars(g, marks.lines, LINE_HEIGHT, COLOURS.hold);
  fillBars(g, marks.selectedLines, LINE_HEIGHT, COLOURS.selectedHold);
  fillDiamonds(g, marks.keys, DIAMOND, COLOURS.key);
  fillDiamonds(g, marks.selectedKeys, DIAMOND, COLOURS.selected);
  g.restore();

  if (rows.length === 1) {
    g.font = FONT;
    g.fillStyle = COLOURS.muted;
    g.textAlign = 'left';
    const hint = dopeSheet.onlySelected ? 'No keys on the selected objects (or turn off Only selected)' : 'No keys in the scene';
    g.fillText(hint, left + 12, top + rowHeight * 1.5 + 4);
  }

  drawChannelList(g, dopeSheet, rows, first, last, height);
  g.restore();
  drawRuler(g, dopeSheet, ticks, width);
}

function clipTo(g: CanvasRenderingContext2D, x: number, y: number, width: number, height: number): void {
  g.beginPath();
  g.rect(x, y, width, height);
  g.clip();
}

/**
 * The diamonds of one row on screen at height `y`, and the bars and lines between them that reach the screen. Keys
 * closer than a pixel make one diamond, and diamonds on neighbouring pixels one long one, so a row of a million
 * keys draws no more than its pixels show.
 */
function collectMarks(
  marks: Marks,
  columns: KeyColumns,
  selected: SelectedColumns,
  firstFrame: number,
  x: (frame: number) => number,
  frameAt: (x: number) => number,
  y: number,
  width: number,
): void {
  const at = (i: number) => x(columns.frame(i));
  // Columns within a pixel of the first of them make one diamond, at its pixel.
  let open: { x: number; from: number; to: number } | null = null;
  const close = () => {
    if (!open) return;
    const cx = Math.round(open.x);
    // A bar or line can only follow the last column of the diamond.
    const last = open.to - 1;
    const hold = columns.holdsAfter(last);
    if (hold || columns.nonBezierAfter(last)) {
      const all = selected.allSelectedAfter(columns, last);
      const list = hold ? (all ? marks.selectedHolds : marks.holds) : all ? marks.selectedLines : marks.lines;
      const to = Math.round(at(last + 1));
      if (to - cx > 2 * (DIAMOND + BAR_GAP)) list.push(cx + DIAMOND + BAR_GAP, to - DIAMOND - BAR_GAP, y);
    }
    const list = selected.anySelectedIn(open.from, open.to) ? marks.selectedKeys : marks.keys;
    // A diamond on the pixel next to the last one of its colour lengthens it.
    const end = list.length - 2;
    if (end >= 0 && list[end + 1] === y && list[end]! >= cx - 1) list[end] = cx;
    else list.push(cx, cx, y);
    open = null;
  };
  // From the column before the first on screen (a bar from it may reach onto the screen) to the first beyond it.
  const from = Math.max(0, columns.firstFrom(firstFrame) - 1);
  const to = Math.min(columns.length, columns.firstFrom(frameAt(width + DIAMOND)) + 1);
  alignedRuns(
    from,
    to,
    columns.length,
    (start, stop) => at(stop - 1) - at(start) < 1,
    (start, stop) => {
      if (open && at(stop - 1) < open.x + 1) open.to = stop;
      else {
        close();
        open = { x: at(start), from: start, to: stop };
      }
    },
  );
  close();
}

/** Bars from x0 to x1 centred on y, given as (x0, x1, y) triples, in one path. */
function fillBars(g: CanvasRenderingContext2D, bars: readonly number[], height: number, colour: string): void {
  if (bars.length === 0) return;
  g.fillStyle = colour;
  g.beginPath();
  for (let i = 0; i < bars.length; i += 3) g.rect(bars[i]!, bars[i + 2]! - height / 2, bars[i + 1]! - bars[i]!, height);
  g.fill();
}

/**
 * Diamonds of half-diagonal `size`, given as (x0, x1, y): centred on y, from a diamond's left corner at x0 - size to
 * its right corner at x1 + size, flat on top between x0 and x1 (the diamonds of neighbouring pixels merged),
 * DIAMONDS_PER_PATH to a path.
 */
function fillDiamonds(g: CanvasRenderingContext2D, diamonds: readonly number[], size: number, colour: string): void {
  if (diamonds.length === 0) return;
  g.fillStyle = colour;
  g.beginPath();
  for (let i = 0, n = 0; i < diamonds.length; i += 3) {
    const [x0, x1, y] = [diamonds[i]!, diamonds[i + 1]!, diamonds[i + 2]!];
    g.moveTo(x0, y - size);
    if (x1 > x0) g.lineTo(x1, y - size);
    g.lineTo(x1 + size, y);
    g.lineTo(x1, y + size);
    if (x1 > x0) g.lineTo(x0, y + size);
    g.lineTo(x0 - size, y);
    g.closePath();
    if (++n === DIAMONDS_PER_PATH) {
      g.fill();
      g.beginPath();
      n = 0;
    }
  }
  g.fill();
}

/** Where the names' column of a row stops toggling it (its triangle, with some room) and starts selecting its keys. */
export function disclosureEnd(row: DopeSheetRow): number {
  return nameX(row) + 16;
}

/** Where a row's triangle starts, indented by its depth. */
function nameX(row: DopeSheetRow): number {
  return 6 + row.depth * INDENT;
}

/** The names at the left: a triangle for a row that expands, its curve's colour for a channel. */
function drawChannelList(g: CanvasRenderingContext2D, dopeSheet: DopeSheetSession, rows: readonly DopeSheetRow[], first: number, last: number, height: number): void {
  const v = dopeSheet.view;
  const { listWidth: width, headerHeight: top, rowHeight } = v;
  g.textAlign = 'left';
  g.textBaseline = 'middle';
  const triangles = new Path2D();
  for (let r = first; r < last; r++) {
    const row = rows[r]!;
    const y = Math.round(v.rowTop(r) + rowHeight / 2);
    const x = nameX(row);
    if (row.children.length > 0) {
      if (dopeSheet.isExpanded(row)) {
        triangles.moveTo(x, y - 2);
        triangles.lineTo(x + 8, y - 2);
        triangles.lineTo(x + 4, y + 3);
      } else {
        triangles.moveTo(x + 2, y - 4);
        triangles.lineTo(x + 7, y);
        triangles.lineTo(x + 2, y + 4);
      }
      triangles.closePath();
    }
    g.font = row.kind === 'summary' || row.kind === 'object' ? BOLD : FONT;
    if (row.kind === 'channel') {
      // The colour of the graph editor's curve, as a mark before the name.
      g.fillStyle = channelColour(row.slot!);
      g.fillRect(x + 2, y - 5, 3, 10);
    }
    g.fillStyle = COLOURS.text;
    g.fillText(rowText(row), x + 13, y + 0.5, width - x - 18);
  }
  g.fillStyle = COLOURS.muted;
  g.fill(triangles);
  g.textBaseline = 'alphabetic';
  g.fillStyle = COLOURS.line;
  g.fillRect(width - 1, top, 1, height - top);
}

/** What a row's name says in the list: its own part of the label, its parents being above it. */
function rowText(row: DopeSheetRow): string {
  switch (row.kind) {
    case 'summary':
      return 'Summary';
    case 'object':
      return row.object!.name;
    case 'group':
      return row.property!.label;
    case 'channel':
      return row.slot!.label;
  }
}

/** Whole frames at a step that keeps their labels about 60 pixels apart, across the keys' area. */
function frameTicks(dopeSheet: DopeSheetSession, width: number): number[] {
  const v = dopeSheet.view;
  const step = Math.max(1, tickStep(v.framesPerPixel, 60));
  const ticks: number[] = [];
  for (let f = Math.ceil(v.frameAt(v.listWidth) / step) * step; f <= v.frameAt(width); f += step) ticks.push(f);
  return ticks;
}

/** The frame numbers along the top; a press there scrubs. */
function drawRuler(g: CanvasRenderingContext2D, dopeSheet: DopeSheetSession, ticks: readonly number[], width: number): void {
  const v = dopeSheet.view;
  const top = v.headerHeight;
  g.fillStyle = COLOURS.line;
  g.fillRect(0, top - 1, width, 1);
  g.font = '11px system-ui, sans-serif';
  g.textAlign = 'center';
  g.fillStyle = COLOURS.muted;
  for (const f of ticks) {
    const x = Math.round(v.x(f)) + 0.5;
    if (x < v.listWidth + 8) continue;
    g.fillText(String(f), x, top - 7);
  }
}

const overlayShown = new WeakMap<HTMLCanvasElement, string>();

/**
 * Draws what moves without the keys changing, on a transparent canvas over them: the current frame (its line, and
 * its number on the ruler) and the selection box. Playback and scrubbing redraw only this.
 */
export function drawDopeSheetOverlay(canvas: HTMLCanvasElement, dopeSheet: DopeSheetSession, box: Box | null): void {
  const { g, width, height } = crispCanvas(canvas);
  const v = dopeSheet.view;
  const frame = dopeSheet.session.frame;
  const x = Math.round(v.x(frame));
  const shown = `${width},${height},${canvas.width},${x},${frame},${box ? [box.x0, box.y0, box.x1, box.y1].join(',') : ''}`;
  // Left alone when nothing on it moved, as during a drag of keys: a canvas not drawn on is not composited again.
  if (overlayShown.get(canvas) === shown) return;
  overlayShown.set(canvas, shown);
  g.clearRect(0, 0, width, height);
  if (x >= v.listWidth && x <= width) {
    g.fillStyle = '#4c9aff';
    g.fillRect(x - 1, v.headerHeight, 2, height - v.headerHeight);
    const label = String(Math.round(frame * 100) / 100);
    g.font = '600 11px system-ui, sans-serif';
    const w = Math.max(22, g.measureText(label).width + 10);
    g.beginPath();
    g.roundRect(x - w / 2, 2, w, v.headerHeight - 4, 3);
    g.fill();
    g.fillStyle = '#ffffff';
    g.textAlign = 'center';
    g.fillText(label, x, v.headerHeight - 7);
  }
  if (box) {
    g.strokeStyle = '#4c9aff';
    g.lineWidth = 1;
    g.setLineDash([4, 3]);
    g.strokeRect(Math.min(box.x0, box.x1) + 0.5, Math.min(box.y0, box.y1) + 0.5, Math.abs(box.x1 - box.x0), Math.abs(box.y1 - box.y0));
    g.setLineDash([]);
  }
}
