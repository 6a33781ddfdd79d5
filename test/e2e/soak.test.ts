import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { mulberry32 } from '../support/mutate.js';
import { drag, pg, settle, startApp } from './app.js';

/** 500 random actions in CI; SOAK_ACTIONS=5000 (npm run soak) for the long run. */
const ACTIONS = Number(process.env.SOAK_ACTIONS ?? 500);
/**
 * The test counts actions, not seconds. Its time limit only catches a hang: a second per action, about five times
 * what an action takes on a loaded two-core machine, and a minute to start and finish.
 */
const TIME_LIMIT = ACTIONS * 1000 + 60_000;

let app: Awaited<ReturnType<typeof startApp>>;
beforeAll(async () => {
  app = await startApp(4315);
});
afterAll(async () => {
  await app?.stop();
});

type Action = (page: Page, r: () => number) => Promise<void>;
const pick = <T>(r: () => number, list: readonly T[]): T => list[Math.floor(r() * list.length)]!;
const TYPES = ['Cube', 'Sphere', 'Teapot', 'Plane', 'Locator', 'Camera (with locator)'];
const FIELDS = ['Translate X', 'Translate Y', 'Translate Z', 'Rotate X', 'Rotate Y', 'Rotate Z', 'Scale X', 'Scale Y', 'Scale Z'];

const ACTION_LIST: [string, Action][] = [
  ['create', async (page, r) => {
    await page.getByRole('menuitem', { name: 'Create' }).click();
    await page.getByRole('menuitem', { name: pick(r, TYPES), exact: true }).click();
  }],
  ['select in the outliner', async (page, r) => {
    const options = page.getByRole('tree', { name: 'Objects' }).getByRole('treeitem');
    const count = await options.count();
    if (count > 0) await options.nth(Math.floor(r() * count)).click({ modifiers: r() < 0.3 ? ['Shift'] : [] });
  }],
  ['select in the viewport', async (page, r) => {
    const xml = await pg(page, (p) => p.getSceneXML());
    const ids = [...xml.matchAll(/<Object Type="\w+" Id="(\d+)"/g)].map((m) => Number(m[1]));
    if (ids.length === 0) return;
    const at = await pg(page, (p, id) => p.screenPosition(id), pick(r, ids));
    if (at && at.x > 5 && at.x < 950 && at.y > 70 && at.y < 650) await page.mouse.click(at.x, at.y - 8);
  }],
  ['delete', async (page) => page.keyboard.press('Delete')],
  ['duplicate', async (page) => page.keyboard.press('Shift+D')],
  ['drag a manipulator', async (page, r) => {
    await page.keyboard.press(pick(r, ['w', 'e', 'r', 'd']));
    await settle(page);
    const axis = pick(r, ['X', 'Y', 'Z']);
    const grab = await pg(page, (p, a) => p.handlePosition(a), axis);
    if (!grab || grab.x < 5 || grab.x > 950 || grab.y < 70 || grab.y > 650) return;
    await drag(page, grab, { x: grab.x + (r() - 0.5) * 120, y: grab.y + (r() - 0.5) * 120 });
  }],
  ['key the selection', async (page) => page.keyboard.press('k')],
  ['edit a field', async (page, r) => {
    const field = page.getByRole('spinbutton', { name: pick(r, FIELDS), exact: true });
    if ((await field.count()) === 0 || !(await field.isEnabled())) return;
    await field.fill(String(Math.round((r() - 0.5) * 2000) / 100));
    await field.press('Enter');
  }],
  ['toggle auto-key', async (page) => page.getByRole('button', { name: 'Auto Key' }).click()],
  ['undo', async (page) => page.keyboard.press('Control+z')],
  ['redo', async (page) => page.keyboard.press('Control+Shift+z')],
  ['scrub', async (page, r) => {
    const box = (await page.getByRole('slider', { name: 'Time ruler' }).boundingBox())!;
    const x = box.x + 12 + r() * (box.width - 24);
    await drag(page, { x, y: box.y + 20 }, { x: x + (r() - 0.5) * 200, y: box.y + 20 });
  }],
  ['play', async (page, r) => {
    // A number of frames played, not a time: a seeded run plays the same frames on any machine.
    const from = await pg(page, (p) => p.getFrame());
    const frames = 1 + Math.floor(r() * 4);
    await page.keyboard.press('Space');
    await expect.poll(async () => {
      const now = await pg(page, (p) => p.getFrame());
      return now - from >= frames || now < from;
    }).toBe(true);
    await page.keyboard.press('Space');
  }],
];

async function heapUsed(page: Page): Promise<number> {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('HeapProfiler.collectGarbage');
  const { usedSize } = await cdp.send('Runtime.getHeapUsage');
  await cdp.detach();
  return usedSize;
}

/** The scene file with the current frame set aside: playing and scrubbing move it, and they are not edits. */
const documentOf = (xml: string) => xml.replace(/FrameCurrent="[^"]*"/, '');

describe('soak', () => {
  it(`${ACTIONS} random user actions keep every invariant`, async () => {
    const page = await app.open();
    const random = mulberry32(5000);
    const start = documentOf(await pg(page, (p) => p.getSceneXML()));
    const counts = new Map<string, number>();
    let warmHeap = 0;
    for (let i = 0; i < ACTIONS; i++) {
      const [name, action] = pick(random, ACTION_LIST);
      counts.set(name, (counts.get(name) ?? 0) + 1);
      await action(page, random);
      if (app.errors.length > 0) throw new Error(`after action ${i} (${name}): ${app.errors.join('; ')}`);
      if (i === Math.min(50, ACTIONS - 1)) warmHeap = await heapUsed(page);
    }
    await page.keyboard.press('Space');
    await page.keyboard.press('Space');
    await settle(page);

    // The autosave holds the scene in memory.
    await pg(page, (p) => p.autosaveNow());
    expect(await pg(page, (p) => p.newestAutosave())).toBe(await pg(page, (p) => p.getSceneXML()));

    // The heap after the run stays within a bound of the heap after warm-up.
    const endHeap = await heapUsed(page);
    expect(endHeap).toBeLessThan(warmHeap * 2 + 20 * 1024 * 1024);

    // Undoing everything gives the start file back (in one call: hundreds of key presses cost minutes, not coverage).
    await pg(page, (p) => {
      for (let i = 0; i < 10_000 && p.isModified(); i++) p.undo();
    });
    expect(documentOf(await pg(page, (p) => p.getSceneXML()))).toBe(start);
    expect(app.errors).toEqual([]);
    expect(counts.size).toBe(ACTION_LIST.length);
  }, TIME_LIMIT);
});
