import { describe, expect, it } from 'vitest';
import { cubeGraph } from '../support/cubeGraph.js';
import type { GraphSession } from '../../src/editor/GraphSession.js';

const heightKeys = (graph: GraphSession) => graph.session.selectedObjects()[0]!.channel('TRANSLATE_Y').keys;
const inView = (graph: GraphSession, frame: number, value: number) => {
  const v = graph.view;
  return frame >= v.frameStart && frame <= v.frameEnd && value >= v.valueMin && value <= v.valueMax;
};

describe('framing the graph editor', () => {
  it('Home shows the whole curve between the keys, a Bezier’s and an easing’s overshoot too, and the handles drawn', () => {
    const graph = cubeGraph([
      [101, 0, 0, { handle: 'FREE', outTangent: { x: 4, y: 30 } }],
      [102, 12, 1, { handle: 'FREE', inTangent: { x: -4, y: 30 }, interpolation: 'ELASTIC', easing: 'EASE_OUT', amplitude: 6 }],
      [103, 24, 2],
    ]);
    const id = graph.session.selectedObjects()[0]!.id;
    for (const thirds of [true, false]) {
      graph.set('thirds', thirds);
      graph.select([heightKeys(graph)[2]!.id], 'replace');
      graph.frameAll();
      for (let frame = 0; frame <= 24; frame += 0.25) {
        expect(inView(graph, frame, graph.session.evaluator.evaluateChannel(id, 'TRANSLATE_Y', frame))).toBe(true);
      }
      // The selected key's handles, drawn at a third of their length or at all of it.
      const last = heightKeys(graph)[2]!;
      const f = thirds ? 1 / 3 : 1;
      expect(inView(graph, last.frame + last.inTangent.x * f, last.value + last.inTangent.y * f)).toBe(true);
      expect(inView(graph, last.frame + last.outTangent.x * f, last.value + last.outTangent.y * f)).toBe(true);
    }
  });

  it('a view framed on all keys frames them again when keys arrive, until the user pans, zooms or frames the selection', () => {
    const graph = cubeGraph([[101, 0, 0]]);
    const session = graph.session;
    const id = session.selectedObjects()[0]!.id;
    const keyAt = (frame: number, value: number) => {
      session.setFrame(frame);
      session.setAutoKey(true);
      session.edit([{ id, channel: 1, value }]);
    };
    graph.frameAll();
    expect(inView(graph, 24, 0)).toBe(false);
    keyAt(24, 5);
    graph.followKeys();
    expect(inView(graph, 24, 5)).toBe(true);
    expect(inView(graph, 0, 0)).toBe(true);

    graph.view.pan(30, 0);
    keyAt(60, 9);
    graph.followKeys();
    expect(inView(graph, 60, 9)).toBe(false);

    graph.frameAll();
    graph.select([heightKeys(graph)[0]!.id], 'replace');
    graph.frameSelected();
    keyAt(90, 2);
    graph.followKeys();
    expect(inView(graph, 90, 2)).toBe(false);
  });

  it('Ctrl+click selects the key it inserts, on the curve and off it', () => {
    const graph = cubeGraph([
      [101, 0, 0],
      [102, 20, 4],
    ]);
    graph.frameAll();
    const id = graph.session.selectedObjects()[0]!.id;
    graph.select([101], 'replace');
    const onCurve = graph.session.evaluator.evaluateChannel(id, 'TRANSLATE_Y', 10);
    graph.insertAt(graph.view.x(10), graph.view.y(onCurve));
    const inserted = heightKeys(graph).find((k) => k.frame === 10)!;
    expect([...graph.selection]).toEqual([inserted.id]);
    // Off the curve: the active channel, at the value under the pointer.
    graph.setActive(graph.curves()[0]!.name);
    graph.insertAt(graph.view.x(15), graph.view.y(graph.view.valueMax - 0.1 * (graph.view.valueMax - graph.view.valueMin)));
    expect([...graph.selection]).toEqual([heightKeys(graph).find((k) => k.frame === 15)!.id]);
  });
});
