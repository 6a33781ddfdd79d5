import { useEffect, useRef } from 'react';
import { type Box, clearLayer, drawGraph, drawOverlay } from '../graph/drawGraph.js';
import type { GraphSession } from '../../editor/GraphSession.js';
import type { MovingParts } from '../../editor/MovingParts.js';
import { GraphChannelList, channelListSignature } from './GraphChannelList.js';
import { KeyPanel } from './KeyPanel.js';
import { boxMode, followBox, followPointer } from './followPointer.js';
import { watchCanvasSize } from './crispCanvas.js';
import { useSession } from './useSession.js';

/** Pixels either side of the current frame line where a press grabs it. */
const FRAME_LINE_GRIP = 5;

/**
 * The interpolation editor: the channel list, the curves on a canvas and the value panel of the selected keys.
 * State and edits live in GraphSession; this component turns pointer input into its calls and draws, at most once
 * per animation frame however many changes arrive. A click of the right button alone (not during a drag) selects
 * the key under it, if it is not selected, and calls `onContextMenu` there (client pixels).
 */
export function GraphEditor({ graph, onContextMenu }: { graph: GraphSession; onContextMenu: (x: number, y: number) => void }) {
  const session = graph.session;
  useSession(session);
  useSession(graph);
  const canvas = useRef<HTMLCanvasElement>(null);
  const overlay = useRef<HTMLCanvasElement>(null);
  const moving = useRef<HTMLCanvasElement>(null);
  /** During a drag, the drag and the view the still parts on the main canvas were drawn for. */
  const still = useRef<{ parts: MovingParts; shown: string } | null>(null);
  const box = useRef<Box | null>(null);
  const pending = useRef({ frame: 0, curves: false });

  const curves = graph.curves();

  /**
   * Draws on the next animation frame, however many changes arrive before it: the curves when they or the view
   * changed, the overlay (frame line, selection box) always.
   */
  const requestDraw = (what: 'all' | 'overlay' = 'all') => {
    const p = pending.current;
    if (what === 'all') p.curves = true;
    if (p.frame !== 0) return;
    p.frame = requestAnimationFrame(() => {
      const curvesToo = p.curves;
      p.frame = 0;
      p.curves = false;
      if (curvesToo && canvas.current && moving.current) drawCurves(canvas.current, moving.current);
      if (overlay.current) drawOverlay(overlay.current, graph, box.current);
    });
  };
  const showBox = (b: Box | null) => {
    box.current = b;
    requestDraw('overlay');
  };

  /**
   * Everything on the main canvas; during a drag, the parts that stay there once and the moving parts on the canvas
   * above at every update. The still parts are drawn again when the view, the graph's state or the drag changes.
   */
  const drawCurves = (main: HTMLCanvasElement, above: HTMLCanvasElement) => {
    const curves = graph.curves();
    if (!graph.moving) {
      if (still.current !== null) {
        clearLayer(above);
        still.current = null;
      }
      drawGraph(main, graph, curves);
      return;
    }
    const v = graph.view;
    const shown = [graph.version, v.frameStart, v.frameEnd, v.valueMin, v.valueMax, ...curves.map((c) => c.name)].join(',');
    if (still.current?.parts !== graph.moving || still.current.shown !== shown) {
      drawGraph(main, graph, curves, 'still');
      still.current = { parts: graph.moving, shown };
    }
    drawGraph(above, graph, curves, 'moving');
  };
  // Resizes redraw everything, played frames the overlay alone; the handlers read the latest state on the frame.
  const latestRequest = useRef(requestDraw);
  latestRequest.current = requestDraw;
  useEffect(() => {
    const resized = () => {
      still.current = null;
      latestRequest.current('all');
    };
    const unwatchCurves = watchCanvasSize(canvas.current!, resized);
    const unwatchMoving = watchCanvasSize(moving.current!, resized);
    const unwatchOverlay = watchCanvasSize(overlay.current!, () => latestRequest.current('overlay'));
    const off = session.subscribeFrame(() => latestRequest.current('overlay'));
    const p = pending.current;
    return () => {
      unwatchCurves();
      unwatchMoving();
      unwatchOverlay();
      off();
      cancelAnimationFrame(p.frame);
      p.frame = 0;
    };
  }, [session]);
  useEffect(() => requestDraw());

  // Frame the curves when the selection brings new ones, and again when keys arrive while the view shows them all.
  const shown = curves.map((c) => c.name).join(',');
  const lastShown = useRef('');
  useEffect(() => {
    if (shown !== lastShown.current) {
      lastShown.current = shown;
      graph.frameAll();
    } else {
      graph.followKeys();
    }
  });

  const onPointerDown = (e: React.PointerEvent<HTMLCanvasElement>) => {
    const element = e.currentTarget;
    element.focus();
    element.setPointerCapture(e.pointerId);
    const rect = element.getBoundingClientRect();
    const x0 = e.clientX - rect.left;
    const y0 = e.clientY - rect.top;
    const v = graph.view;

    if (e.button === 1 || (e.button === 0 && e.altKey)) {
      let last = { x: e.clientX, y: e.clientY };
      followPointer(element, (m) => {
        v.pan(m.clientX - last.x, m.clientY - last.y);
        last = { x: m.clientX, y: m.clientY };
        requestDraw();
      });
      return;
    }
    if (e.button === 2) {
      const hit = graph.hitTest(x0, y0);
      if (hit?.kind === 'key' && !graph.selection.has(hit.key.id)) graph.select([hit.key.id], 'replace');
      // At the release: the press would close at once a menu that opened with it.
      const release = (up: PointerEvent) => {
        if (up.button === 2) onContextMenu(up.clientX, up.clientY);
      };
      element.addEventListener('pointerup', release, { once: true });
      return;
    }
    if (e.button !== 0) return;
    const hit = graph.hitTest(x0, y0);

    if (!hit && Math.abs(x0 - v.x(session.frame)) <= FRAME_LINE_GRIP && !e.ctrlKey && !e.metaKey && !e.shiftKey) {
      // The current frame line: drag to scrub.
      followPointer(element, (m) => {
        const frame = v.frameAt(m.clientX - rect.left);
        session.setFrame(graph.snap ? Math.round(frame) : frame);
      });
      return;
    }

    if (!hit && (e.ctrlKey || e.metaKey) && !e.shiftKey) {
      graph.insertAt(x0, y0);
      return;
    }

    if (!hit) {
      // Box select: Shift adds, Ctrl removes.
      const mode = boxMode(e);
      const pointAt = (m: PointerEvent) => ({ x: m.clientX - rect.left, y: m.clientY - rect.top });
      followBox(element, { x: x0, y: y0 }, pointAt, showBox, (b) => graph.select(graph.keysInBox(b.x0, b.y0, b.x1, b.y1), mode));
      return;
    }

    graph.setActive(hit.curve.name);
    if (hit.kind === 'handle') {
      const drag = graph.beginHandleDrag(hit);
      const stop = followPointer(
        element,
        (m) => drag.update(v.frameAt(m.clientX - rect.left), v.valueAt(m.clientY - rect.top)),
        () => drag.commit(),
        () => drag.cancel(),
      );
      drag.onCancel(stop);
      return;
    }

    if (e.shiftKey) {
      graph.select([hit.key.id], 'toggle');
      return;
    }
    if (!graph.selection.has(hit.key.id)) graph.select([hit.key.id], 'replace');
    const drag = graph.beginKeyDrag(hit.key);
    const stop = followPointer(
      element,
      (m) => {
        const dx = m.clientX - rect.left - x0;
        const dy = m.clientY - rect.top - y0;
        // Shift keeps to one axis: the one the pointer has moved further along, on screen.
        const axis = m.shiftKey ? (Math.abs(dx) > Math.abs(dy) ? 'frames' : 'values') : 'both';
        const dFrame = axis === 'values' ? 0 : dx * v.scale.frames;
        const dValue = axis === 'frames' ? 0 : -dy * v.scale.values;
        drag.update(dFrame, dValue);
      },
      () => drag.commit(),
      () => drag.cancel(),
    );
    drag.onCancel(stop);
  };

  return (
    <section className="graph-editor" aria-label="Graph editor">
      <GraphChannelList graph={graph} signature={channelListSignature(graph)} />
      <div className="graph-canvas-area">
        <canvas
          ref={canvas}
          className="graph-canvas"
          role="application"
          aria-label="Curves"
          tabIndex={0}
          onPointerDown={onPointerDown}
          onContextMenu={(e) => e.preventDefault()}
          onWheel={(e) => {
            const rect = e.currentTarget.getBoundingClientRect();
            const axis = e.ctrlKey ? 'frames' : e.shiftKey ? 'values' : 'both';
            graph.view.zoom(Math.exp(e.deltaY * 0.001), e.clientX - rect.left, e.clientY - rect.top, axis);
            requestDraw();
          }}
        />
        <canvas ref={moving} className="graph-moving" aria-hidden="true" />
        <canvas ref={overlay} className="graph-overlay" aria-hidden="true" />
      </div>
      <KeyPanel graph={graph} />
    </section>
  );
}
