import { WebGLRenderer } from 'three';
import { MAX_FRAME } from '../core/limits.js';
import type { RenderSettings } from '../core/RenderSettings.js';
import type { SceneRenderer } from '../three/SceneRenderer.js';
import { enableShadows } from '../three/stage.js';

/** Which frames to render as pictures, how large, and through which camera. */
export interface StillRange {
  start: number;
  end: number;
  width: number;
  height: number;
  /** A scene camera, or null for the current view. */
  cameraId: number | null;
}

/** The smallest picture. */
export const MIN_FRAME_SIZE = 16;

/** Why these frames cannot be rendered, in words for a dialog, or null when they can. */
export function stillRangeProblem({ start, end, width, height }: StillRange): string | null {
  for (const [what, frame] of [['The first frame', start], ['The last frame', end]] as const) {
    if (!Number.isInteger(frame) || Math.abs(frame) > MAX_FRAME) return `${what} must be a whole number within ±${MAX_FRAME}.`;
  }
  if (end < start) return 'The last frame comes before the first.';
  for (const [what, size] of [['Width', width], ['Height', height]] as const) {
    if (!Number.isInteger(size) || size < MIN_FRAME_SIZE) return `${what} must be a whole number of pixels, at least ${MIN_FRAME_SIZE}.`;
  }
  return null;
}

/** One rendered frame: the canvas holds its picture until the next one is asked for. */
export interface Still {
  canvas: HTMLCanvasElement;
  frame: number;
  /** How many frames are rendered with this one, and how many there are in all. */
  done: number;
  total: number;
}

/**
 * What stills are rendered from: the editor's viewport, or a page with a scene alone. Each still renderer draws with
 * a SceneRenderer of its own, so that rendering never changes what a view of the scene shows.
 */
export interface StillSource {
  /** A SceneRenderer of the scene as its render settings say, for the caller alone, who disposes it. */
  createStillScene(): SceneRenderer;
}

/** A still renderer of one size with the scene's render settings: the canvas holds the frame last rendered. */
export interface StillRenderer {
  readonly canvas: HTMLCanvasElement;
  /** Renders `frame` through a scene camera, or the current view when `cameraId` is null. */
  render(frame: number, cameraId: number | null): void;
  dispose(): void;
}

/** Opens a still renderer of `width` × `height`; refuses a size the browser cannot draw. */
export function openStillRenderer(source: StillSource, width: number, height: number): StillRenderer {
  // Asked of a small context first: a picture larger than the browser draws loses its own, which then says nothing.
  const side = largestSide();
  if (side !== null && (width > side || height > side)) {
    throw new Error(`This browser draws pictures of at most ${side} pixels a side here, not ${width} × ${height}.`);
  }
  const sceneRenderer = source.createStillScene();
  let renderer: WebGLRenderer;
  try {
    renderer = createRenderer(sceneRenderer.scene.render, width, height);
  } catch (error) {
    sceneRenderer.dispose();
    throw error;
  }
  const dispose = () => {
    renderer.dispose();
    renderer.forceContextLoss();
    sceneRenderer.dispose();
  };
  // The browser draws no larger than its limits and says nothing: a smaller picture than asked is refused.
  const gl = renderer.getContext();
  if (gl.drawingBufferWidth !== width || gl.drawingBufferHeight !== height) {
    const drawn = `${gl.drawingBufferWidth} × ${gl.drawingBufferHeight}`;
    dispose();
    throw new Error(`This browser drew ${drawn} pixels here when asked for ${width} × ${height}: it has not the memory for more.`);
  }
  return {
    canvas: renderer.domElement,
    render: (frame, cameraId) => sceneRenderer.renderStill(renderer, frame, cameraId),
    dispose,
  };
}

/** A renderer of its own for stills, apart from any on screen, with the render settings' antialiasing and shadows. */
function createRenderer({ antialias, shadows }: RenderSettings, width: number, height: number): WebGLRenderer {
  const renderer = new WebGLRenderer({ antialias, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setSize(width, height, false);
  enableShadows(renderer, shadows);
  return renderer;
}

/** The longest side of a picture this browser draws (its largest renderbuffer and viewport), or null without WebGL 2. */
function largestSide(): number | null {
  const gl = document.createElement('canvas').getContext('webgl2');
  if (!gl) return null;
  const [maxWidth, maxHeight] = gl.getParameter(gl.MAX_VIEWPORT_DIMS) as Int32Array;
  const side = Math.min(gl.getParameter(gl.MAX_RENDERBUFFER_SIZE) as number, gl.getParameter(gl.MAX_TEXTURE_SIZE) as number, maxWidth!, maxHeight!);
  gl.getExtension('WEBGL_lose_context')?.loseContext();
  return side;
}

/** The canvas's picture as a PNG file. */
export async function canvasPng(canvas: HTMLCanvasElement): Promise<Uint8Array> {
  const blob = await new Promise<Blob>((resolve, reject) =>
    canvas.toBlob((b) => (b ? resolve(b) : reject(new Error('the frame could not be encoded'))), 'image/png'),
  );
  return new Uint8Array(await blob.arrayBuffer());
}

/**
 * Renders the frames start..end one after the other offscreen, with a still renderer of their own, and yields each
 * (always the same canvas, redrawn). Between frames the page breathes, so progress bars and cancel buttons stay
 * live. An aborted `signal` ends the run with an AbortError before the next frame; the renderer is released however
 * the run ends, and the editor is untouched afterwards.
 */
export async function* renderStills(source: StillSource, range: StillRange, signal?: AbortSignal): AsyncGenerator<Still, void, undefined> {
  const { start, end, width, height, cameraId } = range;
  const still = openStillRenderer(source, width, height);
  try {
    const total = end - start + 1;
    for (let frame = start; frame <= end; frame++) {
      if (signal?.aborted) throw new DOMException('Export cancelled', 'AbortError');
      still.render(frame, cameraId);
      yield { canvas: still.canvas, frame, done: frame - start + 1, total };
      await new Promise((resolve) => setTimeout(resolve, 0));
    }
  } finally {
    still.dispose();
  }
}
