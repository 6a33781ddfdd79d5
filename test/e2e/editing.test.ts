import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { ChannelType } from '../../src/core/types.js';
import { drag, pg, pixelAt, settle, startApp } from './app.js';

let app: Awaited<ReturnType<typeof startApp>>;
beforeAll(async () => {
  app = await startApp(4312);
});
afterAll(async () => {
  await app?.stop();
});

/** The bouncing-ball example's ids. */
const FLOOR = 1;
const BALL = 2;

const screen = (page: Page, id: number) => pg(page, (p, i) => p.screenPosition(i)!, id);
const shown = (page: Page, id: number, channel: ChannelType) => pg(page, (p, [i, c]) => p.shownValue(i, c), [id, channel] as const);
const ids = async (page: Page, type: string) => {
  const xml = await pg(page, (p) => p.getSceneXML());
  return [...xml.matchAll(new RegExp(`Type="${type}" Id="(\\d+)"`, 'g'))].map((m) => Number(m[1]));
};

/** A new scene with cubes created from the menu, optionally moved by their fields; returns their ids. */
async function cubes(page: Page, xs: number[]): Promise<number[]> {
  await page.getByRole('menuitem', { name: 'File' }).click();
  page.once('dialog', (d) => void d.accept());
  await page.getByRole('menuitem', { name: 'New' }).click();
  const result: number[] = [];
  for (const x of xs) {
    await page.getByRole('menuitem', { name: 'Create' }).click();
    await page.getByRole('menuitem', { name: 'Cube', exact: true }).click();
    const field = page.getByRole('spinbutton', { name: 'Translate X' });
    await field.fill(String(x));
    await field.press('Enter');
    result.push((await pg(page, (p) => p.selectedIds()))[0]!);
  }
  await settle(page);
  return result;
}

describe('picking and selection', () => {
  it('a click picks the object under the mouse, empty space clears, Shift+click adds and removes', async () => {
    const page = await app.open();
    await settle(page);
    // The pivot is at the ball's bottom, where the handles appear once it is selected: click a little above it.
    const ball = await screen(page, BALL);
    await page.mouse.click(ball.x, ball.y - 15);
    expect(await pg(page, (p) => p.selectedIds())).toEqual([BALL]);
    await page.mouse.click(40, 120);
    expect(await pg(page, (p) => p.selectedIds())).toEqual([]);
    const floor = await screen(page, FLOOR);
    await page.keyboard.down('Shift');
    await page.mouse.click(ball.x, ball.y - 15);
    await page.mouse.click(floor.x, floor.y + 30);
    expect(await pg(page, (p) => p.selectedIds())).toEqual([BALL, FLOOR]);
    await page.mouse.click(ball.x, ball.y - 15);
    await page.keyboard.up('Shift');
    expect(await pg(page, (p) => p.selectedIds())).toEqual([FLOOR]);
  });

  it('the outliner selects too, and shows the selection', async () => {
    const page = await app.open();
    const list = page.getByRole('tree', { name: 'Objects' });
    await list.getByRole('treeitem', { name: /Camera target/ }).click();
    const [locator] = await ids(page, 'Locator');
    expect(await pg(page, (p) => p.selectedIds())).toEqual([locator]);
    await list.getByRole('treeitem', { name: /Ball/ }).click({ modifiers: ['Shift'] });
    expect(await pg(page, (p) => p.selectedIds())).toEqual([locator, BALL]);
    expect(await list.getByRole('treeitem', { name: /Ball/ }).getAttribute('aria-selected')).toBe('true');
  });
});

describe('manipulators', () => {
  it('translate with several objects selected moves them all by the same amount, as one undo step', async () => {
    const page = await app.open();
    const [a, b] = await cubes(page, [-2, 2]);
    await pg(page, (p) => p.select([]));
    await pg(page, (p, [x, y]) => p.select([x!, y!]), [a, b]);
    await settle(page);
    const grab = (await pg(page, (p) => p.handlePosition('Y')))!;
    await drag(page, grab, { x: grab.x, y: grab.y - 80 });
    const ya = await shown(page, a!, 'TRANSLATE_Y');
    const yb = await shown(page, b!, 'TRANSLATE_Y');
    expect(ya).toBeGreaterThan(1.3);
    expect(yb).toBeCloseTo(ya, 9);
    expect(await shown(page, a!, 'TRANSLATE_X')).toBeCloseTo(-2, 9);
    await page.keyboard.press('Control+z');
    expect(await shown(page, a!, 'TRANSLATE_Y')).toBeCloseTo(1, 9);
    expect(await shown(page, b!, 'TRANSLATE_Y')).toBeCloseTo(1, 9);
  });

  it('rotate turns about one axis only', async () => {
    const page = await app.open();
    const [cube] = await cubes(page, [0]);
    await page.keyboard.press('e');
    await settle(page);
    const grab = (await pg(page, (p) => p.handlePosition('Z')))!;
    const centre = await screen(page, cube!);
    // Drag along the ring: perpendicular to the line from the centre.
    const r = { x: grab.x - centre.x, y: grab.y - centre.y };
    await drag(page, grab, { x: grab.x - r.y, y: grab.y + r.x });
    expect(Math.abs(await shown(page, cube!, 'ROTATE_Z'))).toBeGreaterThan(10);
    expect(await shown(page, cube!, 'ROTATE_X')).toBeCloseTo(0, 6);
    expect(await shown(page, cube!, 'ROTATE_Y')).toBeCloseTo(0, 6);
  });

  it('scale stretches along one axis only', async () => {
    const page = await app.open();
    const [cube] = await cubes(page, [0]);
    await page.keyboard.press('r');
    await settle(page);
    const grab = (await pg(page, (p) => p.handlePosition('X')))!;
    const centre = await screen(page, cube!);
    await drag(page, grab, { x: grab.x + (grab.x - centre.x), y: grab.y + (grab.y - centre.y) });
    expect(await shown(page, cube!, 'SCALE_X')).toBeGreaterThan(1.3);
    expect(await shown(page, cube!, 'SCALE_Y')).toBe(1);
    expect(await shown(page, cube!, 'SCALE_Z')).toBe(1);
  });

  it('pivot moves the pivot and leaves the object where it is; rotation then turns about it', async () => {
    const page = await app.open();
    const [cube] = await cubes(page, [0]);
    await page.keyboard.press('d');
    await settle(page);
    const grab = (await pg(page, (p) => p.handlePosition('X')))!;
    const centre = await screen(page, cube!);
    await drag(page, grab, { x: grab.x + (grab.x - centre.x), y: grab.y + (grab.y - centre.y) });
    const pivot = Number(await page.getByRole('spinbutton', { name: 'Pivot X' }).inputValue());
    // Far enough that a half turn moves the cube (half a unit wide) off its old centre.
    expect(pivot).toBeGreaterThan(0.3);
    // The object stays: its translation is unchanged, and its centre is still drawn where it was.
    expect(await shown(page, cube!, 'TRANSLATE_X')).toBeCloseTo(0, 6);
    expect(Math.hypot((await screen(page, cube!)).x - centre.x, (await screen(page, cube!)).y - centre.y)).toBeGreaterThan(5);
    await page.mouse.click(40, 120); // clear the selection: no handles over the cube
    await settle(page);
    const lit = (p: [number, number, number]) => p[0] + p[1] + p[2];
    const background = lit(await pixelAt(page, 40, 120));
    expect(lit(await pixelAt(page, centre.x, centre.y))).toBeGreaterThan(background + 60);
    // Turning 180° about Z swings the cube around the pivot: it is drawn 2 × pivot away, no longer at its centre.
    await pg(page, (p, id) => p.select([id]), cube!);
    const field = page.getByRole('spinbutton', { name: 'Rotate Z' });
    await field.fill('180');
    await field.press('Enter');
    await page.mouse.click(40, 120);
    await settle(page);
    expect(lit(await pixelAt(page, centre.x, centre.y))).toBeLessThan(background + 20);
  });
});

describe('navigation', () => {
  it('orbits, pans and dollies in the Maya and the Blender scheme', async () => {
    const page = await app.open();
    await settle(page);
    const centre = { x: 450, y: 380 };
    const where = async () => {
      await settle(page);
      const a = await screen(page, BALL);
      const b = await screen(page, FLOOR);
      return { a, b, spread: Math.hypot(a.x - b.x, a.y - b.y) };
    };
    const moved = (p: { a: { x: number; y: number } }, q: { a: { x: number; y: number } }) => Math.hypot(p.a.x - q.a.x, p.a.y - q.a.y);

    let before = await where();
    await drag(page, centre, { x: centre.x + 120, y: centre.y }, ['Alt']); // Maya orbit
    let after = await where();
    expect(moved(before, after)).toBeGreaterThan(20);
    expect(await pg(page, (p) => p.selectedIds())).toEqual([]);

    before = after;
    await page.mouse.move(centre.x, centre.y);
    await page.mouse.wheel(0, 400); // dolly out
    after = await where();
    expect(after.spread).toBeLessThan(before.spread * 0.9);

    before = after;
    await page.keyboard.down('Shift');
    await page.mouse.move(centre.x, centre.y);
    await page.mouse.down({ button: 'middle' });
    await page.mouse.move(centre.x + 100, centre.y + 50, { steps: 5 });
    await page.mouse.up({ button: 'middle' });
    await page.keyboard.up('Shift');
    after = await where(); // Blender pan: everything follows the mouse (nearer things more: perspective)
    for (const k of ['a', 'b'] as const) {
      expect(after[k].x - before[k].x).toBeGreaterThan(30);
      expect(after[k].y - before[k].y).toBeGreaterThan(10);
    }

    before = after;
    await page.mouse.move(centre.x, centre.y);
    await page.mouse.down({ button: 'middle' });
    await page.mouse.move(centre.x, centre.y - 80, { steps: 5 });
    await page.mouse.up({ button: 'middle' });
    after = await where(); // Blender orbit
    expect(moved(before, after)).toBeGreaterThan(10);

    await page.keyboard.press('1'); // front view, orthographic
    await settle(page);
    const floor = await screen(page, FLOOR);
    const ball = await screen(page, BALL);
    expect(ball.y).toBeLessThan(floor.y);
    await page.keyboard.press('a'); // frame all
    await settle(page);
  });
});

describe('camera', () => {
  it('a camera always looks at its locator: looking through it puts the locator at the centre', async () => {
    const page = await app.open();
    await page.keyboard.press('0');
    expect(await page.getByLabel('Active camera').textContent()).toBe('Camera');
    const [locator] = await ids(page, 'Locator');
    const canvas = (await page.locator('.viewport-host canvas').boundingBox())!;
    for (const frame of [0, 17, 40]) {
      await pg(page, (p, f) => p.setFrame(f), frame);
      await settle(page);
      const at = await screen(page, locator!);
      expect(Math.abs(at.x - (canvas.x + canvas.width / 2))).toBeLessThan(1.5);
      expect(Math.abs(at.y - (canvas.y + canvas.height / 2))).toBeLessThan(1.5);
    }
  });
});

describe('object panel', () => {
  it('shows each channel as not animated, animated, keyed here, or changed but not keyed', async () => {
    const page = await app.open();
    await pg(page, (p) => p.select([2]));
    const state = (name: string) => page.getByRole('spinbutton', { name }).getAttribute('data-state');
    expect(await state('Translate X')).toBe('keyed');
    expect(await state('Translate Z')).toBe('static');
    await pg(page, (p) => p.setFrame(5));
    expect(await state('Translate Y')).toBe('animated');
    const field = page.getByRole('spinbutton', { name: 'Translate Y' });
    await field.fill('9');
    await field.press('Enter');
    expect(await state('Translate Y')).toBe('changed');
    expect(await shown(page, BALL, 'TRANSLATE_Y')).toBe(9);
    // Without auto-key the change shows until the frame changes, as in Blender.
    await pg(page, (p) => p.setFrame(6));
    expect(await state('Translate Y')).toBe('animated');
    expect(await shown(page, BALL, 'TRANSLATE_Y')).toBeLessThan(4);
    expect(await pg(page, (p) => p.isModified())).toBe(false);
  });

  it('with auto-key on, an edit writes a key at the current frame', async () => {
    const page = await app.open();
    await pg(page, (p) => p.select([2]));
    await page.getByRole('button', { name: 'Auto Key' }).click();
    expect(await page.getByRole('button', { name: 'Auto Key' }).getAttribute('aria-pressed')).toBe('true');
    await pg(page, (p) => p.setFrame(30));
    const field = page.getByRole('spinbutton', { name: 'Translate Z' });
    await field.fill('2');
    await field.press('Enter');
    expect(await field.getAttribute('data-state')).toBe('keyed');
    expect(await pg(page, (p) => p.evaluate(2, 'TRANSLATE_Z', 30))).toBe(2);
  });

  it('key buttons set and remove keys of a channel at the current frame', async () => {
    const page = await app.open();
    await pg(page, (p) => p.select([2]));
    await pg(page, (p) => p.setFrame(7));
    await page.getByRole('button', { name: 'Key Translate Z' }).click();
    expect(await page.getByRole('spinbutton', { name: 'Translate Z' }).getAttribute('data-state')).toBe('keyed');
    await page.getByRole('button', { name: 'Remove key Translate Z' }).click();
    expect(await page.getByRole('spinbutton', { name: 'Translate Z' }).getAttribute('data-state')).toBe('static');
  });
});

describe('files', () => {
  it('asks before discarding unsaved changes', async () => {
    const page = await app.open();
    await pg(page, (p) => p.select([2]));
    await page.keyboard.press('Delete');
    expect(await page.title()).toContain('•');
    const before = await pg(page, (p) => p.getSceneXML());
    let asked = '';
    page.once('dialog', (d) => {
      asked = d.message();
      void d.dismiss();
    });
    await page.getByRole('menuitem', { name: 'File' }).click();
    await page.getByRole('menuitem', { name: 'New' }).click();
    expect(asked).toMatch(/unsaved changes/);
    expect(await pg(page, (p) => p.getSceneXML())).toBe(before);
    page.once('dialog', (d) => void d.accept());
    await page.getByRole('menuitem', { name: 'File' }).click();
    await page.getByRole('menuitem', { name: 'New' }).click();
    expect(await pg(page, (p) => p.getSceneXML())).not.toContain('<Object ');
  });

  it('opens a file dropped onto the window', async () => {
    const page = await app.open();
    const text = (await pg(page, (p) => p.getSceneXML())).replace('Name="Ball"', 'Name="Dropped ball"');
    await page.evaluate((content) => {
      const data = new DataTransfer();
      data.items.add(new File([content], 'dropped.apg.xml', { type: 'application/xml' }));
      document.querySelector('.app')!.dispatchEvent(new DragEvent('drop', { dataTransfer: data, bubbles: true, cancelable: true }));
    }, text);
    await page.waitForFunction(() => document.title.startsWith('dropped.apg.xml'));
    expect(await pg(page, (p) => p.getSceneXML())).toContain('Name="Dropped ball"');
    await expect.poll(() => page.getByRole('treeitem', { name: /Dropped ball/ }).count()).toBe(1);
  });

  it('a broken file shows what and where, and the open scene stays as it was', async () => {
    const page = await app.open();
    const before = await pg(page, (p) => p.getSceneXML());
    const broken = before.replace('Value="4"', 'Value="four"');
    const ok = await pg(page, (p, text) => p.loadSceneXML(text), broken);
    expect(ok).toBe(false);
    const alert = page.getByRole('dialog').getByRole('alert');
    await expect.poll(() => alert.textContent()).toMatch(/^line \d+, <Keyframe>: Value="four" is not a finite number/);
    expect(await pg(page, (p) => p.getSceneXML())).toBe(before);
    expect(await page.title()).toContain('bouncing-ball.apg.xml');
  });
});

describe('help', () => {
  it('? shows every shortcut, from the same list as the menus', async () => {
    const page = await app.open();
    await page.keyboard.press('?');
    const help = page.getByRole('dialog', { name: 'Keyboard shortcuts' });
    await expect.poll(() => help.isVisible()).toBe(true);
    const text = await help.textContent();
    for (const [label, key] of [['Undo', 'Ctrl+Z'], ['Duplicate', 'Shift+D'], ['Move', 'W'], ['Move Pivot', 'D'], ['Play / Pause', 'Space']]) {
      expect(text).toContain(label!);
      expect(text).toContain(key!);
    }
  });
});
