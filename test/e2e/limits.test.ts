import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { pg, settle, startApp } from './app.js';

let app: Awaited<ReturnType<typeof startApp>>;
beforeAll(async () => {
  app = await startApp(4322);
});
afterAll(() => app?.stop());

const CAMERA = 40;

describe('inputs beyond what the editor can do', () => {
  it('Export frames says what is too many frames, too large a picture or no width, and exports nothing', async () => {
    const page = await app.open();
    const cases: [string, string, RegExp][] = [
      ['Last frame', '300000000', /The last frame must be a whole number within ±1048574/],
      ['Last frame', '20000', /20001 frames; one export takes at most 10000/],
      ['Width', '', /Width must be a whole number of pixels, at least 16/],
      ['Width', '40000', /draws pictures of at most [1-9]\d* pixels a side here, not 40000 × 720/],
    ];
    for (const [field, value, message] of cases) {
      await page.getByRole('menuitem', { name: 'Render' }).click();
      await page.getByRole('menuitem', { name: 'Export Frames…' }).click();
      const dialog = page.getByRole('dialog', { name: 'Export frames' });
      await dialog.getByRole('spinbutton', { name: field }).fill(value);
      await dialog.getByRole('button', { name: 'Export .zip' }).click();
      await expect.poll(() => dialog.getByRole('alert').textContent()).toMatch(message);
      await dialog.getByRole('button', { name: 'Close' }).click();
    }
    expect(app.errors).toEqual([]);
  });

  it('a picture wider than the browser draws is refused with the limit it has, not 0 × 0', async () => {
    const page = await app.open();
    const side = await page.evaluate(() => {
      const gl = document.createElement('canvas').getContext('webgl2')!;
      return Math.min(gl.getParameter(gl.MAX_RENDERBUFFER_SIZE) as number, gl.getParameter(gl.MAX_TEXTURE_SIZE) as number);
    });
    await page.getByRole('menuitem', { name: 'Render' }).click();
    await page.getByRole('menuitem', { name: 'Export Frames…' }).click();
    const dialog = page.getByRole('dialog', { name: 'Export frames' });
    // One pixel more than the browser draws a side, on a picture otherwise small.
    await dialog.getByRole('spinbutton', { name: 'Width' }).fill(String(Math.min(side + 1, 16_384)));
    await dialog.getByRole('spinbutton', { name: 'Height' }).fill('16');
    await dialog.getByRole('spinbutton', { name: 'Last frame' }).fill('0');
    await dialog.getByRole('button', { name: 'Export .zip' }).click();
    if (side < 16_384) {
      await expect.poll(() => dialog.getByRole('alert').textContent()).toBe(`This browser draws pictures of at most ${side} pixels a side here, not ${side + 1} × 16.`);
    }
    expect(app.errors).toEqual([]);
  });

  it('number fields stop at the largest value and frame fields at Blender’s frame range', async () => {
    const page = await app.open();
    await pg(page, (p) => p.select([2]));
    const z = page.getByRole('spinbutton', { name: 'Translate Z', exact: true });
    await z.fill('1e308');
    await z.press('Enter');
    expect(await pg(page, (p) => p.shownValue(2, 'TRANSLATE_Z'))).toBe(1e15);
    await z.press('ArrowUp');
    expect(await pg(page, (p) => p.shownValue(2, 'TRANSLATE_Z'))).toBe(1e15);
    const end = page.getByRole('spinbutton', { name: 'End frame' });
    await end.fill('1e300');
    await end.press('Enter');
    await settle(page);
    expect(await page.getByRole('spinbutton', { name: 'End frame' }).inputValue()).toBe('1048574');
    expect(app.errors).toEqual([]);
  });

  it('deleting the camera looked through goes back to the perspective view, and says so', async () => {
    const page = await app.open();
    await pg(page, (p, id) => p.select([id]), CAMERA);
    await page.keyboard.press('0');
    await expect.poll(() => page.getByLabel('Active camera').textContent()).toBe('Camera');
    await page.getByRole('menuitem', { name: 'Edit' }).click();
    await page.getByRole('menuitem', { name: 'Delete', exact: true }).click();
    await expect.poll(() => page.getByLabel('Active camera').textContent()).toBe('User Perspective');
    expect(app.errors).toEqual([]);
  });
});
