import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { chooseKeymap, drag, pg, settle, startApp } from './app.js';

let app: Awaited<ReturnType<typeof startApp>>;
beforeAll(async () => {
  app = await startApp(4318);
});
afterAll(async () => {
  await app?.stop();
});

type Point = { x: number; y: number };

/** Where a row's diamond on a frame is drawn, on the page. */
async function at(page: Page, row: string, frame: number): Promise<Point> {
  await settle(page);
  const point = await pg(page, (p, a) => p.dopeSheetPoint(a.row, a.frame), { row, frame });
  if (!point) throw new Error(`no row ${row} in the dope sheet`);
  return point;
}

const frames = (page: Page, channel: 'TRANSLATE_Y' | 'SCALE_X' | 'SCALE_Y' | 'SCALE_Z') => pg(page, (p, c) => p.keyFrames(2, c), channel);
const selectedKeys = async (page: Page) => (await pg(page, (p) => p.selectedKeys())).sort((a, b) => a - b);

async function menu(page: Page, name: string, item: string): Promise<void> {
  await page.getByRole('menuitem', { name, exact: true }).click();
  await page.getByRole('menu', { name }).getByRole('menuitem', { name: item }).or(page.getByRole('menu', { name }).getByRole('menuitemcheckbox', { name: item })).click();
}

/** The editor with the ball selected and the dope sheet open from the View menu. */
async function ballDopeSheet(options: { expanded?: boolean } = {}): Promise<Page> {
  const page = await app.open();
  await pg(page, (p) => p.select([2]));
  await menu(page, 'View', 'Dope Sheet');
  await page.getByRole('application', { name: 'Keys' }).waitFor();
  if (options.expanded) await menu(page, 'Channel', 'Expand All Channels');
  await settle(page);
  return page;
}

describe('dope sheet', () => {
  it('with Blender’s keys, A over the dope sheet selects every key, and S 2 Enter doubles them about the current frame, saying the factor', async () => {
    const page = await ballDopeSheet({ expanded: true });
    await chooseKeymap(page, 'Blender');
    await pg(page, (p) => p.setFrame(12));
    const over = await at(page, 'Ball Translate Y', 30);
    await page.mouse.move(over.x, over.y - 4);
    await page.keyboard.press('a');
    expect(await selectedKeys(page)).toHaveLength(2 + 5 + 27);
    // The objects' selection is the ball's still: A did not select every object.
    expect(await pg(page, (p) => p.selectedIds())).toEqual([2]);
    await pg(page, (p) => p.selectKeys([5, 6, 7, 8, 9]));
    await page.keyboard.press('s');
    const readout = page.getByRole('status').filter({ hasText: /^Scale/ });
    await expect.poll(() => readout.textContent()).toBe('Scale: 1');
    await page.keyboard.press('2');
    await expect.poll(() => readout.textContent()).toBe('Scale: 2');
    await page.keyboard.press('Enter');
    expect(await frames(page, 'TRANSLATE_Y')).toEqual([-12, 12, 36, 60, 84]);
    expect(await pg(page, (p) => p.undoLabel())).toBe('Scale keys in time');
    expect(app.errors).toEqual([]);
  });

  it('box-selects keys and drags them by 5 frames; undo restores them', async () => {
    const page = await ballDopeSheet();
    expect(await pg(page, (p) => p.dopeSheetRows())).toEqual(['Summary', 'Ball', 'Ball Translate', 'Ball Scale']);
    const start = await pg(page, (p) => p.getSceneXML());
    // A box on the Scale row from frame 8 to 16: the three scale channels' keys on 9, 12 and 15.
    const from = await at(page, 'Ball Scale', 8);
    const to = await at(page, 'Ball Scale', 16);
    await drag(page, { x: from.x, y: from.y - 8 }, { x: to.x, y: to.y + 8 });
    expect(await selectedKeys(page)).toEqual([11, 12, 13, 20, 21, 22, 29, 30, 31]);

    await drag(page, await at(page, 'Ball Scale', 12), await at(page, 'Ball Scale', 17));
    expect(await frames(page, 'SCALE_X')).toEqual([0, 14, 17, 19, 20, 33, 36, 39, 43]);
    expect(await frames(page, 'SCALE_Y')).toEqual([0, 14, 17, 19, 20, 33, 36, 39, 43]);
    expect(await frames(page, 'SCALE_Z')).toEqual([0, 14, 17, 19, 20, 33, 36, 39, 43]);
    expect(await frames(page, 'TRANSLATE_Y')).toEqual([0, 12, 24, 36, 48]);

    await page.keyboard.press('Control+z');
    expect(await pg(page, (p) => p.getSceneXML())).toBe(start);
    expect(await pg(page, (p) => p.undo())).toBe(false);
    expect(app.errors).toEqual([]);
  });

  it('S scales the selected keys about the current frame, their handles with them', async () => {
    const page = await ballDopeSheet({ expanded: true });
    await pg(page, (p) => p.setFrame(12));
    const left = await at(page, 'Ball Translate Y', -1.5);
    const right = await at(page, 'Ball Translate Y', 49.5);
    await drag(page, { x: left.x, y: left.y - 6 }, { x: right.x, y: right.y + 6 });
    expect(await selectedKeys(page)).toEqual([5, 6, 7, 8, 9]);

    // From frame 24 (12 frames from the current one) to 36 (24 frames): twice as long.
    const grab = await at(page, 'Ball Translate Y', 24);
    const target = await at(page, 'Ball Translate Y', 36);
    await page.mouse.move(grab.x, grab.y);
    await page.keyboard.press('s');
    for (let i = 1; i <= 8; i++) await page.mouse.move(grab.x + ((target.x - grab.x) * i) / 8, grab.y);
    await page.mouse.click(target.x, target.y);
    expect(await frames(page, 'TRANSLATE_Y')).toEqual([-12, 12, 36, 60, 84]);
    // The free key on frame 12 keeps its shape: its tangents (-4 and 4 frames long) twice as long in time (by the
    // pointer's ratio, which snapping does not round), as high.
    const tangents = /Id="6" Frame="12" Value="0.5" Handle="FREE"[^>]*>\s*<InTangent x="([^"]+)" y="([^"]+)"\/><OutTangent x="([^"]+)"/.exec(
      await pg(page, (p) => p.getSceneXML()),
    )!;
    expect(Number(tangents[1])).toBeCloseTo(-8, 1);
    expect(Number(tangents[2])).toBe(7 / 3);
    expect(Number(tangents[3])).toBeCloseTo(8, 1);
    expect(await pg(page, (p) => p.evaluate(2, 'TRANSLATE_Y', 84))).toBe(2);

    await page.keyboard.press('Control+z');
    expect(await frames(page, 'TRANSLATE_Y')).toEqual([0, 12, 24, 36, 48]);
    expect(app.errors).toEqual([]);
  });

  it('Alt+click selects a column; the graph editor shows the same keys selected, and back', async () => {
    const page = await ballDopeSheet();
    const twelve = await at(page, 'Ball Translate', 12);
    await page.keyboard.down('Alt');
    await page.mouse.click(twelve.x, twelve.y);
    await page.keyboard.up('Alt');
    // Every key on frame 12: Translate Y's and the three scale channels'.
    expect(await selectedKeys(page)).toEqual([6, 12, 21, 30]);

    await page.getByRole('tab', { name: 'Graph Editor' }).click();
    const panel = page.getByRole('complementary', { name: 'Selected keys' });
    await expect.poll(() => panel.getByText('4 keys selected').count()).toBe(1);
    expect(await selectedKeys(page)).toEqual([6, 12, 21, 30]);
    // Changed there, seen here: the graph editor's Ctrl+A selects all of the ball's keys.
    await page.getByRole('application', { name: 'Curves' }).hover();
    await page.keyboard.press('Control+a');
    await page.getByRole('tab', { name: 'Dope Sheet' }).click();
    await page.getByRole('application', { name: 'Keys' }).waitFor();
    expect(await selectedKeys(page)).toHaveLength(2 + 5 + 27);
    // A click on a diamond selects its keys alone.
    const key24 = await at(page, 'Ball Translate', 24);
    await page.mouse.click(key24.x, key24.y);
    expect(await selectedKeys(page)).toEqual([7]);
    expect(app.errors).toEqual([]);
  });

  it('Escape or the right button during a drag or a G move puts the keys back and leaves nothing to undo', async () => {
    const page = await ballDopeSheet();
    const before = await pg(page, (p) => p.getSceneXML());
    const key = await at(page, 'Ball Translate', 24);
    const step = (await at(page, 'Ball Translate', 25)).x - key.x;
    await page.mouse.move(key.x, key.y);
    await page.mouse.down();
    for (let i = 1; i <= 5; i++) await page.mouse.move(key.x + i * step, key.y);
    await settle(page);
    expect(await frames(page, 'TRANSLATE_Y')).toEqual([0, 12, 29, 36, 48]);
    await page.keyboard.press('Escape');
    await page.mouse.move(key.x + 8 * step, key.y);
    await page.mouse.up();
    expect(await pg(page, (p) => p.getSceneXML())).toBe(before);
    expect(await pg(page, (p) => p.undo())).toBe(false);

    // G follows the pointer without a button; the right button cancels.
    await page.mouse.move(key.x, key.y);
    await page.keyboard.press('g');
    for (let i = 1; i <= 4; i++) await page.mouse.move(key.x - i * step, key.y);
    await settle(page);
    expect(await frames(page, 'TRANSLATE_Y')).toEqual([0, 12, 20, 36, 48]);
    await page.mouse.click(key.x - 4 * step, key.y, { button: 'right' });
    expect(await pg(page, (p) => p.getSceneXML())).toBe(before);
    expect(await pg(page, (p) => p.undo())).toBe(false);
    expect(app.errors).toEqual([]);
  });

  it('keys that would land on one frame are refused with the reason; Shift+D, Insert Time and Delete are one step each', async () => {
    const page = await ballDopeSheet({ expanded: true });
    const start = await pg(page, (p) => p.getSceneXML());
    const k12 = await at(page, 'Ball Translate Y', 12);
    const k23 = await at(page, 'Ball Translate Y', 23);
    const k24 = await at(page, 'Ball Translate Y', 24);
    await page.mouse.move(k12.x, k12.y);
    await page.mouse.down();
    for (let i = 1; i <= 4; i++) await page.mouse.move(k12.x + ((k23.x - k12.x) * i) / 4, k12.y);
    await settle(page);
    await page.mouse.move(k24.x, k24.y);
    await settle(page);
    await page.mouse.up();
    await expect.poll(() => page.getByRole('alert').textContent()).toMatch(/TRANSLATE_Y: two keys on frame 24/);
    // The key stays on the last frame it could take.
    expect(await frames(page, 'TRANSLATE_Y')).toEqual([0, 23, 24, 36, 48]);
    await page.keyboard.press('Control+z');

    // Shift+D: copies of the key on 12 follow the pointer; a click puts them down.
    await page.mouse.click(k12.x, k12.y);
    await page.keyboard.press('Shift+D');
    const to = await at(page, 'Ball Translate Y', 16);
    for (let i = 1; i <= 4; i++) await page.mouse.move(k12.x + ((to.x - k12.x) * i) / 4, k12.y);
    await page.mouse.click(to.x, to.y);
    expect(await frames(page, 'TRANSLATE_Y')).toEqual([0, 12, 16, 24, 36, 48]);
    expect(await pg(page, (p) => p.evaluate(2, 'TRANSLATE_Y', 16))).toBe(0.5);

    // Insert Time… asks how many frames: 10 at frame 20 move the keys from 24 on.
    await pg(page, (p) => p.setFrame(20));
    await menu(page, 'Keys', 'Insert Time…');
    const dialog = page.getByRole('dialog', { name: 'Insert time' });
    await dialog.getByRole('spinbutton').fill('10');
    await dialog.getByRole('button', { name: 'OK' }).click();
    expect(await frames(page, 'TRANSLATE_Y')).toEqual([0, 12, 16, 34, 46, 58]);
    expect(await frames(page, 'SCALE_X')).toEqual([0, 9, 12, 15, 19, 43, 46, 49, 53]);

    // X deletes the selected keys (the copy): pointer over the dope sheet.
    await page.mouse.move(to.x, to.y);
    await page.keyboard.press('x');
    expect(await frames(page, 'TRANSLATE_Y')).toEqual([0, 12, 34, 46, 58]);

    for (let i = 0; i < 3; i++) await page.keyboard.press('Control+z');
    await pg(page, (p) => p.setFrame(0));
    expect(await pg(page, (p) => p.getSceneXML())).toBe(start);
    expect(app.errors).toEqual([]);
  });
});
