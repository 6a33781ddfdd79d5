import { zipSync } from 'fflate';
import { framePatternName } from '../core/framePattern.js';
import { MAX_FRAME } from '../core/limits.js';
import type { Viewport } from '../viewport/Viewport.js';

export interface FrameExportOptions {
  start: number;
  end: number;
  width: number;
  height: number;
  /** A scene camera, or null for the current view. */
  cameraId: number | null;
  /** '#' runs become the zero-padded absolute frame number: "ball_####.png" → "ball_0012.png". */
  pattern: string;
}

/** At most this many frames in one export: they are kept in memory until the zip is made. */
export const MAX_EXPORT_FRAMES = 10_000;
/** The smallest picture. */
export const MIN_FRAME_SIZE = 16;

/** Why these options cannot be exported, in words for the dialog, or null when they can. */
export function frameExportProblem({ start, end, width, height }: FrameExportOptions): string | null {
  for (const [what, frame] of [['The first frame', start], ['The last frame', end]] as const) {
    if (!Number.isInteger(frame) || Math.abs(frame) > MAX_FRAME) return `${what} must be a whole number within ±${MAX_FRAME}.`;
  }
  if (end < start) return 'The last frame comes before the first.';
  if (end - start + 1 > MAX_EXPORT_FRAMES) return `That is ${end - start + 1} frames; one export takes at most ${MAX_EXPORT_FRAMES}.`;
  for (const [what, size] of [['Width', width], ['Height', height]] as const) {
    if (!Number.isInteger(size) || size < MIN_FRAME_SIZE) return `${what} must be a whole number of pixels, at least ${MIN_FRAME_SIZE}.`;
  }
  return null;
}

/**
 * The file name of a frame: the pattern's run of '#' (or printf %0Nd) becomes the frame number (see framePatternName);
 * a pattern with neither is the start of the name, the number and ".png" follow, as the field names PNG files.
 */
export function frameFileName(pattern: string, frame: number): string {
  return framePatternName(pattern, frame) ?? `${pattern}${frame}.png`;
}

/** Renders frames of the scene offscreen as PNG files, at one size: the editor's export and the command line's render. */
export interface FrameRenderer {
  /** The PNG of `frame` through a scene camera, or the current view when `cameraId` is null. */
  render(frame: number, cameraId: number | null): Promise<Uint8Array>;
  dispose(): void;
}

/**
 * A still renderer of `width` × `height` with the scene's render settings. Refuses a size the browser cannot draw:
 * it would draw a smaller picture than asked and say nothing.
 */
export function createFrameRenderer(viewport: Viewport, width: number, height: number): FrameRenderer {
  const renderer = viewport.createStillRenderer(width, height);
  const dispose = () => {
    renderer.dispose();
    renderer.forceContextLoss();
  };
  const gl = renderer.getContext();
  if (gl.drawingBufferWidth !== width || gl.drawingBufferHeight !== height) {
    const [maxWidth, maxHeight] = gl.getParameter(gl.MAX_VIEWPORT_DIMS) as Int32Array;
    dispose();
    throw new Error(
      `This browser draws pictures of at most ${Math.min(maxWidth!, gl.drawingBufferWidth)} × ${Math.min(maxHeight!, gl.drawingBufferHeight)} pixels here, not ${width} × ${height}.`,
    );
  }
  return {
    async render(frame, cameraId) {
      viewport.renderStill(renderer, frame, cameraId);
      const blob = await new Promise<Blob>((resolve, reject) =>
        renderer.domElement.toBlob((b) => (b ? resolve(b) : reject(new Error('the frame could not be encoded'))), 'image/png'),
      );
      return new Uint8Array(await blob.arrayBuffer());
    },
    dispose,
  };
}

/**
 * Renders each frame of the range offscreen to PNG and returns the files by name. Reports progress after each frame
 * and stops when `signal` aborts (the promise then rejects with an AbortError). The editor is untouched afterwards.
 */
export async function exportFrames(
  viewport: Viewport,
  options: FrameExportOptions,
  onProgress: (done: number, total: number) => void,
  signal: AbortSignal,
): Promise<Record<string, Uint8Array>> {
  const problem = frameExportProblem(options);
  if (problem) throw new Error(problem);
  const frames: number[] = [];
  for (let f = options.start; f <= options.end; f++) frames.push(f);
  const renderer = createFrameRenderer(viewport, options.width, options.height);
  const files: Record<string, Uint8Array> = {};
  try {
    for (let i = 0; i < frames.length; i++) {
      if (signal.aborted) throw new DOMException('Export cancelled', 'AbortError');
      files[frameFileName(options.pattern, frames[i]!)] = await renderer.render(frames[i]!, options.cameraId);
      onProgress(i + 1, frames.length);
      // Let the page breathe between frames, so the progress bar and the cancel button stay live.
      await new Promise((resolve) => setTimeout(resolve, 0));
    }
  } finally {
    renderer.dispose();
  }
  return files;
}

/** The frames as one .zip; PNGs are compressed already, so they are stored as they are. */
export function zipFrames(files: Record<string, Uint8Array>): Uint8Array {
  return zipSync(files, { level: 0 });
}
