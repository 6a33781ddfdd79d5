/**
 * The graph editor in headless Chromium with 10,000 keys on 90 curves (10 objects × 9 channels), all in view:
 *
 * - Full redraw, rasterising included, with the canvas at 1280×720 CSS pixels; the reference in the same run is the
 *   same curves' Bezier segments and key squares drawn with the plainest Canvas 2D code (one stroke per curve, one
 *   fillRect per key), so the ratio is what the editor's grid, labels, handles and extrapolation cost on top.
 * - Dragging 1,000 selected keys in time, as retiming does (snapping off, so every move of the pointer within 20
 *   pixels moves them), each move followed by the next animation frame (the graph redrawn, the 3D viewport rendered
 *   with the objects where the moved keys put them); updates per second from the median move, one selected key as
 *   the reference.
 *
 * Run: npm run build && npm run bench:graph   (uses Debian's Chromium, as the tests do)
 */
import type { Page } from 'playwright-core';
import { createChannel } from '../../src/core/Channel.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import { bezierControlPoints } from '../../src/core/Segment.js';
import { CHANNEL_TYPES } from '../../src/core/types.js';
import { writeScene } from '../../src/io/writeScene.js';
import { launchBrowser, serveApp } from '../../test/e2e/browser.js';
import { median, random } from '../stats.js';

const OBJECTS = 10;
const KEYS = 10_000;
const SAMPLES = 40;

function keyedScene(): Scene {
  const rand = random(11);
  const scene = new Scene();
  scene.setTime({ frameStart: 0, frameEnd: 240, framesPerSecond: 24 });
  const curves = OBJECTS * CHANNEL_TYPES.length;
  for (let o = 0; o < OBJECTS; o++) {
    const id = scene.allocateId();
    const channels = CHANNEL_TYPES.map((type, c) => {
      const curve = o * CHANNEL_TYPES.length + c;
      const count = Math.floor(KEYS / curves) + (curve < KEYS % curves ? 1 : 0);
      // Dense keys as baked or captured motion has them: smooth, with a little noise, in each channel's usual range.
      const [base, amplitude] = c < 3 ? [(o - 5) * 1.5, 2] : c < 6 ? [0, 90] : [1, 0.3];
      const phase = rand() * 6;
      const value = (k: number) => base + amplitude * (Math.sin(k * 0.2 + phase) + (rand() - 0.5) * 0.1);
      const keys = Array.from({ length: count }, (_, k) => createKeyframe(scene.allocateId(), k * 2, value(k)));
      return createChannel(type, keys, 'CONSTANT');
    });
    scene.insertObject(new SceneObject(id, 'Cube', {}, channels));
  }
  return scene;
}

type Handle = {
  loadSceneXML(t: string): boolean;
  select(ids: number[]): void;
  selectKeys(ids: number[]): void;
  redrawGraph(): number;
  evaluate(id: number, channel: string, frame: number): number;
};

/**
 * Milliseconds per pointer move while dragging the selected keys: the event's handling (the edit, the panels) and
 * the whole update until the next frame has been drawn (graph and viewport).
 */
async function dragTimes(page: Page, from: { x: number; y: number }): Promise<{ handler: number[]; update: number[] }> {
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  const times = await page.evaluate(
    async ({ x, y, samples }) => {
      const canvas = document.querySelector('canvas.graph-canvas')!;
      const handler: number[] = [];
      const update: number[] = [];
      for (let i = 1; i <= samples + 5; i++) {
        const start = performance.now();
        canvas.dispatchEvent(new PointerEvent('pointermove', { clientX: x - 1 - (i % 20), clientY: y, pointerId: 1, bubbles: true }));
        const handled = performance.now();
        await new Promise((r) => requestAnimationFrame(() => setTimeout(r, 0)));
        if (i > 5) {
          handler.push(handled - start);
          update.push(performance.now() - start);
        }
      }
      return { handler, update };
    },
    { ...from, samples: SAMPLES },
  );
  await page.mouse.up();
  return times;
}

const scene = keyedScene();
const server = await serveApp(4391);
const browser = await launchBrowser();
/** The editor with the scene open, all objects selected and the graph editor showing all curves. */
async function openEditor(width: number, height: number): Promise<Page> {
  const page = await browser.newPage({ viewport: { width, height } });
  await page.goto(server.url);
  await page.waitForFunction(() => 'playground' in window);
  await page.evaluate((text) => (window as never as { playground: Handle }).playground.loadSceneXML(text), writeScene(scene));
  await page.evaluate((ids) => (window as never as { playground: Handle }).playground.select(ids), scene.objects.map((o) => o.id));
  await page.keyboard.press('g');
  await page.waitForSelector('canvas.graph-canvas');
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  return page;
}

/** The window the graph editor shows: first and last frame, lowest and highest value. */
async function graphView(page: Page): Promise<[number, number, number, number]> {
  return (await page.getAttribute('canvas.graph-canvas', 'data-view'))!.split(',').map(Number) as [number, number, number, number];
}

try {
  const page = await openEditor(1700, 1200);
  // The graph editor's canvas at 1280×720 CSS pixels (styles set through the CSSOM, which the app's CSP allows).
  await page.evaluate(() => {
    const editor = document.querySelector('.graph-editor') as HTMLElement;
    Object.assign(editor.style, { gridTemplateRows: '720px', height: '720px', gridTemplateColumns: '190px 1280px 210px' });
    (document.querySelector('canvas.graph-canvas') as HTMLElement).style.height = '720px';
  });
  await page.keyboard.press('Home');
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const size = await page.evaluate(() => {
    const c = document.querySelector('canvas.graph-canvas') as HTMLCanvasElement;
    return `${c.clientWidth}×${c.clientHeight} CSS px, ${c.width}×${c.height} device px`;
  });

  // Redraw: the editor's drawing and the plain reference, alternated so both see the same machine state.
  const view = await graphView(page);
  const segments: number[] = [];
  const keyPoints: number[] = [];
  for (const o of scene.objects) {
    for (const c of o.channels) {
      for (let i = 0; i < c.keys.length; i++) {
        const a = c.keys[i]!;
        keyPoints.push(a.frame, a.value);
        const b = c.keys[i + 1];
        if (!b) continue;
        const [x1, y1, x2, y2] = bezierControlPoints(a, b);
        segments.push(a.frame, a.value, a.frame + x1, a.value + y1, a.frame + x2, a.value + y2, b.frame, b.value);
      }
      segments.push(NaN);
    }
  }
  const redraw = await page.evaluate(
    ({ samples, view: [f0, f1, v0, v1], segments, keyPoints }) => {
      const p = (window as never as { playground: Handle }).playground;
      const canvas = document.querySelector('canvas.graph-canvas') as HTMLCanvasElement;
      const g = canvas.getContext('2d')!;
      const w = canvas.clientWidth;
      const h = canvas.clientHeight;
      const sx = w / (f1 - f0);
      const sy = h / (v1 - v0);
      const editor: number[] = [];
      const plain: number[] = [];
      for (let s = 0; s < samples + 5; s++) {
        const t0 = performance.now();
        g.setTransform(devicePixelRatio, 0, 0, devicePixelRatio, 0, 0);
        g.fillStyle = '#1f2125';
        g.fillRect(0, 0, w, h);
        g.strokeStyle = '#57ab5a';
        g.lineWidth = 1;
        g.beginPath();
        let start = true;
        for (let i = 0; i < segments.length; ) {
          if (Number.isNaN(segments[i])) {
            g.stroke();
            g.beginPath();
            start = true;
            i++;
            continue;
          }
          if (start) g.moveTo((segments[i]! - f0) * sx, h - (segments[i + 1]! - v0) * sy);
          start = false;
          g.bezierCurveTo(
            (segments[i + 2]! - f0) * sx,
            h - (segments[i + 3]! - v0) * sy,
            (segments[i + 4]! - f0) * sx,
            h - (segments[i + 5]! - v0) * sy,
            (segments[i + 6]! - f0) * sx,
            h - (segments[i + 7]! - v0) * sy,
          );
          i += 8;
        }
        g.fillStyle = '#e8eaed';
        for (let i = 0; i < keyPoints.length; i += 2) g.fillRect((keyPoints[i]! - f0) * sx - 3.5, h - (keyPoints[i + 1]! - v0) * sy - 3.5, 7, 7);
        g.getImageData(0, 0, 1, 1);
        const reference = performance.now() - t0;
        const ours = p.redrawGraph();
        if (s >= 5) {
          plain.push(reference);
          editor.push(ours);
        }
      }
      return { editor, plain };
    },
    { samples: SAMPLES, view, segments, keyPoints },
  );

  await page.close();

  // Dragging, in the editor's own layout at 1280×720: 1,000 selected keys (the first keys of each curve), then one
  // key, grabbed at the first object's TRANSLATE_X key on frame 0.
  const editor = await openEditor(1280, 720);
  await editor.getByRole('checkbox', { name: 'Snap to frames' }).uncheck();
  const dragView = await graphView(editor);
  const thousand: number[] = [];
  const curves = scene.objects.flatMap((o) => o.channels);
  for (let k = 0; thousand.length < 1000; k++) for (const c of curves) if (thousand.length < 1000 && c.keys[k]) thousand.push(c.keys[k]!.id);
  const grabbed = scene.objects[0]!.channels[0]!.keys[0]!;
  const box = (await editor.locator('canvas.graph-canvas').boundingBox())!;
  const [f0, f1, v0, v1] = dragView;
  const at = { x: box.x + ((grabbed.frame - f0) / (f1 - f0)) * box.width, y: box.y + box.height - ((grabbed.value - v0) / (v1 - v0)) * box.height };
  const times = { many: { handler: [] as number[], update: [] as number[] }, one: { handler: [] as number[], update: [] as number[] } };
  for (let round = 0; round < 2; round++) {
    for (const [name, ids] of [['many', thousand], ['one', [grabbed.id]]] as [keyof typeof times, number[]][]) {
      await editor.evaluate((list) => (window as never as { playground: Handle }).playground.selectKeys(list), ids);
      const t = await dragTimes(editor, at);
      const value = await editor.evaluate((id) => (window as never as { playground: Handle }).playground.evaluate(id, 'TRANSLATE_X', 0), scene.objects[0]!.id);
      if (value === grabbed.value) throw new Error('the drag did not move the grabbed key');
      times[name].handler.push(...t.handler);
      times[name].update.push(...t.update);
      await editor.keyboard.press('Control+z');
    }
  }

  const editorMs = median(redraw.editor);
  const plainMs = median(redraw.plain);
  const manyMs = median(times.many.update);
  const oneMs = median(times.one.update);
  console.log(`Graph editor in headless Chromium (software rendering): ${KEYS} keys on ${curves.length} curves, canvas ${size}`);
  console.log(`full redraw          median ${editorMs.toFixed(2)} ms (target ≤ 8 ms)`);
  console.log(`plain reference      median ${plainMs.toFixed(2)} ms (same segments and keys, nothing else): ratio ${(editorMs / plainMs).toFixed(2)}`);
  console.log(`Dragging in the editor at 1280×720, each pointer move followed by the next frame (graph and viewport drawn):`);
  console.log(`drag 1,000 keys      median ${manyMs.toFixed(1)} ms per update = ${(1000 / manyMs).toFixed(0)} updates/s (target ≥ 30); handling the move ${median(times.many.handler).toFixed(1)} ms`);
  console.log(`drag 1 key           median ${oneMs.toFixed(1)} ms per update = ${(1000 / oneMs).toFixed(0)} updates/s; handling ${median(times.one.handler).toFixed(1)} ms: ratio ${(manyMs / oneMs).toFixed(2)}`);
} finally {
  await browser.close();
  server.stop();
}
