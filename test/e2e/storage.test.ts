import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { KEY_STRIDE, createChannel } from '../../src/core/Channel.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import { kindChannels } from '../../src/core/kinds.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import { writeScene } from '../../src/io/writeScene.js';
import { WRITE_PART_NUMBERS, WRITE_TASK_NUMBERS } from '../../src/ui/backgroundFiles.js';
import { pg, startApp } from './app.js';

let app: Awaited<ReturnType<typeof startApp>>;
beforeAll(async () => {
  app = await startApp(4321);
});
afterAll(() => app?.stop());

/** An edit that the autosave writes at once. */
async function edit(page: Page, value: number): Promise<void> {
  await pg(page, (p) => p.select([2]));
  const field = page.getByRole('spinbutton', { name: 'Translate Z', exact: true });
  await field.fill(String(value));
  await field.press('Enter');
  await pg(page, (p) => p.autosaveNow());
}

describe('when the browser keeps no autosave', () => {
  it.each([
    ['IndexedDB is missing', 'delete window.indexedDB;', /no IndexedDB/],
    ['storage is refused', "IDBFactory.prototype.open = () => { throw new DOMException('refused', 'SecurityError'); };", /refuses to keep data/],
  ])('%s: the editor says autosave is off, once, and editing goes on', async (_, script, reason) => {
    const page = await app.open({ initScript: script });
    await edit(page, 1);
    const notice = page.getByRole('alert');
    await expect.poll(() => notice.textContent()).toMatch(reason);
    expect(await notice.textContent()).toMatch(/^Autosave is off/);
    await edit(page, 2);
    expect(await page.getByRole('alert').count()).toBe(1);
    expect(await pg(page, (p) => p.shownValue(2, 'TRANSLATE_Z'))).toBe(2);
  });

  it("storage filled by the tab's own autosaves: its oldest make room, and every edit is kept", async () => {
    // A quota of three autosaves, kept by counting what is added and deleted.
    const page = await app.open({
      initScript: `
        const add = IDBObjectStore.prototype.add;
        const remove = IDBObjectStore.prototype.delete;
        window.stored = 0;
        IDBObjectStore.prototype.add = function (...args) {
          if (window.stored >= 3) throw new DOMException('full', 'QuotaExceededError');
          const request = add.apply(this, args);
          request.addEventListener('success', () => window.stored++);
          return request;
        };
        IDBObjectStore.prototype.delete = function (...args) {
          const request = remove.apply(this, args);
          request.addEventListener('success', () => window.stored--);
          return request;
        };`,
    });
    for (let i = 1; i <= 8; i++) await edit(page, i);
    expect(await pg(page, (p) => p.newestAutosave())).toContain('<CurrentTransformation><Vector3D x="-6" y="4" z="8"/>');
    expect(await page.getByRole('alert').count()).toBe(0);
    expect(app.errors).toEqual([]);
  });

  it('storage over its quota: says so, and says when autosave works again', async () => {
    const page = await app.open({
      initScript: `
        const add = IDBObjectStore.prototype.add;
        window.storageFull = true;
        IDBObjectStore.prototype.add = function (...args) {
          if (window.storageFull) throw new DOMException('full', 'QuotaExceededError');
          return add.apply(this, args);
        };`,
    });
    await edit(page, 1);
    await expect.poll(() => page.getByRole('alert').textContent()).toMatch(/storage for this site is full/);
    await page.evaluate(() => ((window as unknown as { storageFull: boolean }).storageFull = false));
    await edit(page, 2);
    await expect.poll(() => page.getByRole('status').filter({ hasText: 'Autosave works again.' }).count()).toBe(1);
    expect(await page.getByRole('alert').count()).toBe(0);
    expect(app.errors).toEqual([]);
  });
});

describe('autosave of a large scene', () => {
  it('copies the keys to the writer worker a part at a time with frames drawn between, and keeps the file as a Blob, never as text on the page', async () => {
    // What the page hands the worker and does on its own thread: the key numbers in each message, the animation
    // frames drawn before each, and every reading of a Blob's text.
    const page = await app.open({
      initScript: `
        window.autosaveWatch = { messages: [], frames: 0, blobTexts: 0 };
        const w = window.autosaveWatch;
        const numbers = (value) => value instanceof Float64Array ? value.length
          : value && typeof value === 'object' && !(value instanceof Blob) ? Object.values(value).reduce((n, v) => n + numbers(v), 0) : 0;
        const post = Worker.prototype.postMessage;
        Worker.prototype.postMessage = function (message, transfer) {
          w.messages.push({ kind: message.kind, numbers: numbers(message), frame: w.frames });
          return post.call(this, message, transfer);
        };
        const tick = () => { w.frames++; requestAnimationFrame(tick); };
        requestAnimationFrame(tick);
        const text = Blob.prototype.text;
        Blob.prototype.text = function () { w.blobTexts++; return text.call(this); };`,
    });
    // 12 objects × 9 channels × 1,000 keys: 108,000 keys, more than the page writes on its own thread.
    const scene = new Scene();
    for (let o = 0; o < 12; o++) {
      const id = scene.allocateId();
      const channels = kindChannels('Cube').map(({ type }, c) =>
        createChannel(type, c < 9 ? Array.from({ length: 1000 }, (_, k) => createKeyframe(scene.allocateId(), k, ((k * 7 + o + c) % 13) / 4)) : [], 'CONSTANT'),
      );
      scene.insertObject(new SceneObject(id, 'Cube', { name: `Cube ${o}` }, channels));
    }
    expect(await pg(page, (p, text) => p.loadSceneXML(text, 'large.apg.xml'), writeScene(scene))).toBe(true);
    // Opening autosaves at once; the autosave watched is the next one, of a change.
    await pg(page, (p) => p.autosaveNow());
    await page.evaluate(() => ((window as never as { autosaveWatch: { messages: unknown[] } }).autosaveWatch.messages = []));
    await pg(page, (p) => p.setFrame(5));
    await pg(page, (p) => p.autosaveNow());
    const watch = await page.evaluate(() => (window as never as { autosaveWatch: { messages: { kind: string; numbers: number; frame: number }[]; blobTexts: number } }).autosaveWatch);
    const keyMessages = watch.messages.filter((m) => m.kind === 'write-keys');
    const numbers = keyMessages.reduce((n, m) => n + m.numbers, 0);
    expect(numbers).toBe(108_000 * KEY_STRIDE);
    // A part at a time, and the page drew frames while it copied them: at least one after each WRITE_TASK_NUMBERS.
    expect(Math.max(...keyMessages.map((m) => m.numbers))).toBeLessThanOrEqual(WRITE_PART_NUMBERS);
    const framesBetween = keyMessages.at(-1)!.frame - keyMessages[0]!.frame;
    expect(framesBetween).toBeGreaterThanOrEqual(Math.ceil(numbers / WRITE_TASK_NUMBERS) - 1);
    expect(watch.blobTexts).toBe(0);
    // IndexedDB holds the file as a Blob, and the Blob is the scene's file.
    const stored = await page.evaluate(
      () =>
        new Promise<{ blob: boolean; text: boolean }>((resolve, reject) => {
          const open = indexedDB.open('animation-playground');
          open.onsuccess = () => {
            const request = open.result.transaction('autosave').objectStore('autosave').getAll();
            request.onsuccess = () => {
              const newest = (request.result as { file?: unknown; text?: unknown; time: number }[]).sort((a, b) => b.time - a.time)[0]!;
              resolve({ blob: newest.file instanceof Blob, text: 'text' in newest });
            };
            request.onerror = () => reject(request.error);
          };
          open.onerror = () => reject(open.error);
        }),
    );
    expect(stored).toEqual({ blob: true, text: false });
    expect(await pg(page, (p) => p.newestAutosave())).toBe(await pg(page, (p) => p.getSceneXML()));
    expect(app.errors).toEqual([]);
  });
});
