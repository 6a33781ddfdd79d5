import type { GraphDrag, GraphSession, Hit } from '../GraphSession.js';
import type { Point, ToolPointer } from './PointerTool.js';
import { PressTool } from './PressTool.js';

/** Pixels either side of the current frame line where a press grabs it. */
const FRAME_LINE_GRIP = 5;

/** What the graph editor's canvas is told beside the session: that it should draw again, and where to open its menu. */
export interface GraphToolHooks {
  /** The view changed (a pan), or only what the overlay shows (the box). */
  changed(what: 'view' | 'overlay'): void;
  /** The right button was released over the canvas: the keys' context menu opens there. */
  contextMenu(at: Point): void;
}

/**
 * The graph editor's pointer, as Blender's: a press on a key selects it and, once the pointer moves, drags the
 * selected keys (Shift keeps the drag to the axis it moves further along); a press on a handle drags it; Shift+click
 * toggles a key; Ctrl+click in empty space inserts a key; a press in empty space boxes (Shift adds, Ctrl removes);
 * the current frame line scrubs; the middle button or Alt pans; the right button selects the key under it and
 * opens the menu on release.
 */
export class GraphTool extends PressTool<Hit, GraphDrag> {
  private menuPending = false;

  constructor(
    private readonly graph: GraphSession,
    private readonly hooks: GraphToolHooks,
  ) {
    super();
  }

  protected changed(what: 'view' | 'overlay'): void {
    this.hooks.changed(what);
  }

  down(e: ToolPointer): void {
    if (this.mode !== 'idle') return;
    const graph = this.graph;
    const v = graph.view;
    this.pressed(e);
    if (e.button === 1 || (e.button === 0 && e.altKey)) {
      this.mode = 'panning';
      return;
    }
    if (e.button === 2) {
      const hit = graph.hitTest(e.x, e.y);
      if (hit?.kind === 'key' && !graph.selection.has(hit.key.id)) graph.select([hit.key.id], 'replace');
      // The menu opens at the release: the press would close at once a menu that opened with it.
      this.menuPending = true;
      return;
    }
    if (e.button !== 0) return;
    const hit = graph.hitTest(e.x, e.y);
    const modifiers = e.ctrlKey || e.metaKey || e.shiftKey;
    if (!hit && Math.abs(e.x - v.x(graph.session.frame)) <= FRAME_LINE_GRIP && !modifiers) {
      this.mode = 'scrubbing';
      return;
    }
    if (!hit && (e.ctrlKey || e.metaKey) && !e.shiftKey) {
      graph.insertAt(e.x, e.y);
      return;
    }
    if (!hit) {
      this.beginBox(e);
      return;
    }
    graph.setActive(hit.curve.name);
    if (hit.kind === 'key' && e.shiftKey) {
      graph.select([hit.key.id], 'toggle');
      return;
    }
    if (hit.kind === 'key' && !graph.selection.has(hit.key.id)) graph.select([hit.key.id], 'replace');
    this.hit = hit;
    this.mode = 'pointing';
  }

  up(e: ToolPointer): void {
    if (this.menuPending && e.button === 2) this.hooks.contextMenu(e);
    this.menuPending = false;
    const { mode, drag, box } = this;
    this.reset();
    if (mode === 'dragging') drag!.commit();
    if (mode === 'boxing') this.endBox(box!, (b, selects) => this.graph.select(this.graph.keysInBox(b.x0, b.y0, b.x1, b.y1), selects));
  }

  protected pan(dx: number, dy: number): void {
    this.graph.view.pan(dx, dy);
  }

  protected scrub(e: ToolPointer): void {
    const frame = this.graph.view.frameAt(e.x);
    this.graph.session.setFrame(this.graph.keys.snap ? Math.round(frame) : frame);
  }

  protected beginDrag(hit: Hit): GraphDrag {
    return hit.kind === 'handle' ? this.graph.beginHandleDrag(hit) : this.graph.beginKeyDrag(hit.key);
  }

  protected updateDrag(e: ToolPointer): void {
    const v = this.graph.view;
    const start = this.start!;
    if (this.hit!.kind === 'handle') {
      this.drag!.update(v.frameAt(e.x), v.valueAt(e.y));
      return;
    }
    const dx = e.x - start.x;
    const dy = e.y - start.y;
    // Shift keeps to one axis: the one the pointer has moved further along, on screen.
    const axis = e.shiftKey ? (Math.abs(dx) > Math.abs(dy) ? 'frames' : 'values') : 'both';
    this.drag!.update(axis === 'values' ? 0 : dx * v.scale.frames, axis === 'frames' ? 0 : -dy * v.scale.values);
  }

}
