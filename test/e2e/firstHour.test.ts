import type { Page } from 'playwright-core';
import { afterAll, beforeAll, beforeEach, describe, expect, it } from 'vitest';
import { graphPoint, pg, settle, startApp } from './app.js';

/**
 * What anyone meets in a first hour with the editor: cancelling drags, playing, inserting and framing keys, the
 * views, new objects, the file pickers. Each driven with the mouse and the keyboard.
 */
let app: Awaited<ReturnType<typeof startApp>>;
beforeAll(async () => {
  app = await startApp(4331);
});
afterAll(async () => {
  await app?.stop();
});
beforeEach(() => {
  app.errors.length = 0;
});

/** The bouncing-ball example's ball. */
const BALL = 2;

/** Whether the Edit menu offers Undo and Redo, read from the menu as the user sees it. */
async function undoRedo(page: Page): Promise<{ undo: boolean; redo: boolean }> {
  const edit = page.getByRole('menuitem', { name: 'Edit', exact: true });
  await edit.click();
  const menu = page.getByRole('menu', { name: 'Edit' });
  const state = {
    undo: await menu.getByRole('menuitem', { name: /^Undo/ }).isEnabled(),
    redo: await menu.getByRole('menuitem', { name: /^Redo/ }).isEnabled(),
  };
  await edit.click();
  return state;
}

/** Presses the left button on a handle of the manipulator and moves the pointer in steps, without letting go. */
async function grabAndMove(page: Page, axis: string, dx: number, dy: number): Promise<{ x: number; y: number }> {
  await settle(page);
  const grab = (await pg(page, (p, a) => p.handlePosition(a), axis))!;
  await page.mouse.move(grab.x, grab.y);
  await page.mouse.down();
  for (let i = 1; i <= 6; i++) await page.mouse.move(grab.x + (dx * i) / 6, grab.y + (dy * i) / 6);
  await settle(page);
  return grab;
}

const height = (page: Page) => pg(page, (p, id) => p.shownValue(id, 'TRANSLATE_Y'), BALL);

describe('cancelling a drag', () => {
  it('other shortcuts wait while a drag lasts: K (key) and Delete change nothing and throw nothing', async () => {
    const page = await app.open();
    await pg(page, (p, id) => p.select([id]), BALL);
    const keys = (xml: string) => xml.split('<Keyframe ').length - 1;
    const before = keys(await pg(page, (p) => p.getSceneXML()));
    const y0 = await height(page);
    const grab = await grabAndMove(page, 'Y', 0, -80);
    await page.keyboard.press('k');
    await page.keyboard.press('Delete');
    expect(app.errors).toEqual([]);
    await page.mouse.move(grab.x, grab.y - 100);
    await page.mouse.up();
    await settle(page);
    // The drag went on to its end; the ball is still there, and the K pressed meanwhile keyed nothing.
    expect(await height(page)).toBeGreaterThan(y0 + 0.5);
    expect(keys(await pg(page, (p) => p.getSceneXML()))).toBe(before);
    expect(await pg(page, (p) => p.getSceneXML())).toContain('Name="Ball"');
    expect(app.errors).toEqual([]);
  });

  it('Ctrl+Z during a manipulator drag cancels it: no error, the ball where it was, nothing to redo', async () => {
    const page = await app.open();
    await pg(page, (p, id) => p.select([id]), BALL);
    const before = await pg(page, (p) => p.getSceneXML());
    const y0 = await height(page);
    const grab = await grabAndMove(page, 'Y', 0, -80);
    expect(await height(page)).toBeGreaterThan(y0 + 0.5);
    await page.keyboard.press('Control+z');
    expect(await height(page)).toBe(y0);
    // The rest of the gesture moves nothing.
    await page.mouse.move(grab.x, grab.y - 120);
    await page.mouse.up();
    await settle(page);
    expect(await height(page)).toBe(y0);
    expect(await pg(page, (p) => p.getSceneXML())).toBe(before);
    expect(await undoRedo(page)).toEqual({ undo: false, redo: false });
    expect(app.errors).toEqual([]);
  });

  it('Escape or the right button during a manipulator drag puts the ball back, with nothing to undo', async () => {
    const page = await app.open();
    await pg(page, (p, id) => p.select([id]), BALL);
    const before = await pg(page, (p) => p.getSceneXML());
    const y0 = await height(page);
    let grab = await grabAndMove(page, 'Y', 0, -80);
    expect(await height(page)).toBeGreaterThan(y0 + 0.5);
    await page.keyboard.press('Escape');
    expect(await height(page)).toBe(y0);
    await page.mouse.move(grab.x, grab.y - 120);
    await page.mouse.up();
    expect(await height(page)).toBe(y0);

    grab = await grabAndMove(page, 'Y', 0, -80);
    expect(await height(page)).toBeGreaterThan(y0 + 0.5);
    await page.mouse.down({ button: 'right' });
    await page.mouse.up({ button: 'right' });
    expect(await height(page)).toBe(y0);
    await page.mouse.move(grab.x, grab.y - 120);
    await page.mouse.up();
    await settle(page);
    expect(await height(page)).toBe(y0);
    expect(await pg(page, (p) => p.getSceneXML())).toBe(before);
    expect(await undoRedo(page)).toEqual({ undo: false, redo: false });
    // The selection stays; no context menu opened over the viewport.
    expect(await pg(page, (p) => p.selectedIds())).toEqual([BALL]);
    expect(app.errors).toEqual([]);
  });

  it('Ctrl+Z during a graph editor key drag puts the key back, with nothing to redo', async () => {
    const page = await app.open();
    await pg(page, (p, id) => p.select([id]), BALL);
    await page.keyboard.press('g');
    await page.getByRole('treeitem', { name: 'Ball Translate Y' }).click();
    const before = await pg(page, (p) => p.getSceneXML());
    const key = await graphPoint(page, 24, 3);
    await page.mouse.move(key.x, key.y);
    await page.mouse.down();
    for (let i = 1; i <= 5; i++) await page.mouse.move(key.x + i * 6, key.y - i * 12);
    expect(await pg(page, (p) => p.evaluate(2, 'TRANSLATE_Y', 24))).not.toBe(3);
    await page.keyboard.press('Control+z');
    expect(await pg(page, (p) => p.getSceneXML())).toBe(before);
    await page.mouse.move(key.x, key.y - 90);
    await page.mouse.up();
    await settle(page);
    expect(await pg(page, (p) => p.getSceneXML())).toBe(before);
    expect(await undoRedo(page)).toEqual({ undo: false, redo: false });
    expect(app.errors).toEqual([]);
  });

  it('Ctrl+Z during a dope sheet drag puts the keys back, with nothing to redo', async () => {
    const page = await app.open();
    await pg(page, (p, id) => p.select([id]), BALL);
    await page.keyboard.press('Shift+G');
    await settle(page);
    const before = await pg(page, (p) => p.getSceneXML());
    const diamond = (await pg(page, (p) => p.dopeSheetPoint('Ball', 24)))!;
    await page.mouse.move(diamond.x, diamond.y);
    await page.mouse.down();
    for (let i = 1; i <= 5; i++) await page.mouse.move(diamond.x + i * 8, diamond.y);
    await settle(page);
    expect(await pg(page, (p) => p.getSceneXML())).not.toBe(before);
    await page.keyboard.press('Control+z');
    expect(await pg(page, (p) => p.getSceneXML())).toBe(before);
    await page.mouse.move(diamond.x + 80, diamond.y);
    await page.mouse.up();
    await settle(page);
    expect(await pg(page, (p) => p.getSceneXML())).toBe(before);
    expect(await undoRedo(page)).toEqual({ undo: false, redo: false });
    expect(app.errors).toEqual([]);
  });
});

describe('playback', () => {
  it('the frame field and the object panel show the played frame while playing, and its key state', async () => {
    const page = await app.open();
    await pg(page, (p, id) => p.select([id]), BALL);
    const keys = await pg(page, (p, id) => p.keyFrames(id, 'TRANSLATE_Y'), BALL);
    await page.keyboard.press('Space');
    await expect.poll(() => pg(page, (p) => p.getFrame())).toBeGreaterThan(3);
    // Read in one go, as a look at the screen does: the fields against the session at the same moment.
    const seen = [];
    for (let i = 0; i < 3; i++) {
      seen.push(
        await pg(page, (p) => {
          const field = (name: string) => document.querySelector(`input[aria-label="${name}"]`) as HTMLInputElement;
          return {
            playing: p.isPlaying(),
            frame: p.getFrame(),
            frameField: field('Current frame').value,
            height: p.shownValue(2, 'TRANSLATE_Y'),
            heightField: field('Translate Y').value,
            heightState: field('Translate Y').dataset.state,
          };
        }),
      );
      await settle(page);
    }
    for (const s of seen) {
      expect(s.playing).toBe(true);
      expect(s.frameField).toBe(String(s.frame));
      expect(Number(s.heightField)).toBeCloseTo(s.height, 3);
      expect(s.heightState).toBe(keys.includes(s.frame) ? 'keyed' : 'animated');
    }
    await page.keyboard.press('Space');
    const paused = await pg(page, (p) => p.getFrame());
    expect(await page.getByRole('spinbutton', { name: 'Current frame' }).inputValue()).toBe(String(paused));
    expect(app.errors).toEqual([]);
  });
});

/** The editor with the ball selected and the graph editor showing its height curve alone. */
async function ballHeightCurve(): Promise<Page> {
  const page = await app.open();
  await pg(page, (p, id) => p.select([id]), BALL);
  await page.keyboard.press('g');
  await page.getByRole('treeitem', { name: 'Ball Translate Y' }).click();
  await settle(page);
  return page;
}

async function ctrlClick(page: Page, at: { x: number; y: number }): Promise<void> {
  await page.keyboard.down('Control');
  await page.mouse.click(at.x, at.y);
  await page.keyboard.up('Control');
}

describe('the graph editor', () => {
  it('with Snap on, Ctrl+click on the curve near frame 16 inserts a key on frame 16 exactly', async () => {
    const page = await ballHeightCurve();
    expect(await page.getByRole('checkbox', { name: 'Snap to frames' }).first().isChecked()).toBe(true);
    const value = await pg(page, (p) => p.evaluate(2, 'TRANSLATE_Y', 16.2));
    // A little off the whole frame, as a hand clicks.
    await ctrlClick(page, await graphPoint(page, 16.2, value));
    expect(await pg(page, (p, id) => p.keyFrames(id, 'TRANSLATE_Y'), BALL)).toContain(16);
    expect(await pg(page, (p) => p.getSceneXML())).toMatch(/<Keyframe Id="\d+" Frame="16" /);
  });

  it('selects the key a Ctrl+click inserts, as Blender does', async () => {
    const page = await ballHeightCurve();
    const key24 = await graphPoint(page, 24, 3);
    await page.mouse.click(key24.x, key24.y);
    const value = await pg(page, (p) => p.evaluate(2, 'TRANSLATE_Y', 30));
    await ctrlClick(page, await graphPoint(page, 30, value));
    const id = Number((await pg(page, (p) => p.getSceneXML())).match(/<Keyframe Id="(\d+)" Frame="30" /)![1]);
    expect(await pg(page, (p) => p.selectedKeys())).toEqual([id]);
    // The value panel shows it, ready to be typed into.
    expect(await page.getByRole('spinbutton', { name: 'Key frame' }).inputValue()).toBe('30');
  });

  it('Home frames the whole curve, its overshoot and the handles drawn', async () => {
    const page = await app.open();
    // The first key's free handles: the curve rises far above both keys, the left handle reaches before the keys.
    const xml = (await pg(page, (p) => p.getSceneXML())).replace(
      '<Keyframe Id="5" Frame="0" Value="4" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>',
      '<Keyframe Id="5" Frame="0" Value="4" Handle="FREE" Interpolation="BEZIER"><InTangent x="-12" y="12"/><OutTangent x="4" y="8"/></Keyframe>',
    );
    expect(await pg(page, (p, text) => p.loadSceneXML(text), xml)).toBe(true);
    await pg(page, (p, id) => p.select([id]), BALL);
    await page.keyboard.press('g');
    await page.getByRole('treeitem', { name: 'Ball Translate Y' }).click();
    const key0 = await graphPoint(page, 0, 4);
    await page.mouse.click(key0.x, key0.y);
    expect(await pg(page, (p) => p.selectedKeys())).toEqual([5]);
    await page.keyboard.press('Home');
    await settle(page);
    const [f0, f1, v0, v1] = (await page.getByRole('application', { name: 'Curves' }).getAttribute('data-view'))!.split(',').map(Number) as number[];
    const heights = await pg(page, (p) => Array.from({ length: 193 }, (_, i) => p.evaluate(2, 'TRANSLATE_Y', i / 4)));
    expect(Math.max(...heights)).toBeGreaterThan(5);
    for (const h of heights) expect(h >= v0! && h <= v1!).toBe(true);
    // The selected key's left handle, drawn at a third of its length: at frame -4, value 8.
    expect(f0).toBeLessThan(-4);
    expect(v1).toBeGreaterThan(8);
    expect(f1).toBeGreaterThan(48);
  });

  it('a view framed on one key frames again when more keys arrive, and stays where the user put it', async () => {
    const page = await app.open();
    await page.getByRole('menuitem', { name: 'File' }).click();
    page.once('dialog', (d) => void d.accept());
    await page.getByRole('menuitem', { name: 'New' }).click();
    await page.getByRole('menuitem', { name: 'Create' }).click();
    await page.getByRole('menuitem', { name: 'Cube', exact: true }).click();
    await page.keyboard.press('g');
    await page.keyboard.press('k');
    const view = async () => (await page.getByRole('application', { name: 'Curves' }).getAttribute('data-view'))!.split(',').map(Number) as number[];
    await settle(page);
    expect((await view())[1]).toBeLessThan(24);
    const frame = page.getByRole('spinbutton', { name: 'Current frame' });
    await frame.fill('24');
    await frame.press('Enter');
    const height = page.getByRole('spinbutton', { name: 'Translate Y' });
    await height.fill('3');
    await height.press('Enter');
    await page.keyboard.press('k');
    await settle(page);
    const [f0, f1, v0, v1] = await view();
    expect(f0).toBeLessThan(0);
    expect(f1).toBeGreaterThan(24);
    expect(v0).toBeLessThan(1);
    expect(v1).toBeGreaterThan(3);

    // Panned by the user, the view stays where it is when keys arrive.
    const canvas = (await page.getByRole('application', { name: 'Curves' }).boundingBox())!;
    await page.mouse.move(canvas.x + canvas.width / 2, canvas.y + canvas.height / 2);
    await page.mouse.down({ button: 'middle' });
    for (let i = 1; i <= 5; i++) await page.mouse.move(canvas.x + canvas.width / 2 - i * 20, canvas.y + canvas.height / 2);
    await page.mouse.up({ button: 'middle' });
    await settle(page);
    const panned = await view();
    await frame.fill('60');
    await frame.press('Enter');
    await page.keyboard.press('k');
    await settle(page);
    expect(await view()).toEqual(panned);
  });

  it('the value panel’s menus are wide enough for their choices (Auto clamped, Ease in and out, Repeat with offset)', async () => {
    const page = await ballHeightCurve();
    const key24 = await graphPoint(page, 24, 3);
    await page.mouse.click(key24.x, key24.y);
    await page.keyboard.press('Shift+C');
    await page.getByRole('combobox', { name: 'Key handle' }).selectOption('AUTO_CLAMPED');
    await page.getByRole('combobox', { name: 'Key interpolation' }).selectOption('ELASTIC');
    await page.getByRole('combobox', { name: 'Key easing' }).selectOption('EASE_IN_OUT');
    await page.getByRole('combobox', { name: 'Key cycles before' }).selectOption('REPEAT_OFFSET');
    // Each menu against the same menu sized by the browser to fit its longest choice.
    const menus = await page.evaluate(() =>
      [...document.querySelectorAll<HTMLSelectElement>('.key-panel select')].map((select) => {
        const fitted = select.cloneNode(true) as HTMLSelectElement;
        fitted.style.cssText = 'position: absolute; width: auto';
        select.parentElement!.append(fitted);
        const needs = fitted.getBoundingClientRect().width;
        fitted.remove();
        return { menu: select.getAttribute('aria-label'), shows: select.selectedOptions[0]?.text, width: select.getBoundingClientRect().width, needs };
      }),
    );
    expect(menus.map((m) => m.menu)).toEqual(expect.arrayContaining(['Key handle', 'Key easing', 'Key cycles before']));
    expect(menus.find((m) => m.menu === 'Key handle')!.shows).toBe('Auto clamped');
    for (const m of menus) expect(m.width, `${m.menu} (${m.shows})`).toBeGreaterThanOrEqual(m.needs);
  });
});

describe('the viewport', () => {
  it('names the view as Blender does, and drops the camera’s name once the view leaves the camera', async () => {
    const page = await app.open();
    const label = page.getByLabel('Active camera');
    await expect.poll(() => label.textContent()).toBe('User Perspective');
    for (const [key, name] of [
      ['0', 'Camera'],
      ['1', 'Front Orthographic'],
      ['0', 'Camera'],
      ['3', 'Right Orthographic'],
      ['7', 'Top Orthographic'],
      ['0', 'Camera'],
      ['5', 'User Perspective'],
      ['7', 'Top Orthographic'],
    ] as const) {
      await page.keyboard.press(key);
      await expect.poll(() => label.textContent()).toBe(name);
    }
    // Orbiting out of the top view (middle button, as in Blender) makes it a perspective view again.
    const canvas = (await page.locator('.viewport-host canvas').boundingBox())!;
    await page.mouse.move(canvas.x + canvas.width / 2, canvas.y + canvas.height / 2);
    await page.mouse.down({ button: 'middle' });
    for (let i = 1; i <= 5; i++) await page.mouse.move(canvas.x + canvas.width / 2 + i * 10, canvas.y + canvas.height / 2 + i * 6);
    await page.mouse.up({ button: 'middle' });
    await expect.poll(() => label.textContent()).toBe('User Perspective');
    // The View menu names the view as the label does.
    await page.getByRole('menuitem', { name: 'View', exact: true }).click();
    await page.getByRole('menuitem', { name: 'Right', exact: true }).click();
    await expect.poll(() => label.textContent()).toBe('Right Orthographic');
    expect(app.errors).toEqual([]);
  });
});

describe('files', () => {
  /** File pickers that fail as the test asks (window.pickerFailure: a DOMException's name), counting their calls. */
  const failingPickers = `
    window.pickerCalls = 0;
    const fail = async () => {
      window.pickerCalls++;
      throw new DOMException('The request is not allowed by the user agent or the platform in the current context.', window.pickerFailure);
    };
    window.showOpenFilePicker = fail;
    window.showSaveFilePicker = fail;
  `;
  const calls = (page: Page) => page.evaluate(() => (window as unknown as { pickerCalls: number }).pickerCalls);
  const failWith = (page: Page, name: string) => page.evaluate((n) => ((window as unknown as { pickerFailure: string }).pickerFailure = n), name);

  it('Open and Save say what happened when the file picker fails, and nothing when it is cancelled', async () => {
    const page = await app.open({ pickers: true, initScript: failingPickers });
    const dialog = page.getByRole('dialog');

    await failWith(page, 'AbortError');
    await page.keyboard.press('Control+o');
    await expect.poll(() => calls(page)).toBe(1);
    await page.keyboard.press('Control+Shift+s');
    await expect.poll(() => calls(page)).toBe(2);
    await settle(page);
    expect(await dialog.count()).toBe(0);

    await failWith(page, 'SecurityError');
    await page.keyboard.press('Control+o');
    await expect.poll(() => dialog.count()).toBe(1);
    expect(await dialog.getAttribute('aria-label')).toBe('Cannot open a file');
    expect(await dialog.getByRole('alert').textContent()).toMatch(/^SecurityError: The request is not allowed/);
    await dialog.getByRole('button', { name: 'OK' }).click();
    await expect.poll(() => dialog.count()).toBe(0);

    await failWith(page, 'NotAllowedError');
    await page.keyboard.press('Control+s');
    await expect.poll(() => dialog.count()).toBe(1);
    expect(await dialog.getAttribute('aria-label')).toBe('Cannot save');
    expect(await dialog.getByRole('alert').textContent()).toMatch(/^NotAllowedError: /);
    expect(await calls(page)).toBe(4);
    // Nothing was saved: the scene keeps its name and stays as it was.
    expect(await page.title()).toMatch(/^bouncing-ball\.apg\.xml/);
    expect(app.errors).toEqual([]);
  });
});

/** A new, empty scene, as File → New makes it. */
async function newScene(page: Page): Promise<void> {
  await page.getByRole('menuitem', { name: 'File' }).click();
  page.once('dialog', (d) => void d.accept());
  await page.getByRole('menuitem', { name: 'New' }).click();
}

async function create(page: Page, type: string): Promise<number> {
  await page.getByRole('menuitem', { name: 'Create' }).click();
  await page.getByRole('menuitem', { name: type, exact: true }).click();
  return (await pg(page, (p) => p.selectedIds()))[0]!;
}

/**
 * The viewport's pixels of a kind, counted in a box of page pixels (the whole view by default), with the box around
 * them; read in one go from the canvas. `surface`: light grey, a lit surface (brighter than the grid and the
 * background); `light`: near white, lighter than the lines from cameras to their targets (#9aa0a6); `red`: the X axis.
 */
async function pixels(page: Page, kind: 'surface' | 'light' | 'red', box?: { x0: number; y0: number; x1: number; y1: number }) {
  await settle(page);
  return page.evaluate(
    ([source, area]) => {
      const canvas = document.querySelector('.viewport-host canvas') as HTMLCanvasElement;
      const rect = canvas.getBoundingClientRect();
      const scale = canvas.width / rect.width;
      const copy = document.createElement('canvas');
      copy.width = canvas.width;
      copy.height = canvas.height;
      const g = copy.getContext('2d')!;
      g.drawImage(canvas, 0, 0);
      const data = g.getImageData(0, 0, copy.width, copy.height).data;
      const kinds = {
        surface: (r: number, g: number, b: number) => r > 100 && g > 100 && b > 100 && Math.abs(r - b) < 40,
        light: (r: number, g: number, b: number) => r > 190 && g > 190 && b > 190,
        red: (r: number, g: number, b: number) => r > g + 30 && r > b + 60,
      };
      const passes = kinds[source];
      const [x0, y0, x1, y1] = area ? [area.x0, area.y0, area.x1, area.y1] : [rect.left, rect.top, rect.right, rect.bottom];
      let count = 0;
      const found = { left: Infinity, right: -Infinity, top: Infinity, bottom: -Infinity };
      for (let py = Math.max(0, Math.round((y0 - rect.top) * scale)); py < Math.min(copy.height, Math.round((y1 - rect.top) * scale)); py++) {
        for (let px = Math.max(0, Math.round((x0 - rect.left) * scale)); px < Math.min(copy.width, Math.round((x1 - rect.left) * scale)); px++) {
          const i = (py * copy.width + px) * 4;
          if (!passes(data[i]!, data[i + 1]!, data[i + 2]!)) continue;
          count++;
          found.left = Math.min(found.left, rect.left + px / scale);
          found.right = Math.max(found.right, rect.left + px / scale);
          found.top = Math.min(found.top, rect.top + py / scale);
          found.bottom = Math.max(found.bottom, rect.top + py / scale);
        }
      }
      return { count, ...found, width: rect.width, height: rect.height };
    },
    [kind, box] as const,
  );
}

describe('the viewport’s objects', () => {
  it('names new objects as Blender does: Cube, Cube.001, Camera', async () => {
    const page = await app.open();
    await newScene(page);
    await create(page, 'Cube');
    await create(page, 'Cube');
    await create(page, 'Camera (with locator)');
    await create(page, 'Cube');
    const names = await page.getByRole('tree', { name: 'Objects' }).getByRole('treeitem').allTextContents();
    expect(names).toEqual(['Cube Cube', 'Cube Cube.001', 'Locator Locator', 'Camera Camera', 'Cube Cube.002']);
    expect(app.errors).toEqual([]);
  });

  it('A frames a small scene to fill the view', async () => {
    const page = await app.open();
    await newScene(page);
    const ids = [];
    for (const x of [-2, 2]) {
      ids.push(await create(page, 'Cube'));
      const field = page.getByRole('spinbutton', { name: 'Translate X' });
      await field.fill(String(x));
      await field.press('Enter');
    }
    await pg(page, (p) => p.select([]));
    await page.keyboard.press('a');
    await settle(page);
    const [a, b] = [await pg(page, (p, id) => p.screenPosition(id)!, ids[0]!), await pg(page, (p, id) => p.screenPosition(id)!, ids[1]!)];
    const canvas = (await page.locator('.viewport-host canvas').boundingBox())!;
    // The cubes' centres are 4 apart and the cubes 5 across: framed, the centres are most of the width apart.
    expect(Math.hypot(b!.x - a!.x, b!.y - a!.y) / canvas.width).toBeGreaterThan(0.6);
    for (const p of [a!, b!]) expect(p.x > canvas.x && p.x < canvas.x + canvas.width && p.y > canvas.y && p.y < canvas.y + canvas.height).toBe(true);
  });

  it('a new teapot sits centred on its pivot, as a cube does', async () => {
    const page = await app.open();
    await newScene(page);
    const pot = await create(page, 'Teapot');
    await pg(page, (p) => p.select([]));
    await page.keyboard.press('1');
    await page.keyboard.press('a');
    const pivot = (await pg(page, (p, id) => p.screenPosition(id)!, pot))!;
    const drawn = await pixels(page, 'surface');
    expect(drawn.count).toBeGreaterThan(1000);
    // Seen from the front, spout to handle (its lower half is in shade, so only across).
    expect(Math.abs((drawn.left + drawn.right) / 2 - pivot.x)).toBeLessThan(4);
  });

  it('draws a camera light, with the outline of its view', async () => {
    const page = await app.open();
    await page.keyboard.press('a');
    const camera = (await pg(page, (p) => p.screenPosition(40)))!;
    const around = { x0: camera.x - 120, y0: camera.y - 120, x1: camera.x + 120, y1: camera.y + 120 };
    // Lines and a body lighter than the line from the camera to its target.
    const light = await pixels(page, 'light', around);
    expect(light.count).toBeGreaterThan(150);
    // The frustum reaches out in front of the body, towards where the camera looks.
    expect(light.right - light.left).toBeGreaterThan(60);
  });

  it('the grid and the axes are drawn whole on a floor plane, not dashed by it', async () => {
    const page = await app.open();
    // A hidden locator on the X axis, 1.2 from the origin, to find the axis on screen.
    const xml = (await pg(page, (p) => p.getSceneXML())).replace(
      '</ObjectIndex>',
      '<Object Type="Locator" Id="900" Name="On the axis" Visible="0" RotationMode="XYZ"><Color r="1" g="1" b="0"/><CurrentTransformation><Vector3D x="1.2" y="0" z="0"/></CurrentTransformation><CurrentRotation><Vector3D x="0" y="0" z="0"/></CurrentRotation><CurrentScale><Vector3D x="1" y="1" z="1"/></CurrentScale><Pivot><Vector3D x="0" y="0" z="0"/></Pivot><KeyframeIndex/></Object></ObjectIndex>',
    );
    expect(await pg(page, (p, text) => p.loadSceneXML(text), xml)).toBe(true);
    await settle(page);
    const origin = (await pg(page, (p) => p.screenPosition(1)))!;
    const end = (await pg(page, (p) => p.screenPosition(900)))!;
    // Along the red X axis where it lies on the floor: red at every step (within a pixel), no gaps.
    let red = 0;
    const steps = 24;
    for (let i = 2; i < steps; i++) {
      const x = origin.x + ((end.x - origin.x) * i) / steps;
      const y = origin.y + ((end.y - origin.y) * i) / steps;
      const found = await pixels(page, 'red', { x0: x - 1.5, y0: y - 1.5, x1: x + 1.5, y1: y + 1.5 });
      if (found.count > 0) red++;
    }
    expect(red).toBe(steps - 2);
  });
});
