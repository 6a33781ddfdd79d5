import { type RefObject, useEffect, useRef } from 'react';
import type { DopeSheetSession, KeyTransform } from '../../editor/DopeSheetSession.js';
import { type Box, DIAMOND, disclosureEnd, drawDopeSheet, drawDopeSheetOverlay } from '../dopesheet/drawDopeSheet.js';
import { watchCanvasSize } from './crispCanvas.js';
import { boxMode, followBox, followPointer, followPointerUntilClick } from './followPointer.js';
import { useSession } from './useSession.js';

/** Pixels beside a diamond that still hit it. */
const REACH = DIAMOND + 2;
/** Pixels a press on a key may wander and still be a click, not a drag. */
const CLICK_SLOP = 3;
/** Pixels from the current frame that scaling measures at least, so a start beside it does not jump. */
const MIN_SCALE_PIXELS = 10;

/** Where a transform started from the keyboard begins, and what starts it: App calls `current` for G, S, E, Shift+D. */
export type KeyTransforms = RefObject<((kind: KeyTransform) => void) | null>;

/**
 * The dope sheet: a row per object (expandable to its keyed properties and their channels) under a summary, a
 * diamond per key, drawn on a canvas. State and edits live in DopeSheetSession; this component turns pointer input
 * into its calls and draws, at most once per animation frame however many changes arrive.
 */
export function DopeSheet({ dopeSheet, transforms }: { dopeSheet: DopeSheetSession; transforms: KeyTransforms }) {
  const { graph, session } = dopeSheet;
  useSession(session);
  useSession(graph);
  useSession(dopeSheet);
  const canvas = useRef<HTMLCanvasElement>(null);
  const overlay = useRef<HTMLCanvasElement>(null);
  const box = useRef<Box | null>(null);
  const pending = useRef({ frame: 0, keys: false });
  /** The last pointer position over the canvas (client pixels): where G, S, E and Shift+D start from. */
  const pointer = useRef<{ x: number; y: number } | null>(null);
  /** Whether a button is held on the canvas: a transform from the keyboard then waits (one drag at a time). */
  const pressed = useRef(false);

  /** Draws on the next animation frame: the keys when they or the view changed, the overlay always. */
  const requestDraw = (what: 'all' | 'overlay' = 'all') => {
    const p = pending.current;
    if (what === 'all') p.keys = true;
    if (p.frame !== 0) return;
    p.frame = requestAnimationFrame(() => {
      const keysToo = p.keys;
      p.frame = 0;
      p.keys = false;
      if (keysToo && canvas.current) drawDopeSheet(canvas.current, dopeSheet);
      if (overlay.current) drawDopeSheetOverlay(overlay.current, dopeSheet, box.current);
    });
  };
  const showBox = (b: Box | null) => {
    box.current = b;
    requestDraw('overlay');
  };

  const latestRequest = useRef(requestDraw);
  latestRequest.current = requestDraw;
  useEffect(() => {
    const element = canvas.current!;
    const unwatchKeys = watchCanvasSize(element, () => latestRequest.current('all'));
    const unwatchOverlay = watchCanvasSize(overlay.current!, () => latestRequest.current('overlay'));
    const off = session.subscribeFrame(() => latestRequest.current('overlay'));
    // Not React's wheel handler: it is passive, and Ctrl+wheel would zoom the page as well as the frames.
    const wheel = (e: WheelEvent) => {
      e.preventDefault();
      const v = dopeSheet.view;
      const x = e.clientX - element.getBoundingClientRect().left;
      if (e.ctrlKey || e.metaKey) v.zoom(Math.exp(e.deltaY * 0.001), x);
      else if (e.shiftKey) v.pan(-(e.deltaY || e.deltaX));
      else v.scroll(e.deltaY, dopeSheet.rows().length);
      latestRequest.current('all');
    };
    element.addEventListener('wheel', wheel, { passive: false });
    const p = pending.current;
    return () => {
      unwatchKeys();
      unwatchOverlay();
      off();
      element.removeEventListener('wheel', wheel);
      cancelAnimationFrame(p.frame);
      p.frame = 0;
    };
  }, [session, dopeSheet]);
  useEffect(() => requestDraw());
  // Show the keys when the dope sheet opens.
  useEffect(() => dopeSheet.frameAll(), [dopeSheet]);

  useEffect(() => {
    transforms.current = (kind) => {
      const element = canvas.current;
      if (!element || pressed.current) return;
      const rect = element.getBoundingClientRect();
      const v = dopeSheet.view;
      const frameAt = (clientX: number) => v.frameAt(clientX - rect.left);
      const start = pointer.current ?? { x: rect.left + (v.listWidth + rect.width) / 2, y: rect.top };
      const drag = dopeSheet.beginTransform(kind, frameAt(start.x), MIN_SCALE_PIXELS * v.framesPerPixel);
      // Shift+D leaves Shift down for a moment: it means fine only once it has been let go and pressed again.
      let shiftFromStart = kind === 'duplicate';
      followPointerUntilClick(
        (m) => {
          if (!m.shiftKey) shiftFromStart = false;
          drag.update(frameAt(m.clientX), m.shiftKey && !shiftFromStart);
        },
        () => drag.commit(),
        () => drag.cancel(),
      );
    };
    return () => {
      transforms.current = null;
    };
  }, [dopeSheet, transforms]);

  const onPointerDown = (e: React.PointerEvent<HTMLCanvasElement>) => {
    const element = e.currentTarget;
    element.focus();
    element.setPointerCapture(e.pointerId);
    pressed.current = true;
    const rect = element.getBoundingClientRect();
    const at = (m: { clientX: number; clientY: number }) => ({ x: m.clientX - rect.left, y: m.clientY - rect.top });
    const { x: x0, y: y0 } = at(e);
    const v = dopeSheet.view;
    const rows = dopeSheet.rows();

    if (e.button === 1) {
      let last = { x: x0, y: y0 };
      followPointer(element, (m) => {
        const p = at(m);
        v.pan(p.x - last.x);
        v.scroll(last.y - p.y, rows.length);
        last = p;
        requestDraw();
      });
      return;
    }
    if (e.button !== 0) return;

    if (y0 < v.headerHeight) {
      if (x0 < v.listWidth) return;
      // The ruler: press and drag to scrub.
      const scrub = (x: number) => {
        const frame = v.frameAt(x);
        session.setFrame(graph.snap ? Math.round(frame) : frame);
      };
      scrub(x0);
      followPointer(element, (m) => scrub(at(m).x));
      return;
    }

    const rowIndex = Math.floor(v.rowAt(y0));
    if (x0 < v.listWidth) {
      // The names: the triangle expands or collapses a row; a click on the name selects its keys, Shift adds.
      const row = rows[rowIndex];
      if (!row) return;
      if (row.children.length > 0 && x0 < disclosureEnd(row)) dopeSheet.toggleExpanded(row);
      else if (e.shiftKey) dopeSheet.toggle(dopeSheet.keysOfRow(row));
      else dopeSheet.select(dopeSheet.keysOfRow(row), 'replace');
      return;
    }

    const frame = v.frameAt(x0);
    const hit = dopeSheet.diamondAt(rowIndex, frame, REACH * v.framesPerPixel);
    if (e.altKey) {
      // A column: every key on the frame of the diamond under the pointer (or the frame under it).
      dopeSheet.select(dopeSheet.keysOnFrame(hit ? hit.frame : Math.round(frame)), e.shiftKey ? 'add' : 'replace');
      return;
    }

    if (!hit) {
      // Box select: Shift adds, Ctrl removes; a click in empty space selects nothing.
      const mode = boxMode(e);
      followBox(element, { x: x0, y: y0 }, at, showBox, (b) => {
        // A diamond touched by the box counts: the box grows by a diamond's size.
        const [left, right] = [Math.min(b.x0, b.x1) - DIAMOND, Math.max(b.x0, b.x1) + DIAMOND];
        const [top, bottom] = [Math.min(b.y0, b.y1) - DIAMOND, Math.max(b.y0, b.y1) + DIAMOND];
        dopeSheet.select(dopeSheet.keysInBox(v.frameAt(left), v.frameAt(right), v.rowAt(top), v.rowAt(bottom)), mode);
      });
      return;
    }

    if (e.shiftKey) {
      dopeSheet.toggle(hit.ids);
      return;
    }
    // A press on a diamond with no selected key selects its keys; on a selected one the selection stays, to drag.
    const selection = graph.selection;
    if (!hit.ids.some((id) => selection.has(id))) dopeSheet.select(hit.ids, 'replace');
    const drag = dopeSheet.beginMove(frame);
    let moved = false;
    const stop = followPointer(
      element,
      (m) => {
        const p = at(m);
        if (!moved && Math.hypot(p.x - x0, p.y - y0) < CLICK_SLOP) return;
        moved = true;
        drag.update(v.frameAt(p.x), m.shiftKey);
      },
      () => {
        if (moved) {
          drag.commit();
          return;
        }
        // A click: the diamond's keys alone become the selection.
        drag.cancel();
        dopeSheet.select(hit.ids, 'replace');
      },
      () => drag.cancel(),
    );
    drag.onCancel(stop);
  };

  return (
    <section className="dope-sheet" aria-label="Dope sheet">
      <div className="dope-sheet-tools" role="toolbar" aria-label="Dope sheet tools">
        <label title="Only the selected objects' keys">
          <input type="checkbox" checked={dopeSheet.onlySelected} onChange={(e) => dopeSheet.setOnlySelected(e.target.checked)} aria-label="Only selected objects" /> Only selected
        </label>
        <label title="Keys move by whole frames">
          <input type="checkbox" checked={graph.snap} onChange={(e) => graph.set('snap', e.target.checked)} aria-label="Snap to frames" /> Snap
        </label>
        {dopeSheet.message && (
          <p role="alert" className="error-message">
            {dopeSheet.message}
          </p>
        )}
      </div>
      <div className="dope-sheet-area">
        <canvas
          ref={canvas}
          className="dope-sheet-canvas"
          role="application"
          aria-label="Keys"
          tabIndex={0}
          onPointerDown={onPointerDown}
          onPointerMove={(e) => {
            pointer.current = { x: e.clientX, y: e.clientY };
          }}
          onLostPointerCapture={() => {
            pressed.current = false;
          }}
          onContextMenu={(e) => e.preventDefault()}
        />
        <canvas ref={overlay} className="dope-sheet-overlay" aria-hidden="true" />
      </div>
    </section>
  );
}
