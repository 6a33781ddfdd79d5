/**
 * The page the command-line renderer drives in headless Chromium: the editor's viewport and frame renderer without
 * the editor around them, so that a frame rendered here is the editor's export of that frame, pixel for pixel.
 * The command line loads a scene with `load`, then asks for frames one by one (see src/cli/render.ts).
 */
import { renderCamera } from '../core/RenderSettings.js';
import { EditorSession } from '../editor/EditorSession.js';
import { readScene } from '../io/readScene.js';
import { Viewport } from '../viewport/Viewport.js';
import { type StillRenderer, canvasPng, openStillRenderer } from './stills.js';

/** What the page offers on `window.renderPage`. Messages of thrown errors are the command's error lines. */
export interface RenderPage {
  /** Reads the scene; answers the size and camera its render settings render with. */
  load(text: string): { width: number; height: number; camera: number | null };
  /** The PNG of a frame, as base64 (what crosses from the page to the command line cheaply). */
  frame(frame: number): Promise<string>;
}

let viewport: Viewport | null = null;
let renderer: StillRenderer | null = null;
let camera: number | null = null;

const page: RenderPage = {
  load(text) {
    const scene = readScene(text);
    renderer?.dispose();
    viewport?.dispose();
    const host = document.createElement('div');
    host.style.cssText = 'width: 320px; height: 240px';
    document.body.append(host);
    viewport = new Viewport(host, new EditorSession(scene));
    const { width, height } = scene.render;
    renderer = openStillRenderer(viewport, width, height);
    camera = renderCamera(scene);
    return { width, height, camera };
  },
  async frame(frame) {
    if (!renderer) throw new Error('no scene is loaded');
    renderer.render(frame, camera);
    return toBase64(await canvasPng(renderer.canvas));
  },
};

function toBase64(bytes: Uint8Array): string {
  let text = '';
  for (let i = 0; i < bytes.length; i += 0x8000) text += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(text);
}

(window as unknown as { renderPage: RenderPage }).renderPage = page;
