import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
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

  it("storage filled by the tab's own autosaves: its oldest make room, and every edit is kept (issue 27, finding 6)", async () => {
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
