/**
 * One very dense curve in headless Chromium: a cube whose Translate X has 1,000,000 Bezier keys (baked or captured
 * motion), the whole curve in view, the canvas at 1280×720 CSS pixels. The redraw of the graph editor and of the
 * dope sheet (its summary, object, group and channel rows), rasterising included, against the same redraws of a
 * curve of 10,000 keys in the same run: the target is a ratio of at most 2, which a drawing that does work per key
 * rather than per pixel cannot reach (100 times the keys).
 *
 * Run: npm run build && npm run bench:dense   (uses Debian's Chromium, as the tests do)
 */
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { Channel, createChannel } from '../../src/core/Channel.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import { writeSceneFile } from '../../src/cli/writeSceneFile.js';
import { keyValueRanges, segmentRanges } from '../../src/editor/curveDrawing.js';
import { launchBrowser, serveApp } from '../../test/e2e/browser.js';
import { median, random } from '../stats.js';
import { openOnPage } from './openOnPage.js';

const SAMPLES = 20;
const WARM_UP = 3;

/** A cube whose Translate X has `count` keys one frame apart: smooth, with a little noise. */
function denseScene(count: number): Scene {
  const rand = random(7);
  const scene = new Scene();
  scene.setTime({ frameStart: 0, frameEnd: count - 1, framesPerSecond: 24 });
  const id = scene.allocateId();
  const keys = Array.from({ length: count }, (_, k) => createKeyframe(scene.allocateId(), k, Math.sin((k / count) * 40) * 3 + (rand() - 0.5) * 0.4));
  scene.insertObject(new SceneObject(id, 'Cube', {}, [createChannel('TRANSLATE_X', keys, 'CONSTANT')]));
  return scene;
}

type Handle = { select(ids: number[]): void; redrawGraph(): number; redrawDopeSheet(): number };

/** Redraw times of one editor (graph or dope sheet), the warm-up dropped. */
async function redraws(page: Page, editor: 'redrawGraph' | 'redrawDopeSheet'): Promise<number[]> {
  return page.evaluate(
    ({ editor, samples, warmUp }) => {
      const p = (window as never as { playground: Handle }).playground;
      const times: number[] = [];
      for (let s = 0; s < samples + warmUp; s++) {
        const t = p[editor]();
        if (t < 0) throw new Error(`${editor}: the editor is not shown`);
        if (s >= warmUp) times.push(t);
      }
      return times;
    },
    { editor, samples: SAMPLES, warmUp: WARM_UP },
  );
}

/** Sizes a dock editor's canvas to 1280×720 CSS pixels (styles through the CSSOM, which the app's CSP allows). */
async function sizeCanvas(page: Page, editor: string, canvas: string): Promise<void> {
  await page.evaluate(
    ({ editor, canvas }) => {
      const area = document.querySelector(editor) as HTMLElement;
      Object.assign(area.style, { gridTemplateRows: '720px', height: '720px', gridTemplateColumns: '190px 1280px 210px' });
      (document.querySelector(canvas) as HTMLElement).style.height = '720px';
      (document.querySelector(canvas) as HTMLElement).style.width = '1280px';
    },
    { editor, canvas },
  );
  await page.keyboard.press('Home');
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

const folder = mkdtempSync(join(tmpdir(), 'apg-bench-dense-'));
const path = join(folder, 'dense.apg.xml');
const server = await serveApp(4392);
const browser = await launchBrowser();
const results: Record<string, { graph: number; dopeSheet: number; indexes: number }> = {};
try {
  for (const count of [10_000, 1_000_000]) {
    const scene = denseScene(count);
    const page = await browser.newPage({ viewport: { width: 1700, height: 1200 } });
    await page.goto(server.url);
    await page.waitForFunction(() => 'playground' in window);
    writeSceneFile(scene, path);
    await openOnPage(page, path, 'dense.apg.xml');
    await page.evaluate((id) => (window as never as { playground: Handle }).playground.select([id]), scene.objects[0]!.id);
    await page.keyboard.press('g');
    await page.waitForSelector('canvas.graph-canvas');
    await sizeCanvas(page, '.graph-editor', 'canvas.graph-canvas');
    const graph = median(await redraws(page, 'redrawGraph'));
    await page.keyboard.press('Shift+G');
    await page.waitForSelector('canvas.dope-sheet-canvas');
    await sizeCanvas(page, '.dope-sheet', 'canvas.dope-sheet-canvas');
    const dopeSheet = median(await redraws(page, 'redrawDopeSheet'));
    // What the first drawing after a change of the curve adds: its indexes (here in Node, as the editor's code runs
    // the same in both), median of three.
    const channel = scene.objects[0]!.channels[0]!;
    const indexes = median(
      [0, 1, 2].map(() => {
        const copy = new Channel(channel.type, channel.extrapolation, channel.data.slice());
        const t0 = performance.now();
        segmentRanges(copy);
        keyValueRanges(copy);
        return performance.now() - t0;
      }),
    );
    results[count] = { graph, dopeSheet, indexes };
    await page.close();
  }
  const [small, large] = [results[10_000]!, results[1_000_000]!];
  console.log('One curve, all of it in view, canvas 1280×720 CSS px, headless Chromium (software rendering): median redraw');
  console.log(`graph editor   1,000,000 keys ${large.graph.toFixed(2)} ms, 10,000 keys ${small.graph.toFixed(2)} ms: ratio ${(large.graph / small.graph).toFixed(2)} (target ≤ 2)`);
  console.log(`curve indexes  1,000,000 keys ${large.indexes.toFixed(0)} ms, 10,000 keys ${small.indexes.toFixed(1)} ms, made once per change of the curve (Node)`);
  console.log(`dope sheet     1,000,000 keys ${large.dopeSheet.toFixed(2)} ms, 10,000 keys ${small.dopeSheet.toFixed(2)} ms: ratio ${(large.dopeSheet / small.dopeSheet).toFixed(2)} (target ≤ 2)`);
} finally {
  await browser.close();
  server.stop();
  rmSync(folder, { recursive: true, force: true });
}
