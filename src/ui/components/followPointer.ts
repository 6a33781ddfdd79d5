import type { Box } from '../graph/drawGraph.js';
/**
 * Calls `move` for each pointer move until the button is released, then `end`. With `cancel`, Escape or the right
 * button ends the drag there instead, as in Blender, and calls `cancel`. Returns a function that stops following
 * without calling either (for a drag cancelled elsewhere: by an undo in the middle of it).
 */
export function followPointer(element: HTMLElement, move: (e: PointerEvent) => void, end?: () => void, cancel?: () => void): () => void {
  const moves = oncePerFrame(move);
  const stop = () => {
    moves.stop();
    element.removeEventListener('pointermove', moved);
    element.removeEventListener('pointerup', up);
    element.removeEventListener('pointercancel', up);
    window.removeEventListener('keydown', escape, true);
  };
  // A second button pressed during a drag arrives as a move with more buttons down.
  const moved = (e: PointerEvent) => {
    if (e.buttons & 2 && cancel) abort();
    else moves.moved(e);
  };
  const up = () => {
    // The last position counts, even if its frame has not come yet.
    moves.flush();
    stop();
    end?.();
  };
  const abort = () => {
    stop();
    (cancel ?? end)?.();
  };
  const escape = (e: KeyboardEvent) => {
    if (e.key !== 'Escape' || !cancel) return;
    e.preventDefault();
    e.stopPropagation();
    abort();
  };
  element.addEventListener('pointermove', moved);
  element.addEventListener('pointerup', up);
  element.addEventListener('pointercancel', up);
  window.addEventListener('keydown', escape, true);
  return stop;
}

/**
 * A transform started from the keyboard (G, S, E, Shift+D), as in Blender: `move` follows the pointer, no button
 * held, until a left click or Enter ends it with `end`; the right button or Escape ends it with `cancel`. Other
 * keys go to `key` (an axis, a typed number) or do nothing meanwhile: an undo in the middle of a transform would
 * undo beneath it.
 */
export function followPointerUntilClick(move: (e: PointerEvent) => void, end: () => void, cancel: () => void, key?: (e: KeyboardEvent) => void): void {
  const moves = oncePerFrame(move);
  const stop = () => {
    moves.stop();
    window.removeEventListener('pointermove', moves.moved, true);
    window.removeEventListener('pointerdown', down, true);
    window.removeEventListener('keydown', typed, true);
  };
  const down = (e: PointerEvent) => {
    // The click ends the transform and does nothing else: it selects nothing under the pointer.
    e.preventDefault();
    e.stopPropagation();
    stop();
    if (e.button === 0) {
      moves.flush();
      end();
      return;
    }
    // The right button's context menu comes with its release.
    const noMenu = (m: Event) => m.preventDefault();
    window.addEventListener('contextmenu', noMenu, { capture: true, once: true });
    window.addEventListener('pointerup', () => setTimeout(() => window.removeEventListener('contextmenu', noMenu, true)), { once: true });
    cancel();
  };
  const typed = (e: KeyboardEvent) => {
    if (e.key === 'Shift' || e.key === 'Control' || e.key === 'Alt' || e.key === 'Meta') return;
    e.preventDefault();
    e.stopPropagation();
    if (e.key === 'Escape') {
      stop();
      cancel();
    } else if (e.key === 'Enter') {
      moves.flush();
      stop();
      end();
    } else {
      key?.(e);
    }
  };
  window.addEventListener('pointermove', moves.moved, true);
  window.addEventListener('pointerdown', down, true);
  window.addEventListener('keydown', typed, true);
}

/**
 * Pointer moves applied at most once per frame: a mouse can report several times a frame, and browsers do not
 * always merge the reports, so that editing many keys at each of them would leave no time to draw. A move applies at
 * once if none did since the last frame was drawn; later ones wait until it has been, and only the latest applies.
 * (Right after the frame, not in it: what the edit asks to redraw then goes into the next frame, not the one after.)
 */
function oncePerFrame(move: (e: PointerEvent) => void): { moved(e: PointerEvent): void; flush(): void; stop(): void } {
  let latest: PointerEvent | null = null;
  // Between an applied move and the task after its frame, one of these is pending; moves then wait.
  let frame = 0;
  let timer = 0;
  const afterFrame = () => {
    frame = 0;
    timer = window.setTimeout(() => {
      timer = 0;
      if (latest) {
        const e = latest;
        latest = null;
        moved(e);
      }
    }, 0);
  };
  const moved = (e: PointerEvent) => {
    if (frame !== 0 || timer !== 0) {
      latest = e;
    } else {
      move(e);
      frame = requestAnimationFrame(afterFrame);
    }
  };
  return {
    moved,
    flush: () => {
      if (latest) move(latest);
      latest = null;
    },
    stop: () => {
      cancelAnimationFrame(frame);
      clearTimeout(timer);
    },
  };
}

/** What a box does to the selection: Shift adds, Ctrl (Cmd) removes, otherwise it replaces. */
export function boxMode(e: { shiftKey: boolean; ctrlKey: boolean; metaKey: boolean }): 'add' | 'remove' | 'replace' {
  return e.shiftKey ? 'add' : e.ctrlKey || e.metaKey ? 'remove' : 'replace';
}

/**
 * Box select from `start`, as both key editors do it: `show` is given the box while the pointer moves and null when
 * the button is released, then `done` the final box. `pointAt` turns a pointer event into canvas pixels.
 */
export function followBox(
  element: HTMLElement,
  start: { x: number; y: number },
  pointAt: (e: PointerEvent) => { x: number; y: number },
  show: (box: Box | null) => void,
  done: (box: Box) => void,
): void {
  let box: Box = { x0: start.x, y0: start.y, x1: start.x, y1: start.y };
  show(box);
  followPointer(
    element,
    (m) => {
      const p = pointAt(m);
      box = { x0: start.x, y0: start.y, x1: p.x, y1: p.y };
      show(box);
    },
    () => {
      show(null);
      done(box);
    },
  );
}
