import { useEffect, useRef, useState } from 'react';
import { ChannelCommand } from '../../core/commands/ChannelCommand.js';
import { CompositeCommand } from '../../core/commands/Command.js';
import type { Drag } from '../../core/History.js';
import { insertKeyOnCurve, moveKeys, setTangent } from '../../core/keyEdits.js';
import { bezierControlPoints } from '../../core/Segment.js';
import { endSlope } from '../../core/Evaluator.js';
import type { SceneObject } from '../../core/SceneObject.js';
import { CHANNEL_TYPES, type ChannelType } from '../../core/types.js';
import { GraphView, tickStep } from '../graph/GraphView.js';
import type { EditorSession } from '../session/EditorSession.js';
import { useSession } from './useSession.js';
import { crispCanvas } from './crispCanvas.js';

const AXIS_COLOURS = ['#e5534b', '#57ab5a', '#539bf5'];
const GROUPS = ['Translate', 'Rotate', 'Scale'] as const;
const KEY_SIZE = 7;
const HANDLE_RADIUS = 4;
const LEFT_MARGIN = 44;

/** A curve on screen: one channel of one object. */
interface CurveRef {
  object: SceneObject;
  channel: number;
}

type Hit =
  | { kind: 'key'; curve: CurveRef; keyId: number }
  | { kind: 'handle'; curve: CurveRef; keyId: number; side: 'in' | 'out' };

/** Keys are named by object, channel and key id: "12:1:40". */
const keyName = (objectId: number, channel: number, keyId: number) => `${objectId}:${channel}:${keyId}`;

/**
 * The interpolation editor: the value-time curves of the selected objects' channels, drawn on a canvas exactly from
 * their Bezier segments (the control points evaluation uses), with keys and the handles of selected keys.
 * Click selects, Shift+click adds, a drag on empty space box-selects; dragging keys moves them (whole frames unless
 * snapping is off; Shift keeps to one axis); dragging a handle sets its tangent; Ctrl+click on a curve inserts a key
 * without changing its shape. Middle drag or Alt+drag pans, the
 * wheel zooms (Ctrl: frames only, Shift: values only), Home frames all.
 */
export function GraphEditor({ session }: { session: EditorSession }) {
  useSession(session);
  const canvas = useRef<HTMLCanvasElement>(null);
  const view = useRef(new GraphView());
  const [hidden, setHidden] = useState<Set<string>>(new Set());
  const [snap, setSnap] = useState(true);
  const [thirds, setThirds] = useState(true);
  const selection = useRef(new Set<string>());
  const box = useRef<{ x0: number; y0: number; x1: number; y1: number } | null>(null);
  const [, redrawCount] = useState(0);
  const redraw = () => redrawCount((n) => n + 1);

  const objects = session.selectedObjects();
  const curves: CurveRef[] = objects.flatMap((object) =>
    CHANNEL_TYPES.map((_, channel) => ({ object, channel })).filter(
      ({ object: o, channel }) => o.channels[channel]!.keys.length > 0 && !hidden.has(`${o.id}:${channel}`),
    ),
  );

  const draw = () => {
    const element = canvas.current;
    if (!element) return;
    drawGraph(element, view.current, session, curves, selection.current, thirds, box.current);
  };

  // Resizes and played frames redraw with the latest render's state, without re-subscribing on every render.
  const latestDraw = useRef(draw);
  latestDraw.current = draw;
  useEffect(() => {
    const observer = new ResizeObserver(() => latestDraw.current());
    observer.observe(canvas.current!);
    const off = session.subscribeFrame(() => latestDraw.current());
    return () => {
      observer.disconnect();
      off();
    };
  }, [session]);
  useEffect(() => draw());

  const frameAll = () => {
    const keys = curves.flatMap((c) => c.object.channels[c.channel]!.keys);
    if (keys.length === 0) return;
    const frames = keys.map((k) => k.frame);
    const values = keys.flatMap((k) => [k.value, k.value + k.inTangent.y / 3, k.value + k.outTangent.y / 3]);
    view.current.fit(Math.min(...frames), Math.max(...frames), Math.min(...values), Math.max(...values));
    draw();
  };

  // Frame the curves when the selection brings new ones.
  const shownKey = curves.map((c) => `${c.object.id}:${c.channel}`).join(',');
  const lastShown = useRef('');
  useEffect(() => {
    if (shownKey !== lastShown.current && canvas.current) {
      lastShown.current = shownKey;
      frameAll();
    }
  });

  const hitTest = (x: number, y: number): Hit | null => {
    const v = view.current;
    for (const curve of curves) {
      const channel = curve.object.channels[curve.channel]!;
      for (const key of channel.keys) {
        const name = keyName(curve.object.id, curve.channel, key.id);
        if (selection.current.has(name)) {
          const f = thirds ? 1 / 3 : 1;
          for (const side of ['in', 'out'] as const) {
            const t = side === 'in' ? key.inTangent : key.outTangent;
            const hx = v.x(key.frame + t.x * f);
            const hy = v.y(key.value + t.y * f);
            if (Math.hypot(hx - x, hy - y) <= HANDLE_RADIUS + 3) return { kind: 'handle', curve, keyId: key.id, side };
          }
        }
        if (Math.abs(v.x(key.frame) - x) <= KEY_SIZE && Math.abs(v.y(key.value) - y) <= KEY_SIZE) return { kind: 'key', curve, keyId: key.id };
      }
    }
    return null;
  };

  const onPointerDown = (e: React.PointerEvent<HTMLCanvasElement>) => {
    const element = e.currentTarget;
    element.focus();
    element.setPointerCapture(e.pointerId);
    const rect = element.getBoundingClientRect();
    const x0 = e.clientX - rect.left;
    const y0 = e.clientY - rect.top;
    const v = view.current;

    if (e.button === 1 || (e.button === 0 && e.altKey)) {
      let last = { x: e.clientX, y: e.clientY };
      followPointer(element, (m) => {
        v.pan(m.clientX - last.x, m.clientY - last.y);
        last = { x: m.clientX, y: m.clientY };
        draw();
      });
      return;
    }
    if (e.button !== 0) return;
    const hit = hitTest(x0, y0);

    if (!hit && (e.ctrlKey || e.metaKey)) {
      // Ctrl+click on a curve: a key there, without changing the curve's shape.
      const frame = v.frameAt(x0);
      const near = curves.find((c) => Math.abs(v.y(session.evaluator.evaluateChannel(c.object.id, CHANNEL_TYPES[c.channel]!, frame)) - y0) <= 6);
      if (near) {
        const type = CHANNEL_TYPES[near.channel]!;
        const at = Math.round(frame * 1000) / 1000;
        session.execute(
          new ChannelCommand('Insert key', near.object.id, type, (c, scene) =>
            insertKeyOnCurve(c, scene.allocateId(), snap ? Math.round(at) : at, (f) => session.evaluator.evaluateChannel(near.object.id, type, f)),
          ),
        );
        return;
      }
    }

    if (!hit) {
      // Box select: Shift adds, Ctrl removes.
      const mode = e.shiftKey ? 'add' : e.ctrlKey || e.metaKey ? 'remove' : 'replace';
      box.current = { x0, y0, x1: x0, y1: y0 };
      followPointer(
        element,
        (m) => {
          box.current = { x0, y0, x1: m.clientX - rect.left, y1: m.clientY - rect.top };
          draw();
        },
        () => {
          const b = box.current!;
          box.current = null;
          const inside = keysInBox(curves, v, b);
          if (mode === 'replace') selection.current = new Set(inside);
          else if (mode === 'add') for (const name of inside) selection.current.add(name);
          else for (const name of inside) selection.current.delete(name);
          redraw();
        },
      );
      return;
    }

    if (hit.kind === 'handle') {
      const key = hit.curve.object.channels[hit.curve.channel]!.keys.find((k) => k.id === hit.keyId)!;
      const drag = session.history.beginDrag();
      const f = thirds ? 3 : 1;
      followPointer(
        element,
        (m) => {
          const tangent = { x: (v.frameAt(m.clientX - rect.left) - key.frame) * f, y: (v.valueAt(m.clientY - rect.top) - key.value) * f };
          updateDrag(drag, new ChannelCommand('Drag tangent', hit.curve.object.id, CHANNEL_TYPES[hit.curve.channel]!, (c) => setTangent(c, hit.keyId, hit.side, tangent)));
          draw();
        },
        () => drag.commit(),
      );
      return;
    }

    const name = keyName(hit.curve.object.id, hit.curve.channel, hit.keyId);
    if (e.shiftKey) {
      if (selection.current.has(name)) selection.current.delete(name);
      else selection.current.add(name);
      redraw();
      return;
    }
    if (!selection.current.has(name)) selection.current = new Set([name]);
    redraw();
    const grabbed = hit.curve.object.channels[hit.curve.channel]!.keys.find((k) => k.id === hit.keyId)!;
    const drag = session.history.beginDrag();
    followPointer(
      element,
      (m) => {
        let dFrame = v.frameAt(m.clientX - rect.left) - v.frameAt(x0);
        let dValue = v.valueAt(m.clientY - rect.top) - v.valueAt(y0);
        if (m.shiftKey) {
          // One axis: the one the pointer has moved further along, on screen.
          if (Math.abs(m.clientX - rect.left - x0) > Math.abs(m.clientY - rect.top - y0)) dValue = 0;
          else dFrame = 0;
        }
        if (snap) dFrame = Math.round(grabbed.frame + dFrame) - grabbed.frame;
        const command = moveCommand(curves, selection.current, dFrame, dValue);
        if (command) updateDrag(drag, command);
        draw();
      },
      () => drag.commit(),
    );
  };

  const toggle = (id: string, solo: boolean) => {
    const all = objects.flatMap((o) => CHANNEL_TYPES.map((_, c) => `${o.id}:${c}`));
    setHidden(solo ? new Set(all.filter((k) => k !== id)) : new Set([...hidden].filter((k) => k !== id).concat(hidden.has(id) ? [] : [id])));
  };

  return (
    <section className="graph-editor" aria-label="Graph editor">
      <div className="graph-channels" role="tree" aria-label="Channels">
        <div className="graph-tools" role="toolbar" aria-label="Graph tools">
          <label>
            <input type="checkbox" checked={snap} onChange={(e) => setSnap(e.target.checked)} aria-label="Snap to frames" /> Snap
          </label>
          <label>
            <input type="checkbox" checked={thirds} onChange={(e) => setThirds(e.target.checked)} aria-label="Handles at a third" /> ⅓
          </label>
          <button type="button" onClick={frameAll} aria-label="Frame all curves" title="Frame all (Home)">
            ⤢
          </button>
        </div>
        {objects.map((o) => (
          <div key={o.id} role="group" aria-label={o.name}>
            <div className="graph-object">{o.name}</div>
            {GROUPS.map((group, g) =>
              g > 0 && !o.usesRotationAndScale ? null : (
                <div key={group} className="graph-group">
                  <span>{group}</span>
                  {[0, 1, 2].map((axis) => {
                    const channel = g * 3 + axis;
                    const id = `${o.id}:${channel}`;
                    return (
                      <button
                        type="button"
                        role="treeitem"
                        key={axis}
                        aria-selected={!hidden.has(id)}
                        aria-label={`${o.name} ${group} ${'XYZ'[axis]}`}
                        className={hidden.has(id) ? 'off' : ''}
                        style={{ color: AXIS_COLOURS[axis] }}
                        title="Click: show only this channel; Shift+click: show or hide it"
                        onClick={(e) => toggle(id, !e.shiftKey)}
                      >
                        {'XYZ'[axis]}
                      </button>
                    );
                  })}
                </div>
              ),
            )}
          </div>
        ))}
      </div>
      <canvas
        ref={canvas}
        className="graph-canvas"
        role="application"
        aria-label="Curves"
        tabIndex={0}
        onPointerDown={onPointerDown}
        onWheel={(e) => {
          const rect = e.currentTarget.getBoundingClientRect();
          const axis = e.ctrlKey ? 'frames' : e.shiftKey ? 'values' : 'both';
          view.current.zoom(Math.exp(e.deltaY * 0.001), e.clientX - rect.left, e.clientY - rect.top, axis);
          draw();
        }}
        onKeyDown={(e) => {
          if (e.key === 'Home') {
            frameAll();
            e.preventDefault();
            e.stopPropagation();
          }
        }}
      />
    </section>
  );
}

function updateDrag(drag: Drag, command: ChannelCommand | CompositeCommand): void {
  try {
    drag.update(command);
  } catch {
    // A move that would put two keys on one frame is refused; the previous position stays.
  }
}

/** Moves every selected key by the same offset; keys of one channel move together in one command. */
function moveCommand(curves: CurveRef[], selection: ReadonlySet<string>, dFrame: number, dValue: number): CompositeCommand | null {
  const parts: ChannelCommand[] = [];
  for (const { object, channel } of curves) {
    const ids = new Set(object.channels[channel]!.keys.filter((k) => selection.has(keyName(object.id, channel, k.id))).map((k) => k.id));
    if (ids.size === 0) continue;
    parts.push(new ChannelCommand('Move keys', object.id, CHANNEL_TYPES[channel] as ChannelType, (c) => moveKeys(c, ids, dFrame, dValue)));
  }
  return parts.length > 0 ? new CompositeCommand('Move keys', parts) : null;
}

function keysInBox(curves: CurveRef[], v: GraphView, b: { x0: number; y0: number; x1: number; y1: number }): string[] {
  const [left, right] = [Math.min(b.x0, b.x1), Math.max(b.x0, b.x1)];
  const [top, bottom] = [Math.min(b.y0, b.y1), Math.max(b.y0, b.y1)];
  const names: string[] = [];
  for (const { object, channel } of curves) {
    for (const key of object.channels[channel]!.keys) {
      const x = v.x(key.frame);
      const y = v.y(key.value);
      if (x >= left && x <= right && y >= top && y <= bottom) names.push(keyName(object.id, channel, key.id));
    }
  }
  return names;
}

/** Calls `move` for each pointer move until the button is released, then `end`. */
function followPointer(element: HTMLElement, move: (e: PointerEvent) => void, end?: () => void): void {
  const up = () => {
    element.removeEventListener('pointermove', move);
    element.removeEventListener('pointerup', up);
    element.removeEventListener('pointercancel', up);
    end?.();
  };
  element.addEventListener('pointermove', move);
  element.addEventListener('pointerup', up);
  element.addEventListener('pointercancel', up);
}

function drawGraph(
  canvas: HTMLCanvasElement,
  v: GraphView,
  session: EditorSession,
  curves: CurveRef[],
  selection: ReadonlySet<string>,
  thirds: boolean,
  box: { x0: number; y0: number; x1: number; y1: number } | null,
): void {
  const { g, width, height } = crispCanvas(canvas);
  v.width = Math.max(1, width);
  v.height = Math.max(1, height);
  // The window shown, for scripts and tests that need to find a key on screen.
  canvas.dataset.view = [v.frameStart, v.frameEnd, v.valueMin, v.valueMax].join(',');
  g.fillStyle = '#1f2125';
  g.fillRect(0, 0, width, height);

  // The scene's frame range.
  const { frameStart, frameEnd } = session.scene.time;
  g.fillStyle = '#262a30';
  g.fillRect(v.x(frameStart), 0, v.x(frameEnd) - v.x(frameStart), height);

  // Grid and labels: frames along the bottom, values at the left.
  g.font = '11px system-ui, sans-serif';
  g.lineWidth = 1;
  const frameStep = Math.max(1, tickStep(v.scale.frames, 60));
  const valueStep = tickStep(v.scale.values, 36);
  g.strokeStyle = '#30343b';
  g.fillStyle = '#8c939c';
  g.textAlign = 'center';
  for (let f = Math.ceil(v.frameStart / frameStep) * frameStep; f <= v.frameEnd; f += frameStep) {
    const x = Math.round(v.x(f)) + 0.5;
    g.beginPath();
    g.moveTo(x, 0);
    g.lineTo(x, height);
    g.stroke();
    g.fillText(String(Math.round(f * 1000) / 1000), x, height - 4);
  }
  g.textAlign = 'left';
  for (let value = Math.ceil(v.valueMin / valueStep) * valueStep; value <= v.valueMax; value += valueStep) {
    const y = Math.round(v.y(value)) + 0.5;
    g.beginPath();
    g.moveTo(LEFT_MARGIN, y);
    g.lineTo(width, y);
    g.stroke();
    g.fillText(String(Math.round(value * 1e4) / 1e4), 4, y + 4);
  }

  // Curves, exactly: each Bezier segment with the control points evaluation uses.
  for (const { object, channel } of curves) {
    const c = object.channels[channel]!;
    const keys = c.keys;
    g.strokeStyle = AXIS_COLOURS[channel % 3]!;
    g.lineWidth = 1.5;
    g.beginPath();
    const first = keys[0]!;
    const last = keys[keys.length - 1]!;
    g.moveTo(0, v.y(first.value - endSlope(c, 'start') * (first.frame - v.frameAt(0))));
    g.lineTo(v.x(first.frame), v.y(first.value));
    for (let i = 0; i < keys.length - 1; i++) {
      const a = keys[i]!;
      const b = keys[i + 1]!;
      if (a.interpolation === 'CONSTANT') {
        g.lineTo(v.x(b.frame), v.y(a.value));
        g.lineTo(v.x(b.frame), v.y(b.value));
      } else if (a.interpolation === 'LINEAR') {
        g.lineTo(v.x(b.frame), v.y(b.value));
      } else {
        const [x1, y1, x2, y2] = bezierControlPoints(a, b);
        g.bezierCurveTo(v.x(a.frame + x1), v.y(a.value + y1), v.x(a.frame + x2), v.y(a.value + y2), v.x(b.frame), v.y(b.value));
      }
    }
    g.lineTo(width, v.y(last.value + endSlope(c, 'end') * (v.frameAt(width) - last.frame)));
    g.stroke();

    // Keys, and the handles of selected keys (at their length, or a third of it as the seed draws them).
    const f = thirds ? 1 / 3 : 1;
    for (const key of keys) {
      const x = v.x(key.frame);
      const y = v.y(key.value);
      const selected = selection.has(keyName(object.id, channel, key.id));
      if (selected) {
        g.strokeStyle = '#c9cdd2';
        g.lineWidth = 1;
        g.beginPath();
        g.moveTo(v.x(key.frame + key.inTangent.x * f), v.y(key.value + key.inTangent.y * f));
        g.lineTo(x, y);
        g.lineTo(v.x(key.frame + key.outTangent.x * f), v.y(key.value + key.outTangent.y * f));
        g.stroke();
        g.fillStyle = '#c9cdd2';
        for (const t of [key.inTangent, key.outTangent]) {
          g.beginPath();
          g.arc(v.x(key.frame + t.x * f), v.y(key.value + t.y * f), HANDLE_RADIUS, 0, Math.PI * 2);
          g.fill();
        }
      }
      g.fillStyle = selected ? '#ffb347' : '#e8eaed';
      g.fillRect(x - KEY_SIZE / 2, y - KEY_SIZE / 2, KEY_SIZE, KEY_SIZE);
    }
  }

  const x = v.x(session.frame);
  g.fillStyle = '#4c9aff';
  g.fillRect(Math.round(x) - 1, 0, 2, height);

  if (box) {
    g.strokeStyle = '#4c9aff';
    g.setLineDash([4, 3]);
    g.strokeRect(Math.min(box.x0, box.x1), Math.min(box.y0, box.y1), Math.abs(box.x1 - box.x0), Math.abs(box.y1 - box.y0));
    g.setLineDash([]);
  }
}
