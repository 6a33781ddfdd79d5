import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { writeSceneFile } from '../../src/cli/writeSceneFile.js';
import { largeScene } from '../support/largeScene.js';
import { pg, startApp } from './app.js';

/** The 900,000-key file (209 MB), opened through the File menu as a user opens it. */
let app: Awaited<ReturnType<typeof startApp>>;
let folder: string;
let large: string;
beforeAll(async () => {
  folder = mkdtempSync(join(tmpdir(), 'apg-open-'));
  large = join(folder, 'large.apg.xml');
  writeSceneFile(largeScene(1000, 100), large);
  app = await startApp(4317);
});
afterAll(async () => {
  await app?.stop();
  rmSync(folder, { recursive: true, force: true });
});

/** Chooses `path` in the File → Open… chooser. */
async function open(page: Page, path: string): Promise<void> {
  const chooser = page.waitForEvent('filechooser');
  await page.getByRole('menuitem', { name: 'File' }).click();
  await page.getByRole('menuitem', { name: 'Open…' }).click();
  await (await chooser).setFiles(path);
}


describe('opening a large file', () => {
  it('shows progress at once, keeps the page answering while parsing, and Cancel leaves the open scene as it was', async () => {
    const page = await app.open();
    const before = await pg(page, (p) => p.getSceneXML());
    // Every value the progress bar shows, as the page draws it: the panel appears with the file, before the worker
    // has reported anything (its first value is 0), and rises while the file is parsed.
    await page.evaluate(() => {
      const w = window as unknown as { shownProgress: number[] };
      w.shownProgress = [];
      const observer = new MutationObserver(() => {
        const bar = document.querySelector<HTMLProgressElement>('.opening progress');
        if (bar && bar.value !== w.shownProgress.at(-1)) w.shownProgress.push(bar.value);
      });
      observer.observe(document.body, { childList: true, subtree: true, attributes: true });
    });
    await open(page, large);
    const shown = () => page.evaluate(() => (window as unknown as { shownProgress: number[] }).shownProgress);
    // The page's thread draws the bar rising, three times, while the file is parsed: the parse runs elsewhere.
    await page.waitForFunction(() => (window as unknown as { shownProgress: number[] }).shownProgress.filter((v) => v > 0).length >= 3, undefined, {
      timeout: 120_000,
    });
    const values = await shown();
    expect(values[0]).toBe(0);
    expect(values.slice(0, 4)).toEqual([...values.slice(0, 4)].sort((a, b) => a - b));
    expect(values[3]).toBeLessThan(1);
    // Meanwhile the open scene is still the one shown.
    expect(await pg(page, (p) => p.getSceneXML())).toBe(before);

    await page.getByRole('status', { name: 'Opening a file' }).getByRole('button', { name: 'Cancel' }).click();
    await expect.poll(() => page.locator('.opening').count()).toBe(0);
    expect(await pg(page, (p) => p.getSceneXML())).toBe(before);
    expect(await page.title()).toContain('bouncing-ball.apg.xml');
    expect(app.errors).toEqual([]);
  });

  it('opens the whole file in the end, as the new scene of the whole editor', async () => {
    const page = await app.open();
    await open(page, large);
    await page.waitForFunction(() => document.title.startsWith('large.apg.xml'), undefined, { timeout: 300_000 });
    expect(await page.getByRole('tree', { name: 'Objects' }).getByRole('treeitem').count()).toBe(1000);
    expect(await pg(page, (p) => p.evaluate(1, 'TRANSLATE_X', 0))).toBe(largeScene(1, 1).objects[0]!.channels[0]!.keys[0]!.value);
    await expect.poll(() => page.locator('.opening').count()).toBe(0);
    expect(app.errors).toEqual([]);
  }, 360_000);

  it('a broken file read in the worker shows what and where, and the open scene stays', async () => {
    const page = await app.open();
    const before = await pg(page, (p) => p.getSceneXML());
    const broken = join(folder, 'broken.apg.xml');
    writeFileSync(broken, before.replace('Value="4"', 'Value="four"'));
    await open(page, broken);
    const alert = page.getByRole('dialog').getByRole('alert');
    await expect.poll(() => alert.textContent()).toMatch(/^line \d+, <Keyframe>: Value="four" is not a finite number/);
    expect(await pg(page, (p) => p.getSceneXML())).toBe(before);
  });
});
