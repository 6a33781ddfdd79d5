import type { PointerTool, ToolPointer } from '../../editor/tools/PointerTool.js';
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

/**
 * Feeds a key editor's pointer tool a press on `element` and what follows it until the release, in the element's
 * pixels: moves once per frame, Escape or a second button as a cancel. The right button's release comes to the tool
 * too, where its menu opens.
 */
export function pressTool(tool: PointerTool, element: HTMLElement, press: PointerEvent): void {
  const rect = element.getBoundingClientRect();
  const at = (e: PointerEvent, button = e.button): ToolPointer => ({
    x: e.clientX - rect.left,
    y: e.clientY - rect.top,
    button,
    shiftKey: e.shiftKey,
    ctrlKey: e.ctrlKey,
    metaKey: e.metaKey,
    altKey: e.altKey,
  });
  tool.down(at(press));
  if (press.button === 2) {
    element.addEventListener('pointerup', (up) => tool.up(at(up)), { once: true });
    return;
  }
  // A press that did all it does (a Shift+click, a Ctrl+click that inserts a key) leaves the tool idle.
  if (tool.state === 'idle') return;
  let last = at(press);
  followPointer(
    element,
    (m) => {
      last = at(m, press.button);
      tool.move(last);
    },
    () => tool.up(last),
    () => tool.cancel(),
  );
}
