import { type ChildProcess, spawn } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { type Browser, chromium, type Page } from 'playwright-core';
import { afterAll, afterEach, beforeAll, describe, expect, it } from 'vitest';
import { CHROMIUM, CHROMIUM_FLAGS, launchBrowser, serveApp } from './browser.js';
import { pg } from './app.js';

/**
 * Crash recovery with a real profile: Chromium started by hand (so it can be killed like a crashing browser),
 * driven over the DevTools protocol, killed with SIGKILL, and started again on the same profile.
 */
let server: Awaited<ReturnType<typeof serveApp>>;
beforeAll(async () => {
  server = await serveApp(4313);
  // Fail early and clearly when there is no browser, as the other browser tests do.
  await (await launchBrowser()).close();
});
afterAll(() => server?.stop());
/** Every browser a test started, killed after it whether it passed or not. */
const started: ChildProcess[] = [];
afterEach(() => {
  for (const child of started.splice(0)) child.kill('SIGKILL');
});

async function startChromium(profile: string, port: number): Promise<{ process: ChildProcess; browser: Browser }> {
  // After a crash Chromium brings the killed tabs back, and each shows its own work again; these tests want the
  // other case, a browser that starts with none (the user closed them, or declined the restore).
  const preferences = join(profile, 'Default', 'Preferences');
  if (existsSync(preferences)) {
    const prefs = JSON.parse(readFileSync(preferences, 'utf8'));
    prefs.profile = { ...prefs.profile, exit_type: 'Normal', exited_cleanly: true };
    writeFileSync(preferences, JSON.stringify(prefs));
  }
  // A browser left on the port by an earlier run would answer in this one's place.
  const busy = await fetch(`http://127.0.0.1:${port}/json/version`).then(() => true, () => false);
  if (busy) throw new Error(`port ${port} is taken: a Chromium from an earlier run is still alive`);
  const args = ['--headless', `--remote-debugging-port=${port}`, `--user-data-dir=${profile}`, ...CHROMIUM_FLAGS, 'about:blank'];
  const child = spawn(CHROMIUM, args, { stdio: 'ignore' });
  started.push(child);
  for (let i = 0; i < 100; i++) {
    try {
      if ((await fetch(`http://127.0.0.1:${port}/json/version`)).ok) break;
    } catch {
      // not up yet
    }
    await new Promise((r) => setTimeout(r, 100));
  }
  const browser = await chromium.connectOverCDP(`http://127.0.0.1:${port}`);
  return { process: child, browser };
}

async function openEditor(browser: Browser): Promise<Page> {
  const page = await browser.contexts()[0]!.newPage();
  await page.setViewportSize({ width: 1280, height: 800 });
  await page.goto(server.url);
  await page.waitForFunction(() => 'playground' in window);
  return page;
}

/**
 * Restores the offer behind the dialog's `index`th Restore button and waits until its scene is open: it is read in
 * a worker, and restored work is unsaved work.
 */
async function restore(page: Page, index: number): Promise<void> {
  const dialog = page.getByRole('dialog', { name: 'Restore unsaved work?' });
  await dialog.getByRole('button', { name: /^Restore / }).nth(index).click();
  await expect.poll(() => pg(page, (p) => p.isModified()), { timeout: 30_000 }).toBe(true);
}

async function setField(page: Page, name: string, value: number): Promise<void> {
  const field = page.getByRole('spinbutton', { name, exact: true });
  await field.fill(String(value));
  await field.press('Enter');
}

describe('autosave and recovery', () => {
  it('after the browser is killed, restores the scene as it was, losing at most the last 2 seconds', async () => {
    const profile = mkdtempSync(join(tmpdir(), 'apg-profile-'));
    let run = await startChromium(profile, 9341);
    let page = await openEditor(run.browser);
    await pg(page, (p) => p.select([2]));
    await setField(page, 'Translate Z', 3);
    await setField(page, 'Pivot X', 0.25);
    await page.getByRole('menuitem', { name: 'Create' }).click();
    await page.getByRole('menuitem', { name: 'Teapot' }).click();
    await setField(page, 'Rotate Y', 45);
    // The autosave of its own accord, after its delay: not written sooner.
    await pg(page, (p) => p.autosaveSettled());
    const settled = await pg(page, (p) => p.getSceneXML());
    // One more edit right before the crash: it may or may not have been saved.
    await setField(page, 'Rotate Y', 90);
    const final = await pg(page, (p) => p.getSceneXML());
    run.process.kill('SIGKILL');
    await new Promise((r) => run.process.once('exit', r));

    run = await startChromium(profile, 9342);
    page = await openEditor(run.browser);
    const dialog = page.getByRole('dialog', { name: 'Restore unsaved work?' });
    await expect.poll(() => dialog.isVisible(), { timeout: 10_000 }).toBe(true);
    expect(await dialog.textContent()).toMatch(/autosaved \d+ (second|minute)s? ago/);
    // Restored work is unsaved work.
    await restore(page, 0);
    const restored = await pg(page, (p) => p.getSceneXML());
    expect([settled, final]).toContain(restored);
    await run.browser.close();
    run.process.kill('SIGKILL');
  });

  it('declining keeps the autosave until the next change', async () => {
    const profile = mkdtempSync(join(tmpdir(), 'apg-profile-'));
    const run = await startChromium(profile, 9343);
    let page = await openEditor(run.browser);
    await pg(page, (p) => p.select([2]));
    await setField(page, 'Translate Z', -2);
    await pg(page, (p) => p.autosaveNow());
    await page.close();
    page = await openEditor(run.browser);
    const dialog = page.getByRole('dialog', { name: 'Restore unsaved work?' });
    await expect.poll(() => dialog.isVisible()).toBe(true);
    await dialog.getByRole('button', { name: 'Start without restoring' }).click();
    await page.reload();
    await page.waitForFunction(() => 'playground' in window);
    await expect.poll(() => page.getByRole('dialog', { name: 'Restore unsaved work?' }).isVisible()).toBe(true);
    await run.browser.close();
    run.process.kill('SIGKILL');
  });

  it('two tabs keep their own autosaves: six saves in one leave the other’s unsaved work to restore', async () => {
    const profile = mkdtempSync(join(tmpdir(), 'apg-profile-'));
    let run = await startChromium(profile, 9344);
    const a = await openEditor(run.browser);
    await pg(a, (p) => p.select([2]));
    await setField(a, 'Translate Z', 4.5);
    await pg(a, (p) => p.autosaveNow());
    const work = await pg(a, (p) => p.getSceneXML());
    const b = await openEditor(run.browser);
    await pg(b, (p) => p.select([2]));
    for (let i = 1; i <= 6; i++) {
      await setField(b, 'Translate Z', i);
      await pg(b, (p) => p.autosaveNow());
    }
    run.process.kill('SIGKILL');
    await new Promise((r) => run.process.once('exit', r));

    run = await startChromium(profile, 9345);
    const page = await openEditor(run.browser);
    const dialog = page.getByRole('dialog', { name: 'Restore unsaved work?' });
    await expect.poll(() => dialog.isVisible(), { timeout: 10_000 }).toBe(true);
    expect(await dialog.textContent()).toContain('2 editor tabs were closed');
    // Newest first: B's work, then A's.
    await restore(page, 1);
    expect(await pg(page, (p) => p.getSceneXML())).toBe(work);
    await run.browser.close();
    run.process.kill('SIGKILL');
  });

  it("restoring one crashed tab's work keeps the other's, offered again until declined", async () => {
    const profile = mkdtempSync(join(tmpdir(), 'apg-profile-'));
    let run = await startChromium(profile, 9348);
    const a = await openEditor(run.browser);
    await pg(a, (p) => p.select([2]));
    await setField(a, 'Translate Z', 4.5);
    await pg(a, (p) => p.autosaveNow());
    const b = await openEditor(run.browser);
    await pg(b, (p) => p.select([2]));
    await setField(b, 'Translate Z', -7.25);
    await pg(b, (p) => p.autosaveNow());
    const other = await pg(b, (p) => p.getSceneXML());
    run.process.kill('SIGKILL');
    await new Promise((r) => run.process.once('exit', r));

    run = await startChromium(profile, 9349);
    const page = await openEditor(run.browser);
    const dialog = page.getByRole('dialog', { name: 'Restore unsaved work?' });
    await expect.poll(() => dialog.isVisible(), { timeout: 10_000 }).toBe(true);
    expect(await dialog.textContent()).toContain('the others are offered again');
    // A's work (newest first: B's, then A's), then an edit, which autosaves and trims.
    await restore(page, 1);
    await pg(page, (p) => p.select([2]));
    await setField(page, 'Translate X', 1);
    await pg(page, (p) => p.autosaveNow());
    const texts = await page.evaluate(
      () =>
        new Promise<string[]>((resolve, reject) => {
          const open = indexedDB.open('animation-playground');
          open.onsuccess = () => {
            const request = open.result.transaction('autosave').objectStore('autosave').getAll();
            // Each autosave's scene file is kept as a Blob.
            request.onsuccess = () => void Promise.all((request.result as { file: Blob }[]).map((e) => e.file.text())).then(resolve, reject);
            request.onerror = () => reject(request.error);
          };
          open.onerror = () => reject(open.error);
        }),
    );
    expect(texts).toContain(other);
    await run.browser.close();
    run.process.kill('SIGKILL');
  });

  it('a tab opened beside a live one does not offer its work, nor does a clean autosave hide it after a crash', async () => {
    const profile = mkdtempSync(join(tmpdir(), 'apg-profile-'));
    let run = await startChromium(profile, 9346);
    const a = await openEditor(run.browser);
    await pg(a, (p) => p.select([2]));
    await setField(a, 'Translate Z', -1.5);
    await pg(a, (p) => p.autosaveNow());
    const work = await pg(a, (p) => p.getSceneXML());
    const b = await openEditor(run.browser);
    expect(await pg(b, (p) => p.recoveryChecked())).toBe(false);
    expect(await b.getByRole('dialog', { name: 'Restore unsaved work?' }).count()).toBe(0);
    // B edits and undoes back to its file's state: its newest autosave is clean.
    await pg(b, (p) => p.select([2]));
    await setField(b, 'Translate Z', 2);
    await pg(b, (p) => p.autosaveNow());
    expect(await pg(b, (p) => p.isModified())).toBe(true);
    await pg(b, (p) => p.undo());
    await pg(b, (p) => p.autosaveNow());
    expect(await pg(b, (p) => p.isModified())).toBe(false);
    run.process.kill('SIGKILL');
    await new Promise((r) => run.process.once('exit', r));

    run = await startChromium(profile, 9347);
    const page = await openEditor(run.browser);
    const dialog = page.getByRole('dialog', { name: 'Restore unsaved work?' });
    await expect.poll(() => dialog.isVisible(), { timeout: 10_000 }).toBe(true);
    await restore(page, 0);
    expect(await pg(page, (p) => p.getSceneXML())).toBe(work);
    await run.browser.close();
    run.process.kill('SIGKILL');
  });
});
