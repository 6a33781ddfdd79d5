import type { Locator, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { ACTIONS, MENUS, inMenu, keyEditorOf, shortcutsOf, type AppContext } from '../../src/editor/actions.js';
import type { Keymap } from '../../src/editor/keymap.js';
import { ariaKeys } from '../../src/ui/components/ariaKeys.js';
import { chooseKeymap, drag, pg, settle, startApp } from './app.js';

let app: Awaited<ReturnType<typeof startApp>>;
beforeAll(async () => {
  app = await startApp(4332);
});
afterAll(async () => {
  await app?.stop();
});

/** The bouncing-ball example's ids. */
const FLOOR = 1;
const BALL = 2;

type Point = { x: number; y: number };

/** The editor in the Blender keymap, the pointer resting in the middle of the viewport. */
async function blender(): Promise<Page> {
  const page = await app.open();
  await chooseKeymap(page, 'Blender');
  const centre = await viewportCentre(page);
  await page.mouse.move(centre.x, centre.y);
  return page;
}

async function viewportCentre(page: Page): Promise<Point> {
  const box = (await page.locator('.viewport-host canvas').boundingBox())!;
  return { x: box.x + box.width / 2, y: box.y + box.height / 2 };
}

/** A new scene with one cube made from the Create menu, selected; its id. */
async function newCube(page: Page): Promise<number> {
  await page.getByRole('menuitem', { name: 'File' }).click();
  page.once('dialog', (d) => void d.accept());
  await page.getByRole('menuitem', { name: 'New' }).click();
  await page.getByRole('menuitem', { name: 'Create' }).click();
  await page.getByRole('menuitem', { name: 'Cube', exact: true }).click();
  await settle(page);
  return (await pg(page, (p) => p.selectedIds()))[0]!;
}

const translation = (page: Page, id: number) =>
  pg(page, (p, i) => [p.shownValue(i, 'TRANSLATE_X'), p.shownValue(i, 'TRANSLATE_Y'), p.shownValue(i, 'TRANSLATE_Z')], id);
const xml = (page: Page) => pg(page, (p) => p.getSceneXML());
const visible = async (page: Page, id: number) => new RegExp(`Id="${id}" Name="[^"]*" Visible="1"`).test(await xml(page));
const exists = async (page: Page, id: number) => (await xml(page)).includes(` Id="${id}" Name=`);
const count = async (page: Page, type: string) => (await xml(page)).split(`Type="${type}"`).length - 1;
const openMenus = (page: Page) => page.getByRole('menu').count();
/** The entries of a menu, as their labels read (without their keys). */
async function labels(menu: Locator): Promise<(string | null)[]> {
  await menu.waitFor();
  return menu.getByRole('menuitem').evaluateAll((items) => items.map((i) => i.querySelector('.label')!.textContent));
}

describe('keymap preference', () => {
  it('Edit → Preferences chooses the keymap, kept in localStorage across a reload; menus and tool bar show its keys', async () => {
    const page = await app.open();
    const graphButton = page.getByRole('toolbar', { name: 'Tools' }).getByRole('button', { name: /^Graph/ });
    expect(await graphButton.getAttribute('aria-keyshortcuts')).toBe('G');
    await chooseKeymap(page, 'Blender');
    expect(await page.evaluate(() => localStorage.getItem('animation-playground.keymap'))).toBe('blender');
    expect(await graphButton.getAttribute('aria-keyshortcuts')).toBe('Shift+F6');
    // The tools have no keys in Blender (R rotates at once there).
    expect(await page.getByRole('toolbar', { name: 'Tools' }).getByRole('button', { name: /^Move/ }).getAttribute('aria-keyshortcuts')).toBeNull();
    await page.reload();
    await page.waitForFunction(() => 'playground' in window);
    await page.getByRole('menuitem', { name: 'Edit' }).click();
    expect(await page.getByRole('menuitem', { name: 'Hide Selected', exact: true }).getAttribute('aria-keyshortcuts')).toBe('H');
    await page.getByRole('menuitem', { name: 'Preferences…' }).click();
    expect(await page.getByRole('radio', { name: /^Blender/ }).isChecked()).toBe(true);
  });

  it('every action is a menu item, by its role and name, with the active keymap\'s key, in both keymaps', async () => {
    for (const keymap of ['maya', 'blender'] as const) {
      const page = await app.open();
      if (keymap === 'blender') await chooseKeymap(page, 'Blender');
      // The dock's editors list their own actions while they are the one there.
      for (const dopeSheetOpen of [false, true]) {
        if (dopeSheetOpen) {
          await page.getByRole('menuitem', { name: 'View' }).click();
          await page.getByRole('menuitemcheckbox', { name: 'Dope Sheet' }).click();
        }
        const shown = ACTIONS.filter((a) => inMenu(a, { dopeSheetOpen } as AppContext) && (!dopeSheetOpen || keyEditorOf(a) === 'dopesheet'));
        for (const menu of MENUS) {
          const actions = shown.filter((a) => a.menu === menu);
          if (actions.length === 0) continue;
          await page.getByRole('menubar').getByRole('menuitem', { name: menu, exact: true }).click();
          const list = page.getByRole('menu', { name: menu });
          for (const a of actions) {
            const item = list.getByRole('menuitem', { name: a.label, exact: true }).or(list.getByRole('menuitemcheckbox', { name: a.label, exact: true }));
            expect(await item.count(), `${keymap}: ${menu} → ${a.label}`).toBe(1);
            expect(await item.getAttribute('aria-keyshortcuts'), `${keymap}: key of ${a.label}`).toBe(ariaKeys(shortcutsOf(a, keymap)[0]) ?? null);
          }
          await page.getByRole('menubar').getByRole('menuitem', { name: menu, exact: true }).click();
        }
      }
    }
  });
});

describe('the help overlay', () => {
  /** The rows of the action tables: each action's label and keys, as shown. */
  const helpRows = (page: Page) =>
    page.evaluate(() =>
      [...document.querySelectorAll('dialog table.actions tr')].map((tr) => `${tr.querySelector('th')!.textContent} = ${[...tr.querySelectorAll('kbd')].map((k) => k.textContent).join(' ')}`),
    );

  it('lists every action that has keys once, with its keys in the active keymap; no section is empty', async () => {
    for (const keymap of ['maya', 'blender'] as Keymap[]) {
      const page = await app.open();
      if (keymap === 'blender') await chooseKeymap(page, 'Blender');
      // From its menu entry, which does not depend on where the keyboard's focus is on a page just opened (a
      // key's way there is editing.test.ts's "? shows every shortcut").
      await page.getByRole('menubar').getByRole('menuitem', { name: 'Help', exact: true }).click();
      await page.getByRole('menuitem', { name: 'Keyboard Shortcuts' }).click();
      const dialog = page.getByRole('dialog', { name: /^Keyboard shortcuts/ });
      await dialog.waitFor();
      const expected = ACTIONS.filter((a) => shortcutsOf(a, keymap).length > 0).map((a) => `${a.label} = ${shortcutsOf(a, keymap).join(' ')}`);
      expect((await helpRows(page)).sort()).toEqual(expected.sort());
      const sections = await dialog.locator('table').evaluateAll((tables) => tables.map((t) => [t.querySelector('caption')?.textContent, t.querySelectorAll('tr').length] as const));
      for (const [caption, rows] of sections) expect(rows, String(caption)).toBeGreaterThan(0);
      expect(sections.some(([caption]) => caption === 'Create')).toBe(keymap === 'blender');
      expect(sections.some(([caption]) => caption === 'While moving, rotating, scaling')).toBe(keymap === 'blender');
    }
  });
});

describe('Blender habits, with real input', () => {
  it('Shift+D duplicates and the copy follows the pointer until a click; Escape leaves it on the original', async () => {
    const page = await blender();
    const cube = await newCube(page);
    const start = await translation(page, cube);
    const centre = await viewportCentre(page);
    await page.mouse.move(centre.x, centre.y);
    await page.keyboard.press('Shift+D');
    const [copy] = await pg(page, (p) => p.selectedIds());
    expect(copy).not.toBe(cube);
    // The copy follows the pointer before any click.
    await page.mouse.move(centre.x + 80, centre.y + 30, { steps: 5 });
    await settle(page);
    const moved = await translation(page, copy!);
    expect(moved).not.toEqual(start);
    await page.mouse.click(centre.x + 80, centre.y + 30);
    expect(await translation(page, copy!)).toEqual(moved);
    expect(await translation(page, cube)).toEqual(start);
    // One step, as Blender's: an undo takes the copy and its move away together.
    await expect.poll(() => pg(page, (p) => p.undoLabel())).toBe('Duplicate and move');
    await pg(page, (p) => p.undo());
    expect(await count(page, 'Cube')).toBe(1);
    await pg(page, (p) => p.redo());
    expect(await translation(page, copy!)).toEqual(moved);

    await pg(page, (p, id) => p.select([id]), cube);
    await page.keyboard.press('Shift+D');
    const [second] = await pg(page, (p) => p.selectedIds());
    await page.mouse.move(centre.x - 60, centre.y, { steps: 5 });
    await page.keyboard.press('Escape');
    expect(await count(page, 'Cube')).toBe(3);
    expect(await translation(page, second!)).toEqual(start);
  });

  it('G X 2 Enter moves exactly 2 along X, as one undo step; the pointer moves it before that', async () => {
    const page = await blender();
    const cube = await newCube(page);
    const start = await translation(page, cube);
    const centre = await viewportCentre(page);
    await page.mouse.move(centre.x, centre.y);
    await page.keyboard.press('g');
    await page.mouse.move(centre.x + 60, centre.y + 40, { steps: 5 });
    await settle(page);
    expect(await translation(page, cube)).not.toEqual(start);
    await page.keyboard.press('x');
    await page.keyboard.press('2');
    // What is typed shows over the viewport while the move runs.
    expect(await page.locator('output.transform-status').textContent()).toBe('Move along X: 2');
    await page.keyboard.press('Enter');
    expect(await page.locator('output.transform-status').count()).toBe(0);
    expect(await translation(page, cube)).toEqual([start[0]! + 2, start[1], start[2]]);
    await page.keyboard.press('Control+z');
    expect(await translation(page, cube)).toEqual(start);
    expect(await exists(page, cube)).toBe(true);
    expect(app.errors).toEqual([]);
  });

  it('R Z 90 Enter turns about Z; S 2 Enter doubles the scale', async () => {
    const page = await blender();
    const cube = await newCube(page);
    await page.keyboard.press('r');
    for (const k of ['z', '9', '0', 'Enter']) await page.keyboard.press(k);
    expect(await pg(page, (p, i) => p.shownValue(i, 'ROTATE_Z'), cube)).toBeCloseTo(90, 9);
    expect(await pg(page, (p, i) => p.shownValue(i, 'ROTATE_X'), cube)).toBeCloseTo(0, 9);
    await page.keyboard.press('s');
    for (const k of ['2', 'Enter']) await page.keyboard.press(k);
    expect(await pg(page, (p, i) => [p.shownValue(i, 'SCALE_X'), p.shownValue(i, 'SCALE_Y'), p.shownValue(i, 'SCALE_Z')], cube)).toEqual([2, 2, 2]);
  });

  it('a right click cancels a grab (the object where it was, nothing to undo, no menu); so does Escape', async () => {
    const page = await blender();
    const cube = await newCube(page);
    const before = await xml(page);
    const start = await translation(page, cube);
    const centre = await viewportCentre(page);
    for (const cancel of ['right', 'Escape'] as const) {
      await page.mouse.move(centre.x, centre.y);
      await page.keyboard.press('g');
      await page.mouse.move(centre.x + 80, centre.y - 30, { steps: 5 });
      await settle(page);
      expect(await translation(page, cube)).not.toEqual(start);
      if (cancel === 'right') await page.mouse.click(centre.x + 80, centre.y - 30, { button: 'right' });
      else await page.keyboard.press('Escape');
      expect(await translation(page, cube)).toEqual(start);
      expect(await xml(page)).toBe(before);
      expect(await openMenus(page)).toBe(0);
    }
    // The step to undo is the cube's creation: the grabs left none.
    await page.keyboard.press('Control+z');
    expect(await exists(page, cube)).toBe(false);
  });

  it('G during a manipulator drag starts nothing: the drag goes on and is one undo step', async () => {
    const page = await blender();
    const cube = await newCube(page);
    const start = await translation(page, cube);
    const grab = (await pg(page, (p) => p.handlePosition('Y')))!;
    await page.mouse.move(grab.x, grab.y);
    await page.mouse.down();
    await page.mouse.move(grab.x, grab.y - 20, { steps: 3 });
    await page.keyboard.press('g');
    await page.mouse.move(grab.x, grab.y - 60, { steps: 3 });
    await page.mouse.up();
    const moved = await translation(page, cube);
    expect(moved[1]).toBeGreaterThan(start[1]!);
    expect([moved[0], moved[2]]).toEqual([start[0], start[2]]);
    expect(app.errors).toEqual([]);
    await page.keyboard.press('Control+z');
    expect(await translation(page, cube)).toEqual(start);
  });

  it('I → Location keys the location at the current frame, and only it; Alt+I deletes the keys there', async () => {
    const page = await blender();
    await pg(page, (p) => p.select([2]));
    await pg(page, (p) => p.setFrame(5));
    await page.keyboard.press('i');
    const menu = page.getByRole('menu', { name: 'Insert Keyframe' });
    // What a sphere can key: its transform, and its colour.
    expect(await labels(menu)).toEqual(['Location', 'Rotation', 'Scale', 'LocRotScale', 'Colour']);
    await menu.getByRole('menuitem', { name: 'Location' }).click();
    const keyed = (channel: string) => pg(page, (p, c) => p.keyFrames(2, c as 'TRANSLATE_X').includes(5), channel);
    expect([await keyed('TRANSLATE_X'), await keyed('TRANSLATE_Y'), await keyed('TRANSLATE_Z')]).toEqual([true, true, true]);
    expect([await keyed('ROTATE_X'), await keyed('SCALE_X')]).toEqual([false, false]);
    await page.keyboard.press('Alt+i');
    expect([await keyed('TRANSLATE_X'), await keyed('TRANSLATE_Y'), await keyed('TRANSLATE_Z')]).toEqual([false, false, false]);
  });

  it('H hides the selection, Alt+H unhides all and selects them', async () => {
    const page = await blender();
    await pg(page, (p) => p.select([2]));
    await page.keyboard.press('h');
    expect(await visible(page, BALL)).toBe(false);
    expect(await visible(page, FLOOR)).toBe(true);
    expect(await pg(page, (p) => p.selectedIds())).toEqual([]);
    await page.keyboard.press('Alt+h');
    expect(await visible(page, BALL)).toBe(true);
    expect(await pg(page, (p) => p.selectedIds())).toEqual([BALL]);
  });

  it('X and Delete ask first: Escape keeps the object, Delete in the menu deletes it', async () => {
    const page = await blender();
    await pg(page, (p) => p.select([2]));
    await page.keyboard.press('x');
    const ask = page.getByRole('menu', { name: 'Delete the selected objects?' });
    await ask.waitFor();
    await page.keyboard.press('Escape');
    expect(await openMenus(page)).toBe(0);
    expect(await exists(page, BALL)).toBe(true);
    await page.keyboard.press('Delete');
    await ask.getByRole('menuitem', { name: 'Delete' }).click();
    expect(await exists(page, BALL)).toBe(false);
  });

  it('Shift+A opens the Create menu\'s objects at the pointer; one adds', async () => {
    const page = await blender();
    const at = { x: 120, y: 160 };
    await page.mouse.move(at.x, at.y);
    const spheres = await count(page, 'Sphere');
    await page.keyboard.press('Shift+A');
    const menu = page.getByRole('menu', { name: 'Add' });
    const box = (await menu.boundingBox())!;
    expect([Math.round(box.x), Math.round(box.y)]).toEqual([at.x, at.y]);
    expect(await labels(menu)).toEqual(['Cube', 'Sphere', 'Teapot', 'Plane', 'Camera (with locator)', 'Locator', 'Point Light', 'Spot Light', 'Sun Light', 'Path']);
    await menu.getByRole('menuitem', { name: 'Sphere' }).click();
    expect(await count(page, 'Sphere')).toBe(spheres + 1);
  });

  it('Ctrl+Space maximises the area under the pointer (the viewport, the graph editor) and restores it', async () => {
    const page = await blender();
    const canvas = page.locator('.viewport-host canvas');
    const panel = page.getByRole('complementary', { name: 'Object panel' });
    const normal = (await canvas.boundingBox())!;
    await page.keyboard.press('Control+Space');
    await settle(page);
    const maximised = (await canvas.boundingBox())!;
    expect(await panel.isVisible()).toBe(false);
    expect(maximised.width).toBeGreaterThan(normal.width + 200);
    expect(maximised.height).toBeGreaterThan(normal.height + 80);
    await page.keyboard.press('Control+Space');
    await settle(page);
    expect(await panel.isVisible()).toBe(true);
    expect(await canvas.boundingBox()).toEqual(normal);

    // The graph editor, opened with Blender's Shift+F6.
    await pg(page, (p) => p.select([2]));
    await page.keyboard.press('Shift+F6');
    const curves = page.getByRole('application', { name: 'Curves' });
    const docked = (await curves.boundingBox())!;
    await page.mouse.move(docked.x + docked.width / 2, docked.y + docked.height / 2);
    await page.keyboard.press('Control+Space');
    await settle(page);
    expect((await curves.boundingBox())!.height).toBeGreaterThan(docked.height + 200);
    expect(await canvas.isVisible()).toBe(false);
    await page.keyboard.press('Control+Space');
    await settle(page);
    expect(await curves.boundingBox()).toEqual(docked);
  });

  it('the middle button orbits, Shift+middle pans, the wheel zooms, Alt+wheel steps frames; Alt+left does not orbit', async () => {
    const page = await blender();
    const centre = await viewportCentre(page);
    const ball = () => pg(page, (p) => p.screenPosition(2)!);
    let before = await ball();
    // Alt+left is not navigation in Blender's keymap.
    await drag(page, { x: centre.x - 250, y: centre.y + 150 }, { x: centre.x - 150, y: centre.y + 150 }, ['Alt']);
    await settle(page);
    expect(await ball()).toEqual(before);
    for (const modifiers of [[], ['Shift']]) {
      before = await ball();
      for (const m of modifiers) await page.keyboard.down(m);
      await page.mouse.move(centre.x - 200, centre.y + 150);
      await page.mouse.down({ button: 'middle' });
      await page.mouse.move(centre.x - 120, centre.y + 130, { steps: 5 });
      await page.mouse.up({ button: 'middle' });
      for (const m of modifiers) await page.keyboard.up(m);
      await settle(page);
      expect(await ball()).not.toEqual(before);
    }
    before = await ball();
    await page.mouse.wheel(0, 300);
    await settle(page);
    expect(await ball()).not.toEqual(before);
    await pg(page, (p) => p.setFrame(3));
    await page.keyboard.down('Alt');
    await page.mouse.wheel(0, 100);
    await page.mouse.wheel(0, 100);
    await page.mouse.wheel(0, -100);
    await page.keyboard.up('Alt');
    expect(await pg(page, (p) => p.getFrame())).toBe(4);
  });
});

describe('context menus', () => {
  it('on an object in the viewport: its actions; Duplicate duplicates it; on empty space: Add', async () => {
    const page = await app.open();
    await settle(page);
    const ball = await pg(page, (p) => p.screenPosition(2)!);
    await page.mouse.click(ball.x, ball.y - 15, { button: 'right' });
    const menu = page.getByRole('menu', { name: 'Ball' });
    expect(await labels(menu)).toEqual([
      'Insert Keyframe…',
      'Delete',
      'Duplicate',
      'Rename…',
      'Hide Selected',
      'Unhide All',
      'Frame Selected',
    ]);
    expect(await pg(page, (p) => p.selectedIds())).toEqual([BALL]);
    await menu.getByRole('menuitem', { name: 'Duplicate' }).click();
    expect(await xml(page)).toContain('Name="Ball.001"');

    const cubes = await count(page, 'Cube');
    await page.mouse.click(40, 120, { button: 'right' });
    await page.getByRole('menu', { name: 'Add' }).getByRole('menuitem', { name: 'Cube' }).click();
    expect(await count(page, 'Cube')).toBe(cubes + 1);
  });

  it('on an outliner row: selects it and offers its actions', async () => {
    const page = await app.open();
    await page.getByRole('tree', { name: 'Objects' }).getByRole('treeitem', { name: /Floor/ }).click({ button: 'right' });
    expect(await pg(page, (p) => p.selectedIds())).toEqual([FLOOR]);
    await page.getByRole('menu', { name: 'Floor' }).getByRole('menuitem', { name: 'Hide Selected' }).click();
    expect(await visible(page, FLOOR)).toBe(false);
  });

  it('on graph-editor keys: interpolation, handle type, delete, copy and paste; Delete Keys deletes the key clicked', async () => {
    const page = await app.open();
    await pg(page, (p) => p.select([2]));
    await page.keyboard.press('g');
    await page.getByRole('treeitem', { name: 'Ball Translate Y' }).click();
    await settle(page);
    const canvas = page.getByRole('application', { name: 'Curves' });
    const box = (await canvas.boundingBox())!;
    const [f0, f1, v0, v1] = (await canvas.getAttribute('data-view'))!.split(',').map(Number) as [number, number, number, number];
    const key = { x: box.x + ((12 - f0) / (f1 - f0)) * box.width, y: box.y + box.height - ((0.5 - v0) / (v1 - v0)) * box.height };
    await page.mouse.click(key.x, key.y, { button: 'right' });
    const menu = page.getByRole('menu', { name: 'Keys' });
    expect(await labels(menu)).toEqual([
      'Interpolation…',
      'Handle Type…',
      'Delete Keys',
      'Copy Keys',
      'Paste Keys at Current Frame',
    ]);
    await menu.getByRole('menuitem', { name: 'Delete Keys' }).click();
    expect(await pg(page, (p) => p.keyFrames(2, 'TRANSLATE_Y'))).toEqual([0, 24, 36, 48]);
  });
});

describe('renaming', () => {
  it('a double-click on an outliner row renames inline: Enter commits as one undo step', async () => {
    const page = await app.open();
    await page.getByRole('treeitem', { name: /Ball/ }).dblclick();
    const field = page.getByRole('textbox', { name: 'Rename Ball' });
    await field.fill('Bouncer');
    await field.press('Enter');
    expect(await field.count()).toBe(0);
    expect(await xml(page)).toContain('Name="Bouncer"');
    await page.keyboard.press('Control+z');
    expect(await xml(page)).toContain('Name="Ball"');
  });

  it('F2 renames the active object; an empty or too long name is refused with the reason; Escape leaves it', async () => {
    const page = await blender();
    await pg(page, (p) => p.select([2]));
    await page.keyboard.press('F2');
    const field = page.getByRole('textbox', { name: 'Rename Ball' });
    await field.fill('');
    await field.press('Enter');
    expect(await page.getByRole('alert').textContent()).toBe('Not renamed: a name may not be empty.');
    await field.fill('x'.repeat(257));
    await field.press('Enter');
    expect(await page.getByRole('alert').textContent()).toBe('Not renamed: a name may have at most 256 characters, not 257.');
    await field.press('Escape');
    expect(await field.count()).toBe(0);
    expect(await xml(page)).toContain('Name="Ball"');
    expect(await pg(page, (p) => p.isModified())).toBe(false);
  });
});

describe('the Maya keymap works as before', () => {
  it('W/E/R choose tools, G opens the graph editor, X means nothing, Alt+left orbits; Alt+right dolly opens no menu', async () => {
    const page = await app.open();
    const tools = page.getByRole('toolbar', { name: 'Tools' });
    for (const [key, name] of [['w', /^Move W/], ['e', /^Rotate/], ['r', /^Scale/]] as const) {
      await page.keyboard.press(key);
      expect(await tools.getByRole('button', { name }).getAttribute('aria-pressed')).toBe('true');
    }
    await pg(page, (p) => p.select([2]));
    await page.keyboard.press('x');
    expect(await exists(page, BALL)).toBe(true);
    expect(await openMenus(page)).toBe(0);
    await page.keyboard.press('g');
    expect(await page.getByRole('application', { name: 'Curves' }).count()).toBe(1);
    await page.keyboard.press('g');

    const centre = await viewportCentre(page);
    const ball = () => pg(page, (p) => p.screenPosition(2)!);
    let before = await ball();
    await drag(page, { x: centre.x - 250, y: centre.y + 150 }, { x: centre.x - 150, y: centre.y + 150 }, ['Alt']);
    await settle(page);
    expect(await ball()).not.toEqual(before);
    before = await ball();
    await page.keyboard.down('Alt');
    await page.mouse.move(centre.x - 250, centre.y + 150);
    await page.mouse.down({ button: 'right' });
    await page.mouse.move(centre.x - 200, centre.y + 100, { steps: 5 });
    await page.mouse.up({ button: 'right' });
    await page.keyboard.up('Alt');
    await settle(page);
    expect(await ball()).not.toEqual(before);
    expect(await openMenus(page)).toBe(0);
  });

  it('on an object where the manipulator stands (its centre): the object\'s menu, as anywhere else', async () => {
    const page = await app.open();
    await newCube(page);
    const centre = (await pg(page, (p) => p.handlePosition('XYZ')))!;
    await page.mouse.move(centre.x, centre.y);
    await page.mouse.click(centre.x, centre.y, { button: 'right' });
    expect(await labels(page.getByRole('menu', { name: 'Cube' }))).toContain('Duplicate');
  });

  it('opened at the window\'s right and bottom edges, stay inside it, whole: the right button\'s and I\'s', async () => {
    const page = await blender();
    await newCube(page);
    const viewport = (await page.locator('.viewport-host canvas').boundingBox())!;
    const size = page.viewportSize()!;
    // Near the viewport's bottom right corner, where a menu at the pointer would run off both edges.
    const at = { x: viewport.x + viewport.width - 4, y: viewport.y + viewport.height - 4 };
    await page.mouse.move(at.x, at.y);
    await page.mouse.click(at.x, at.y, { button: 'right' });
    await expectInside(page.getByRole('menu'), size);
    await page.keyboard.press('Escape');
    await page.mouse.move(size.width - 3, at.y);
    await page.keyboard.press('i');
    await expectInside(page.getByRole('menu'), size);
  });

  async function expectInside(menu: Locator, size: { width: number; height: number }) {
    await menu.waitFor();
    const box = (await menu.boundingBox())!;
    expect(box.x + box.width).toBeLessThanOrEqual(size.width);
    expect(box.y + box.height).toBeLessThanOrEqual(size.height);
    expect(box.x).toBeGreaterThanOrEqual(0);
    expect(box.y).toBeGreaterThanOrEqual(0);
  }

  it('a right click during a manipulator drag opens no menu', async () => {
    const page = await app.open();
    const cube = await newCube(page);
    const grab = (await pg(page, (p) => p.handlePosition('Y')))!;
    await page.mouse.move(grab.x, grab.y);
    await page.mouse.down();
    await page.mouse.move(grab.x, grab.y - 40, { steps: 4 });
    await page.mouse.down({ button: 'right' });
    await page.mouse.up({ button: 'right' });
    await page.mouse.up();
    expect(await openMenus(page)).toBe(0);
    expect(await exists(page, cube)).toBe(true);
  });
});
