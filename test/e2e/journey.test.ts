import { readFileSync, mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { unzipSync } from 'fflate';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { drag, pg, pixelAt, settle, startApp } from './app.js';

let app: Awaited<ReturnType<typeof startApp>>;
beforeAll(async () => {
  app = await startApp(4311);
});
afterAll(async () => {
  await app?.stop();
});

function luminance([r, g, b]: [number, number, number]): number {
  return 0.2126 * r + 0.7152 * g + 0.0722 * b;
}

describe("a new user's journey", () => {
  it('creates, moves, keys, scrubs, plays, undoes, saves, reopens and exports an animation', async () => {
    const page = await app.open();
    const dir = mkdtempSync(join(tmpdir(), 'apg-journey-'));

    // The editor opens with the bouncing ball.
    expect(await page.title()).toContain('bouncing-ball.apg.xml');
    expect(await pg(page, (p) => p.getSceneXML())).toContain('Name="Ball"');

    // File → New, then Create → Cube: the cube appears, selected, at the orbit centre.
    await page.getByRole('menuitem', { name: 'File' }).click();
    await page.getByRole('menuitem', { name: 'New' }).click();
    await page.getByRole('menuitem', { name: 'Create' }).click();
    await page.getByRole('menuitem', { name: 'Cube', exact: true }).click();
    const [cube] = await pg(page, (p) => p.selectedIds());
    expect(cube).toBeGreaterThan(0);
    expect(await pg(page, (p) => p.getSceneXML())).toContain('Type="Cube"');
    const x0 = await pg(page, (p, id) => p.shownValue(id, 'TRANSLATE_X'), cube!);

    // Move it along X with the translate manipulator's red arrow.
    await settle(page);
    const grab = (await pg(page, (p) => p.handlePosition('X')))!;
    const centre = (await pg(page, (p, id) => p.screenPosition(id), cube!))!;
    const direction = { x: grab.x - centre.x, y: grab.y - centre.y };
    const length = Math.hypot(direction.x, direction.y);
    await drag(page, grab, { x: grab.x + (direction.x / length) * 120, y: grab.y + (direction.y / length) * 120 });
    const moved = await pg(page, (p, id) => [p.shownValue(id, 'TRANSLATE_X'), p.shownValue(id, 'TRANSLATE_Y'), p.shownValue(id, 'TRANSLATE_Z')], cube!);
    expect(moved[0]).toBeGreaterThan(x0 + 0.5);
    expect(moved[1]).toBeCloseTo(1, 6);
    expect(moved[2]).toBeCloseTo(0, 6);

    // Key the translation at frame 0; at frame 24 type a new X and key again.
    await pg(page, (p) => p.setFrame(0));
    await page.getByRole('button', { name: 'Key Translate', exact: true }).click();
    await pg(page, (p) => p.setFrame(24));
    const field = page.getByRole('spinbutton', { name: 'Translate X' });
    await field.fill(String(moved[0]! + 4));
    await field.press('Enter');
    expect(await field.getAttribute('data-state')).toBe('changed');
    await page.getByRole('button', { name: 'Key Translate', exact: true }).click();
    expect(await field.getAttribute('data-state')).toBe('keyed');

    // Scrub the ruler to the middle: the cube lies between its keys, in the scene and on screen.
    const ruler = page.getByRole('slider', { name: 'Time ruler' });
    const box = (await ruler.boundingBox())!;
    const span = await pg(page, (p) => p.getSceneXML().match(/FrameEnd="([^"]+)"/)![1]);
    const at12 = box.x + 12 + ((box.width - 24) * 12) / Number(span);
    await drag(page, { x: box.x + 14, y: box.y + 20 }, { x: at12, y: box.y + 20 });
    expect(await pg(page, (p) => p.getFrame())).toBe(12);
    const mid = await pg(page, (p, id) => p.shownValue(id, 'TRANSLATE_X'), cube!);
    expect(mid).toBeGreaterThan(moved[0]! + 0.5);
    expect(mid).toBeLessThan(moved[0]! + 3.5);
    // A click on empty space clears the selection, so no handle covers the cube.
    await page.mouse.click(60, 640);
    expect(await pg(page, (p) => p.selectedIds())).toEqual([]);
    await settle(page);
    const here = (await pg(page, (p, id) => p.screenPosition(id), cube!))!;
    await pg(page, (p) => p.setFrame(0));
    await settle(page);
    const start = (await pg(page, (p, id) => p.screenPosition(id), cube!))!;
    await pg(page, (p) => p.setFrame(12));
    await settle(page);
    expect(Math.hypot(here.x - start.x, here.y - start.y)).toBeGreaterThan(40);
    const background = luminance(await pixelAt(page, start.x, start.y));
    expect(luminance(await pixelAt(page, here.x, here.y))).toBeGreaterThan(background + 40);

    // Play, then pause: time moves, then stands.
    await page.getByRole('button', { name: 'Play' }).click();
    await expect.poll(() => pg(page, (p) => p.getFrame())).not.toBe(12);
    await page.getByRole('button', { name: 'Pause' }).click();
    const paused = await pg(page, (p) => p.getFrame());
    // Frames drawn after the pause show the same frame: playback asks for no more.
    await page.evaluate(() => new Promise((drawn) => requestAnimationFrame(() => requestAnimationFrame(() => requestAnimationFrame(drawn)))));
    expect(await pg(page, (p) => p.getFrame())).toBe(paused);

    // Undo the second key and redo it.
    const keyed = await pg(page, (p) => p.getSceneXML());
    await page.keyboard.press('Control+z');
    expect(await pg(page, (p) => p.getSceneXML())).not.toBe(keyed);
    await page.keyboard.press('Control+Shift+z');
    expect(await pg(page, (p) => p.getSceneXML())).toBe(keyed);

    // Save (a download without a file picker); the title loses its unsaved mark.
    expect(await page.title()).toContain('•');
    const [saving] = await Promise.all([page.waitForEvent('download'), page.keyboard.press('Control+s')]);
    const saved = join(dir, 'journey.apg.xml');
    await saving.saveAs(saved);
    expect(readFileSync(saved, 'utf8')).toBe(keyed);
    expect(await page.title()).not.toContain('•');

    // Reload, open the saved file: the animation is intact. (Saved work is not offered for recovery.)
    await pg(page, (p) => p.autosaveNow());
    await page.reload();
    await page.waitForFunction(() => 'playground' in window);
    expect(await pg(page, (p) => p.recoveryChecked())).toBe(false);
    expect(await page.getByRole('dialog', { name: 'Restore unsaved work?' }).count()).toBe(0);
    await page.getByRole('menuitem', { name: 'File' }).click();
    const [chooser] = await Promise.all([page.waitForEvent('filechooser'), page.getByRole('menuitem', { name: 'Open…' }).click()]);
    await chooser.setFiles(saved);
    await page.waitForFunction(() => document.title.startsWith('journey.apg.xml'));
    expect(await pg(page, (p) => p.getSceneXML())).toBe(keyed);
    expect(await pg(page, (p, id) => p.evaluate(id, 'TRANSLATE_X', 12), cube!)).toBeCloseTo(mid, 9);

    // Render → Export frames 1 to 5 at 320 × 200: a zip of five different PNGs of that size.
    await page.getByRole('menuitem', { name: 'Render' }).click();
    await page.getByRole('menuitem', { name: 'Export Frames…' }).click();
    const dialog = page.getByRole('dialog', { name: 'Export frames' });
    await dialog.getByRole('spinbutton', { name: 'First frame' }).fill('1');
    await dialog.getByRole('spinbutton', { name: 'Last frame' }).fill('5');
    await dialog.getByRole('spinbutton', { name: 'Width' }).fill('320');
    await dialog.getByRole('spinbutton', { name: 'Height' }).fill('200');
    await dialog.getByRole('combobox', { name: 'Camera' }).selectOption({ label: 'Current view' });
    const [exported] = await Promise.all([page.waitForEvent('download'), dialog.getByRole('button', { name: 'Export .zip' }).click()]);
    const zipPath = join(dir, 'frames.zip');
    await exported.saveAs(zipPath);
    const files = unzipSync(readFileSync(zipPath));
    const names = Object.keys(files).sort();
    expect(names).toEqual(['journey_0001.png', 'journey_0002.png', 'journey_0003.png', 'journey_0004.png', 'journey_0005.png']);
    const pngs = names.map((n) => files[n]!);
    for (const png of pngs) {
      const view = new DataView(png.buffer, png.byteOffset);
      expect(view.getUint32(16)).toBe(320);
      expect(view.getUint32(20)).toBe(200);
    }
    for (let i = 1; i < pngs.length; i++) expect(Buffer.from(pngs[i]!).equals(Buffer.from(pngs[i - 1]!))).toBe(false);
    // The editor is still usable afterwards.
    await expect.poll(() => page.getByRole('dialog', { name: 'Export frames' }).count()).toBe(0);
    await pg(page, (p) => p.setFrame(3));
    expect(await pg(page, (p) => p.getFrame())).toBe(3);
    expect(app.errors).toEqual([]);
  });
});
