import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { drag, pg, settle, startApp } from './app.js';

let app: Awaited<ReturnType<typeof startApp>>;
beforeAll(async () => {
  app = await startApp(4316);
});
afterAll(async () => {
  await app?.stop();
});

/** Where a (frame, value) point of the curves is on the page, from the window the graph editor shows. */
async function graphPoint(page: Page, frame: number, value: number): Promise<{ x: number; y: number }> {
  const canvas = page.getByRole('application', { name: 'Curves' });
  const box = (await canvas.boundingBox())!;
  const [f0, f1, v0, v1] = (await canvas.getAttribute('data-view'))!.split(',').map(Number) as [number, number, number, number];
  return { x: box.x + ((frame - f0) / (f1 - f0)) * box.width, y: box.y + box.height - ((value - v0) / (v1 - v0)) * box.height };
}

/** The editor with the ball selected and the graph editor showing its height curve alone. */
async function ballHeightCurve(): Promise<Page> {
  const page = await app.open();
  await pg(page, (p) => p.select([2]));
  await page.keyboard.press('g');
  await page.getByRole('treeitem', { name: 'Ball Translate Y' }).click();
  await settle(page);
  return page;
}

describe('graph editor', () => {
  it('shows the selected object’s curves; dragging a key moves it in value, on its whole frame; undo restores', async () => {
    const page = await ballHeightCurve();
    const before = await pg(page, (p) => p.evaluate(2, 'TRANSLATE_Y', 24));
    expect(before).toBe(3);
    const key = await graphPoint(page, 24, 3);
    await drag(page, key, { x: key.x + 3, y: key.y - 60 });
    const after = await pg(page, (p) => p.evaluate(2, 'TRANSLATE_Y', 24));
    expect(after).toBeGreaterThan(3.2);
    // Snapped: the key is still on frame 24 (the neighbours' values are unchanged).
    expect(await pg(page, (p) => p.evaluate(2, 'TRANSLATE_Y', 12))).toBe(0.5);
    expect(await pg(page, (p) => p.getSceneXML())).toMatch(/Frame="24" Value="3\.\d+"/);
    await page.keyboard.press('Control+z');
    expect(await pg(page, (p) => p.evaluate(2, 'TRANSLATE_Y', 24))).toBe(3);
  });

  it('box-selects keys and drags a handle: an auto key turns aligned and the curve stays a function of time', async () => {
    const page = await ballHeightCurve();
    // Select the key at frame 24 with a box around it.
    const key = await graphPoint(page, 24, 3);
    await drag(page, { x: key.x - 15, y: key.y - 15 }, { x: key.x + 15, y: key.y + 15 });
    // Its out-handle, drawn at a third of its length: drag it up.
    const xml = await pg(page, (p) => p.getSceneXML());
    const out = /Frame="24" Value="3" Handle="AUTO_CLAMPED"[^>]*>\s*<InTangent x="([^"]+)" y="([^"]+)"\/><OutTangent x="([^"]+)" y="([^"]+)"/.exec(xml)!;
    const handle = await graphPoint(page, 24 + Number(out[3]) / 3, 3 + Number(out[4]) / 3);
    await drag(page, handle, { x: handle.x, y: handle.y - 40 });
    const edited = await pg(page, (p) => p.getSceneXML());
    const now = /Frame="24" Value="3" Handle="(\w+)"[^>]*>\s*<InTangent x="([^"]+)" y="([^"]+)"\/><OutTangent x="([^"]+)" y="([^"]+)"/.exec(edited)!;
    expect(now[1]).toBe('ALIGNED');
    const [ix, iy, ox, oy] = now.slice(2).map(Number) as [number, number, number, number];
    expect(oy).toBeGreaterThan(0.1);
    expect(ix).toBeLessThanOrEqual(0);
    expect(ox).toBeGreaterThanOrEqual(0);
    // Collinear: the in-tangent points the opposite way.
    expect(ix * oy - iy * ox).toBeCloseTo(0, 9);
    // A function of time: values along the segment exist and are finite at every sampled frame.
    for (let f = 24; f <= 36; f += 0.5) {
      expect(Number.isFinite(await page.evaluate((t) => (window as never as { playground: { evaluate(i: number, c: string, x: number): number } }).playground.evaluate(2, 'TRANSLATE_Y', t), f))).toBe(true);
    }
  });
});
