import { readFileSync } from 'node:fs';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { readScene } from '../../src/io/readScene.js';
import { GraphSession, limitShift } from '../../src/editor/GraphSession.js';
import { KeyEditing } from '../../src/editor/KeyEditing.js';
import { EditorSession } from '../../src/editor/EditorSession.js';

const BALL = 2;

function ballGraph(): GraphSession {
  const session = new EditorSession(readScene(readFileSync('examples/bouncing-ball.apg.xml', 'utf8')), 'ball');
  session.select([BALL]);
  const graph = new GraphSession(new KeyEditing(session));
  graph.view.width = 800;
  graph.view.height = 300;
  graph.frameAll();
  return graph;
}

const heightKeys = (graph: GraphSession) => graph.session.scene.requireObject(BALL).channel('TRANSLATE_Y').keys;

describe('GraphSession', () => {
  it('limits a snapped shift to whole frames strictly inside the limits', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: -50, max: 50 }),
        fc.double({ min: -100, max: 100, noNaN: true }),
        fc.integer({ min: 1, max: 30 }),
        fc.integer({ min: 1, max: 30 }),
        (from, shift, before, after) => {
          const d = limitShift(shift, -before, after, from);
          expect(Number.isInteger(from + d)).toBe(true);
          expect(d).toBeGreaterThan(-before);
          expect(d).toBeLessThan(after);
          // Inside the limits the shift is the nearest whole frame.
          if (shift > -before + 0.5 && shift < after - 0.5) expect(d).toBe(Math.round(from + shift) - from);
        },
      ),
    );
    expect(limitShift(5, -Infinity, 2, null)).toBeCloseTo(1.99, 9);
  });

  it('a press on a selected key whose short handles sit on it grabs the key', () => {
    const graph = ballGraph();
    const key = heightKeys(graph)[2]!;
    graph.select([key.id], 'replace');
    // Zoomed out so far that both handles are within a pixel of the key.
    graph.view.zoom(40, graph.view.x(key.frame), graph.view.y(key.value));
    const [curve] = graph.curves().filter((c) => c.channel === 1);
    const onHandle = { x: graph.view.x(key.frame + key.outTangent.x / 3), y: graph.view.y(key.value + key.outTangent.y / 3) };
    expect(Math.hypot(onHandle.x - graph.view.x(key.frame), onHandle.y - graph.view.y(key.value))).toBeLessThan(2);
    expect(Math.hypot(onHandle.x - graph.view.x(key.frame), onHandle.y - graph.view.y(key.value))).toBeGreaterThan(0);
    expect(graph.hitTest(onHandle.x, onHandle.y, [curve!])?.kind).toBe('key');
    // Zoomed in, the handle is hit where it is.
    graph.view.zoom(1 / 400, graph.view.x(key.frame), graph.view.y(key.value));
    const hx = graph.view.x(key.frame + key.outTangent.x / 3);
    const hy = graph.view.y(key.value + key.outTangent.y / 3);
    expect(graph.hitTest(hx, hy, [curve!])).toMatchObject({ kind: 'handle', side: 'out' });
  });

  it('copies keys and pastes them at the current frame onto the same channel, as one undo step', () => {
    const graph = ballGraph();
    const [, k12, k24] = heightKeys(graph);
    graph.select([k12!.id, k24!.id], 'replace');
    graph.copy();
    graph.session.setFrame(60);
    graph.paste();
    const frames = heightKeys(graph).map((k) => k.frame);
    expect(frames).toEqual([0, 12, 24, 36, 48, 60, 72]);
    expect(graph.selection.size).toBe(2);
    graph.session.history.undo();
    expect(heightKeys(graph).map((k) => k.frame)).toEqual([0, 12, 24, 36, 48]);
  });

  it('pastes nothing onto a locked curve, and says so', () => {
    const graph = ballGraph();
    const [, k12] = heightKeys(graph);
    graph.select([k12!.id], 'replace');
    graph.copy();
    graph.toggleLocked(graph.curves().find((c) => c.channel === 1)!.name);
    graph.session.setFrame(60);
    const revision = graph.session.history.revision;
    graph.paste();
    expect(heightKeys(graph).map((k) => k.frame)).toEqual([0, 12, 24, 36, 48]);
    expect(graph.session.history.revision).toBe(revision);
    expect(graph.keys.message).toBe('The curves to paste onto are locked.');
  });

  it('Ctrl+click in empty space of the normalised view keys the first curve at the value under the pointer', () => {
    const graph = ballGraph();
    graph.set('normalised', true);
    const [first] = graph.curves();
    expect(first!.channel).toBe(0);
    // TRANSLATE_X runs from -6 to 6: normalised, 1.2 on screen is 7.2.
    graph.insertAt(graph.view.x(10), graph.view.y(1.2));
    const key = graph.session.scene.requireObject(BALL).channel('TRANSLATE_X').keys.find((k) => k.frame === 10)!;
    expect(key.value).toBeCloseTo(7.2, 9);
  });

  it('a refused edit changes nothing and says why', () => {
    const graph = ballGraph();
    const [k0, k12] = heightKeys(graph);
    graph.select([k0!.id, k12!.id], 'replace');
    const before = heightKeys(graph);
    graph.setFields({ frame: 5 });
    expect(heightKeys(graph)).toBe(before);
    expect(graph.keys.message).toMatch(/two keys on frame 5/);
    expect(graph.session.history.canUndo).toBe(false);
  });

  it('one drag update of many channels tells the views once', async () => {
    const graph = ballGraph();
    graph.select(
      graph.curves().flatMap((c) => c.object.channels[c.channel]!.keys.map((k) => k.id)),
      'replace',
    );
    let calls = 0;
    graph.session.subscribe(() => calls++);
    const drag = graph.beginKeyDrag(heightKeys(graph)[0]!);
    drag.update(0, 0.5);
    drag.update(0, 1);
    await Promise.resolve();
    expect(calls).toBe(1);
    drag.commit();
  });
});
