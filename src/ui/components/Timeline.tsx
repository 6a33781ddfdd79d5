import { useEffect, useRef } from 'react';
import { SetTimeCommand } from '../../core/commands/SetTimeCommand.js';
import { SceneError } from '../../core/Scene.js';
import { sentence } from '../../editor/Notices.js';
import type { AppContext } from '../../editor/actions.js';
import { ACTIONS, shortcutsOf } from '../../editor/actions.js';
import type { EditorSession } from '../../editor/EditorSession.js';
import type { GraphSession } from '../../editor/GraphSession.js';
import { NumberField } from './NumberField.js';
import { MAX_FRAME } from '../../core/limits.js';
import { crispCanvas, watchCanvasSize } from './crispCanvas.js';
import { useFrame, useSession } from './useSession.js';

const CONTROLS: [string, string][] = [
  ['stop', '■'],
  ['previous-key', '◆◀'],
  ['step-back', '◀'],
  ['play', '▶'],
  ['step-forward', '▶'],
  ['next-key', '▶◆'],
];

/**
 * Frame ruler with the current-frame marker (drag to scrub) and the key ticks of the selected objects, drawn on a
 * canvas that follows the frame without re-rendering React; play controls; scene range, visible range and fps.
 */
export function Timeline({ app }: { app: AppContext }) {
  const { session, playback } = app;
  useSession(session);
  const { frameStart, frameEnd, framesPerSecond } = session.scene.time;
  const setTime = (time: Partial<typeof session.scene.time>) => {
    try {
      session.execute(new SetTimeCommand(time));
    } catch (error) {
      if (!(error instanceof SceneError)) throw error;
      session.notices.sayError('Frame range not changed', sentence(error.message));
    }
  };
  const setView = (start: number, end: number) => session.setViewRange(start, end);
  const action = (id: string) => ACTIONS.find((a) => a.id === id)!;
  return (
    <footer className="timeline" aria-label="Timeline">
      <div className="timeline-controls" role="toolbar" aria-label="Playback">
        {CONTROLS.map(([id, glyph]) => {
          const a = action(id);
          const label = id === 'play' ? (playback.playing ? 'Pause' : 'Play') : a.label;
          return (
            <button type="button" key={id} aria-label={label} title={`${label} (${shortcutsOf(a, session.keymap)[0] ?? ''})`} onClick={() => a.run(app)}>
              {id === 'play' && playback.playing ? '❚❚' : glyph}
            </button>
          );
        })}
        <button type="button" aria-label="Loop" aria-pressed={session.loop} className={session.loop ? 'on' : ''} onClick={() => action('loop').run(app)}>
          ⟳
        </button>
        <label>
          Frame <CurrentFrame session={session} />
        </label>
        <label>
          Start <NumberField label="Start frame" value={frameStart} step={1} max={MAX_FRAME} onCommit={(f) => setTime({ frameStart: f })} />
        </label>
        <label>
          End <NumberField label="End frame" value={frameEnd} step={1} max={MAX_FRAME} onCommit={(f) => setTime({ frameEnd: f })} />
        </label>
        <label>
          View <NumberField label="Visible start" value={session.viewRange.start} step={1} max={MAX_FRAME} onCommit={(f) => setView(f, session.viewRange.end)} />
          <NumberField label="Visible end" value={session.viewRange.end} step={1} max={MAX_FRAME} onCommit={(f) => setView(session.viewRange.start, f)} />
        </label>
        <label>
          FPS <NumberField label="Frames per second" value={framesPerSecond} step={1} onCommit={(fps) => setTime({ framesPerSecond: fps })} />
        </label>
      </div>
      <Ruler session={session} graph={app.graph} />
    </footer>
  );
}

/** The current frame as a field; it follows every played frame (and writes only when the text changes). */
function CurrentFrame({ session }: { session: EditorSession }) {
  const frame = useFrame(session);
  return <NumberField label="Current frame" value={frame} step={1} max={MAX_FRAME} onCommit={(f) => session.setFrame(f)} />;
}

function Ruler({ session, graph }: { session: EditorSession; graph: GraphSession }) {
  const canvas = useRef<HTMLCanvasElement>(null);

  useEffect(() => {
    const element = canvas.current!;
    const draw = () => drawRuler(element, session, graph.selection);
    const unwatch = watchCanvasSize(element, draw);
    const offFrame = session.subscribeFrame(draw);
    const offSession = session.subscribe(draw);
    // The key selection of the graph editor and the dope sheet: its keys are marked here too.
    const offKeys = graph.subscribe(draw);
    draw();
    return () => {
      unwatch();
      offFrame();
      offSession();
      offKeys();
    };
  }, [session, graph]);

  const frameAt = (clientX: number) => {
    const rect = canvas.current!.getBoundingClientRect();
    const { start, end } = session.viewRange;
    const t = (clientX - rect.left - PAD) / Math.max(1, rect.width - 2 * PAD);
    return Math.round(Math.min(end, Math.max(start, start + t * (end - start))));
  };

  return (
    <canvas
      ref={canvas}
      className="ruler"
      role="slider"
      aria-label="Time ruler"
      aria-valuemin={session.viewRange.start}
      aria-valuemax={session.viewRange.end}
      aria-valuenow={session.frame}
      tabIndex={0}
      onPointerDown={(e) => {
        e.currentTarget.setPointerCapture(e.pointerId);
        session.setFrame(frameAt(e.clientX));
      }}
      onPointerMove={(e) => {
        if (e.buttons & 1) session.setFrame(frameAt(e.clientX));
      }}
    />
  );
}

const PAD = 12;

/** The smallest of 1, 2, 5, 10, 20, 50… frames that is at least `least` frames. */
export function tickStep(least: number): number {
  const decade = 10 ** Math.max(0, Math.floor(Math.log10(Math.max(1, least))));
  return [1, 2, 5, 10].map((m) => m * decade).find((s) => s >= least) ?? 10 * decade;
}

function drawRuler(canvas: HTMLCanvasElement, session: EditorSession, selectedKeys: ReadonlySet<number>): void {
  const { g, width, height } = crispCanvas(canvas);
  g.clearRect(0, 0, width, height);
  const { start, end } = session.viewRange;
  const span = Math.max(1, end - start);
  const x = (f: number) => PAD + ((f - start) / span) * (width - 2 * PAD);

  // Ticks every 1, 2, 5, 10, 20… frames, whichever keeps labels about 50 px apart: as many ticks as the width
  // holds, whatever the range.
  const step = tickStep((span * 50) / Math.max(1, width - 2 * PAD));
  g.font = '11px system-ui, sans-serif';
  g.textAlign = 'center';
  const first = Math.ceil(start / step);
  for (let i = first; i * step <= end && i - first <= width; i++) {
    const f = i * step;
    g.fillStyle = '#5b616b';
    g.fillRect(Math.round(x(f)), 0, 1, 8);
    g.fillStyle = '#aab0b8';
    g.fillText(String(f), x(f), 20);
  }

  // Keys of the selected objects: one mark per pixel column, however many channels have a key there (selected, in
  // the key editors' orange, when one of them is), each colour in one path (a fill each would cost a rasteriser's
  // setup per mark).
  const marked = new Uint8Array(Math.ceil(width) + 1);
  for (const object of session.selectedObjects()) {
    for (const channel of object.channels) {
      for (let i = 0; i < channel.keyCount; i++) {
        const frame = channel.frame(i);
        if (frame < start || frame > end) continue;
        const kx = Math.round(x(frame));
        marked[kx] = Math.max(marked[kx]!, selectedKeys.has(channel.keyId(i)) ? 2 : 1);
      }
    }
  }
  for (const [mark, colour] of [
    [1, '#d5d9de'],
    [2, '#ffb347'],
  ] as const) {
    g.fillStyle = colour;
    g.beginPath();
    marked.forEach((m, kx) => {
      if (m !== mark) return;
      g.moveTo(kx, height - 14);
      g.lineTo(kx + 4, height - 9);
      g.lineTo(kx, height - 4);
      g.lineTo(kx - 4, height - 9);
      g.closePath();
    });
    g.fill();
  }

  const frame = session.frame;
  if (frame >= start && frame <= end) {
    g.fillStyle = '#4c9aff';
    g.fillRect(Math.round(x(frame)) - 1, 0, 2, height);
  }
}
