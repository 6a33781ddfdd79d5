import { readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import validator from 'gltf-validator';
import { unzipSync } from 'fflate';
import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { pg, startApp } from './app.js';

const BALL = readFileSync('examples/bouncing-ball.apg.xml', 'utf8');
const LAMP = readFileSync('examples/desk-lamp.apg.xml', 'utf8');
let app: Awaited<ReturnType<typeof startApp>>;

beforeAll(async () => {
  app = await startApp(4319);
});
afterAll(() => app?.stop());

/** The share of pixels of two PNGs (same size) whose colour differs by more than `threshold` in any channel. */
async function differingShare(page: Page, a: Uint8Array, b: Uint8Array, threshold: number): Promise<number> {
  return page.evaluate(
    async ([first, second, limit]) => {
      const pixels = async (base64: string) => {
        const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
        const bitmap = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
        const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
        const g = canvas.getContext('2d')!;
        g.drawImage(bitmap, 0, 0);
        return g.getImageData(0, 0, bitmap.width, bitmap.height);
      };
      const [x, y] = await Promise.all([pixels(first as string), pixels(second as string)]);
      if (x.width !== y.width || x.height !== y.height) return 1;
      let differing = 0;
      for (let i = 0; i < x.data.length; i += 4) {
        const d = Math.max(...[0, 1, 2].map((c) => Math.abs(x.data[i + c]! - y.data[i + c]!)));
        if (d > (limit as number)) differing++;
      }
      return differing / (x.width * x.height);
    },
    [Buffer.from(a).toString('base64'), Buffer.from(b).toString('base64'), threshold] as const,
  );
}

/** A frame as the editor's Export Frames writes it, 320 × 200 through the scene's camera named `camera`. */
async function editorFrame(text: string, file: string, frame: number, camera: string): Promise<Uint8Array> {
  const page = await app.open();
  await pg(page, (p, [xml, name]) => p.loadSceneXML(xml, name), [text, file] as const);
  await page.getByRole('menuitem', { name: 'Render' }).click();
  await page.getByRole('menuitem', { name: 'Export Frames…' }).click();
  const dialog = page.getByRole('dialog', { name: 'Export frames' });
  for (const [field, value] of [['First frame', String(frame)], ['Last frame', String(frame)], ['Width', '320'], ['Height', '200']]) {
    await dialog.getByRole('spinbutton', { name: field }).fill(value!);
  }
  await dialog.getByRole('combobox', { name: 'Camera' }).selectOption({ label: camera });
  const [download] = await Promise.all([page.waitForEvent('download'), dialog.getByRole('button', { name: 'Export .zip' }).click()]);
  const zip = unzipSync(new Uint8Array(readFileSync(await download.path())));
  return Object.values(zip)[0]!;
}

/** The embed example's picture of a frame of the scene `text` (none: the page's own scene, the desk lamp). */
async function playerFrame(player: Page, frame: number, text?: string): Promise<Uint8Array> {
  // The page fetches the scene from the URL it is given; this one the test answers.
  if (text) await player.route('**/given-scene.apg.xml', (route) => route.fulfill({ body: text, contentType: 'application/xml' }));
  const query = `${text ? 'scene=/given-scene.apg.xml&' : ''}frame=${frame}&width=320&height=200`;
  await player.goto(`${app.url}examples/embed/?${query}`);
  await player.waitForSelector('body[data-ready="true"]');
  return player.locator('canvas').screenshot();
}

describe('a scene leaves the editor', () => {
  it("the three.js player page shows the editor's frame export of the same frame and camera", async () => {
    const exported = await editorFrame(BALL, 'bouncing-ball.apg.xml', 14, 'Camera');
    const player = await app.open();
    // Antialiasing may differ along edges: at most 1 % of the pixels by more than 8/255.
    expect(await differingShare(player, exported, await playerFrame(player, 14, BALL), 8)).toBeLessThanOrEqual(0.01);
    // And the picture is not empty: another frame differs from it (the ball has moved).
    expect(await differingShare(player, exported, await playerFrame(player, 2, BALL), 8)).toBeGreaterThan(0.001);
    expect(app.errors).toEqual([]);
  });

  it('the player shows a hierarchy as the editor does: the desk lamp, the embed page’s own scene, its joints turned', async () => {
    const exported = await editorFrame(LAMP, 'desk-lamp.apg.xml', 30, 'Camera');
    const player = await app.open();
    expect(await differingShare(player, exported, await playerFrame(player, 30), 8)).toBeLessThanOrEqual(0.01);
    // The joints move the parts above them: another frame differs.
    expect(await differingShare(player, exported, await playerFrame(player, 60), 8)).toBeGreaterThan(0.001);
    expect(app.errors).toEqual([]);
  });

  it('File → Export glTF Binary downloads a valid .glb named after the scene, and leaves it unsaved as it was', async () => {
    const page = await app.open();
    await pg(page, (p, text) => p.loadSceneXML(text, 'bouncing-ball.apg.xml'), BALL);
    await page.getByRole('menuitem', { name: 'File' }).click();
    const [download] = await Promise.all([page.waitForEvent('download'), page.getByRole('menuitem', { name: 'Export glTF Binary (.glb)…' }).click()]);
    expect(download.suggestedFilename()).toBe('bouncing-ball.glb');
    const report = await validator.validateBytes(new Uint8Array(readFileSync(await download.path())));
    expect([report.issues.numErrors, report.issues.numWarnings]).toEqual([0, 0]);
    expect(await pg(page, (p) => p.isModified())).toBe(false);
    expect(app.errors).toEqual([]);
  });

  it('exports in the background with progress, and Cancel stops it and writes nothing', async () => {
    const page = await app.open();
    await pg(page, (p, text) => p.loadSceneXML(text, 'long-shot.apg.xml'), longShot());
    let downloads = 0;
    page.on('download', () => downloads++);
    await page.getByRole('menuitem', { name: 'File' }).click();
    await page.getByRole('menuitem', { name: 'Export glTF Binary (.glb)…' }).click();
    const status = page.getByRole('status', { name: 'Exporting a file' });
    const bar = () => page.evaluate(() => document.querySelector<HTMLProgressElement>('[aria-label="Exporting long-shot.glb"]')?.value ?? null);
    // The bar rises, read on the page's own thread: the export runs elsewhere.
    await expect.poll(bar, { timeout: 60_000 }).toBeGreaterThan(0.02);
    await page.screenshot({ path: join(tmpdir(), 'export-progress.png') });
    expect(await status.textContent()).toMatch(/^Exporting long-shot\.glb… \d+ %Cancel$/);
    await status.getByRole('button', { name: 'Cancel' }).click();
    await expect.poll(() => status.count()).toBe(0);
    // Nothing arrives after the cancel, and the scene is as it was.
    await page.waitForTimeout(500);
    expect(downloads).toBe(0);
    expect(await pg(page, (p) => p.isModified())).toBe(false);
    expect(app.errors).toEqual([]);
  });
});

/**
 * A long shot: 60 cubes, each with a REPEAT cycle of a turn and a bounce, over 20,000 frames. Its export samples
 * millions of frames: long enough to watch, and to cancel.
 */
function longShot(): string {
  const cube = (i: number) => `
      <Object Type="Cube" Id="${i + 1}" Name="Cube ${i}" Visible="1" RotationMode="XYZ">
        <KeyframeIndex>
          <Channel Type="ROTATE_Y" Extrapolation="CONSTANT">
            <Cycles Before="REPEAT" After="REPEAT" BeforeCount="0" AfterCount="0"/>
            <Keyframe Id="${1000 + 3 * i}" Frame="0" Value="0" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="${1001 + 3 * i}" Frame="${7 + (i % 5)}" Value="${90 + i}" Handle="AUTO_CLAMPED" Interpolation="BOUNCE"/>
            <Keyframe Id="${1002 + 3 * i}" Frame="${19 + (i % 3)}" Value="360" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
          </Channel>
        </KeyframeIndex>
      </Object>`;
  return `<?xml version="1.0" encoding="UTF-8"?>
<AnimationPlaygroundFile Version="6">
  <Scene>
    <Time FrameStart="0" FrameEnd="20000" FrameCurrent="0" FramesPerSecond="24"/>
    <ObjectIndex>${Array.from({ length: 60 }, (_, i) => cube(i)).join('')}
    </ObjectIndex>
  </Scene>
</AnimationPlaygroundFile>`;
}
