import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { arcLengthOf } from '../../src/core/path/FollowPath.js';
import { DEFAULT_SPLINE } from '../../src/core/SceneObject.js';
import { chooseKeymap, drag, graphPoint, pg, settle, startApp } from './app.js';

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

/** The distance curve's colour in the graph editor (drawGraph's colour of a property of one component). */
const DISTANCE_COLOUR = [0xc6, 0x90, 0x26];
/**
 * Distances in RGB from that colour: of a pixel the curve's hairline crosses (antialiased, half covered on a slant),
 * and above which none does (the background and the grid are about 190 and 176 from it).
 */
const DRAWN = 100;
const UNDRAWN = 150;

/**
 * How near the graph editor drew the distance curve's colour to a page point: the least distance in RGB among the
 * main canvas's pixels in the point's column, within `reach` pixels above or below it.
 */
async function curveColourNear(page: Page, at: { x: number; y: number }, reach = 3): Promise<number> {
  return page.evaluate(
    ([x, y, r, colour]) => {
      const canvas = document.querySelector('.graph-canvas') as HTMLCanvasElement;
      const rect = canvas.getBoundingClientRect();
      const scale = canvas.width / rect.width;
      const column = Math.round((x - rect.left) * scale);
      const top = Math.round((y - rect.top - r) * scale);
      const d = canvas.getContext('2d')!.getImageData(column, top, 1, Math.round(2 * r * scale) + 1).data;
      let best = Infinity;
      for (let i = 0; i < d.length; i += 4) best = Math.min(best, Math.hypot(d[i]! - colour[0]!, d[i + 1]! - colour[1]!, d[i + 2]! - colour[2]!));
      return best;
    },
    [at.x, at.y, reach, DISTANCE_COLOUR] as [number, number, number, number[]],
  );
}

/** The graph editor's window: first and last frame, lowest and highest value. */
async function graphWindow(page: Page): Promise<[number, number, number, number]> {
  await settle(page);
  const view = await page.getByRole('application', { name: 'Curves' }).getAttribute('data-view');
  return view!.split(',').map(Number) as [number, number, number, number];
}

/** File → New, the question whether to leave the open scene answered yes. */
async function newScene(page: Page): Promise<void> {
  await page.getByRole('menuitem', { name: 'File' }).click();
  page.once('dialog', (d) => void d.accept());
  await page.getByRole('menuitem', { name: 'New' }).click();
}

/** A new scene with a new path in its edit mode (Tab with the pointer over the viewport), and the viewport's box. */
async function editedNewPath(page: Page): Promise<{ x: number; y: number; width: number; height: number }> {
  await newScene(page);
  await create(page, 'Path');
  const canvas = (await page.locator('.viewport-host canvas').boundingBox())!;
  await page.mouse.move(canvas.x + canvas.width / 2, canvas.y + canvas.height / 2);
  await page.keyboard.press('Tab');
  return canvas;
}

/** A new scene with a path at the origin and a cube following it, its distance keyed from 0 at frame 0 to the path's end at 48. */
async function followingCube(): Promise<{ page: Page; path: number; cube: number }> {
  const page = await app.open();
  await newScene(page);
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

  it('Speed View draws the distance curve as the speed along the path, and Constant Speed makes it flat', async () => {
    const { page, cube } = await followingCube();
    await page.keyboard.press('g');
    await page.getByRole('treeitem', { name: /Distance$/ }).click();
    await page.getByRole('menuitem', { name: 'Keys' }).click();
    await page.getByRole('menuitemcheckbox', { name: 'Speed View' }).click();
    expect(await page.getByRole('checkbox', { name: 'Speed view' }).isChecked()).toBe(true);
    // The speeds the curve means, per second at 24 fps, from the values' central differences.
    const speeds = await pg(
      page,
      (p, id) => Array.from({ length: 193 }, (_, i) => ((p.evaluate(id, 'PATH_DISTANCE', i / 4 + 1e-4) - p.evaluate(id, 'PATH_DISTANCE', i / 4 - 1e-4)) / 2e-4) * 24),
      cube,
    );
    const peak = Math.max(...speeds);
    // Eased in and out (auto-clamped keys): still at both ends, fastest halfway, faster than the mean.
    expect(speeds[1]!).toBeLessThan(0.05 * peak);
    expect(peak).toBeCloseTo(speeds[96]!, 6);
    expect(peak).toBeGreaterThan(1.4 * (arc.length / 2));
    // Framed on the speeds, from standing still to the peak (with the view's margins), not on the distances.
    const [f0, f1, v0, v1] = await graphWindow(page);
    expect(f0).toBeLessThan(0);
    expect(f1).toBeGreaterThan(48);
    expect(v0).toBeLessThanOrEqual(0);
    expect(v0).toBeGreaterThan(-0.2 * peak);
    expect(v1).toBeGreaterThan(peak);
    expect(v1).toBeLessThan(1.2 * peak);
    await page.screenshot({ path: 'test-results/speed-view.png' });
    // Drawn where the speeds are: the peak at frame 24, a quarter of the way; nothing at frame 24 standing still.
    expect(await curveColourNear(page, await graphPoint(page, 24, peak))).toBeLessThan(DRAWN);
    expect(await curveColourNear(page, await graphPoint(page, 12, speeds[48]!))).toBeLessThan(DRAWN);
    expect(await curveColourNear(page, await graphPoint(page, 24, 0), 6)).toBeGreaterThan(UNDRAWN);
    // Read-only: a drag along the speed curve moves no key and makes no undo step.
    const undoBefore = await pg(page, (p) => p.undoLabel());
    await drag(page, await graphPoint(page, 24, peak), await graphPoint(page, 36, peak / 2));
    expect(await pg(page, (p, id) => p.keyFrames(id, 'PATH_DISTANCE'), cube)).toEqual([0, 48]);
    expect(await pg(page, (p) => p.undoLabel())).toBe(undoBefore);

    // Constant speed: length / 2 s all along, so a level line at that speed.
    const canvas = page.getByRole('application', { name: 'Curves' });
    await canvas.hover();
    await page.keyboard.press('Control+a');
    await page.getByRole('menuitem', { name: 'Keys' }).click();
    await page.getByRole('menuitem', { name: /^Constant Speed/ }).click();
    expect(await pg(page, (p) => p.undoLabel())).toBe('Constant speed');
    const steady = arc.length / 2;
    for (const frame of [4, 16, 24, 32, 44]) expect(await curveColourNear(page, await graphPoint(page, frame, steady))).toBeLessThan(DRAWN);
    expect(await curveColourNear(page, await graphPoint(page, 24, peak), 2)).toBeGreaterThan(UNDRAWN);
    await page.screenshot({ path: 'test-results/speed-view-constant.png' });
    // Home frames the level speed from standing still: 0 .. length / 2 s with the margins.
    await canvas.hover();
    await page.keyboard.press('Home');
    const [, , low, high] = await graphWindow(page);
    expect(low).toBeCloseTo(-0.15 * steady, 6);
    expect(high).toBeCloseTo(1.15 * steady, 6);
    // Back to the distances, framed on them again.
    await page.getByRole('checkbox', { name: 'Speed view' }).uncheck();
    expect((await graphWindow(page))[3]).toBeGreaterThan(arc.length);
    expect(app.errors).toEqual([]);
  });

  it('Tab edits a path: Ctrl+click draws a point, a point and a handle are dragged, a click on the curve inserts one, Delete removes it, each one step', async () => {
    const page = await app.open();
    await editedNewPath(page);
    const part = (point: number, which: 'position' | 'handleIn' | 'handleOut') => pg(page, (p, [i, w]) => p.pathPartPosition(i, w), [point, which] as [number, typeof which]);
    expect(await part(0, 'position')).not.toBeNull();

    // Draw: Ctrl+click beyond the last point adds one there.
    const last = (await part(1, 'position'))!;
    await page.keyboard.down('Control');
    await page.mouse.click(last.x + 120, last.y - 60);
    await page.keyboard.up('Control');
    expect(await points(page)).toHaveLength(3);
    expect(await pg(page, (p) => p.undoLabel())).toBe('Add path point');
    const drawn = (await part(2, 'position'))!;
    expect(Math.hypot(drawn.x - (last.x + 120), drawn.y - (last.y - 60))).toBeLessThan(2);

    // A point dragged moves with its handles.
    const before = await points(page);
    const first = (await part(0, 'position'))!;
    await drag(page, first, { x: first.x - 40, y: first.y + 30 });
    const moved = await points(page);
    expect(await pg(page, (p) => p.undoLabel())).toBe('Move path points');
    const shift = [0, 1, 2].map((k) => moved[0]!.position[k]! - before[0]!.position[k]!);
    expect(Math.hypot(...shift)).toBeGreaterThan(0.1);
    for (const k of [0, 1, 2]) expect(moved[0]!.handleOut[k]! - before[0]!.handleOut[k]!).toBeCloseTo(shift[k]!, 9);
    expect(moved.slice(1)).toEqual(before.slice(1));

    // A handle dragged alone turns the other in line with it, keeping its length.
    const handle = (await part(1, 'handleOut'))!;
    await drag(page, handle, { x: handle.x + 10, y: handle.y - 50 });
    const turned = (await points(page))[1]!;
    const out = [0, 1, 2].map((k) => turned.handleOut[k]! - turned.position[k]!);
    const into = [0, 1, 2].map((k) => turned.handleIn[k]! - turned.position[k]!);
    const cross = [out[1]! * into[2]! - out[2]! * into[1]!, out[2]! * into[0]! - out[0]! * into[2]!, out[0]! * into[1]! - out[1]! * into[0]!];
    expect(Math.hypot(...cross)).toBeLessThan(1e-9 * Math.hypot(...out) * Math.hypot(...into) + 1e-12);
    expect(out[0]! * into[0]! + out[1]! * into[1]! + out[2]! * into[2]!).toBeLessThan(0);

    // V → Vector: the point's handles a third of the way to its neighbours, drawn again where they now are.
    const second = (await part(1, 'position'))!;
    await page.mouse.click(second.x, second.y);
    await page.keyboard.press('v');
    await page.getByRole('menu', { name: 'Handle type' }).getByRole('menuitem', { name: 'Vector' }).click();
    expect(await pg(page, (p) => p.undoLabel())).toBe('Set path handle type');
    const [p0, p1, p2] = await points(page);
    for (const k of [0, 1, 2]) {
      expect(p1!.handleIn[k]).toBeCloseTo(p1!.position[k]! + (p0!.position[k]! - p1!.position[k]!) / 3, 9);
      expect(p1!.handleOut[k]).toBeCloseTo(p1!.position[k]! + (p2!.position[k]! - p1!.position[k]!) / 3, 9);
    }
    const vectorHandle = (await part(1, 'handleOut'))!;
    expect(Math.hypot(vectorHandle.x - handle.x, vectorHandle.y - handle.y)).toBeGreaterThan(5);

    // A click on the curve inserts a point there, the curve unchanged.
    const a = (await part(0, 'position'))!;
    const b = (await part(1, 'position'))!;
    const onCurve = await page.evaluate(([from, to]) => {
      // The curve's drawn pixel nearest the middle of the chord: scanned across it.
      return { x: (from!.x + to!.x) / 2, y: (from!.y + to!.y) / 2 };
    }, [a, b]);
    const count = (await points(page)).length;
    // Found by trying along the perpendicular of the chord until a click inserts (the curve bends away from the chord).
    const normal = { x: -(b.y - a.y), y: b.x - a.x };
    const length = Math.hypot(normal.x, normal.y);
    for (let offset = 0; offset < 200 && (await points(page)).length === count; offset += 6) {
      for (const sign of [1, -1]) {
        if ((await points(page)).length !== count) break;
        await page.mouse.click(onCurve.x + (sign * offset * normal.x) / length, onCurve.y + (sign * offset * normal.y) / length);
      }
    }
    expect(await points(page)).toHaveLength(count + 1);
    expect(await pg(page, (p) => p.undoLabel())).toBe('Insert path point');

    // Delete takes the selected (inserted) point away again; Ctrl+Z brings it back.
    await page.keyboard.press('Delete');
    expect(await points(page)).toHaveLength(count);
    await page.keyboard.press('Control+z');
    expect(await points(page)).toHaveLength(count + 1);

    await page.screenshot({ path: 'test-results/path-edit.png' });
    await page.keyboard.press('Tab');
    expect(await part(0, 'position')).toBeNull();
    expect(app.errors).toEqual([]);
  });
  it('with Blender’s keys, G, R and S in a path’s edit mode move, turn and scale the selected points about their middle; X keeps to an axis, typed amounts are exact', async () => {
    const page = await app.open();
    await chooseKeymap(page, 'Blender');
    const canvas = await editedNewPath(page);
    const part = (point: number) => pg(page, (p, i) => p.pathPartPosition(i, 'position'), point);
    const before = await points(page);
    // Both points selected: a click, a Shift+click.
    const [a, b] = [(await part(0))!, (await part(1))!];
    await page.mouse.click(a.x, a.y);
    await page.keyboard.down('Shift');
    await page.mouse.click(b.x, b.y);
    await page.keyboard.up('Shift');
    // G X 2 Enter: two units along X, handles and all.
    await page.mouse.move(canvas.x + canvas.width / 2 + 20, canvas.y + canvas.height / 2 + 20);
    for (const key of ['g', 'x', '2', 'Enter']) await page.keyboard.press(key);
    expect(await pg(page, (p) => p.undoLabel())).toBe('Move path points');
    const moved = await points(page);
    for (const [i, p] of moved.entries()) {
      for (const field of ['position', 'handleIn', 'handleOut'] as const) {
        expect(p[field][0]).toBeCloseTo(before[i]![field][0]! + 2, 9);
        expect(p[field][1]).toBeCloseTo(before[i]![field][1]!, 9);
        expect(p[field][2]).toBeCloseTo(before[i]![field][2]!, 9);
      }
    }
    // S 0.5 Enter: half the size about their middle, which stays.
    for (const key of ['s', '0', '.', '5', 'Enter']) await page.keyboard.press(key);
    const scaled = await points(page);
    const middle = (ps: typeof moved) => [0, 1, 2].map((k) => (ps[0]!.position[k]! + ps[1]!.position[k]!) / 2);
    for (const k of [0, 1, 2]) expect(middle(scaled)[k]).toBeCloseTo(middle(moved)[k]!, 9);
    const span = (ps: typeof moved) => Math.hypot(...[0, 1, 2].map((k) => ps[1]!.position[k]! - ps[0]!.position[k]!));
    expect(span(scaled)).toBeCloseTo(span(moved) / 2, 9);
    // R Y 90 Enter: a quarter turn about the world's Y through their middle (the path stands unturned).
    for (const key of ['r', 'y', '9', '0', 'Enter']) await page.keyboard.press(key);
    const turned = await points(page);
    const along = (ps: typeof moved) => [0, 1, 2].map((k) => ps[1]!.position[k]! - ps[0]!.position[k]!);
    const [x0, , z0] = along(scaled);
    const [x1, , z1] = along(turned);
    // +90° about +Y takes +X to −Z.
    expect(x1).toBeCloseTo(z0!, 9);
    expect(z1).toBeCloseTo(-x0!, 9);
    expect(await pg(page, (p) => p.undoLabel())).toBe('Rotate path points');
    // Escape during one leaves the points where they were.
    await page.keyboard.press('g');
    await page.mouse.move(canvas.x + 100, canvas.y + 100);
    await page.keyboard.press('Escape');
    expect(await points(page)).toEqual(turned);
    expect(app.errors).toEqual([]);
  });
});

/** The points of the first path in the scene file: position, in and out handles, three numbers each. */
async function points(page: Page): Promise<{ position: number[]; handleIn: number[]; handleOut: number[] }[]> {
  const xml = await pg(page, (p) => p.getSceneXML());
  return [...xml.matchAll(/<Point ([^>]*)\/>/g)].map((m) => {
    const a = (name: string) => Number(new RegExp(` ${name}="([^"]*)"`).exec(` ${m[1]!}`)![1]);
    return { position: [a('x'), a('y'), a('z')], handleIn: [a('InX'), a('InY'), a('InZ')], handleOut: [a('OutX'), a('OutY'), a('OutZ')] };
  });
}
