/**
 * The command-line renderer against the editor's own PNG export, in one run: the bouncing ball's frames 0–24 at
 * 1280 × 720 through its camera. For each, the rate over frames 2–25 (the first frame builds the shaders, in both)
 * and, for the command line, the start-up time from its start until the first frame is written (Chromium, the page,
 * the scene, the first frame). Rounds alternate between the two; medians are reported.
 *
 * Run: npm run build && npm run bench:render   (uses Debian's Chromium, as the tests do)
 */
import { spawn } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { launchBrowser, serveApp } from '../../test/e2e/browser.js';
import { median } from '../stats.js';

const ROUNDS = 3;
const FIRST = 0;
const LAST = 24;
const FRAMES = LAST - FIRST + 1;
const folder = mkdtempSync(join(tmpdir(), 'apg-bench-render-'));

/** The command: the times (ms after its start) at which it reported each frame written. */
function commandLine(round: number): Promise<number[]> {
  return new Promise((resolve, reject) => {
    const started = performance.now();
    const times: number[] = [];
    const args = ['dist/cli/main.js', 'render', 'examples/bouncing-ball.apg.xml', '--frames', `${FIRST}-${LAST}`, '--size', '1280x720'];
    const child = spawn(process.execPath, [...args, '--output', join(folder, `cli-${round}`, 'ball_####.png')]);
    let pending = '';
    child.stderr.on('data', (data: Buffer) => {
      pending += data;
      const lines = pending.split('\n');
      pending = lines.pop()!;
      for (const line of lines) if (line.startsWith('frame ')) times.push(performance.now() - started);
    });
    child.on('close', (code) => (code === 0 && times.length === FRAMES ? resolve(times) : reject(new Error(`render exited with ${code}`))));
  });
}

const server = await serveApp(4392);
const browser = await launchBrowser();
const cli = { rate: [] as number[], startup: [] as number[] };
const editor = { rate: [] as number[] };
try {
  for (let round = 0; round < ROUNDS; round++) {
    const times = await commandLine(round);
    cli.startup.push(times[0]!);
    cli.rate.push(((FRAMES - 1) * 1000) / (times[FRAMES - 1]! - times[0]!));

    // The editor: Render → Export Frames… as a user runs it, timed from its first frame to the zip's download.
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
    await page.goto(server.url);
    await page.waitForFunction(() => 'playground' in window);
    await page.getByRole('menuitem', { name: 'Render' }).click();
    await page.getByRole('menuitem', { name: 'Export Frames…' }).click();
    const dialog = page.getByRole('dialog', { name: 'Export frames' });
    for (const [field, value] of [['First frame', FIRST], ['Last frame', LAST], ['Width', 1280], ['Height', 720]] as const) {
      await dialog.getByRole('spinbutton', { name: field }).fill(String(value));
    }
    const download = page.waitForEvent('download', { timeout: 600_000 });
    await dialog.getByRole('button', { name: 'Export .zip' }).click();
    await page.waitForFunction(() => Number((document.querySelector('progress') as HTMLProgressElement | null)?.value) >= 1, null, { polling: 'raf' });
    const first = performance.now();
    await download;
    editor.rate.push(((FRAMES - 1) * 1000) / (performance.now() - first));
    await page.close();
  }
} finally {
  await browser.close();
  server.stop();
  rmSync(folder, { recursive: true, force: true });
}

const ours = median(cli.rate);
const theirs = median(editor.rate);
console.log(`render, ${FRAMES} frames at 1280 × 720 (median of ${ROUNDS})`);
console.log(`  command line   ${ours.toFixed(2)} frames/s   start-up until the first frame ${(median(cli.startup) / 1000).toFixed(2)} s`);
console.log(`  editor export  ${theirs.toFixed(2)} frames/s`);
console.log(`  ratio          ${(ours / theirs).toFixed(2)} (target: at least 0.9)`);
