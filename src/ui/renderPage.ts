/**
 * The page the command-line renderer drives in headless Chromium: the editor's frame renderer with a SceneRenderer
 * of the scene alone, without the editor or its viewport, and the scene drawn as the editor's exports draw it, so
 * that a frame rendered here is the editor's export of that frame, pixel for pixel.
 * The command line loads a scene with `load`, then asks for frames one by one (see src/cli/render.ts).
 */
import { renderCamera } from '../core/RenderSettings.js';
import { readScene } from '../io/readScene.js';
import { SceneRenderer } from '../three/SceneRenderer.js';
import type { StreamTargetChunk } from 'mediabunny';
import { type VideoCodecChoice, exportVideo } from './exportVideo.js';
import { type StillRenderer, type StillSource, canvasPng, openStillRenderer } from './stills.js';

/** What the page offers on `window.renderPage`. Messages of thrown errors are the command's error lines. */
export interface RenderPage {
  /** Reads the scene; answers the size and camera its render settings render with. */
  load(text: string): { width: number; height: number; camera: number | null };
  /** The PNG of a frame, as base64 (what crosses from the page to the command line cheaply). */
  frame(frame: number): Promise<string>;
  /**
   * Encodes frames start..end as a video at the scene's frame rate, handing the file out in positioned chunks to the
   * page's `writeVideoChunk(position, base64)` and its progress to `videoProgress(done, total)`, both given to the
   * page by the command line.
   */
  video(start: number, end: number, codec: VideoCodecChoice): Promise<void>;
}

/** What the command line gives the page (Playwright's exposeFunction) for a video. */
interface VideoOutlet {
  writeVideoChunk(position: number, base64: string): Promise<void>;
  videoProgress(done: number, total: number): Promise<void>;
}

let stills: StillSource | null = null;
let renderer: StillRenderer | null = null;
let camera: number | null = null;
let fps = 24;

const page: RenderPage = {
  load(text) {
    const scene = readScene(text);
    renderer?.dispose();
    stills = { createStillScene: () => new SceneRenderer(scene, scene.render.helpers) };
    const { width, height } = scene.render;
    renderer = openStillRenderer(stills, width, height);
    camera = renderCamera(scene);
    fps = scene.time.framesPerSecond;
    return { width, height, camera };
  },
  async frame(frame) {
    if (!renderer) throw new Error('no scene is loaded');
    renderer.render(frame, camera);
    return toBase64(await canvasPng(renderer.canvas));
  },
  async video(start, end, codec) {
    if (!stills || !renderer) throw new Error('no scene is loaded');
    const outlet = window as unknown as VideoOutlet;
    const { width, height } = renderer.canvas;
    const target = new WritableStream<StreamTargetChunk>({ write: ({ data, position }) => outlet.writeVideoChunk(position, toBase64(data)) });
    const options = { start, end, width, height, cameraId: camera, fps, codec, quality: 'high' as const };
    await exportVideo(stills, { ...options, target, onProgress: (done, total) => void outlet.videoProgress(done, total) });
  },
};

function toBase64(bytes: Uint8Array): string {
  let text = '';
  for (let i = 0; i < bytes.length; i += 0x8000) text += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(text);
}

(window as unknown as { renderPage: RenderPage }).renderPage = page;
