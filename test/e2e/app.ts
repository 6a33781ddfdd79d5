import type { Browser, Page } from 'playwright-core';
import type { PlaygroundHandle } from '../../src/ui/automation.js';
import { launchBrowser, serveApp } from './browser.js';

/**
 * One browser and one served app per test file. Pages start without the File System Access pickers, whose native
 * dialogs a headless browser cannot answer: the editor then saves by download and opens by upload, which the tests
 * drive (the picker path shares everything after the picker).
 */
export async function startApp(port: number) {
  const server = await serveApp(port);
  const browser: Browser = await launchBrowser();
  const errors: string[] = [];

  /**
   * A new page of the editor; `initScript` runs in it before the editor's own scripts (to take a browser API away).
   * `bypassCSP` lets a test add a script of its own (the accessibility audit's), which the editor's policy refuses.
   */
  async function open(options: { pickers?: boolean; initScript?: string; bypassCSP?: boolean } = {}): Promise<Page> {
    const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, acceptDownloads: true, bypassCSP: options.bypassCSP ?? false });
    if (options.initScript) await context.addInitScript({ content: options.initScript });
    if (!options.pickers) {
      await context.addInitScript(() => {
        const w = window as unknown as Record<string, unknown>;
        delete w.showOpenFilePicker;
        delete w.showSaveFilePicker;
      });
    }
    const page = await context.newPage();
    page.on('pageerror', (e) => errors.push(e.message));
    page.on('console', (m) => {
      if (m.type() === 'error' && !m.text().includes('favicon') && !m.text().includes('404')) errors.push(m.text());
    });
    await page.goto(server.url);
    await page.waitForFunction(() => 'playground' in window);
    return page;
  }

  return {
    url: server.url,
    open,
    errors,
    async stop() {
      await browser.close();
      server.stop();
    },
  };
}

/**
 * Calls the editor's automation handle in the page. `call` is sent as source and runs there: it sees the handle, the
 * page's globals and `arg` (sent as JSON), none of the test's own variables.
 */
export function pg<T, A = undefined>(page: Page, call: (playground: PlaygroundHandle, arg: A) => T, arg?: A): Promise<T> {
  return page.evaluate(`(${call.toString()})(window.playground, ${JSON.stringify(arg)})`) as Promise<T>;
}

/** The colour the viewport drew at a page position, read from its canvas. */
export async function pixelAt(page: Page, x: number, y: number): Promise<[number, number, number]> {
  return page.evaluate(
    ([px, py]) => {
      const canvas = document.querySelector('.viewport-host canvas') as HTMLCanvasElement;
      const rect = canvas.getBoundingClientRect();
      const scale = canvas.width / rect.width;
      const copy = document.createElement('canvas');
      copy.width = canvas.width;
      copy.height = canvas.height;
      const g = copy.getContext('2d')!;
      g.drawImage(canvas, 0, 0);
      const d = g.getImageData(Math.round((px! - rect.left) * scale), Math.round((py! - rect.top) * scale), 1, 1).data;
      return [d[0]!, d[1]!, d[2]!] as [number, number, number];
    },
    [x, y],
  );
}

/** The viewport's picture as drawn: its RGBA bytes, row by row from the top. */
export async function viewportPixels(page: Page): Promise<Buffer> {
  const text = await page.evaluate(() => {
    const canvas = document.querySelector('.viewport-host canvas') as HTMLCanvasElement;
    const copy = document.createElement('canvas');
    copy.width = canvas.width;
    copy.height = canvas.height;
    const g = copy.getContext('2d')!;
    g.drawImage(canvas, 0, 0);
    const bytes = g.getImageData(0, 0, copy.width, copy.height).data;
    // In pieces: a spread of a whole picture's bytes overflows the stack.
    let binary = '';
    for (let i = 0; i < bytes.length; i += 0x8000) binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
    return btoa(binary);
  });
  return Buffer.from(text, 'base64');
}

/** Waits until the viewport has drawn the current state (two animation frames). */
export async function settle(page: Page): Promise<void> {
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

/** Drags with the left button from one point to another in steps, as a hand would. */
export async function drag(page: Page, from: { x: number; y: number }, to: { x: number; y: number }, modifiers: string[] = []): Promise<void> {
  for (const m of modifiers) await page.keyboard.down(m);
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  for (let i = 1; i <= 10; i++) await page.mouse.move(from.x + ((to.x - from.x) * i) / 10, from.y + ((to.y - from.y) * i) / 10);
  await page.mouse.up();
  for (const m of modifiers) await page.keyboard.up(m);
}

/** Where a (frame, value) point of the curves is on the page, from the window the graph editor shows. */
export async function graphPoint(page: Page, frame: number, value: number): Promise<{ x: number; y: number }> {
  await settle(page);
  const canvas = page.getByRole('application', { name: 'Curves' });
  const box = (await canvas.boundingBox())!;
  const [f0, f1, v0, v1] = (await canvas.getAttribute('data-view'))!.split(',').map(Number) as [number, number, number, number];
  return { x: box.x + ((frame - f0) / (f1 - f0)) * box.width, y: box.y + box.height - ((value - v0) / (v1 - v0)) * box.height };
}

/** Edit → Preferences…, the keymap chosen by its radio button, the dialog closed. */
export async function chooseKeymap(page: Page, keymap: 'Maya' | 'Blender'): Promise<void> {
  await page.getByRole('menuitem', { name: 'Edit' }).click();
  await page.getByRole('menuitem', { name: 'Preferences…' }).click();
  const dialog = page.getByRole('dialog', { name: 'Preferences' });
  await dialog.getByRole('radio', { name: new RegExp(`^${keymap}`) }).check();
  await dialog.getByRole('button', { name: 'Close' }).click();
  await dialog.waitFor({ state: 'detached' });
}
