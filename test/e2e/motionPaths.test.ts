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

  it('a key’s dot dragged on the motion path moves that key in space: the ball passes where the pointer left it, one undo step', async () => {
    const page = await app.open();
    await pg(page, (p, text) => p.loadSceneXML(text, 'bouncing-ball.apg.xml'), BALL);
    await pg(page, (p) => p.select([2]));
    await page.getByRole('menuitem', { name: 'View' }).click();
    await page.getByRole('menuitemcheckbox', { name: 'Motion Paths', exact: true }).click();
    await settle(page);
    const dot = (await pg(page, (p) => p.motionPathKeyPosition(2, 12)))!;
    expect(dot).not.toBeNull();
    const to = { x: dot.x + 40, y: dot.y - 30 };
    await page.mouse.move(dot.x, dot.y);
    await page.mouse.down();
    for (let i = 1; i <= 8; i++) await page.mouse.move(dot.x + (40 * i) / 8, dot.y - (30 * i) / 8);
    await page.mouse.up();
    await settle(page);
    expect(await pg(page, (p) => p.undoLabel())).toBe('Move key on path');
    // The ball still selected (the press was the path's, not a pick), its dot and its place at frame 12 under the pointer.
    expect(await pg(page, (p) => p.selectedIds())).toEqual([2]);
    const moved = (await pg(page, (p) => p.motionPathKeyPosition(2, 12)))!;
    expect(Math.hypot(moved.x - to.x, moved.y - to.y)).toBeLessThan(1.5);
    await page.screenshot({ path: 'test-results/motion-path-key.png' });
    // TRANSLATE_X had no key at 12: one was put there; the key at 12 on TRANSLATE_Y took the new height; TRANSLATE_Z,
    // without keys, was keyed there and, still, at the neighbouring keys' frames.
    expect(await pg(page, (p) => p.keyFrames(2, 'TRANSLATE_X'))).toEqual([0, 12, 48]);
    expect(await pg(page, (p) => p.keyFrames(2, 'TRANSLATE_Z'))).toEqual([0, 12, 24]);
    expect(await pg(page, (p) => p.evaluate(2, 'TRANSLATE_Z', 30))).toBe(0);
    expect(await pg(page, (p) => p.evaluate(2, 'TRANSLATE_Y', 12))).toBeGreaterThan(0.5);
    await page.keyboard.press('Control+z');
    expect(await pg(page, (p) => p.keyFrames(2, 'TRANSLATE_X'))).toEqual([0, 48]);
    expect(await pg(page, (p) => p.evaluate(2, 'TRANSLATE_Y', 12))).toBe(0.5);
    expect(app.errors).toEqual([]);
  });
});
