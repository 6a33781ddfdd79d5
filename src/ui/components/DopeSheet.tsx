import { useEffect, useMemo, useRef } from 'react';
import type { DopeSheetSession } from '../../editor/DopeSheetSession.js';
import { DopeSheetTool } from '../../editor/tools/DopeSheetTool.js';
import { DIAMOND, disclosureEnd, drawDopeSheet, drawDopeSheetOverlay } from '../dopesheet/drawDopeSheet.js';
import { watchCanvasSize } from './crispCanvas.js';
import { pressTool } from './followPointer.js';
import { Refusal } from './Refusal.js';
import { useSession } from './useSession.js';

/** Where the dope sheet's drawing puts things, as its pointer tool reads them: a press beside a diamond still hits it. */
const LAYOUT = { diamond: DIAMOND, reach: DIAMOND + 2, disclosureEnd };

/**
 * The dope sheet: a row per object (expandable to its keyed properties and their channels) under a summary, a
 * diamond per key, drawn on a canvas. State and edits live in DopeSheetSession, what the pointer does in
 * DopeSheetTool; this component feeds it the pointer and draws, at most once per animation frame however many
 * changes arrive.
 */
export function DopeSheet({ dopeSheet }: { dopeSheet: DopeSheetSession }) {
  const { keys, session } = dopeSheet;
  useSession(session);
  useSession(dopeSheet);
  const canvas = useRef<HTMLCanvasElement>(null);
  const overlay = useRef<HTMLCanvasElement>(null);
  const pending = useRef({ frame: 0, keys: false });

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
      if (overlay.current) drawDopeSheetOverlay(overlay.current, dopeSheet, tool.box);
    });
  };

  const latestRequest = useRef(requestDraw);
  latestRequest.current = requestDraw;
  const tool = useMemo(() => new DopeSheetTool(dopeSheet, LAYOUT, (what) => latestRequest.current(what === 'view' ? 'all' : 'overlay')), [dopeSheet]);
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

  const onPointerDown = (e: React.PointerEvent<HTMLCanvasElement>) => {
    const element = e.currentTarget;
    element.focus();
    element.setPointerCapture(e.pointerId);
    pressTool(tool, element, e.nativeEvent);
  };

  return (
    <section className="dope-sheet" aria-label="Dope sheet">
      <div className="dope-sheet-tools" role="toolbar" aria-label="Dope sheet tools">
        <label title="Only the selected objects' keys">
          <input type="checkbox" checked={dopeSheet.onlySelected} onChange={(e) => dopeSheet.setOnlySelected(e.target.checked)} aria-label="Only selected objects" /> Only selected
        </label>
        <label title="Keys move by whole frames">
          <input type="checkbox" checked={keys.snap} onChange={(e) => keys.setSnap(e.target.checked)} aria-label="Snap to frames" /> Snap
        </label>
        <Refusal notices={session.notices} />
      </div>
      <div className="dope-sheet-area">
        <canvas
          ref={canvas}
          className="dope-sheet-canvas"
          role="application"
          aria-label="Keys"
          tabIndex={0}
          onPointerDown={onPointerDown}
          onContextMenu={(e) => e.preventDefault()}
        />
        <canvas ref={overlay} className="dope-sheet-overlay" aria-hidden="true" />
      </div>
    </section>
  );
}
