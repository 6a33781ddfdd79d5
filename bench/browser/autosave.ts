/**
 * Autosave of a scene of 800,000 keys (10 objects of 8,900 keys a channel, about 110 MB as a file) in headless
 * Chromium, as an animator's edits set it off: the longest gap between animation frames from the moment it starts
 * until IndexedDB has committed it, the time that takes, and how far the memory of Chromium's processes (the page,
 * its worker and the browser, which keeps blobs) swings meanwhile, sampled every 20 ms. The reference in the same
 * run, alternated with ours: the scene's text written on the page's own thread (the plainest autosave's first
 * step), whose frame gap is the whole write. (Few objects: the software renderer of this machine takes long to draw
 * a thousand of them, which would be measured here too.)
 *
 * Run: npm run build && npm run bench:autosave   (uses Debian's Chromium, as the tests do)
 */
import { mkdtempSync, readFileSync, readdirSync, rmSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { basename, join } from 'node:path';
import type { Page } from 'playwright-core';
import { writeSceneFile } from '../../src/cli/writeSceneFile.js';
import { launchBrowser, serveApp } from '../../test/e2e/browser.js';
import { largeScene } from '../../test/support/largeScene.js';
import { format, median } from '../stats.js';
import { openOnPage } from './openOnPage.js';

const ROUNDS = 5;
const folder = mkdtempSync(join(tmpdir(), 'apg-bench-autosave-'));
const path = join(folder, 'large.apg.xml');
const scene = largeScene(10, 8900);
const keys = scene.objects.reduce((n, o) => n + o.channels.reduce((m, c) => m + c.keyCount, 0), 0);
writeSceneFile(scene, path);
const megabytes = statSync(path).size / 1e6;

type Handle = { autosaveNow(): Promise<void> };

const PAGE_SIZE = 4096;

/** The resident memory of Chromium's processes, in bytes, read from /proc (whatever their threads are doing). */
function chromiumMemory(): number {
  let bytes = 0;
  for (const pid of readdirSync('/proc')) {
    if (!/^\d+$/.test(pid)) continue;
    try {
      // Debian's /usr/bin/chromium is a script that starts /usr/lib/chromium/chromium, as are all its processes.
      if (basename(readFileSync(`/proc/${pid}/cmdline`, 'utf8').split('\0')[0]!) !== 'chromium') continue;
      bytes += Number(readFileSync(`/proc/${pid}/statm`, 'utf8').split(' ')[1]) * PAGE_SIZE;
    } catch {
      // A process that ended meanwhile.
    }
  }
  return bytes;
}

/**
 * Runs `work` in the page while watching its animation frames: the longest gap between two, how long the work took,
 * and the rise of Chromium's memory above where it was before.
 */
async function watched(page: Page, work: 'autosave' | 'text', round: number): Promise<{ gap: number; ms: number; swing: number }> {
  const base = chromiumMemory();
  let peak = base;
  let sampling = true;
  const sampler = (async () => {
    while (sampling) {
      peak = Math.max(peak, chromiumMemory());
      await new Promise((r) => setTimeout(r, 20));
    }
  })();
  // A string: the script runner wraps functions declared in page code in a helper the page lacks.
  const result = await page
    .evaluate<{ gap: number; ms: number }>(
      `(async () => {
        const p = window.playground;
        // A new frame is a change autosave keeps (the file records the current frame). The editor's own redraw at
        // the new frame is let pass first: it is not autosave's.
        p.setFrame(${round + 1});
        await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => setTimeout(r, 300))));
        let last = performance.now();
        let gap = 0;
        let done = false;
        const tick = (t) => {
          gap = Math.max(gap, t - last);
          last = t;
          if (!done) requestAnimationFrame(tick);
        };
        requestAnimationFrame(tick);
        await new Promise((r) => requestAnimationFrame(r));
        last = performance.now();
        const t0 = performance.now();
        if (${work === 'autosave'}) await p.autosaveNow();
        else if (p.getSceneXML().length === 0) throw new Error('no text');
        const ms = performance.now() - t0;
        // One more frame, so that a stall at the very end is seen.
        await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
        done = true;
        return { gap: Math.max(gap, performance.now() - last), ms };
      })()`,
    )
    .finally(() => (sampling = false));
  await sampler;
  return { ...result, swing: (peak - base) / 1e6 };
}

const server = await serveApp(4397);
const browser = await launchBrowser();
const ours = { gap: [] as number[], ms: [] as number[], swing: [] as number[] };
const plain = { gap: [] as number[], ms: [] as number[], swing: [] as number[] };
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  await page.goto(server.url);
  await page.waitForFunction(() => 'playground' in window);
  await openOnPage(page, path, 'large.apg.xml');
  // The first autosave of the opened scene out of the way.
  await page.evaluate(() => (window as never as { playground: Handle }).playground.autosaveNow());
  for (let round = 0; round < ROUNDS; round++) {
    for (const [work, into] of [
      ['autosave', ours],
      ['text', plain],
    ] as const) {
      const r = await watched(page, work, round);
      into.gap.push(r.gap);
      into.ms.push(r.ms);
      into.swing.push(r.swing);
    }
  }
} finally {
  await browser.close();
  server.stop();
  rmSync(folder, { recursive: true, force: true });
}

console.log(`Autosave of ${keys.toLocaleString('en')} keys (${megabytes.toFixed(1)} MB as a file), ${ROUNDS} rounds, medians`);
console.log(`longest frame gap   autosave ${format(median(ours.gap)).padStart(8)} ms (target ≤ 100)   text on the page ${format(median(plain.gap))} ms (reference)`);
console.log(`until committed     autosave ${format(median(ours.ms)).padStart(8)} ms                   text on the page ${format(median(plain.ms))} ms`);
console.log(`memory swing        autosave ${median(ours.swing).toFixed(0).padStart(8)} MB                   text on the page ${median(plain.swing).toFixed(0)} MB`);
