import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { chooseKeymap, drag, pg, settle, startApp } from './app.js';

/**
 * Parenting with real input: Ctrl+P and Alt+P in both keymaps (the browser's print dialog never opening), Maya's P
 * and Shift+P, rows dragged in the outliner's tree, and a child moved in the world under a rotated, non-uniformly
 * scaled parent.
 */
let app: Awaited<ReturnType<typeof startApp>>;
beforeAll(async () => {
  app = await startApp(4337);
});
afterAll(async () => {
  await app?.stop();
});

const CAR = 1;
const WHEEL = 2;

/** A car turned a quarter about Z and stretched along its own X, and a wheel beside it, not parented. */
const SCENE = `<?xml version="1.0" encoding="UTF-8"?>
<AnimationPlaygroundFile Version="6"><Scene><Time FrameStart="0" FrameEnd="48" FrameCurrent="0" FramesPerSecond="24"/><ObjectIndex>
<Object Type="Cube" Id="${CAR}" Name="Car" Visible="1" RotationMode="XYZ"><Color r="0.8" g="0.2" b="0.2"/><CurrentTransformation><Vector3D x="0" y="1" z="0"/></CurrentTransformation><CurrentRotation><Vector3D x="0" y="0" z="90"/></CurrentRotation><CurrentScale><Vector3D x="2" y="1" z="0.5"/></CurrentScale><Pivot><Vector3D x="0" y="0" z="0"/></Pivot><KeyframeIndex/></Object>
<Object Type="Sphere" Id="${WHEEL}" Name="Wheel" Visible="1" RotationMode="XYZ"><Color r="0.2" g="0.2" b="0.8"/><CurrentTransformation><Vector3D x="2" y="1" z="1"/></CurrentTransformation><CurrentRotation><Vector3D x="0" y="0" z="0"/></CurrentRotation><CurrentScale><Vector3D x="0.5" y="0.5" z="0.5"/></CurrentScale><Pivot><Vector3D x="0" y="0" z="0"/></Pivot><KeyframeIndex/></Object>
</ObjectIndex></Scene></AnimationPlaygroundFile>`;

const world = (page: Page, id: number) => pg(page, (p, i) => p.worldMatrix(i), id);
const parentOf = async (page: Page, id: number) => {
  const xml = await pg(page, (p) => p.getSceneXML());
  const match = new RegExp(`<Object [^>]*Id="${id}"[^>]*>`).exec(xml)![0];
  const parent = / Parent="(\d+)"/.exec(match);
  return parent ? Number(parent[1]) : null;
};
const largest = (a: number[], b: number[]) => Math.max(...a.map((x, i) => Math.abs(x - b[i]!)));
const tree = (page: Page) => page.getByRole('tree', { name: 'Objects' });
const row = (page: Page, name: string) => tree(page).getByRole('treeitem', { name: new RegExp(`${name}$`) });

/** The scene opened, the wheel then the car selected in the outliner (the car active: the parent), keys counted. */
async function open(keymap: 'Maya' | 'Blender'): Promise<Page> {
  const page = await app.open();
  await chooseKeymap(page, keymap);
  expect(await pg(page, (p, text) => p.loadSceneXML(text, 'car.apg.xml'), SCENE)).toBe(true);
  await row(page, 'Wheel').click();
  await row(page, 'Car').click({ modifiers: ['Shift'] });
  // Whether the editor kept each Ctrl+P from the browser (which would open its print dialog).
  await page.evaluate(() => {
    const seen: boolean[] = [];
    (window as unknown as { printKeys: boolean[] }).printKeys = seen;
    window.addEventListener('keydown', (e) => {
      if (e.ctrlKey && e.code === 'KeyP') seen.push(e.defaultPrevented);
    }, true);
  });
  const box = (await page.locator('.viewport-host canvas').boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  return page;
}

const printKeys = (page: Page) => page.evaluate(() => (window as unknown as { printKeys: boolean[] }).printKeys);

describe('parenting from the keyboard', () => {
  it.each(['Blender', 'Maya'] as const)('Ctrl+P → Object (Keep Transform) and Alt+P → Clear and Keep Transformation in the %s keymap', async (keymap) => {
    const page = await open(keymap);
    const before = await world(page, WHEEL);
    await page.keyboard.press('Control+p');
    const menu = page.getByRole('menu', { name: 'Set Parent To' });
    await menu.getByRole('menuitem', { name: /Object \(Keep Transform\)/ }).click();
    expect(await parentOf(page, WHEEL)).toBe(CAR);
    expect(largest(await world(page, WHEEL), before)).toBeLessThan(1e-9);
    // The tree shows the wheel under the car.
    expect(await row(page, 'Wheel').getAttribute('aria-level')).toBe('2');

    await page.keyboard.press('Alt+p');
    await page.getByRole('menu', { name: 'Clear Parent' }).getByRole('menuitem', { name: 'Clear and Keep Transformation' }).click();
    expect(await parentOf(page, WHEEL)).toBeNull();
    expect(largest(await world(page, WHEEL), before)).toBeLessThan(1e-9);

    // One undo step each.
    await page.keyboard.press('Control+z');
    expect(await parentOf(page, WHEEL)).toBe(CAR);
    await page.keyboard.press('Control+z');
    expect(await parentOf(page, WHEEL)).toBeNull();

    // Ctrl+P with the focus in a field, or with nothing to parent, is still not the browser's.
    await page.getByRole('textbox', { name: 'Name' }).focus();
    await page.keyboard.press('Control+p');
    await page.keyboard.press('Escape');
    expect(await printKeys(page)).toEqual([true, true]);
    expect(app.errors).toEqual([]);
  });

  it("Maya's P parents keeping the transform and Shift+P unparents", async () => {
    const page = await open('Maya');
    const before = await world(page, WHEEL);
    await page.keyboard.press('p');
    expect(await parentOf(page, WHEEL)).toBe(CAR);
    await page.keyboard.press('Shift+P');
    expect(await parentOf(page, WHEEL)).toBeNull();
    expect(largest(await world(page, WHEEL), before)).toBeLessThan(1e-9);
  });

  it('a loop is refused with the names on it, and nothing changes', async () => {
    const page = await open('Blender');
    await page.keyboard.press('Control+p');
    await page.getByRole('menu', { name: 'Set Parent To' }).getByRole('menuitem', { name: /Keep Transform/ }).click();
    const file = await pg(page, (p) => p.getSceneXML());
    // Now the wheel active: the car to the wheel, its own child.
    await row(page, 'Car').click();
    await row(page, 'Wheel').click({ modifiers: ['Shift'] });
    await page.keyboard.press('Control+p');
    await page.getByRole('menu', { name: 'Set Parent To' }).getByRole('menuitem', { name: /Keep Transform/ }).click();
    await expect.poll(() => page.getByRole('alert').textContent()).toBe('Parenting Car to Wheel makes a loop: Car → Wheel → Car.');
    expect(await pg(page, (p) => p.getSceneXML())).toBe(file);
  });
});

describe('the outliner tree', () => {
  it('a row dragged onto another is parented to it keeping its place; collapsing hides it; dragged onto the list it leaves', async () => {
    const page = await open('Maya');
    const before = await world(page, WHEEL);
    await row(page, 'Wheel').dragTo(row(page, 'Car'));
    expect(await parentOf(page, WHEEL)).toBe(CAR);
    expect(largest(await world(page, WHEEL), before)).toBeLessThan(1e-9);
    await tree(page).getByRole('button', { name: 'Collapse Car' }).click();
    expect(await row(page, 'Wheel').count()).toBe(0);
    expect(await row(page, 'Car').getAttribute('aria-expanded')).toBe('false');
    await tree(page).getByRole('button', { name: 'Expand Car' }).click();
    await page.screenshot({ path: 'test-results/outliner-tree.png', clip: (await tree(page).boundingBox())! });
    // The list's empty space, below the rows.
    const box = (await tree(page).boundingBox())!;
    await row(page, 'Wheel').dragTo(tree(page), { targetPosition: { x: box.width / 2, y: box.height - 4 } });
    expect(await parentOf(page, WHEEL)).toBeNull();
    expect(largest(await world(page, WHEEL), before)).toBeLessThan(1e-9);
    // The Parent field does the same.
    await row(page, 'Wheel').click();
    await page.getByRole('combobox', { name: 'Parent' }).selectOption({ label: 'Car' });
    expect(await parentOf(page, WHEEL)).toBe(CAR);
    expect(largest(await world(page, WHEEL), before)).toBeLessThan(1e-9);
  });
});

describe('a child in the world', () => {
  it('moves along the world X under a rotated, non-uniformly scaled parent, writing its own translation', async () => {
    const page = await open('Maya');
    // Without the inverse, the wheel's own axes are the car's: turned a quarter and stretched.
    await page.keyboard.press('Control+p');
    await page.getByRole('menu', { name: 'Set Parent To' }).getByRole('menuitem', { name: /Without Inverse/ }).click();
    await row(page, 'Wheel').click();
    await page.keyboard.press('w');
    await settle(page);
    const before = await world(page, WHEEL);
    const grab = (await pg(page, (p) => p.handlePosition('X')))!;
    const centre = (await pg(page, (p, i) => p.screenPosition(i), WHEEL))!;
    await drag(page, grab, { x: grab.x + (grab.x - centre.x), y: grab.y + (grab.y - centre.y) });
    const after = await world(page, WHEEL);
    // Along world X only: its y and z in the world stay, though its own axes are the car's, turned and stretched.
    expect(after[12]! - before[12]!).toBeGreaterThan(0.3);
    expect(Math.abs(after[13]! - before[13]!)).toBeLessThan(1e-6);
    expect(Math.abs(after[14]! - before[14]!)).toBeLessThan(1e-6);
    // Its own translation changed along the car's turned axes: X in the world is the car's −Y (of scale 1).
    expect(await pg(page, (p, i) => p.shownValue(i, 'TRANSLATE_Y'), WHEEL)).toBeCloseTo(-(after[12]! - before[12]!), 6);
    expect(await pg(page, (p, i) => p.shownValue(i, 'TRANSLATE_X'), WHEEL)).toBeCloseTo(0, 6);
    expect(app.errors).toEqual([]);
  });
});
