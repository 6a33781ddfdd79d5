/**
 * Playback in headless Chromium of a scene of 1,000 animated objects: per frame, the time for evaluation plus scene
 * update, and the time for rendering (medians). Also the time from navigation to an interactive editor, the DOM
 * mutations of the panels during playback, and the size of the app's bundle.
 *
 * The panels follow playback: the frame field and the selected object's fields show every played frame. So the
 * mutations are told apart by what they change: those on a field or a key button whose text, state or pressed
 * state changed in that frame show the frame; any other (a write of what was already there, a panel drawn anew)
 * is waste, and should be none.
 *
 * Run: npm run build && npm run bench:browser   (uses Debian's Chromium, as the tests do)
 */
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { createChannel } from '../../src/core/Channel.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import { CHANNEL_TYPES, type ObjectType } from '../../src/core/types.js';
import { writeScene } from '../../src/io/writeScene.js';
import { launchBrowser, serveApp } from '../../test/e2e/browser.js';
import { median, random } from '../stats.js';

const OBJECTS = Number(process.argv[2] ?? 1000);
const FRAMES = 240;

function animatedScene(): Scene {
  const rand = random(3);
  const scene = new Scene();
  scene.setTime({ frameStart: 0, frameEnd: FRAMES, framesPerSecond: 24 });
  const types: ObjectType[] = ['Cube', 'Sphere', 'Teapot'];
  for (let o = 0; o < OBJECTS; o++) {
    const id = scene.allocateId();
    const channels = CHANNEL_TYPES.map((type, c) => {
      const base = c < 3 ? (rand() - 0.5) * 60 : c < 6 ? 0 : 0.5;
      const range = c < 3 ? 3 : c < 6 ? 180 : 0.3;
      const keys = Array.from({ length: 10 }, (_, k) => createKeyframe(scene.allocateId(), k * 24, base + (rand() - 0.5) * range));
      return createChannel(type, keys, 'CONSTANT');
    });
    scene.insertObject(new SceneObject(id, types[o % 3]!, { color: { r: rand(), g: rand(), b: rand() } }, channels));
  }
  return scene;
}

const xml = writeScene(animatedScene());
const server = await serveApp(4390);
const browser = await launchBrowser();
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  const t0 = Date.now();
  await page.goto(server.url);
  await page.waitForFunction(() => 'playground' in window && document.querySelector('.viewport-host canvas') !== null);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const interactive = Date.now() - t0;

  await page.evaluate((text) => {
    const p = (window as never as { playground: { loadSceneXML(t: string): boolean; select(ids: number[]): void } }).playground;
    p.loadSceneXML(text);
    // The first object: the object panel shows its animated fields.
    p.select([1]);
  }, xml);
  const result = (await page.evaluate(async (frames) => {
    const p = (window as never as { playground: { frameTiming(): { update: number; render: number }; getFrame(): number } }).playground;
    (document.querySelector('button[aria-label="Play"]') as HTMLButtonElement).click();
    // (No local function declarations in here: the script runner would wrap them in a helper the page lacks.)
    await new Promise((r) => requestAnimationFrame(r));
    await new Promise((r) => requestAnimationFrame(r));
    // From here on, count DOM changes in the panels (the frame counter in the viewport corner may change). A field
    // or a key button is one thing shown: what it shows is its text, its input's text, its classes and state.
    // (Methods, not arrow functions in constants: those the script runner would wrap in a helper too.)
    const shown = {
      by(node: Node): Element {
        const element = node instanceof Element ? node : node.parentElement!;
        return element.closest('.number-field, button') ?? element;
      },
      looks(element: Element): string {
        const inputs = [...element.querySelectorAll('input')].map((i) => `${i.value} ${i.dataset.state}`);
        return [element.textContent, element.className, element.getAttribute('aria-pressed'), ...inputs].join('|');
      },
    };
    const before = new Map<Element, string>();
    for (const element of document.querySelectorAll('.panel .number-field, .panel button, .timeline-controls .number-field, .timeline-controls button')) {
      before.set(element, shown.looks(element));
    }
    let showing = 0;
    let waste = 0;
    const observer = new MutationObserver((records) => {
      // The records of one commit of the panels: at most one a frame drawn.
      const changed = new Map<Element, boolean>();
      for (const record of records) {
        const element = shown.by(record.target);
        if (!changed.has(element)) {
          const now = shown.looks(element);
          changed.set(element, before.get(element) !== now);
          before.set(element, now);
        }
        if (changed.get(element)) showing++;
        else waste++;
      }
    });
    for (const selector of ['.panel', '.timeline-controls', '.menubar', '.toolbar']) {
      observer.observe(document.querySelector(selector)!, { subtree: true, childList: true, attributes: true, characterData: true });
    }
    const samples: { update: number; render: number; interval: number }[] = [];
    let last = p.getFrame();
    let lastTime = performance.now();
    const until = performance.now() + 30_000;
    while (samples.length < frames && performance.now() < until) {
      await new Promise((r) => requestAnimationFrame(r));
      const f = p.getFrame();
      if (f !== last) {
        const now = performance.now();
        samples.push({ ...p.frameTiming(), interval: now - lastTime });
        last = f;
        lastTime = now;
      }
    }
    observer.disconnect();
    (document.querySelector('button[aria-label="Pause"]') as HTMLButtonElement).click();
    return { samples, showing, waste };
  }, 60)) as { samples: { update: number; render: number; interval: number }[]; showing: number; waste: number };
  const { samples, showing, waste } = result;

  const assets = 'dist/app/assets';
  const gzip = readdirSync(assets)
    .filter((f) => f.endsWith('.js') || f.endsWith('.css'))
    .reduce((sum, f) => sum + gzipSync(readFileSync(`${assets}/${f}`)).length, 0);
  const raw = readdirSync(assets).reduce((sum, f) => sum + statSync(`${assets}/${f}`).size, 0);

  console.log(`Playback in headless Chromium (SwiftShader): ${OBJECTS} animated objects × 9 channels × 10 keys, ${samples.length} frames`);
  console.log(`evaluation + update   median ${median(samples.map((s) => s.update)).toFixed(2)} ms per frame`);
  console.log(`rendering (CPU side)  median ${median(samples.map((s) => s.render)).toFixed(2)} ms per frame`);
  console.log(`frame to frame        median ${median(samples.map((s) => s.interval)).toFixed(1)} ms (software rendering, no GPU)`);
  console.log(`DOM changes in the panels during playback: ${waste}, besides ${showing} on fields and key buttons whose text or state changed`);
  console.log(`navigation to interactive editor with the example: ${interactive} ms`);
  console.log(`bundle: ${(raw / 1024).toFixed(0)} KiB, ${(gzip / 1024).toFixed(0)} KiB gzip`);
} finally {
  await browser.close();
  server.stop();
}
