import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { type Picture, decodePicture, psnr } from '../support/pictures.js';
import { runCli } from '../support/runCli.js';
import { pg, pixelAt, settle, startApp } from './app.js';

/**
 * The stage-lights example, as the renderer and the viewport draw it: a ball whose colour goes from orange (frame 0)
 * to blue (frame 36) and back, under a spot whose intensity rises from 20 to 150 cd and back, seen by a camera
 * whose focal length goes from 24 to 60 mm.
 */
const STAGE = 'examples/stage-lights.apg.xml';
const dir = mkdtempSync(join(tmpdir(), 'apg-lights-'));
let app: Awaited<ReturnType<typeof startApp>>;

beforeAll(async () => {
  app = await startApp(4336);
});
afterAll(async () => {
  await app?.stop();
});

/** The pixels of a picture that pass `test`: how many, and the width of the box around them. */
function region(p: Picture, test: (r: number, g: number, b: number) => boolean): { count: number; width: number; centre: [number, number] } {
  let count = 0;
  let left = Infinity;
  let right = -Infinity;
  let sx = 0;
  let sy = 0;
  for (let y = 0; y < p.height; y++) {
    for (let x = 0; x < p.width; x++) {
      const i = (y * p.width + x) * 3;
      if (!test(p.rgb[i]!, p.rgb[i + 1]!, p.rgb[i + 2]!)) continue;
      count++;
      left = Math.min(left, x);
      right = Math.max(right, x);
      sx += x;
      sy += y;
    }
  }
  return { count, width: right - left + 1, centre: [sx / count, sy / count] };
}

/** The mean brightness (0 to 765) of the picture's lower half: the stage under the ball. */
function stageBrightness(p: Picture): number {
  let sum = 0;
  for (let i = (p.height >> 1) * p.width * 3; i < p.rgb.length; i += 3) sum += p.rgb[i]! + p.rgb[i + 1]! + p.rgb[i + 2]!;
  return sum / ((p.height - (p.height >> 1)) * p.width);
}

const orange = (r: number, g: number, b: number) => r > g + 40 && r > b + 60;
const blue = (r: number, g: number, b: number) => b > r + 60 && b > g + 20;

describe('an animated colour, light and lens', () => {
  it('change the rendered frames as they should', async () => {
    const r = await runCli(['render', STAGE, '--frames', '0,36,72', '--size', '320x180', '--output', `${dir}/stage_##.png`]);
    expect(r.code, r.stderr).toBe(0);
    const [start, middle, end] = ['00', '36', '72'].map((f) => decodePicture(join(dir, `stage_${f}.png`))) as [Picture, Picture, Picture];
    // Colour: an orange ball, then a blue one, then orange again.
    const ballAtStart = region(start, orange);
    const ballAtEnd = region(end, orange);
    expect(ballAtStart.count).toBeGreaterThan(100);
    expect(region(start, blue).count).toBe(0);
    expect(region(middle, blue).count).toBeGreaterThan(100);
    expect(region(middle, orange).count).toBe(0);
    // Lens: at 60 mm the ball is drawn 60 / 24 = 2.5 times as wide as at 24 mm, in the middle of the picture.
    expect(ballAtEnd.width / ballAtStart.width).toBeGreaterThan(2.2);
    expect(ballAtEnd.width / ballAtStart.width).toBeLessThan(2.8);
    for (const ball of [ballAtStart, ballAtEnd]) expect(Math.abs(ball.centre[0] - 160)).toBeLessThan(8);
    // Light: the spot at 150 cd and a wider cone light the stage far more than at 20 cd; at frame 72 it is as at 0.
    expect(stageBrightness(middle)).toBeGreaterThan(2 * stageBrightness(start));
    expect(stageBrightness(end)).toBeLessThan(1.5 * stageBrightness(start));
  });

  it('change the viewport as they should, looking through the camera', async () => {
    const page = await app.open();
    expect(await pg(page, (p, text) => p.loadSceneXML(text, 'stage-lights.apg.xml'), readFileSync(STAGE, 'utf8'))).toBe(true);
    await page.locator('.viewport-host canvas').click({ position: { x: 5, y: 5 } });
    await page.keyboard.press('0');
    const ball = 2;
    const look = async (frame: number) => {
      await pg(page, (p, f) => p.setFrame(f), frame);
      await settle(page);
      const at = (await pg(page, (p, id) => p.screenPosition(id), ball))!;
      // The ball's pixel at its centre, and the mean brightness of points over the view's lower half (the stage).
      const box = (await page.locator('.viewport-host canvas').boundingBox())!;
      let stage = 0;
      for (let i = 0; i < 12; i++) {
        for (let j = 0; j < 4; j++) {
          const [r, g, b] = await pixelAt(page, box.x + (box.width * (i + 0.5)) / 12, box.y + box.height * (0.55 + 0.1 * j));
          stage += (r + g + b) / 48;
        }
      }
      return { ball: await pixelAt(page, at.x, at.y), stage };
    };
    const start = await look(0);
    const middle = await look(36);
    // The ball's centre lies on its shaded side (the spot is above it): its hue, not its brightness, tells.
    const [r0, g0, b0] = start.ball;
    const [r1, g1, b1] = middle.ball;
    expect(r0 > 1.5 * g0 && r0 > 2 * b0, `orange at frame 0: ${start.ball}`).toBe(true);
    expect(b1 > 1.5 * r1 && b1 > g1, `blue at frame 36: ${middle.ball}`).toBe(true);
    expect(middle.stage).toBeGreaterThan(1.5 * start.stage);
    expect(app.errors).toEqual([]);
  });

  it('leave a file from before them looking as it did', async () => {
    // Frame 12 of the bouncing ball as version 4 saved it, rendered by the editor of that version (checked in):
    // its camera's fixed view, its colours lit as they were, the stage's lights.
    const r = await runCli(['render', 'test/io/fixtures/bouncing-ball.v4.apg.xml', '--frames', '12', '--size', '320x180', '--output', `${dir}/v4_##.png`]);
    expect(r.code, r.stderr).toBe(0);
    const now = decodePicture(join(dir, 'v4_12.png'));
    const before = decodePicture('test/reference/bouncing-ball-v4-frame-12.png');
    // The same picture (the same pixels on this machine); 40 dB leaves room for another GPU's rounding.
    expect(psnr(now, before)).toBeGreaterThan(40);
  });
});
