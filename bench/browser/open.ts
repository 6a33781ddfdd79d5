/**
 * Opening the 900,000-key file (126 MB) in headless Chromium through File → Open…, as a user opens it: the time
 * until the progress bar shows, the longest gap between animation frames while the file is parsed in the worker,
 * and the time until the new scene is open. The reference, in the same run: the same text read on the page's own
 * thread (what opening did before the worker), whose frame gap is the whole parse.
 *
 * Run: npm run build && npm run bench:open   (uses Debian's Chromium, as the tests do)
 */
import { mkdtempSync, rmSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { writeSceneFile } from '../../src/cli/writeSceneFile.js';
import { launchBrowser, serveApp } from '../../test/e2e/browser.js';
import { largeScene } from '../../test/support/largeScene.js';
import { format, median } from '../stats.js';
import { openOnPage } from './openOnPage.js';

const ROUNDS = 3;
const folder = mkdtempSync(join(tmpdir(), 'apg-bench-open-'));
const path = join(folder, 'large.apg.xml');
writeSceneFile(largeScene(1000, 100), path);
const megabytes = statSync(path).size / 1e6;

interface Watch {
  start: number;
  progressAt?: number;
  maxGap: number;
  frames: number;
  done: boolean;
}

/**
 * Watches animation frames on the page from the moment the progress bar appears until the new scene is open (or
 * watch.done is set), keeping the longest gap between two of them.
 */
const WATCH_FRAMES = `(() => {
  const w = { start: 0, maxGap: 0, frames: 0, done: false };
  window.watch = w;
  new MutationObserver((_, observer) => {
    if (document.querySelector('.opening')) {
      w.progressAt = performance.now();
      observer.disconnect();
    }
  }).observe(document.body, { childList: true, subtree: true });
  let last = 0;
  const tick = (t) => {
    if (last > 0 && w.progressAt !== undefined && !w.done) w.maxGap = Math.max(w.maxGap, t - last);
    last = t;
    w.frames++;
    if (document.title.startsWith('large.apg.xml')) w.done = true;
    else requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
})()`;

const server = await serveApp(4391);
const browser = await launchBrowser();
const worker = { progress: [] as number[], gap: [] as number[], open: [] as number[] };
const inline = { gap: [] as number[], open: [] as number[] };
try {
  for (let round = 0; round < ROUNDS; round++) {
    const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
    await context.addInitScript(() => delete (window as unknown as { showOpenFilePicker?: unknown }).showOpenFilePicker);
    const page = await context.newPage();
    await page.goto(server.url);
    await page.waitForFunction(() => 'playground' in window);

    // In the worker: animation frames are watched from the moment the file is handed over until the scene is open.
    // (A string: the script runner wraps functions declared in page code in a helper the page lacks.)
    await page.evaluate(WATCH_FRAMES);
    const chooser = page.waitForEvent('filechooser');
    await page.getByRole('menuitem', { name: 'File' }).click();
    await page.getByRole('menuitem', { name: 'Open…' }).click();
    const files = await chooser;
    await page.evaluate(() => ((window as unknown as { watch: Watch }).watch.start = performance.now()));
    await files.setFiles(path);
    // Frames are counted until the progress bar reaches its end: then the scene moves over and is opened.
    await page.waitForFunction(() => ((document.querySelector('.opening progress') as HTMLProgressElement | null)?.value ?? 0) > 0.99, undefined, { timeout: 600_000 });
    const watched = await page.evaluate(() => {
      const w = (window as unknown as { watch: Watch }).watch;
      w.done = true;
      return { ...w };
    });
    await page.waitForFunction(() => document.title.startsWith('large.apg.xml'), undefined, { timeout: 600_000 });
    const opened = await page.evaluate(() => performance.now() - (window as unknown as { watch: Watch }).watch.start);
    worker.progress.push(watched.progressAt! - watched.start);
    worker.gap.push(watched.maxGap);
    worker.open.push(opened);

    // On the page's thread: the whole parse is one task, so the frame gap is its length.
    const ms = await openOnPage(page, path, 'inline.apg.xml');
    inline.gap.push(ms);
    inline.open.push(ms);
    await context.close();
  }
} finally {
  await browser.close();
  server.stop();
  rmSync(folder, { recursive: true, force: true });
}

console.log(`Opening ${megabytes.toFixed(1)} MB (900,000 keys), ${ROUNDS} rounds, medians`);
console.log(`progress shown after         ${format(median(worker.progress)).padStart(8)} ms (from handing over the file)`);
console.log(`longest frame gap, worker    ${format(median(worker.gap)).padStart(8)} ms   on the page: ${format(median(inline.gap))} ms (reference)`);
console.log(`open, worker                 ${format(median(worker.open)).padStart(8)} ms   on the page: ${format(median(inline.open))} ms (reference)`);
