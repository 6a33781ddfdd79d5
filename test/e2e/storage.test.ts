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
