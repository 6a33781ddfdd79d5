import { mkdtempSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { unzipSync } from 'fflate';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { History } from '../../src/core/History.js';
import { CreateObjectCommand } from '../../src/core/commands/ObjectCommands.js';
import { SetRenderCommand } from '../../src/core/commands/SetRenderCommand.js';
import { Scene } from '../../src/core/Scene.js';
import { DEFAULT_BACKGROUND } from '../../src/core/RenderSettings.js';
import { writeScene } from '../../src/io/writeScene.js';
import { execFileSync } from 'node:child_process';
import { decodePicture, psnr } from '../support/pictures.js';
import { runCli } from '../support/runCli.js';
import { pg, settle, startApp, viewportPixels } from './app.js';

const dir = mkdtempSync(join(tmpdir(), 'apg-render-'));
let app: Awaited<ReturnType<typeof startApp>>;

beforeAll(async () => {
  app = await startApp(4334);
});
afterAll(async () => {
  await app?.stop();
});

/** A camera that looks at a locator: with helpers off, a picture of it is nothing but the background. */
function helpersOnlyScene(helpers: boolean): string {
  const scene = new Scene();
  const history = new History(scene);
  const locator = new CreateObjectCommand(scene, 'Locator', { translation: { x: 0, y: 0, z: 0 } });
  history.execute(locator);
  history.execute(new CreateObjectCommand(scene, 'Camera', { translation: { x: 3, y: 2, z: 5 }, target: locator.objectId }));
  history.execute(new SetRenderCommand({ width: 160, height: 90, helpers }));
  return writeScene(scene);
}

describe('render', () => {
  it("writes the editor's Export frames, pixel for pixel, for the same scene, frames, size and camera", async () => {
    const page = await app.open();
    await page.getByRole('menuitem', { name: 'Render' }).click();
    await page.getByRole('menuitem', { name: 'Export Frames…' }).click();
    const dialog = page.getByRole('dialog', { name: 'Export frames' });
    for (const [field, value] of [['First frame', '10'], ['Last frame', '12'], ['Width', '320'], ['Height', '180']]) {
      await dialog.getByRole('spinbutton', { name: field! }).fill(value!);
    }
    await dialog.getByRole('combobox', { name: 'Camera' }).selectOption({ label: 'Camera' });
    const [download] = await Promise.all([page.waitForEvent('download'), dialog.getByRole('button', { name: 'Export .zip' }).click()]);
    const zip = join(dir, 'editor.zip');
    await download.saveAs(zip);
    const editor = unzipSync(readFileSync(zip));

    const out = join(dir, 'cli');
    const r = await runCli(['render', 'examples/bouncing-ball.apg.xml', '--frames', '10-12', '--size', '320x180', '--camera', 'Camera', '--output', `${out}/bouncing-ball_####.png`]);
    expect(r.stderr).toContain('3 frames written');
    expect(r.code).toBe(0);
    expect(readdirSync(out).sort()).toEqual(Object.keys(editor).sort());
    for (const [name, bytes] of Object.entries(editor)) {
      writeFileSync(join(dir, name), bytes);
      const theirs = decodePicture(join(dir, name));
      const ours = decodePicture(join(out, name));
      expect([ours.width, ours.height]).toEqual([320, 180]);
      expect(Buffer.from(ours.rgb).equals(Buffer.from(theirs.rgb)), name).toBe(true);
    }
    // Not a picture that any renderer would draw alike: the frames differ (the ball moves).
    expect(Buffer.from(decodePicture(join(out, 'bouncing-ball_0010.png')).rgb).equals(Buffer.from(decodePicture(join(out, 'bouncing-ball_0012.png')).rgb))).toBe(false);
    expect(app.errors).toEqual([]);
  });

  it('leaves the viewport as it showed the scene, helpers and selection, when an export fails in drawing a frame', async () => {
    // Stills are drawn on canvases off the page, the viewport on one in it: drawing off it fails once asked to.
    const page = await app.open({
      initScript: `
        for (const context of [WebGLRenderingContext, WebGL2RenderingContext]) {
          for (const name of ['drawArrays', 'drawElements', 'drawArraysInstanced', 'drawElementsInstanced', 'drawRangeElements']) {
            const draw = context.prototype[name];
            if (!draw) continue;
            context.prototype[name] = function (...args) {
              if (window.failStills && !this.canvas.isConnected) throw new Error('The frame could not be drawn.');
              return draw.apply(this, args);
            };
          }
        }`,
    });
    const drawnAfresh = async () => {
      // Drawn afresh at the current frame: through a frame and back.
      await pg(page, (p) => p.setFrame(p.getFrame() + 1));
      await pg(page, (p) => p.setFrame(p.getFrame() - 1));
      await settle(page);
      return viewportPixels(page);
    };
    const differing = (x: Buffer, y: Buffer) => {
      let count = Math.abs(x.length - y.length);
      for (let i = 0; i < Math.min(x.length, y.length); i += 4) if (x[i] !== y[i] || x[i + 1] !== y[i + 1] || x[i + 2] !== y[i + 2]) count++;
      return count;
    };
    await pg(page, (p) => p.select([2]));
    await page.mouse.move(0, 0);
    const before = await drawnAfresh();

    await page.evaluate(() => ((window as unknown as { failStills: boolean }).failStills = true));
    await page.getByRole('menuitem', { name: 'Render' }).click();
    await page.getByRole('menuitem', { name: 'Export Frames…' }).click();
    const dialog = page.getByRole('dialog', { name: 'Export frames' });
    for (const [field, value] of [['First frame', '30'], ['Last frame', '30'], ['Width', '160'], ['Height', '90']]) {
      await dialog.getByRole('spinbutton', { name: field! }).fill(value!);
    }
    await dialog.getByRole('button', { name: 'Export .zip' }).click();
    await expect.poll(() => dialog.getByRole('alert').textContent()).toBe('The frame could not be drawn.');
    await dialog.getByRole('button', { name: 'Close' }).click();
    await page.evaluate(() => ((window as unknown as { failStills: boolean }).failStills = false));
    await page.mouse.move(0, 0);

    const after = await drawnAfresh();
    expect(before.length).toBeGreaterThan(0);
    expect(differing(before, after)).toBe(0);
    expect(await pg(page, (p) => p.selectedIds())).toEqual([2]);
  });

  it('leaves the helpers out unless the render settings show them', async () => {
    const background = [DEFAULT_BACKGROUND.r, DEFAULT_BACKGROUND.g, DEFAULT_BACKGROUND.b].map((c) => Math.round(c * 255));
    const counts: number[] = [];
    for (const helpers of [false, true]) {
      const file = join(dir, `helpers-${helpers}.apg.xml`);
      writeFileSync(file, helpersOnlyScene(helpers));
      const r = await runCli(['render', file, '--frames', '0', '--output', join(dir, `helpers-${helpers}-#.png`)]);
      expect(r.code, r.stderr).toBe(0);
      const { rgb } = decodePicture(join(dir, `helpers-${helpers}-0.png`));
      let other = 0;
      for (let i = 0; i < rgb.length; i += 3) if (rgb[i] !== background[0] || rgb[i + 1] !== background[1] || rgb[i + 2] !== background[2]) other++;
      counts.push(other);
    }
    // Off: every pixel is the background. On: the grid, the axes and the locator's cross are drawn.
    expect(counts[0]).toBe(0);
    expect(counts[1]).toBeGreaterThan(160 * 90 * 0.01);
  });

  it.each([
    ['mp4', 'h264'],
    ['webm', 'vp9'],
  ])('--video writes a .%s (%s) that ffprobe reads with the frames, rate and size asked, frame 10 as its PNG', async (extension, codec) => {
    const video = join(dir, `ball.${extension}`);
    const r = await runCli(['render', 'examples/bouncing-ball.apg.xml', '--frames', '0-23', '--size', '320x180', '--video', video]);
    expect(r.code, r.stderr).toBe(0);
    const probe = JSON.parse(execFileSync('ffprobe', ['-v', 'error', '-count_frames', '-show_streams', '-of', 'json', video], { encoding: 'utf8' }));
    const stream = probe.streams[0];
    expect(stream.codec_name).toBe(codec);
    expect([stream.width, stream.height]).toEqual([320, 180]);
    expect(Number(stream.nb_read_frames)).toBe(24);
    expect(stream.r_frame_rate).toBe('24/1');
    // Frame 10 of the video is the scene's frame 10 (the range starts at 0), as the PNG renderer draws it.
    const png = join(dir, 'still');
    expect((await runCli(['render', 'examples/bouncing-ball.apg.xml', '--frames', '9-11', '--size', '320x180', '--output', `${png}/f_##.png`])).code).toBe(0);
    const decoded = decodePicture(video, 10);
    expect(psnr(decoded, decodePicture(join(png, 'f_10.png')))).toBeGreaterThan(30);
    // And not any frame would do: its neighbours differ more.
    expect(psnr(decoded, decodePicture(join(png, 'f_10.png')))).toBeGreaterThan(psnr(decoded, decodePicture(join(png, 'f_11.png'))));
  });

  it('Render Settings… changes the scene\'s settings in one undo step, and the export dialog starts from them', async () => {
    const page = await app.open();
    await page.getByRole('menuitem', { name: 'Render' }).click();
    await page.getByRole('menuitem', { name: 'Render Settings…' }).click();
    const dialog = page.getByRole('dialog', { name: 'Render settings' });
    await dialog.getByRole('spinbutton', { name: 'Width' }).fill('400');
    await dialog.getByRole('spinbutton', { name: 'Height' }).fill('300');
    await dialog.getByRole('checkbox', { name: 'Shadows' }).uncheck();
    await dialog.getByRole('button', { name: 'OK' }).click();
    expect(await pg(page, (p) => p.getSceneXML())).toContain('<Render Width="400" Height="300" Camera="40" Antialias="1" Shadows="0" Helpers="0">');
    await page.getByRole('menuitem', { name: 'Render' }).click();
    await page.getByRole('menuitem', { name: 'Export Frames…' }).click();
    const frames = page.getByRole('dialog', { name: 'Export frames' });
    expect(await frames.getByRole('spinbutton', { name: 'Width' }).inputValue()).toBe('400');
    await frames.getByRole('button', { name: 'Close' }).click();
    await page.keyboard.press('Control+z');
    expect(await pg(page, (p) => p.getSceneXML())).toContain('<Render Width="1280" Height="720" Camera="40" Antialias="1" Shadows="1" Helpers="0">');

    // A size the renders cannot have is refused in the dialog, and nothing changes.
    await page.getByRole('menuitem', { name: 'Render' }).click();
    await page.getByRole('menuitem', { name: 'Render Settings…' }).click();
    await dialog.getByRole('spinbutton', { name: 'Width' }).fill('8');
    await dialog.getByRole('button', { name: 'OK' }).click();
    await expect.poll(() => dialog.getByRole('alert').textContent()).toMatch(/render width must be a whole number of pixels from 16/);
    expect(await pg(page, (p) => p.getSceneXML())).toContain('<Render Width="1280"');
    expect(app.errors).toEqual([]);
  });

  it('with shadows on, the ball landing at frame 12 casts a shadow on its floor', async () => {
    const pictures = [];
    for (const shadows of ['1', '0']) {
      const file = join(dir, `shadows-${shadows}.apg.xml`);
      writeFileSync(file, readFileSync('examples/bouncing-ball.apg.xml', 'utf8').replace('Shadows="1"', `Shadows="${shadows}"`));
      expect((await runCli(['render', file, '--frames', '12', '--size', '640x360', '--output', join(dir, `shadows-${shadows}-#.png`)])).code).toBe(0);
      pictures.push(decodePicture(join(dir, `shadows-${shadows}-12.png`)).rgb);
    }
    const [on, off] = pictures as [Uint8Array, Uint8Array];
    // Pixels the shadow darkens (by more than 30 of 765); nothing is lighter with shadows on.
    let darker = 0;
    for (let i = 0; i < on.length; i += 3) {
      const difference = off[i]! + off[i + 1]! + off[i + 2]! - (on[i]! + on[i + 1]! + on[i + 2]!);
      if (difference > 30) darker++;
      expect(difference).toBeGreaterThanOrEqual(-3);
    }
    // A contact shadow around the squashed ball: about 250 pixels of the 230,400 here.
    expect(darker).toBeGreaterThan(640 * 360 * 0.0005);
  });
});
