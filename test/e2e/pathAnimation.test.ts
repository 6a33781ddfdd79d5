import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { arcLengthOf } from '../../src/core/path/FollowPath.js';
import { DEFAULT_SPLINE } from '../../src/core/SceneObject.js';
import { drag, graphPoint, pg, settle, startApp } from './app.js';

/**
 * Path animation with real input: a path created from the menu, a cube made to follow it in the object panel, its
 * distance keyed (the distance-time curve), its speed changed by dragging that curve's key in the graph editor.
 */
let app: Awaited<ReturnType<typeof startApp>>;
beforeAll(async () => {
  app = await startApp(4338);
});
afterAll(async () => {
  await app?.stop();
});

const arc = arcLengthOf(DEFAULT_SPLINE);
const world = (page: Page, id: number) => pg(page, (p, i) => p.worldMatrix(i), id);
const place = (m: number[]) => [m[12]!, m[13]!, m[14]!];
const distance = (a: ArrayLike<number>, b: ArrayLike<number>) => Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!);
/** A point of the path's own frame in the world, through its world matrix. */
const inWorld = (m: number[], p: ArrayLike<number>) => [0, 1, 2].map((r) => m[r]! * p[0]! + m[4 + r]! * p[1]! + m[8 + r]! * p[2]! + m[12 + r]!);

async function create(page: Page, kind: string): Promise<number> {
  await page.getByRole('menuitem', { name: 'Create' }).click();
  await page.getByRole('menuitem', { name: kind, exact: true }).click();
  return (await pg(page, (p) => p.selectedIds()))[0]!;
}

async function setField(page: Page, name: string, value: number): Promise<void> {
  const field = page.getByRole('spinbutton', { name, exact: true });
  await field.fill(String(value));
  await field.press('Enter');
}

async function goTo(page: Page, frame: number): Promise<void> {
  await setField(page, 'Current frame', frame);
}

/** A new scene with a path at the origin and a cube following it, its distance keyed from 0 at frame 0 to the path's end at 48. */
async function followingCube(): Promise<{ page: Page; path: number; cube: number }> {
  const page = await app.open();
  await page.getByRole('menuitem', { name: 'File' }).click();
  page.once('dialog', (d) => void d.accept());
  await page.getByRole('menuitem', { name: 'New' }).click();
  const path = await create(page, 'Path');
  const cube = await create(page, 'Cube');
  // The cube stands on the path's start once it follows it: its own translation is an offset in the path's frame.
  for (const axis of ['X', 'Y', 'Z']) await setField(page, `Translate ${axis}`, 0);
  await page.getByRole('combobox', { name: 'Follow path' }).selectOption({ label: 'Path' });
  await goTo(page, 0);
  await setField(page, 'Distance', 0);
  await page.getByRole('button', { name: 'Key Distance', exact: true }).click();
  await goTo(page, 48);
  await setField(page, 'Distance', arc.length);
  await page.getByRole('button', { name: 'Key Distance', exact: true }).click();
  return { page, path, cube };
}

describe('path animation', () => {
  it('an object made to follow a path in the object panel moves along it as its keyed distance says, exactly by arc length', async () => {
    const { page, path, cube } = await followingCube();
    expect(await pg(page, (p, id) => p.keyFrames(id, 'PATH_DISTANCE'), cube)).toEqual([0, 48]);
    const pathWorld = await world(page, path);
    for (const frame of [0, 12, 24, 31.5, 48]) {
      await pg(page, (p, f) => p.setFrame(f), frame);
      const d = await pg(page, (p, [id, f]) => p.evaluate(id, 'PATH_DISTANCE', f), [cube, frame] as [number, number]);
      expect(distance(place(await world(page, cube)), inWorld(pathWorld, arc.pointAt(d)))).toBeLessThan(1e-9);
    }
    // Forward is −Z: the cube's −Z axis runs along the path's tangent.
    await pg(page, (p) => p.setFrame(24));
    const m = await world(page, cube);
    const d = await pg(page, (p, id) => p.evaluate(id, 'PATH_DISTANCE', 24), cube);
    const tangent = arc.tangentAt(d);
    expect(distance([-m[8]!, -m[9]!, -m[10]!], tangent)).toBeLessThan(1e-9);
    // Following the path was one step of its own: undone, the cube goes back to its own place.
    for (let i = 0; i < 8 && (await pg(page, (p) => p.undoLabel())) !== 'Follow path'; i++) await page.keyboard.press('Control+z');
    expect(await pg(page, (p) => p.undoLabel())).toBe('Follow path');
    await page.keyboard.press('Control+z');
    expect(distance(place(await world(page, cube)), [0, 0, 0])).toBeLessThan(1e-12);
    expect(pathWorld.slice(12, 15)).not.toEqual([0, 0, 0]);
    expect(app.errors).toEqual([]);
  });

  it('dragging the distance curve’s last key earlier in the graph editor makes the object arrive earlier, on the same path', async () => {
    const { page, path, cube } = await followingCube();
    await page.keyboard.press('g');
    await page.getByRole('treeitem', { name: /Distance$/ }).click();
    await settle(page);
    const end = await graphPoint(page, 48, arc.length);
    const earlier = await graphPoint(page, 24, arc.length);
    await drag(page, end, earlier);
    const frames = await pg(page, (p, id) => p.keyFrames(id, 'PATH_DISTANCE'), cube);
    expect(frames).toHaveLength(2);
    expect(frames[1]!).toBeGreaterThan(22);
    expect(frames[1]!).toBeLessThan(26);
    await pg(page, (p, f) => p.setFrame(f), Math.ceil(frames[1]!));
    expect(distance(place(await world(page, cube)), inWorld(await world(page, path), arc.pointAt(arc.length)))).toBeLessThan(1e-9);
    await page.screenshot({ path: 'test-results/path-animation.png' });
    expect(app.errors).toEqual([]);
  });

  it('Keys → Constant Speed over the distance keys makes the object cover the same distance every frame', async () => {
    const { page, cube } = await followingCube();
    await page.keyboard.press('g');
    await page.getByRole('treeitem', { name: /Distance$/ }).click();
    const canvas = page.getByRole('application', { name: 'Curves' });
    await canvas.hover();
    await page.keyboard.press('Control+a');
    // Eased in and out (auto-clamped keys): slow at the ends.
    const covered = () => pg(page, (p, id) => Array.from({ length: 48 }, (_, f) => p.evaluate(id, 'PATH_DISTANCE', f + 1) - p.evaluate(id, 'PATH_DISTANCE', f)), cube);
    const eased = await covered();
    expect(Math.max(...eased) - Math.min(...eased)).toBeGreaterThan(0.01);
    await page.getByRole('menuitem', { name: 'Keys' }).click();
    await page.getByRole('menuitem', { name: /^Constant Speed/ }).click();
    const steady = await covered();
    for (const step of steady) expect(Math.abs(step - arc.length / 48)).toBeLessThan(1e-9 * arc.length);
    expect(await pg(page, (p) => p.undoLabel())).toBe('Constant speed');
    expect(app.errors).toEqual([]);
  });

  it('Edit → Bake Path to Keys keys the object where the path put it, and it follows the path no more', async () => {
    const { page, cube } = await followingCube();
    const frames = [0, 7, 24, 40, 48];
    const before: number[][] = [];
    for (const f of frames) {
      await pg(page, (p, frame) => p.setFrame(frame), f);
      before.push(await world(page, cube));
    }
    await page.getByRole('menuitem', { name: 'Edit' }).click();
    await page.getByRole('menuitem', { name: 'Bake Path to Keys' }).click();
    expect(await page.getByRole('combobox', { name: 'Follow path' }).inputValue()).toBe('');
    expect((await pg(page, (p, id) => p.keyFrames(id, 'TRANSLATE_X'), cube)).length).toBeGreaterThan(2);
    for (const [i, f] of frames.entries()) {
      await pg(page, (p, frame) => p.setFrame(frame), f);
      const m = await world(page, cube);
      expect(Math.max(...m.map((x, k) => Math.abs(x - before[i]![k]!)))).toBeLessThan(1e-6);
    }
    await page.keyboard.press('Control+z');
    expect(await page.getByRole('combobox', { name: 'Follow path' }).inputValue()).not.toBe('');
    expect(app.errors).toEqual([]);
  });

  it('Edit → Path from Motion turns the bouncing ball’s translation keys into a path and a distance curve, and it moves as before', async () => {
    const page = await app.open();
    const BALL = 2;
    await pg(page, (p, id) => p.select([id]), BALL);
    const frames = [0, 5, 12, 18.5, 30, 48];
    const before: number[][] = [];
    for (const f of frames) {
      await pg(page, (p, frame) => p.setFrame(frame), f);
      before.push(place(await world(page, BALL)));
    }
    await page.getByRole('menuitem', { name: 'Edit' }).click();
    await page.getByRole('menuitem', { name: 'Path from Motion' }).click();
    expect(await pg(page, (p, id) => p.keyFrames(id, 'TRANSLATE_Y'), BALL)).toEqual([]);
    expect((await pg(page, (p, id) => p.keyFrames(id, 'PATH_DISTANCE'), BALL)).length).toBeGreaterThan(1);
    expect(await page.getByRole('combobox', { name: 'Follow path' }).locator('option:checked').textContent()).toMatch(/ path$/);
    for (const [i, f] of frames.entries()) {
      await pg(page, (p, frame) => p.setFrame(frame), f);
      expect(distance(place(await world(page, BALL)), before[i]!)).toBeLessThan(1e-3);
    }
    await settle(page);
    await page.screenshot({ path: 'test-results/path-from-motion.png' });
    await page.keyboard.press('Control+z');
    expect((await pg(page, (p, id) => p.keyFrames(id, 'TRANSLATE_Y'), BALL)).length).toBeGreaterThan(1);
    expect(app.errors).toEqual([]);
  });
});
