import type { Diamond, DopeSheetRow, DopeSheetSession } from '../DopeSheetSession.js';
import type { KeyDrag } from '../KeyEditing.js';
import type { ToolPointer } from './PointerTool.js';
import { PressTool } from './PressTool.js';

/** The dope sheet's layout as its drawing makes it, in canvas pixels. */
export interface DopeSheetLayout {
  /** Half a diamond's size: a box touching a diamond selects it. */
  readonly diamond: number;
  /** How far beside a diamond a press still hits it. */
  readonly reach: number;
  /** Where a row's disclosure triangle ends: a press left of it expands or collapses the row. */
  disclosureEnd(row: DopeSheetRow): number;
}

/**
 * The dope sheet's pointer, as Blender's: a press on a diamond selects its keys if none of them is (a click selects
 * them alone) and, once the pointer moves, moves the selected keys in time (Shift: off whole frames); Shift+click
 * toggles a diamond; Alt+click selects a column; a press in empty space boxes (Shift adds, Ctrl removes); the ruler
 * scrubs; the names select a row's keys or expand it; the middle button pans and scrolls.
 */
export class DopeSheetTool extends PressTool<Diamond, KeyDrag<[frames: number, fine: boolean]>> {
  constructor(
    private readonly dopeSheet: DopeSheetSession,
    private readonly layout: DopeSheetLayout,
    /** The view changed (a pan, a scroll), or only what the overlay shows (the box). */
    private readonly redraw: (what: 'view' | 'overlay') => void,
  ) {
    super();
  }

  protected changed(what: 'view' | 'overlay'): void {
    this.redraw(what);
  }

  down(e: ToolPointer): void {
    if (this.mode !== 'idle') return;
    const d = this.dopeSheet;
    const v = d.view;
    this.pressed(e);
    if (e.button === 1) {
      this.mode = 'panning';
      return;
    }
    if (e.button !== 0) return;
    if (e.y < v.headerHeight) {
      if (e.x < v.listWidth) return;
      this.mode = 'scrubbing';
      this.scrub(e);
      return;
    }
    const rows = d.rows();
    const rowIndex = Math.floor(v.rowAt(e.y));
    if (e.x < v.listWidth) {
      const row = rows[rowIndex];
      if (!row) return;
      if (row.children.length > 0 && e.x < this.layout.disclosureEnd(row)) d.toggleExpanded(row);
      else if (e.shiftKey) d.toggle(d.keysOfRow(row));
      else d.select(d.keysOfRow(row), 'replace');
      return;
    }
    const frame = v.frameAt(e.x);
    const hit = d.diamondAt(rowIndex, frame, this.layout.reach * v.framesPerPixel);
    if (e.altKey) {
      // A column: every key on the frame of the diamond under the pointer (or the frame under it).
      d.select(d.keysOnFrame(hit ? hit.frame : Math.round(frame)), e.shiftKey ? 'add' : 'replace');
      return;
    }
    if (!hit) {
      this.beginBox(e);
      return;
    }
    if (e.shiftKey) {
      d.toggle(hit.ids);
      return;
    }
    // On a selected diamond the selection stays, to be dragged.
    if (!hit.ids.some((id) => d.keys.selection.has(id))) d.select(hit.ids, 'replace');
    this.hit = hit;
    this.mode = 'pointing';
  }

  up(): void {
    const { mode, drag, box, hit } = this;
    this.reset();
    const d = this.dopeSheet;
    if (mode === 'dragging') drag!.commit();
    // A click: the diamond's keys alone become the selection.
    if (mode === 'pointing') d.select(hit!.ids, 'replace');
    if (mode === 'boxing') {
      this.endBox(box!, (b, selects) => {
        const v = d.view;
        const m = this.layout.diamond;
        // A diamond touched by the box counts: the box grows by a diamond's size.
        const [left, right] = [Math.min(b.x0, b.x1) - m, Math.max(b.x0, b.x1) + m];
        const [top, bottom] = [Math.min(b.y0, b.y1) - m, Math.max(b.y0, b.y1) + m];
        d.select(d.keysInBox(v.frameAt(left), v.frameAt(right), v.rowAt(top), v.rowAt(bottom)), selects);
      });
    }
  }

  protected pan(dx: number, dy: number): void {
    const d = this.dopeSheet;
    d.view.pan(dx);
    d.view.scroll(-dy, d.rows().length);
  }

  protected beginDrag(): KeyDrag<[frames: number, fine: boolean]> {
    return this.dopeSheet.beginMove();
  }

  /** Moves the keys by the frames from the press to the pointer. */
  protected updateDrag(e: ToolPointer): void {
    const v = this.dopeSheet.view;
    this.drag!.update(v.frameAt(e.x) - v.frameAt(this.start!.x), e.shiftKey);
  }

  protected scrub(e: ToolPointer): void {
    const d = this.dopeSheet;
    const frame = d.view.frameAt(e.x);
    d.session.setFrame(d.keys.snap ? Math.round(frame) : frame);
  }

}
