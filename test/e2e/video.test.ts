import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { unzipSync } from 'fflate';
import type { Locator, Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { pg, startApp } from './app.js';

const BALL = readFileSync('examples/bouncing-ball.apg.xml', 'utf8');
const dir = mkdtempSync(join(tmpdir(), 'apg-video-'));
let app: Awaited<ReturnType<typeof startApp>>;

beforeAll(async () => {
  app = await startApp(4333);
});
afterAll(async () => {
  await app?.stop();
  rmSync(dir, { recursive: true, force: true });
});

/**
 * A save picker that answers at once with a file whose writable keeps the bytes in the page, each chunk at its
 * position, and notes whether it was closed (the file kept), aborted, or the file removed.
 */
const SAVE_PICKER = `
  window.savedVideo = { bytes: new Uint8Array(0), closed: false, aborted: false, removed: false, suggestedName: null };
  window.showSaveFilePicker = async (options) => {
    const saved = window.savedVideo;
    saved.suggestedName = options.suggestedName;
    return {
      name: options.suggestedName,
      getFile: async () => new File([], options.suggestedName),
      remove: async () => { saved.removed = true; },
      createWritable: async () => new WritableStream({
        write({ data, position }) {
          const end = position + data.length;
          if (end > saved.bytes.length) { const grown = new Uint8Array(end); grown.set(saved.bytes); saved.bytes = grown; }
          saved.bytes.set(data, position);
        },
        close() { saved.closed = true; },
        abort() { saved.aborted = true; },
      }),
    };
  };
`;

interface SavedVideo {
  base64: string;
  closed: boolean;
  aborted: boolean;
  removed: boolean;
  suggestedName: string | null;
}

function savedVideo(page: Page): Promise<SavedVideo> {
  return page.evaluate(() => {
    const saved = (window as unknown as { savedVideo: Omit<SavedVideo, 'base64'> & { bytes: Uint8Array } }).savedVideo;
    let text = '';
    for (const byte of saved.bytes) text += String.fromCharCode(byte);
    return { base64: btoa(text), closed: saved.closed, aborted: saved.aborted, removed: saved.removed, suggestedName: saved.suggestedName };
  });
}

async function openBall(options: Parameters<typeof app.open>[0] = {}): Promise<Page> {
  const page = await app.open(options);
  await pg(page, (p, text) => p.loadSceneXML(text, 'bouncing-ball.apg.xml'), BALL);
  return page;
}

/** Render → Export Video… with these fields filled in. */
async function videoDialog(page: Page, fields: Record<string, string>, format?: 'MP4 (H.264)' | 'WebM (VP9)'): Promise<Locator> {
  await page.getByRole('menuitem', { name: 'Render' }).click();
  await page.getByRole('menuitem', { name: 'Export Video…' }).click();
  const dialog = page.getByRole('dialog', { name: 'Export video' });
  for (const [field, value] of Object.entries(fields)) await dialog.getByRole('spinbutton', { name: field }).fill(value);
  await dialog.getByRole('combobox', { name: 'Camera' }).selectOption({ label: 'Camera' });
  if (format) await dialog.getByRole('combobox', { name: 'Format' }).selectOption({ label: format });
  return dialog;
}

/** Waits until the export's progress bar has counted `n` frames. */
async function framesEncoded(page: Page, n: number): Promise<void> {
  await page.waitForFunction((count) => Number(document.querySelector('dialog progress')?.getAttribute('value')) >= count, n);
}

const SHORT = { 'First frame': '0', 'Last frame': '23', Width: '320', Height: '240' };

interface Stream {
  codec_name: string;
  width: number;
  height: number;
  r_frame_rate: string;
  avg_frame_rate: string;
  nb_read_frames: string;
}

function probe(file: string): Stream[] {
  const out = execFileSync('ffprobe', ['-v', 'error', '-show_streams', '-count_frames', '-of', 'json', file], { encoding: 'utf8' });
  return (JSON.parse(out) as { streams: Stream[] }).streams;
}

/** A picture's pixels as 8-bit RGB, decoded by ffmpeg: a PNG, or frame `n` of a video. */
function rgb(file: string, n?: number): Buffer {
  const select = n === undefined ? [] : ['-vf', `select=eq(n\\,${n})`, '-frames:v', '1'];
  return execFileSync('ffmpeg', ['-v', 'error', '-i', file, ...select, '-f', 'rawvideo', '-pix_fmt', 'rgb24', '-'], { maxBuffer: 1 << 26 });
}

/** Peak signal-to-noise ratio of two pictures of the same size, in dB. */
function psnr(a: Buffer, b: Buffer): number {
  expect(a.length).toBe(b.length);
  let squares = 0;
  for (let i = 0; i < a.length; i++) squares += (a[i]! - b[i]!) ** 2;
  return 10 * Math.log10((255 * 255) / (squares / a.length));
}

/** Frame 10 at 320 × 240 through the scene camera, as Export Frames writes it. */
async function referenceFrame(page: Page): Promise<string> {
  await page.getByRole('menuitem', { name: 'Render' }).click();
  await page.getByRole('menuitem', { name: 'Export Frames…' }).click();
  const dialog = page.getByRole('dialog', { name: 'Export frames' });
  for (const [field, value] of [['First frame', '10'], ['Last frame', '10'], ['Width', '320'], ['Height', '240']]) {
    await dialog.getByRole('spinbutton', { name: field }).fill(value!);
  }
  await dialog.getByRole('combobox', { name: 'Camera' }).selectOption({ label: 'Camera' });
  const [download] = await Promise.all([page.waitForEvent('download'), dialog.getByRole('button', { name: 'Export .zip' }).click()]);
  const file = join(dir, 'frame10.png');
  writeFileSync(file, Object.values(unzipSync(new Uint8Array(readFileSync(await download.path()))))[0]!);
  return file;
}

/** The video holds 24 frames of 320 × 240 at the scene's 24 fps in `codec`, and its frame 10 is the editor's. */
function expectBallVideo(file: string, codec: string, reference: string): void {
  const [stream, ...others] = probe(file);
  expect(others).toEqual([]);
  expect(stream).toMatchObject({ codec_name: codec, width: 320, height: 240, nb_read_frames: '24' });
  expect([stream!.r_frame_rate, stream!.avg_frame_rate]).toContain('24/1');
  const frame10 = rgb(file, 10);
  expect(psnr(frame10, rgb(reference))).toBeGreaterThanOrEqual(30);
  // And the frame is the tenth: the ball has moved since the fifth.
  expect(psnr(rgb(file, 5), rgb(reference))).toBeLessThan(psnr(frame10, rgb(reference)));
}

describe('Render → Export Video…', () => {
  it('downloads an MP4 (H.264) named after the scene: 24 frames at the scene’s rate, frame 10 as Export Frames renders it', async () => {
    const page = await openBall();
    const reference = await referenceFrame(page);
    const dialog = await videoDialog(page, SHORT);
    expect(await dialog.getByRole('textbox', { name: 'File name' }).inputValue()).toBe('bouncing-ball.mp4');
    expect(await dialog.getByLabel('Frame rate').textContent()).toMatch(/^24 fps/);
    const [download] = await Promise.all([page.waitForEvent('download'), dialog.getByRole('button', { name: 'Export', exact: true }).click()]);
    expect(download.suggestedFilename()).toBe('bouncing-ball.mp4');
    const file = join(dir, 'ball.mp4');
    await download.saveAs(file);
    expectBallVideo(file, 'h264', reference);
    await dialog.waitFor({ state: 'detached' });
    expect(app.errors).toEqual([]);
  });

  it('writes a WebM (VP9) into the file the save picker gives, as it encodes, and closes it', async () => {
    const page = await openBall({ pickers: true, initScript: SAVE_PICKER });
    const reference = await referenceFrame(page);
    const dialog = await videoDialog(page, SHORT, 'WebM (VP9)');
    await dialog.getByRole('button', { name: 'Export…' }).click();
    await dialog.waitFor({ state: 'detached' });
    const saved = await savedVideo(page);
    expect(saved).toMatchObject({ suggestedName: 'bouncing-ball.webm', closed: true, aborted: false, removed: false });
    const file = join(dir, 'ball.webm');
    writeFileSync(file, Buffer.from(saved.base64, 'base64'));
    expectBallVideo(file, 'vp9', reference);
    expect(app.errors).toEqual([]);
  });

  it('Cancel stops the export: the picked file’s writable is aborted, never closed, and the new file removed', async () => {
    const page = await openBall({ pickers: true, initScript: SAVE_PICKER });
    const dialog = await videoDialog(page, { ...SHORT, 'Last frame': '480' });
    await dialog.getByRole('button', { name: 'Export…' }).click();
    await framesEncoded(page, 3);
    await dialog.getByRole('button', { name: 'Cancel' }).click();
    await dialog.getByRole('button', { name: 'Export…' }).waitFor();
    expect(await dialog.getByRole('alert').count()).toBe(0);
    expect(await savedVideo(page)).toMatchObject({ closed: false, aborted: true, removed: true });
    expect(app.errors).toEqual([]);
  });

  it('Cancel without a save picker downloads nothing', async () => {
    const page = await openBall();
    const downloads: string[] = [];
    page.on('download', (d) => downloads.push(d.suggestedFilename()));
    const dialog = await videoDialog(page, { ...SHORT, 'Last frame': '480' });
    await dialog.getByRole('button', { name: 'Export', exact: true }).click();
    await framesEncoded(page, 3);
    await dialog.getByRole('button', { name: 'Cancel' }).click();
    await dialog.getByRole('button', { name: 'Export', exact: true }).waitFor();
    // Once the dialog is back, an export that went on would have finished and downloaded (see the first test).
    expect(await dialog.getByRole('progressbar').count()).toBe(0);
    expect(downloads).toEqual([]);
    expect(app.errors).toEqual([]);
  });

  it('without an H.264 encoder says so and offers WebM (VP9), which then exports, or PNG frames with the same settings', async () => {
    const noAvc = `
      const isConfigSupported = VideoEncoder.isConfigSupported.bind(VideoEncoder);
      VideoEncoder.isConfigSupported = async (config) =>
        config.codec.startsWith('avc1') ? { supported: false, config } : isConfigSupported(config);
    `;
    const page = await openBall({ initScript: noAvc });
    let dialog = await videoDialog(page, { ...SHORT, 'Last frame': '5' });
    await dialog.getByRole('button', { name: 'Export', exact: true }).click();
    expect(await dialog.getByRole('alert').textContent()).toMatch(/^This browser cannot encode H\.264 here\./);
    await dialog.getByRole('button', { name: 'Use WebM (VP9)' }).click();
    expect(await dialog.getByRole('combobox', { name: 'Format' }).inputValue()).toBe('vp9');
    expect(await dialog.getByRole('textbox', { name: 'File name' }).inputValue()).toBe('bouncing-ball.webm');
    expect(await dialog.getByRole('alert').count()).toBe(0);
    const [download] = await Promise.all([page.waitForEvent('download'), dialog.getByRole('button', { name: 'Export', exact: true }).click()]);
    const file = join(dir, 'fallback.webm');
    await download.saveAs(file);
    expect(probe(file)[0]).toMatchObject({ codec_name: 'vp9', nb_read_frames: '6' });

    dialog = await videoDialog(page, { ...SHORT, 'First frame': '4', 'Last frame': '9' });
    await dialog.getByRole('button', { name: 'Export', exact: true }).click();
    await dialog.getByRole('button', { name: 'Export PNG frames…' }).click();
    const frames = page.getByRole('dialog', { name: 'Export frames' });
    for (const [field, value] of [['First frame', '4'], ['Last frame', '9'], ['Width', '320'], ['Height', '240']]) {
      expect(await frames.getByRole('spinbutton', { name: field }).inputValue()).toBe(value);
    }
    expect(await page.getByRole('dialog', { name: 'Export video' }).count()).toBe(0);
    expect(app.errors).toEqual([]);
  });

  it('refuses an odd size for H.264, saying which even size would do, and exports nothing', async () => {
    const page = await openBall();
    const downloads: string[] = [];
    page.on('download', (d) => downloads.push(d.suggestedFilename()));
    const dialog = await videoDialog(page, { ...SHORT, Width: '321' });
    await dialog.getByRole('button', { name: 'Export', exact: true }).click();
    expect(await dialog.getByRole('alert').textContent()).toBe('H.264 needs an even width and height, not 321 × 240: try 322 × 240, or WebM (VP9).');
    expect(await dialog.getByRole('progressbar').count()).toBe(0);
    expect(downloads).toEqual([]);
    expect(app.errors).toEqual([]);
  });

  it('a page script exports through window.playground into a stream of positioned chunks, as a command-line renderer would', async () => {
    const page = await openBall();
    let bytes = Buffer.alloc(0);
    let closed = false;
    await page.exposeFunction('videoChunk', (position: number, base64: string) => {
      const data = Buffer.from(base64, 'base64');
      if (position + data.length > bytes.length) bytes = Buffer.concat([bytes, Buffer.alloc(position + data.length - bytes.length)]);
      data.copy(bytes, position);
    });
    await page.exposeFunction('videoClosed', () => (closed = true));
    await page.evaluate(async () => {
      const send = window as unknown as { videoChunk: (p: number, b: string) => Promise<void>; videoClosed: () => Promise<void> };
      const target = new WritableStream<{ data: Uint8Array; position: number }>({
        write: ({ data, position }) => {
          let text = '';
          for (const byte of data) text += String.fromCharCode(byte);
          return send.videoChunk(position, btoa(text));
        },
        close: () => send.videoClosed(),
      });
      const playground = (window as unknown as { playground: import('../../src/ui/automation.js').PlaygroundHandle }).playground;
      await playground.exportVideo({ start: 0, end: 23, width: 320, height: 240, cameraId: 40, fps: 24, codec: 'avc', quality: 'high', target: target as never });
    });
    expect(closed).toBe(true);
    const file = join(dir, 'script.mp4');
    writeFileSync(file, bytes);
    const reference = await referenceFrame(page);
    expectBallVideo(file, 'h264', reference);
    expect(app.errors).toEqual([]);
  });
});
