/**
 * The dope sheet in headless Chromium with 1,000 objects × 9 channels × 10 keys (90,000 keys), all objects selected
 * and shown, the canvas at 1280×720 CSS pixels showing frames 0 to 240:
 *
 * - Redraw, rasterising included, in two states: every row expanded (13,001 rows: summary, objects, groups,
 *   channels), and every object collapsed to its row (1,001 rows). The rows on screen are drawn (about 35 of them).
 *   The reference, measured in the same page and interleaved with ours, is the plainest Canvas 2D drawing of the same
 *   diamonds at precomputed positions: the background, then one path and one fill per diamond. The ratio is what
 *   the dope sheet's merging, bars, names, ruler and batching cost (or save) against it.
 * - Redraw after the key selection changed (between two selections of 1,000 keys each, as a box selects them): which
 *   diamonds are selected is counted again for the rows on screen, the summary's from all 90,000 keys. Beside the
 *   same reference, for scale; the target is the redraw's.
 *
 * Run: npm run build && npm run bench:dopesheet   (uses Debian's Chromium, as the tests do)
 */
import type { Page } from 'playwright-core';
import { createChannel } from '../../src/core/Channel.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import { CHANNEL_TYPES, type Interpolation } from '../../src/core/types.js';
import { writeScene } from '../../src/io/writeScene.js';
import { DopeSheetSession } from '../../src/editor/DopeSheetSession.js';
import { EditorSession } from '../../src/editor/EditorSession.js';
import { KeyEditing } from '../../src/editor/KeyEditing.js';
import { DIAMOND } from '../../src/ui/dopesheet/drawDopeSheet.js';
import { launchBrowser, serveApp } from '../../test/e2e/browser.js';
import { median, random } from '../stats.js';

const OBJECTS = 1000;
const KEYS_PER_CHANNEL = 10;
const SAMPLES = 40;
const WARM_UP = 5;

function keyedScene(): Scene {
  const rand = random(16);
  const scene = new Scene();
  scene.setTime({ frameStart: 0, frameEnd: 240, framesPerSecond: 24 });
  for (let o = 0; o < OBJECTS; o++) {
    const id = scene.allocateId();
    const channels = CHANNEL_TYPES.map((type) => {
      let value = rand() * 10;
      // A key in each 24 frames; some segments hold (CONSTANT, or a repeated value), some are linear.
      const keys = Array.from({ length: KEYS_PER_CHANNEL }, (_, k) => {
        const r = rand();
        const interpolation: Interpolation = r < 0.2 ? 'CONSTANT' : r < 0.4 ? 'LINEAR' : 'BEZIER';
        if (rand() > 0.15) value = rand() * 10;
        return createKeyframe(scene.allocateId(), k * 24 + Math.floor(rand() * 24), value, { interpolation, handle: 'VECTOR' });
      });
      return createChannel(type, keys, 'CONSTANT');
    });
    scene.insertObject(new SceneObject(id, 'Cube', { name: `Cube ${o + 1}` }, channels));
  }
  return scene;
}

type Handle = {
  loadSceneXML(t: string): boolean;
  select(ids: number[]): void;
  selectKeys(ids: number[]): void;
  redrawDopeSheet(): number;
};

/** The diamonds the dope sheet draws for a state of its view, as (x, y) centres: computed here with the editor engine. */
function diamondCentres(scene: Scene, expanded: boolean, view: { frameStart: number; frameEnd: number; scrollTop: number; width: number; height: number }): number[] {
  const session = new EditorSession(scene, null);
  session.select(scene.objects.map((o) => o.id));
  const dopeSheet = new DopeSheetSession(new KeyEditing(session));
  dopeSheet.setAllExpanded(expanded);
  Object.assign(dopeSheet.view, view);
  const v = dopeSheet.view;
  const rows = dopeSheet.rows();
  const [first, last] = v.visibleRows(rows.length);
  const centres: number[] = [];
  for (let r = first; r < last; r++) {
    const y = Math.round(v.rowTop(r) + v.rowHeight / 2);
    const columns = dopeSheet.columns(rows[r]!);
    for (let i = 0; i < columns.length; i++) {
      const x = Math.round(v.x(columns.frame(i)));
      if (x >= v.listWidth - DIAMOND && x <= v.width + DIAMOND) centres.push(x, y);
    }
  }
  return centres;
}

/** Ours and the reference, alternated so that both see the same machine state; `between` runs before each of ours. */
async function redrawTimes(page: Page, centres: number[], between: 'nothing' | 'select'): Promise<{ ours: number[]; plain: number[] }> {
  return page.evaluate(
    ({ samples, warmUp, centres, size, between, selections }) => {
      const p = (window as never as { playground: Handle }).playground;
      const canvas = document.querySelector('canvas.dope-sheet-canvas') as HTMLCanvasElement;
      const g = canvas.getContext('2d')!;
      const ours: number[] = [];
      const plain: number[] = [];
      for (let s = 0; s < samples + warmUp; s++) {
        const t0 = performance.now();
        g.setTransform(devicePixelRatio, 0, 0, devicePixelRatio, 0, 0);
        g.fillStyle = '#1f2125';
        g.fillRect(0, 0, canvas.clientWidth, canvas.clientHeight);
        g.fillStyle = '#e8eaed';
        for (let i = 0; i < centres.length; i += 2) {
          const x = centres[i]!;
          const y = centres[i + 1]!;
          g.beginPath();
          g.moveTo(x, y - size);
          g.lineTo(x + size, y);
          g.lineTo(x, y + size);
          g.lineTo(x - size, y);
          g.closePath();
          g.fill();
        }
        g.getImageData(0, 0, 1, 1);
        const reference = performance.now() - t0;
        if (between === 'select') p.selectKeys(selections[s % 2]!);
        const time = p.redrawDopeSheet();
        if (s >= warmUp) {
          plain.push(reference);
          ours.push(time);
        }
      }
      return { ours, plain };
    },
    { samples: SAMPLES, warmUp: WARM_UP, centres, size: DIAMOND, between, selections: between === 'select' ? keySelections : [] },
  );
}

const scene = keyedScene();
const allKeyIds = scene.objects.flatMap((o) => o.channels.flatMap((c) => c.keys.map((k) => k.id)));
/** Two selections of 1,000 keys spread over the scene: every 90th key, from the first and from the 45th. */
const keySelections = [0, 45].map((from) => allKeyIds.filter((_, i) => i % 90 === from));
const server = await serveApp(4318);
const browser = await launchBrowser();
try {
  const page = await browser.newPage({ viewport: { width: 1700, height: 1200 } });
  await page.goto(server.url);
  await page.waitForFunction(() => 'playground' in window);
  await page.evaluate((text) => (window as never as { playground: Handle }).playground.loadSceneXML(text), writeScene(scene));
  await page.evaluate((ids) => (window as never as { playground: Handle }).playground.select(ids), scene.objects.map((o) => o.id));
  await page.keyboard.press('Shift+G');
  await page.waitForSelector('canvas.dope-sheet-canvas');
  // The dope sheet's canvas at 1280×720 CSS pixels (styles set through the CSSOM, which the app's CSP allows).
  await page.evaluate(() => {
    const sheet = document.querySelector('.dope-sheet') as HTMLElement;
    Object.assign(sheet.style, { width: '1280px', height: '748px', gridTemplateRows: '28px 720px' });
  });
  const canvas = page.locator('canvas.dope-sheet-canvas');
  await canvas.hover();
  await page.keyboard.press('Home');
  const settle = () => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const view = async () => {
    await settle();
    const [frameStart, frameEnd, scrollTop] = (await canvas.getAttribute('data-view'))!.split(',').map(Number) as [number, number, number];
    const [width, height] = await canvas.evaluate((c: HTMLCanvasElement) => [c.clientWidth, c.clientHeight]);
    return { frameStart, frameEnd, scrollTop, width: width!, height: height! };
  };
  const size = await canvas.evaluate((c: HTMLCanvasElement) => `${c.clientWidth}×${c.clientHeight} CSS px, ${c.width}×${c.height} device px`);

  const results: [string, number, { ours: number[]; plain: number[] }][] = [];
  for (const [state, menuItem] of [
    ['all 13,001 rows expanded', 'Expand All Channels'],
    ['objects collapsed, 1,001 rows', 'Collapse All Channels'],
  ] as const) {
    await page.getByRole('menuitem', { name: 'Channel', exact: true }).click();
    await page.getByRole('menuitem', { name: menuItem }).click();
    const shown = await view();
    const centres = diamondCentres(keyedScene(), state.startsWith('all'), shown);
    results.push([`${state}, view unchanged`, centres.length / 2, await redrawTimes(page, centres, 'nothing')]);
    results.push([`${state}, after a selection change`, centres.length / 2, await redrawTimes(page, centres, 'select')]);
  }

  console.log(`Dope sheet in headless Chromium (software rendering): ${OBJECTS} objects × 9 channels × ${KEYS_PER_CHANNEL} keys, canvas ${size}`);
  for (const [name, diamonds, { ours, plain }] of results) {
    const [o, r] = [median(ours), median(plain)];
    const target = name.endsWith('view unchanged') ? ' (target ≤ 1)' : '';
    console.log(`${name.padEnd(56)} ours median ${o.toFixed(2)} ms, plain reference ${r.toFixed(2)} ms (${diamonds} diamonds): ratio ${(o / r).toFixed(2)}${target}`);
  }
} finally {
  await browser.close();
  server.stop();
}
