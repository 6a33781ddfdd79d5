import { useEffect, useMemo, useRef } from 'react';
import { clearLayer, drawGraph, drawOverlay } from '../graph/drawGraph.js';
import type { GraphSession } from '../../editor/GraphSession.js';
import type { MovingParts } from '../../editor/MovingParts.js';
import { GraphTool } from '../../editor/tools/GraphTool.js';
import { GraphChannelList, channelListSignature } from './GraphChannelList.js';
import { KeyPanel } from './KeyPanel.js';
import { pressTool } from './followPointer.js';
import { watchCanvasSize } from './crispCanvas.js';
import { useSession } from './useSession.js';

/**
 * The interpolation editor: the channel list, the curves on a canvas and the value panel of the selected keys.
 * State and edits live in GraphSession, what the pointer does in GraphTool; this component feeds it the pointer and
 * draws, at most once per animation frame however many changes arrive. A click of the right button alone (not during
 * a drag) selects the key under it, if it is not selected, and calls `onContextMenu` there (client pixels).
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
      if (overlay.current) drawOverlay(overlay.current, graph, tool.box);
    });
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
  const latestMenu = useRef(onContextMenu);
  latestMenu.current = onContextMenu;
  const tool = useMemo(
    () =>
      new GraphTool(graph, {
        changed: (what) => latestRequest.current(what === 'view' ? 'all' : 'overlay'),
        contextMenu: (at) => {
          const rect = canvas.current?.getBoundingClientRect();
          if (rect) latestMenu.current(at.x + rect.left, at.y + rect.top);
        },
      }),
    [graph],
  );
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
    pressTool(tool, element, e.nativeEvent);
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
