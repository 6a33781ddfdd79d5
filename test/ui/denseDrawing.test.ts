import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { createChannel } from '../../src/core/Channel.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import { DopeSheetSession } from '../../src/editor/DopeSheetSession.js';
import { EditorSession } from '../../src/editor/EditorSession.js';
import { GraphSession } from '../../src/editor/GraphSession.js';
import { KeyEditing } from '../../src/editor/KeyEditing.js';
import { drawDopeSheet } from '../../src/ui/dopesheet/drawDopeSheet.js';
import { drawGraph } from '../../src/ui/graph/drawGraph.js';

/**
 * The key editors' drawing of one very dense curve, counted on a recording canvas: the calls that put shapes on
 * the canvas (each a piece of a path the rasteriser fills or strokes) grow with the canvas's pixels, not with the
 * keys. A curve of 200,000 keys on 1,000 pixels drew 200,000 segments and 200,000 squares, and its dope sheet rows
 * 800,000 diamonds.
 */

const WIDTH = 1000;
const HEIGHT = 400;
const SHAPES = new Set(['moveTo', 'lineTo', 'bezierCurveTo', 'rect', 'fillRect', 'arc', 'roundRect', 'strokeRect', 'fillText']);

/** A 2D context that counts the calls adding shapes (directly or through a Path2D), and accepts every other call. */
function recordingCanvas(): { canvas: HTMLCanvasElement; shapes: () => number } {
  let shapes = 0;
  const context = new Proxy({} as Record<string | symbol, unknown>, {
    get(target, name) {
      if (name in target) return target[name];
      if (name === 'measureText') return (text: string) => ({ width: text.length * 6 });
      return () => {
        if (SHAPES.has(String(name))) shapes++;
        return undefined;
      };
    },
    set(target, name, value) {
      target[name] = value;
      return true;
    },
  });
  const canvas = { clientWidth: WIDTH, clientHeight: HEIGHT, width: 0, height: 0, dataset: {}, getContext: () => context };
  return { canvas: canvas as unknown as HTMLCanvasElement, shapes: () => shapes };
}

beforeAll(() => {
  const path = class {
    constructor() {
      return new Proxy(this, { get: (_, name) => (SHAPES.has(String(name)) ? () => shapeCount.count++ : () => {}) });
    }
  };
  Object.assign(globalThis, { window: { devicePixelRatio: 1 }, Path2D: path });
});
afterAll(() => {
  delete (globalThis as { window?: unknown }).window;
  delete (globalThis as { Path2D?: unknown }).Path2D;
});
const shapeCount = { count: 0 };

/** The editor with a cube whose Translate X has `count` keys, one a frame, all in view. */
function denseGraph(count: number): GraphSession {
  const scene = new Scene();
  scene.setTime({ frameStart: 0, frameEnd: count - 1, framesPerSecond: 24 });
  const id = scene.allocateId();
  const keys = Array.from({ length: count }, (_, k) => createKeyframe(scene.allocateId(), k, Math.sin(k / 3000) * 2 + Math.sin(k * 7.1) * 0.3));
  scene.insertObject(new SceneObject(id, 'Cube', {}, [createChannel('TRANSLATE_X', keys, 'CONSTANT')]));
  const session = new EditorSession(scene, 'dense');
  session.select([id]);
  const graph = new GraphSession(new KeyEditing(session));
  graph.view.width = WIDTH;
  graph.view.height = HEIGHT;
  graph.frameAll();
  return graph;
}

describe('a curve of 200,000 keys in view', () => {
  const graph = denseGraph(200_000);
  const allKeys = graph.session.scene.objects[0]!.channels[0]!;

  it('draws in the graph editor with a few shapes per pixel column, selected keys and all', () => {
    for (const selected of [[], [allKeys.keyId(5), allKeys.keyId(100_000)], Array.from({ length: 50_000 }, (_, k) => allKeys.keyId(k * 4))]) {
      graph.select(selected, 'replace');
      const { canvas, shapes } = recordingCanvas();
      shapeCount.count = 0;
      drawGraph(canvas, graph, graph.curves());
      expect(shapes() + shapeCount.count).toBeLessThanOrEqual(20 * WIDTH);
    }
  });

  it('draws in the dope sheet with a few shapes per pixel column in each of its rows', () => {
    const dopeSheet = new DopeSheetSession(graph.keys);
    dopeSheet.setAllExpanded(true);
    dopeSheet.view.width = WIDTH;
    dopeSheet.view.height = HEIGHT;
    dopeSheet.view.fit(0, 200_000);
    const rows = dopeSheet.rows().length;
    expect(rows).toBe(4);
    graph.select(Array.from({ length: 50_000 }, (_, k) => allKeys.keyId(k * 4)), 'replace');
    const { canvas, shapes } = recordingCanvas();
    shapeCount.count = 0;
    drawDopeSheet(canvas, dopeSheet);
    expect(shapes() + shapeCount.count).toBeLessThanOrEqual(rows * 8 * WIDTH);
  });
});
