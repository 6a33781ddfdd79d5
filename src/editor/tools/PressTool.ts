import { type Box, type PointerTool, type ToolPointer, type ToolState, beyondSlop, boxMode } from './PointerTool.js';

/** A drag a press begins: the key editors' KeyDrag, of whatever arguments. */
interface BegunDrag {
  commit(): void;
  cancel(): void;
  onCancel(listener: () => void): void;
}

/**
 * What the key editors' pointer tools share: the state machine of a press (idle → pointing → dragging, or boxing,
 * panning, scrubbing) and what it keeps: where the press was and where the pointer last was, what it hit, the drag it
 * began and the box it draws. Each editor says what a press starts (`down`, `up`) and what a pan, a scrub, a drag
 * does; an undo in the middle of a drag leaves the tool idle, and a cancel ends a press without its effect.
 */
export abstract class PressTool<Hit, Drag extends BegunDrag> implements PointerTool {
  protected mode: ToolState = 'idle';
  protected start: ToolPointer | null = null;
  protected last: ToolPointer | null = null;
  protected hit: Hit | null = null;
  protected drag: Drag | null = null;
  private boxed: Box | null = null;
  private boxSelects: 'add' | 'remove' | 'replace' = 'replace';

  get state(): ToolState {
    return this.mode;
  }

  get box(): Box | null {
    return this.boxed;
  }

  abstract down(e: ToolPointer): void;
  abstract up(e: ToolPointer): void;

  move(e: ToolPointer): void {
    const start = this.start;
    if (!start) return;
    switch (this.mode) {
      case 'panning':
        this.pan(e.x - this.last!.x, e.y - this.last!.y);
        this.last = e;
        this.changed('view');
        return;
      case 'scrubbing':
        this.scrub(e);
        return;
      case 'boxing':
        this.growBox(e);
        return;
      case 'pointing':
        // A press that has not left its slop is still a click.
        if (!beyondSlop(start, e)) return;
        this.dragging(this.beginDrag(this.hit!));
        this.updateDrag(e);
        return;
      case 'dragging':
        this.updateDrag(e);
        return;
      case 'idle':
        return;
    }
  }

  /** Moves the view by the pointer's move, in pixels. */
  protected abstract pan(dx: number, dy: number): void;
  /** Sets the current frame to the one under the pointer. */
  protected abstract scrub(e: ToolPointer): void;
  /** The drag a press on `hit` begins once the pointer leaves the slop. */
  protected abstract beginDrag(hit: Hit): Drag;
  /** The drag follows the pointer. */
  protected abstract updateDrag(e: ToolPointer): void;

  cancel(): void {
    const { drag, boxed } = this;
    this.reset();
    drag?.cancel();
    if (boxed) this.changed('overlay');
  }

  /** The view changed (a pan, a scroll), or only what the overlay shows (the box). */
  protected abstract changed(what: 'view' | 'overlay'): void;

  /** A press begins: it is where moves are measured from. */
  protected pressed(e: ToolPointer): void {
    this.start = e;
    this.last = e;
  }

  /** A box from the press: Shift adds what it holds, Ctrl removes it, otherwise it replaces the selection. */
  protected beginBox(e: ToolPointer): void {
    this.mode = 'boxing';
    this.boxSelects = boxMode(e);
    this.boxed = { x0: e.x, y0: e.y, x1: e.x, y1: e.y };
    this.changed('overlay');
  }

  private growBox(e: ToolPointer): void {
    this.boxed = { x0: this.start!.x, y0: this.start!.y, x1: e.x, y1: e.y };
    this.changed('overlay');
  }

  /** Ends the box, handing it and what it does to the selection to `select`. */
  protected endBox(box: Box, select: (box: Box, mode: 'add' | 'remove' | 'replace') => void): void {
    const mode = this.boxSelects;
    this.changed('overlay');
    select(box, mode);
  }

  /** Takes on the drag the press began. However it is cancelled (an undo in the middle of it), the tool is idle again. */
  private dragging(drag: Drag): void {
    this.drag = drag;
    drag.onCancel(() => {
      if (this.drag !== null) this.reset();
    });
    this.mode = 'dragging';
  }

  protected reset(): void {
    this.mode = 'idle';
    this.start = null;
    this.last = null;
    this.hit = null;
    this.drag = null;
    this.boxed = null;
  }
}
