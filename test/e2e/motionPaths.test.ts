import { readFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { pg, settle, startApp, viewportPixels } from './app.js';

const BALL = readFileSync('examples/bouncing-ball.apg.xml', 'utf8');
let app: Awaited<ReturnType<typeof startApp>>;

beforeAll(async () => {
  app = await startApp(4320);
});
afterAll(() => app?.stop());

/** How many pixels of the viewport show a motion path's key dots (their orange, give or take blending). */
async function keyDotPixels(page: Page): Promise<number> {
  const d = await viewportPixels(page);
  let n = 0;
  for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i]! - 255) < 12 && Math.abs(d[i + 1]! - 179) < 12 && Math.abs(d[i + 2]! - 71) < 12) n++;
  return n;
}

describe('motion paths in the viewport', () => {
  it('View → Motion Paths draws the selected ball’s path with its keys, and takes it away again', async () => {
    const page = await app.open();
    await pg(page, (p, text) => p.loadSceneXML(text, 'bouncing-ball.apg.xml'), BALL);
    await pg(page, (p) => p.select([2]));
    await settle(page);
    // The ball's own shading has a few pixels of that orange: the count without paths is the baseline.
    const baseline = await keyDotPixels(page);
    await page.getByRole('menuitem', { name: 'View' }).click();
    await page.getByRole('menuitemcheckbox', { name: 'Motion Paths', exact: true }).click();
    await settle(page);
    const shown = await keyDotPixels(page);
    expect(shown).toBeGreaterThan(baseline + 40);
    await page.screenshot({ path: 'docs/motion-paths.png' });
    await page.getByRole('menuitem', { name: 'View' }).click();
    await page.getByRole('menuitemcheckbox', { name: 'Motion Paths', exact: true }).click();
    await settle(page);
    expect(await keyDotPixels(page)).toBe(baseline);
    expect(app.errors).toEqual([]);
  });
});
