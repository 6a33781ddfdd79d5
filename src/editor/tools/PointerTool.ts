/** A point in a canvas's pixels, from its top left. */
export interface Point {
  readonly x: number;
  readonly y: number;
}

/** A pointer event as the tools read it: where (canvas pixels), which button, and the keys held. */
export interface ToolPointer extends Point {
  readonly button: number;
  readonly shiftKey: boolean;
  readonly ctrlKey: boolean;
  readonly metaKey: boolean;
  readonly altKey: boolean;
}

/** A selection box, from where it started to where the pointer is, in canvas pixels. */
export interface Box {
  readonly x0: number;
  readonly y0: number;
  readonly x1: number;
  readonly y1: number;
}

/**
 * Where a key editor's pointer tool is. Idle until a press; pointing while a press on a key may still be a click;
 * dragging keys or a handle once it has moved; boxing while a box selects; panning the view; scrubbing the frame.
 */
export type ToolState = 'idle' | 'pointing' | 'dragging' | 'boxing' | 'panning' | 'scrubbing';

/** Pixels a press on a key may wander and still be a click, not a drag. */
export const CLICK_SLOP = 3;

/**
 * What a key editor's canvas does with the pointer, as a state machine that takes plain events: the canvas feeds it
 * presses, moves and releases, and Escape or the right button during a drag as `cancel`.
 */
export interface PointerTool {
  readonly state: ToolState;
  /** The selection box while boxing. */
  readonly box: Box | null;
  down(e: ToolPointer): void;
  move(e: ToolPointer): void;
  up(e: ToolPointer): void;
  /** Ends what the press started without its effect: a drag leaves the keys where they were, a box selects nothing. */
  cancel(): void;
}

/** What a box does to the selection: Shift adds, Ctrl (Cmd) removes, otherwise it replaces. */
export function boxMode(e: { shiftKey: boolean; ctrlKey: boolean; metaKey: boolean }): 'add' | 'remove' | 'replace' {
  return e.shiftKey ? 'add' : e.ctrlKey || e.metaKey ? 'remove' : 'replace';
}

/** Whether the pointer has left the slop around where it was pressed. */
export function beyondSlop(from: Point, to: Point): boolean {
  return Math.hypot(to.x - from.x, to.y - from.y) >= CLICK_SLOP;
}
