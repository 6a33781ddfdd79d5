import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { chooseKeymap, drag, graphPoint, pg, settle, startApp } from './app.js';

let app: Awaited<ReturnType<typeof startApp>>;
beforeAll(async () => {
  app = await startApp(4316);
});
afterAll(async () => {
  await app?.stop();
});

type Point = { x: number; y: number };

/** Values of the ball's height at 50 frames across the animation. */
async function heightSamples(page: Page): Promise<number[]> {
  return pg(page, (p) => Array.from({ length: 50 }, (_, i) => p.evaluate(2, 'TRANSLATE_Y', 0.3 + i * 0.95)));
}

async function ctrlClick(page: Page, at: Point): Promise<void> {
  await page.keyboard.down('Control');
  await page.mouse.click(at.x, at.y);
  await page.keyboard.up('Control');
}

/** Box-selects the keys around a point of the curves (±size pixels). */
async function boxSelect(page: Page, at: Point, size = 15): Promise<void> {
  await drag(page, { x: at.x - size, y: at.y - size }, { x: at.x + size, y: at.y + size });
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
  it('with Blender’s keys, G over the graph editor moves the selected key, not the ball: Y keeps it to value, typed amounts are exact, a readout says it', async () => {
    const page = await ballHeightCurve();
    await chooseKeymap(page, 'Blender');
    const key12 = await graphPoint(page, 12, 0.5);
    await page.mouse.click(key12.x, key12.y);
    await page.mouse.move(key12.x + 5, key12.y);
    await page.keyboard.press('g');
    const readout = page.getByRole('status').filter({ hasText: /^Move/ });
    await expect.poll(() => readout.textContent()).toMatch(/^Move: 0 frames, value 0$/);
    for (const key of ['y', '1', '.', '5']) await page.keyboard.press(key);
    await expect.poll(() => readout.textContent()).toBe('Move in value: 1.5');
    await page.keyboard.press('Enter');
    expect(await readout.count()).toBe(0);
    expect(await pg(page, (p) => p.keyFrames(2, 'TRANSLATE_Y'))).toEqual([0, 12, 24, 36, 48]);
    expect(await pg(page, (p) => p.evaluate(2, 'TRANSLATE_Y', 12))).toBe(2);
    // One step, of the keys: the ball was not moved.
    expect(await pg(page, (p) => p.undoLabel())).toBe('Move keys');
    // S over the graph editor scales the key in value about its own value (one key: nothing moves), R turns, E extends.
    await page.mouse.move(key12.x, key12.y);
    await page.keyboard.press('e');
    await page.keyboard.press('3');
    await page.keyboard.press('Enter');
    expect(await pg(page, (p) => p.keyFrames(2, 'TRANSLATE_Y'))).toEqual([0, 15, 24, 36, 48]);
    expect(app.errors).toEqual([]);
  });

  it('T → Bounce gives Blender\'s bounce; Shift+C makes the curve cyclic; undo restores both', async () => {
    const page = await ballHeightCurve();
    const start = await pg(page, (p) => p.getSceneXML());
    const key12 = await graphPoint(page, 12, 0.5);
    await page.mouse.click(key12.x, key12.y);
    await page.keyboard.press('t');
    const menu = page.getByRole('menu', { name: 'Interpolation' });
    // Blender's three groups, headed.
    expect(await menu.getByRole('presentation').allTextContents()).toEqual(['Interpolation', 'Easing (by strength)', 'Dynamic effects']);
    await menu.getByRole('menuitem', { name: 'Bounce' }).click();
    // Blender 3.4's fcurve.evaluate(18) for this segment (0.5 at frame 12 to 3 at 24, BOUNCE, automatic easing).
    expect(await pg(page, (p) => p.evaluate(2, 'TRANSLATE_Y', 18))).toBeCloseTo(2.4140625, 6);

    // Past the last key (48) the curve held its value; cyclic, frame 66 repeats frame 18.
    expect(await pg(page, (p) => p.evaluate(2, 'TRANSLATE_Y', 66))).toBe(2);
    // The graph editor's keys act where the pointer is over it (the menu it clicked in may have been elsewhere).
    await page.mouse.move(key12.x, key12.y);
    await page.keyboard.press('Shift+C');
    const at18 = await pg(page, (p) => p.evaluate(2, 'TRANSLATE_Y', 18));
    expect(await pg(page, (p) => p.evaluate(2, 'TRANSLATE_Y', 66))).toBeCloseTo(at18, 9);
    expect(await pg(page, (p) => p.evaluate(2, 'TRANSLATE_Y', -30))).toBeCloseTo(at18, 9);
    expect(await pg(page, (p) => p.getSceneXML())).toContain('<Cycles Before="REPEAT" After="REPEAT" BeforeCount="0" AfterCount="0"/>');

    await page.keyboard.press('Control+z');
    expect(await pg(page, (p) => p.evaluate(2, 'TRANSLATE_Y', 66))).toBe(2);
    await page.keyboard.press('Control+z');
    expect(await pg(page, (p) => p.getSceneXML())).toBe(start);
    expect(app.errors).toEqual([]);
  });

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

  it('the object panel and the viewport follow a key while it is dragged', async () => {
    const page = await ballHeightCurve();
    await pg(page, (p) => p.setFrame(24));
    await settle(page);
    const field = page.getByRole('spinbutton', { name: 'Translate Y' });
    expect(Number(await field.inputValue())).toBe(3);
    const ballBefore = (await pg(page, (p) => p.screenPosition(2)))!;
    const key = await graphPoint(page, 24, 3);
    await page.mouse.move(key.x, key.y);
    await page.mouse.down();
    for (let i = 1; i <= 6; i++) await page.mouse.move(key.x, key.y - i * 10);
    await settle(page);
    // Still dragging: the field shows the new height, and the ball is drawn higher on screen.
    const during = Number(await field.inputValue());
    expect(during).toBeGreaterThan(3.2);
    const ballDuring = (await pg(page, (p) => p.screenPosition(2)))!;
    expect(ballDuring.y).toBeLessThan(ballBefore.y - 3);
    await page.mouse.up();
    expect(await pg(page, (p) => p.evaluate(2, 'TRANSLATE_Y', 24))).toBeCloseTo(during, 2);
  });

  it('after a popup menu closes, the next shortcut still goes to the graph editor under the pointer', async () => {
    const page = await ballHeightCurve();
    const key = await graphPoint(page, 24, 3);
    await page.mouse.click(key.x, key.y);
    await page.keyboard.press('t');
    await expect.poll(() => page.getByRole('menu', { name: 'Interpolation' }).count()).toBe(1);
    await page.keyboard.press('Escape');
    expect(await page.getByRole('menu', { name: 'Interpolation' }).count()).toBe(0);
    // The pointer has not moved: V opens the handle type menu at it.
    await page.keyboard.press('v');
    await page.getByRole('menu', { name: 'Handle type' }).getByRole('menuitem', { name: 'Vector' }).click();
    expect(await pg(page, (p) => p.getSceneXML())).toMatch(/Frame="24" Value="3" Handle="VECTOR"/);
  });

  it('Escape during a drag puts the key back and leaves nothing to undo', async () => {
    const page = await ballHeightCurve();
    const before = await pg(page, (p) => p.getSceneXML());
    const key = await graphPoint(page, 24, 3);
    await page.mouse.move(key.x, key.y);
    await page.mouse.down();
    for (let i = 1; i <= 5; i++) await page.mouse.move(key.x, key.y - i * 12);
    expect(await pg(page, (p) => p.evaluate(2, 'TRANSLATE_Y', 24))).toBeGreaterThan(3.2);
    await page.keyboard.press('Escape');
    await page.mouse.move(key.x, key.y - 90);
    await page.mouse.up();
    expect(await pg(page, (p) => p.getSceneXML())).toBe(before);
    expect(await pg(page, (p) => p.undo())).toBe(false);
  });

  it('box-selects keys and drags a handle: an auto key turns aligned and the curve stays a function of time', async () => {
    const page = await ballHeightCurve();
    // Select the key at frame 24 with a box around it.
    const key = await graphPoint(page, 24, 3);
    await drag(page, { x: key.x - 15, y: key.y - 15 }, { x: key.x + 15, y: key.y + 15 });
    // Its out-handle, drawn at a third of its length: drag it up.
    // An auto key's tangents are derived, and files leave them out: read them from the editor.
    const { out } = (await pg(page, (p) => p.keyTangents(2, 'TRANSLATE_Y', 24)))!;
    const handle = await graphPoint(page, 24 + out.x / 3, 3 + out.y / 3);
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
      expect(Number.isFinite(await pg(page, (p, t) => p.evaluate(2, 'TRANSLATE_Y', t), f))).toBe(true);
    }
  });
});

describe('graph editor editing', () => {
  it('inserts, sets linear, pastes and deletes keys; undoing everything gives the start file', async () => {
    const page = await ballHeightCurve();
    const start = await pg(page, (p) => p.getSceneXML());
    const samples = await heightSamples(page);

    // Ctrl+click on the curve at frame 18: a key there, the curve unchanged at 50 frames.
    const onCurve = await graphPoint(page, 18, await pg(page, (p) => p.evaluate(2, 'TRANSLATE_Y', 18)));
    await ctrlClick(page, onCurve);
    const withKey = await pg(page, (p) => p.getSceneXML());
    expect(withKey).toMatch(/<Keyframe Id="\d+" Frame="18" /);
    const after = await heightSamples(page);
    for (let i = 0; i < samples.length; i++) expect(after[i]).toBeCloseTo(samples[i]!, 9);

    // Select the key at frame 12 and make its segment linear through the T menu: the midpoint is the average.
    await page.mouse.click((await graphPoint(page, 12, 0.5)).x, (await graphPoint(page, 12, 0.5)).y);
    expect(await pg(page, (p) => p.selectedKeys())).toEqual([6]);
    await page.keyboard.press('t');
    await page.getByRole('menu', { name: 'Interpolation' }).getByRole('menuitem', { name: 'Linear' }).click();
    const value18 = await pg(page, (p) => p.evaluate(2, 'TRANSLATE_Y', 18));
    expect(await pg(page, (p) => p.evaluate(2, 'TRANSLATE_Y', 15))).toBeCloseTo((0.5 + value18) / 2, 9);

    // Copy the keys at 24 and 36, paste them at frame 60 (outside the scene's range, as Blender allows).
    const k24 = await graphPoint(page, 24, 3);
    const k36 = await graphPoint(page, 36, 0.5);
    await drag(page, { x: k24.x - 8, y: k24.y - 8 }, { x: k36.x + 8, y: k36.y + 8 });
    expect((await pg(page, (p) => p.selectedKeys())).sort()).toEqual([7, 8]);
    await page.keyboard.press('Control+c');
    await pg(page, (p) => p.setFrame(60));
    await page.keyboard.press('Control+v');
    expect(await pg(page, (p) => p.evaluate(2, 'TRANSLATE_Y', 60))).toBe(3);
    expect(await pg(page, (p) => p.evaluate(2, 'TRANSLATE_Y', 72))).toBe(0.5);
    expect(await pg(page, (p) => p.evaluate(2, 'TRANSLATE_Y', 24))).toBe(3);
    expect(await pg(page, (p) => p.selectedKeys())).toHaveLength(2);

    // Box-select the original key at 24 and delete it: the curve joins its neighbours, the ball stays.
    await pg(page, (p) => p.setFrame(0));
    await page.keyboard.press('Home');
    await boxSelect(page, await graphPoint(page, 24, 3), 8);
    await page.keyboard.press('Delete');
    const deleted = await pg(page, (p) => p.getSceneXML());
    expect(deleted).not.toMatch(/Frame="24" /);
    expect(deleted).toContain('Name="Ball"');
    expect(await pg(page, (p) => p.evaluate(2, 'TRANSLATE_Y', 36))).toBe(0.5);
    expect(await pg(page, (p) => p.evaluate(2, 'TRANSLATE_Y', 24))).toBeLessThan(3);

    // Undo everything: the file is the one we started from.
    while (await pg(page, (p) => p.undo()));
    expect(await pg(page, (p) => p.getSceneXML())).toBe(start);
  });

  it('keys stop short of their neighbours; the value panel shows mixed values and sets all selected keys', async () => {
    const page = await ballHeightCurve();
    const key = await graphPoint(page, 24, 3);
    const far = await graphPoint(page, 45, 3);
    await drag(page, key, far);
    // Snapping on: the key stops on frame 35, the last whole frame before its neighbour at 36.
    expect(await pg(page, (p) => p.getSceneXML())).toMatch(/Frame="35" Value="3"/);
    expect(await pg(page, (p) => p.evaluate(2, 'TRANSLATE_Y', 36))).toBe(0.5);
    await page.keyboard.press('Control+z');

    // Two keys with different values: the value field is mixed; a typed value sets both.
    const k24 = await graphPoint(page, 24, 3);
    const k36 = await graphPoint(page, 36, 0.5);
    const k48 = await graphPoint(page, 48, 2);
    await drag(page, { x: k24.x - 12, y: k24.y - 12 }, { x: k48.x + 12, y: k36.y + 12 });
    const panel = page.getByRole('complementary', { name: 'Selected keys' });
    await expect.poll(() => panel.getByText('3 keys selected').count()).toBe(1);
    const value = panel.getByRole('spinbutton', { name: 'Key value' });
    expect(await value.inputValue()).toBe('');
    expect(await value.getAttribute('placeholder')).toBe('—');
    expect(await panel.getByRole('combobox', { name: 'Key handle' }).inputValue()).toBe('');
    await value.fill('2.5');
    await value.press('Enter');
    expect(await pg(page, (p) => [24, 36, 48].map((f) => p.evaluate(2, 'TRANSLATE_Y', f)))).toEqual([2.5, 2.5, 2.5]);
    expect(await value.inputValue()).toBe('2.5');
    // The handle type of all three at once.
    await panel.getByRole('combobox', { name: 'Key handle' }).selectOption('VECTOR');
    expect((await pg(page, (p) => p.getSceneXML())).match(/Value="2\.5" Handle="VECTOR"/g)).toHaveLength(3);
  });

  it('a locked curve shows but does not edit; Ctrl+click in empty space keys the active channel', async () => {
    const page = await ballHeightCurve();
    await page.getByRole('button', { name: 'Lock Ball Translate Y' }).click();
    const before = await pg(page, (p) => p.getSceneXML());
    const key = await graphPoint(page, 24, 3);
    await drag(page, key, { x: key.x, y: key.y - 60 });
    expect(await pg(page, (p) => p.getSceneXML())).toBe(before);
    expect(await pg(page, (p) => p.selectedKeys())).toEqual([]);
    await page.getByRole('button', { name: 'Lock Ball Translate Y' }).click();

    // Translate Z has no keys: make it the active channel from the list, then Ctrl+click where no curve is.
    await page.getByRole('treeitem', { name: 'Ball Translate Z' }).click();
    const empty = await graphPoint(page, 10, 2);
    await ctrlClick(page, empty);
    const z = await pg(page, (p) => p.evaluate(2, 'TRANSLATE_Z', 10));
    expect(z).toBeGreaterThan(1.9);
    expect(z).toBeLessThan(2.1);
    expect(await pg(page, (p) => p.getSceneXML())).toMatch(/<Channel Type="TRANSLATE_Z" Extrapolation="CONSTANT">\s*<Keyframe Id="\d+" Frame="10" /);
  });

  it('dragging the frame line scrubs; F frames the selected keys; the normalised view fits every curve in -1..1', async () => {
    const page = await ballHeightCurve();
    const canvas = page.getByRole('application', { name: 'Curves' });
    const line = await graphPoint(page, 0, 0);
    const box = (await canvas.boundingBox())!;
    const to = await graphPoint(page, 20, 0);
    await drag(page, { x: line.x, y: box.y + 4 }, { x: to.x, y: box.y + 4 });
    expect(await pg(page, (p) => p.getFrame())).toBe(20);

    const view = async () => {
      await settle(page);
      return (await canvas.getAttribute('data-view'))!.split(',').map(Number);
    };
    const all = await view();
    await page.mouse.click((await graphPoint(page, 12, 0.5)).x, (await graphPoint(page, 12, 0.5)).y);
    await page.keyboard.press('f');
    const selected = await view();
    expect(selected[1]! - selected[0]!).toBeLessThan((all[1]! - all[0]!) / 4);
    expect(selected[0]! < 12 && selected[1]! > 12).toBe(true);

    await page.getByRole('treeitem', { name: 'Ball Translate X' }).click({ modifiers: ['Shift'] });
    // Turning it on frames the curves anew.
    await page.getByRole('checkbox', { name: 'Normalised view' }).check();
    const [, , v0, v1] = await view();
    expect(v0).toBeGreaterThan(-2);
    expect(v1).toBeLessThan(2);
    // X runs from -6 to 6 and Y from 0.5 to 4: normalised, both keys ends sit at -1 or 1 on screen.
    const x48 = await graphPoint(page, 48, 1);
    await page.mouse.click(x48.x, x48.y);
    expect(await pg(page, (p) => p.selectedKeys())).toEqual([4]);
  });

  it('the Euler filter removes a 350° jump in a rotation curve', async () => {
    const page = await app.open();
    const xml = await pg(page, (p) => p.getSceneXML());
    const [head, ball] = xml.split('Name="Ball"') as [string, string];
    // The ball has no ROTATE_Z keys, so the file has no such channel: it is added first in the ball's channels.
    const jump = ball.replace(
      '<KeyframeIndex>',
      '<KeyframeIndex><Channel Type="ROTATE_Z" Extrapolation="CONSTANT">' +
        [[900, 0, 170], [901, 10, -180], [902, 20, -170]]
          .map(([id, f, v]) => `<Keyframe Id="${id}" Frame="${f}" Value="${v}" Handle="AUTO_CLAMPED" Interpolation="BEZIER"><InTangent x="0" y="0"/><OutTangent x="0" y="0"/></Keyframe>`)
          .join('') +
        '</Channel>',
    );
    expect(await pg(page, (p, text) => p.loadSceneXML(text), `${head}Name="Ball"${jump}`)).toBe(true);
    await pg(page, (p) => p.select([2]));
    await page.keyboard.press('g');
    await page.getByRole('treeitem', { name: 'Ball Rotate Z' }).click();
    expect(await pg(page, (p) => p.evaluate(2, 'ROTATE_Z', 5))).toBeLessThan(0);
    await page.getByRole('menuitem', { name: 'Keys' }).click();
    await page.getByRole('menuitem', { name: 'Euler Filter' }).click();
    expect(await pg(page, (p) => p.evaluate(2, 'ROTATE_Z', 10))).toBe(180);
    expect(await pg(page, (p) => p.evaluate(2, 'ROTATE_Z', 20))).toBe(190);
    const values = await pg(page, (p) => Array.from({ length: 41 }, (_, i) => p.evaluate(2, 'ROTATE_Z', i * 0.5)));
    for (let i = 1; i < values.length; i++) expect(Math.abs(values[i]! - values[i - 1]!)).toBeLessThan(5);
  });

  it('after the window is resized, the curves, the overlay and the time ruler are drawn at their new size', async () => {
    const page = await ballHeightCurve();
    const sizes = () =>
      page.evaluate(() =>
        ['canvas.graph-canvas', 'canvas.graph-overlay', 'canvas.ruler'].map((selector) => {
          const c = document.querySelector(selector) as HTMLCanvasElement;
          return { css: [c.clientWidth, c.clientHeight], store: [c.width / devicePixelRatio, c.height / devicePixelRatio] };
        }),
      );
    const before = await sizes();
    const viewport = page.viewportSize()!;
    await page.setViewportSize({ width: viewport.width - 200, height: viewport.height - 100 });
    await settle(page);
    const after = await sizes();
    for (const [i, { css, store }] of after.entries()) {
      expect(css[0]).not.toBe(before[i]!.css[0]);
      expect(store).toEqual(css);
    }
    // The view follows the new width: the key on frame 24 is still found where the view says it is.
    const key = await graphPoint(page, 24, 3);
    await page.mouse.click(key.x, key.y);
    expect(await pg(page, (p) => p.selectedKeys())).toHaveLength(1);
  });

  it('while a key is dragged, the parts left still and the parts redrawn show what a full drawing shows', async () => {
    const page = await ballHeightCurve();
    const key = await graphPoint(page, 24, 3);
    await page.mouse.move(key.x, key.y);
    await page.mouse.down();
    for (let i = 1; i <= 6; i++) await page.mouse.move(key.x + i, key.y - i * 8);
    await settle(page);
    // The still canvas with the moving one over it, blended as the compositor shows them; kept in the page.
    const blended = await page.evaluateHandle(() => {
      const [still, moving] = ['canvas.graph-canvas', 'canvas.graph-moving'].map((s) => document.querySelector(s) as HTMLCanvasElement);
      const g = document.createElement('canvas').getContext('2d')!;
      g.canvas.width = still!.width;
      g.canvas.height = still!.height;
      g.drawImage(still!, 0, 0);
      const stillOnly = g.getImageData(0, 0, g.canvas.width, g.canvas.height).data;
      g.drawImage(moving!, 0, 0);
      const both = g.getImageData(0, 0, g.canvas.width, g.canvas.height).data;
      let changed = 0;
      for (let i = 0; i < both.length; i += 4) if (both[i] !== stillOnly[i] || both[i + 1] !== stillOnly[i + 1]) changed++;
      return { both, changed };
    });
    expect(await blended.evaluate(({ changed }) => changed)).toBeGreaterThan(200);
    // Releasing without moving commits the same state and draws it all on the main canvas.
    await page.mouse.up();
    await settle(page);
    const differing = await blended.evaluate(({ both: layered }) => {
      const c = document.querySelector('canvas.graph-canvas') as HTMLCanvasElement;
      const full = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
      if (layered.length !== full.length) return -1;
      let count = 0;
      for (let i = 0; i < full.length; i += 4) {
        const d = Math.abs(full[i]! - layered[i]!) + Math.abs(full[i + 1]! - layered[i + 1]!) + Math.abs(full[i + 2]! - layered[i + 2]!);
        if (d > 48) count++;
      }
      return count;
    });
    // Only antialiased edges where a redrawn segment meets a still one may differ by more than a shade.
    expect(differing).toBeGreaterThanOrEqual(0);
    expect(differing).toBeLessThan(40);
  });

  it('moves arriving faster than frames apply once a frame, and the last one always counts', async () => {
    const page = await ballHeightCurve();
    const key = await graphPoint(page, 24, 3);
    const [, , v0, v1] = (await page.getByRole('application', { name: 'Curves' }).getAttribute('data-view'))!.split(',').map(Number) as number[];
    const box = (await page.getByRole('application', { name: 'Curves' }).boundingBox())!;
    const perPixel = (v1! - v0!) / box.height;
    /** Sends pointer moves 10, 20 … 60 pixels up in one task, as a fast mouse does between two frames. */
    const burst = (then: 'nothing' | 'release') =>
      pg(
        page,
        (p, { x, y, release }) => {
          const canvas = document.querySelector('canvas.graph-canvas')!;
          const read = () => p.evaluate(2, 'TRANSLATE_Y', 24);
          for (let i = 1; i <= 6; i++) canvas.dispatchEvent(new PointerEvent('pointermove', { clientX: x, clientY: y - i * 10, pointerId: 1, buttons: 1, bubbles: true }));
          const first = read();
          if (release) canvas.dispatchEvent(new PointerEvent('pointerup', { clientX: x, clientY: y - 60, pointerId: 1, bubbles: true }));
          return { first, afterRelease: read() };
        },
        { x: key.x, y: key.y, release: then === 'release' },
      );
    const read = () => pg(page, (p) => p.evaluate(2, 'TRANSLATE_Y', 24));

    await page.mouse.move(key.x, key.y);
    await page.mouse.down();
    const { first } = await burst('nothing');
    expect(first).toBeCloseTo(3 + 10 * perPixel, 1);
    await settle(page);
    expect(await read()).toBeCloseTo(3 + 60 * perPixel, 1);
    await page.mouse.up();
    await page.keyboard.press('Control+z');
    expect(await read()).toBe(3);

    // Released before the next frame: the drag ends where the last move was.
    await page.mouse.move(key.x, key.y);
    await page.mouse.down();
    const { afterRelease } = await burst('release');
    expect(afterRelease).toBeCloseTo(3 + 60 * perPixel, 1);
    await page.mouse.up();
  });
});
