import { existsSync, mkdirSync } from 'node:fs';
import { constants } from 'node:os';
import { basename, dirname, extname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Browser, Page } from 'playwright-core';
import { MAX_VIDEO_FPS, type RenderSettings, sceneCameras } from '../core/RenderSettings.js';
import type { Scene } from '../core/Scene.js';
import { serveFolder } from './appServer.js';
import { parseWholeNumber } from './arguments.js';
import { launchChromium } from './chromium.js';
import { removeLeftPartials, replaceFile, systemReason } from './files.js';
import { chunkCount, chunkOfFrames, outputPath, parseFrameSpec } from './frameSpec.js';
import { InputError } from './InputError.js';

export interface RenderOptions {
  frames?: string;
  output?: string;
  size?: string;
  camera?: string;
  chunkSize?: string;
  /** --task-index, else the JOB_COMPLETION_INDEX a Kubernetes Indexed Job gives each pod. */
  taskIndex?: string;
  skipExisting: boolean;
  /** A video file (.mp4: H.264, .webm: VP9) instead of PNG frames. */
  video?: string;
}

/** What the render page offers (src/ui/renderPage.ts), as the command line sees it across the browser's boundary. */
interface RenderPage {
  load(text: string): { width: number; height: number; camera: number | null };
  frame(frame: number): Promise<string>;
  video(start: number, end: number, codec: 'avc' | 'vp9'): Promise<void>;
}

type PageGlobal = { renderPage: RenderPage };

/** A render's work, decided and checked before Chromium starts. The scene takes the overrides before it is rendered. */
export interface RenderPlan {
  /** The frames of this task, in order, with the files they go to. */
  readonly jobs: readonly { frame: number; file: string }[];
  /** Frames of the task left out because their file exists (--skip-existing). */
  readonly skipped: number;
  readonly overrides: Partial<RenderSettings>;
  /** "chunk 2 of 4 (3 of 12 frames)" for the progress lines. */
  readonly share: string;
  /** Instead of the frames' files: one video of the frames, which follow one another. */
  readonly video: { readonly file: string; readonly codec: 'avc' | 'vp9'; readonly start: number; readonly end: number } | null;
}

const VIDEO_CODECS: Record<string, 'avc' | 'vp9'> = { '.mp4': 'avc', '.webm': 'vp9' };

/**
 * The `render` command's plan: the frame list (a render-farm frame spec, the scene's range by default), this task's
 * chunk of it, and the file of each frame. Every mistake is found here, before a browser is started.
 */
export function planRender(scene: Scene, input: string, options: RenderOptions, environment = process.env): RenderPlan {
  const all =
    options.frames === undefined
      ? range(scene.time.frameStart, scene.time.frameEnd)
      : Array.from(parseFrameSpec(options.frames, { wholeFramesBecause: 'a render draws whole frames' }));
  const overrides = renderOverrides(scene, options);
  if (options.video !== undefined) {
    const fps = scene.time.framesPerSecond;
    if (fps > MAX_VIDEO_FPS) throw new InputError(`--video plays at most ${MAX_VIDEO_FPS} frames a second, not the scene's ${fps}: convert it with retime --fps`);
    return { jobs: [], skipped: 0, overrides, share: `${all.length} frames`, video: videoPlan(options, all) };
  }
  const pattern = options.output ?? `${basename(input).replace(/(\.apg)?\.xml$/i, '')}_####.png`;
  if (!/\.png$/i.test(pattern)) throw new InputError(`--output must name .png files, not "${pattern}"`);
  const files = new Map<string, number>();
  for (const frame of all) {
    // Compared as paths, not as text: o/0001/../x.png and o/0002/../x.png are one file.
    const file = resolve(outputPath(pattern, frame));
    const other = files.get(file);
    if (other !== undefined && other !== frame) throw new InputError(`--output "${pattern}" names frames ${other} and ${frame} both ${file}`);
    files.set(file, frame);
  }

  let frames = all;
  let share = `${all.length} frames`;
  const index = options.taskIndex ?? environment.JOB_COMPLETION_INDEX;
  if (options.chunkSize !== undefined) {
    const size = parseWholeNumber('--chunk-size', options.chunkSize);
    if (size < 1) throw new InputError('--chunk-size must be at least 1');
    const task = index === undefined ? 0 : parseWholeNumber(options.taskIndex !== undefined ? '--task-index' : 'JOB_COMPLETION_INDEX', index);
    frames = chunkOfFrames(all, size, task);
    share = `chunk ${task} of ${chunkCount(all, size)} (${frames.length} of ${all.length} frames)`;
  } else if (options.taskIndex !== undefined) {
    throw new InputError('--task-index needs --chunk-size');
  }

  let jobs = frames.map((frame) => ({ frame, file: outputPath(pattern, frame) }));
  const before = jobs.length;
  if (options.skipExisting) jobs = jobs.filter((job) => !existsSync(job.file));
  return { jobs, skipped: before - jobs.length, overrides, share, video: null };
}

/** --size and --camera, which take the place of the scene's own render settings. */
function renderOverrides(scene: Scene, options: RenderOptions): Partial<RenderSettings> {
  const overrides: { -readonly [K in keyof RenderSettings]?: RenderSettings[K] } = {};
  if (options.size !== undefined) {
    const match = /^(\d+)x(\d+)$/.exec(options.size);
    if (!match) throw new InputError(`--size wants WIDTHxHEIGHT, such as 1280x720, not "${options.size}"`);
    overrides.width = Number(match[1]);
    overrides.height = Number(match[2]);
  }
  if (options.camera !== undefined) overrides.camera = cameraNamed(scene, options.camera);
  return overrides;
}

/** A video is one file of frames that follow one another: it is not split into chunks, and has no frame files. */
function videoPlan(options: RenderOptions, frames: readonly number[]): NonNullable<RenderPlan['video']> {
  const file = options.video!;
  const codec = VIDEO_CODECS[extname(file).toLowerCase()];
  if (!codec) throw new InputError(`--video writes .mp4 (H.264) or .webm (VP9), not "${basename(file)}"`);
  for (const [option, given] of [['--output', options.output], ['--chunk-size', options.chunkSize], ['--task-index', options.taskIndex]] as const) {
    if (given !== undefined) throw new InputError(`--video takes no ${option}: a video is one file, rendered by one task`);
  }
  if (options.skipExisting) throw new InputError('--video takes no --skip-existing: a video is one file, rendered by one task');
  const start = frames[0]!;
  const end = frames[frames.length - 1]!;
  if (frames.some((frame, i) => frame !== start + i)) {
    throw new InputError(`--video renders frames that follow one another (such as ${start}-${start + frames.length - 1}), not "${options.frames}"`);
  }
  return { file, codec, start, end };
}

function range(start: number, end: number): number[] {
  const frames: number[] = [];
  for (let f = start; f <= end; f++) frames.push(f);
  return frames;
}

/** A camera by its name or id; anything else is refused with the cameras there are. */
function cameraNamed(scene: Scene, text: string): number {
  const cameras = sceneCameras(scene);
  const camera = cameras.find((o) => o.name === text) ?? cameras.find((o) => String(o.id) === text);
  if (camera) return camera.id;
  const names = cameras.map((o) => `"${o.name}"`).join(', ');
  throw new InputError(`--camera "${text}" is no camera of the scene (${names ? `its cameras: ${names}` : 'it has none'})`);
}

/**
 * Makes a folder and the folders above it that are missing, one at a time from the first that is there: Node's
 * recursive mkdir never returns on some file systems (procfs: /proc/self/x/y), and a step that fails says why.
 */
function makeFolders(dir: string): void {
  const missing: string[] = [];
  for (let at = resolve(dir); ; at = dirname(at)) {
    if (existsSync(at)) break;
    missing.unshift(at);
    if (dirname(at) === at) break;
  }
  for (const folder of missing) {
    try {
      mkdirSync(folder);
    } catch (error) {
      throw new InputError(`${dir}: cannot be made: ${systemReason(error)}`);
    }
  }
}

/** The built app, beside this command in the package (dist/app next to dist/cli). */
function appFolder(): string {
  const folder = fileURLToPath(new URL('../app/', import.meta.url));
  if (!existsSync(join(folder, 'render.html'))) throw new InputError(`the built app is missing at ${folder}: run npm run build`);
  return folder;
}

/**
 * Renders the plan's frames in headless Chromium with the editor's own renderer (the built app's render page), each
 * written beside its file and renamed over it once complete, so that a killed task leaves no half-written picture.
 * `progress` hears a line per frame. Resolves once every frame is written.
 */
export async function renderScene(sceneText: string, plan: RenderPlan, progress: (done: number, frame: number, file: string) => void): Promise<void> {
  const files = plan.video ? [plan.video.file] : plan.jobs.map((job) => job.file);
  if (files.length === 0) return;
  const folder = appFolder();
  // As Blender does, the folders of the pattern are made; before Chromium starts, so that a bad one fails at once.
  for (const dir of new Set(files.map((file) => dirname(file)))) makeFolders(dir);
  // What a killed run of these frames left half-written goes, once, before anything is rendered.
  removeLeftPartials(files);
  const server = await serveFolder(folder);
  let browser: Browser | null = null;
  // A farm stops a task with SIGTERM, sent to Chromium too, whose page then fails: the task is stopped, not failed,
  // and says so as a shell does (143, or 130 for Ctrl+C), its partial files gone. The handlers stay to the end of
  // the process, for a signal that comes after the page's failure.
  const stop = (signal: NodeJS.Signals) => {
    void (browser?.close() ?? Promise.resolve())
      .catch(() => {})
      .finally(() => {
        removeLeftPartials(files);
        process.exit(128 + constants.signals[signal]);
      });
  };
  process.once('SIGTERM', stop);
  process.once('SIGINT', stop);
  try {
    browser = await launchChromium();
    const page = await browser.newPage();
    const errors: string[] = [];
    page.on('pageerror', (error) => errors.push(error.message));
    await page.goto(`${server.url}render.html`);
    await page.waitForFunction(() => 'renderPage' in globalThis);
    // The functions passed to evaluate run in the page, where the render page has put its API on the global object.
    await call(page, errors, () => page.evaluate((text) => (globalThis as unknown as PageGlobal).renderPage.load(text), sceneText));
    if (plan.video) {
      await renderVideo(page, errors, plan.video, progress);
      return;
    }
    for (let i = 0; i < plan.jobs.length; i++) {
      const { frame, file } = plan.jobs[i]!;
      const png = await call(page, errors, () => page.evaluate((f) => (globalThis as unknown as PageGlobal).renderPage.frame(f), frame));
      await replaceFile(file, async (handle) => {
        await handle.writeFile(Buffer.from(png, 'base64'));
      });
      progress(i + 1, frame, file);
    }
  } finally {
    await browser?.close();
    await server.stop();
  }
}

/**
 * Encodes the video in the page and writes it as the page hands it out: chunks at positions of the file (the
 * container's header is filled in at the end), into a file beside the video that is renamed over it once complete.
 */
async function renderVideo(page: Page, errors: string[], video: NonNullable<RenderPlan['video']>, progress: (done: number, frame: number, file: string) => void) {
  await replaceFile(video.file, async (handle) => {
    await page.exposeFunction('writeVideoChunk', async (position: number, base64: string) => {
      const bytes = Buffer.from(base64, 'base64');
      for (let offset = 0; offset < bytes.length; ) offset += (await handle.write(bytes, offset, bytes.length - offset, position + offset)).bytesWritten;
    });
    await page.exposeFunction('videoProgress', (done: number) => progress(done, video.start + done - 1, video.file));
    const { start, end, codec } = video;
    await call(page, errors, () => page.evaluate(([s, e, c]) => (globalThis as unknown as PageGlobal).renderPage.video(s, e, c), [start, end, codec] as const));
  });
}

/** Runs a call into the page; its error becomes the command's one line, with the page's own message. */
async function call<T>(page: Page, errors: string[], run: () => Promise<T>): Promise<T> {
  try {
    return await run();
  } catch (error) {
    const message = (error as Error).message.replace(/^page\.evaluate: (Error: )?/, '').split('\n')[0];
    throw new InputError(`render: ${errors[0] ?? message}`);
  }
}
