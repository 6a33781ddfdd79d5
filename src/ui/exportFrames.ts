import { zipSync } from 'fflate';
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

/** The file name of a frame: the pattern's run of '#' replaced by the frame number, padded to the run's length. */
export function frameFileName(pattern: string, frame: number): string {
  const match = /#+/.exec(pattern);
  const digits = String(Math.abs(Math.round(frame)));
  if (!match) return `${pattern}${digits}.png`;
  const number = (frame < 0 ? '-' : '') + digits.padStart(match[0].length, '0');
  return pattern.slice(0, match.index) + number + pattern.slice(match.index + match[0].length);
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
  const frames: number[] = [];
  for (let f = options.start; f <= options.end; f++) frames.push(f);
  const renderer = viewport.createStillRenderer(options.width, options.height);
  const files: Record<string, Uint8Array> = {};
  try {
    for (let i = 0; i < frames.length; i++) {
      if (signal.aborted) throw new DOMException('Export cancelled', 'AbortError');
      viewport.renderStill(renderer, frames[i]!, options.cameraId);
      const blob = await new Promise<Blob>((resolve, reject) =>
        renderer.domElement.toBlob((b) => (b ? resolve(b) : reject(new Error('the frame could not be encoded'))), 'image/png'),
      );
      files[frameFileName(options.pattern, frames[i]!)] = new Uint8Array(await blob.arrayBuffer());
      onProgress(i + 1, frames.length);
      // Let the page breathe between frames, so the progress bar and the cancel button stay live.
      await new Promise((resolve) => setTimeout(resolve, 0));
    }
  } finally {
    renderer.dispose();
    renderer.forceContextLoss();
  }
  return files;
}

/** The frames as one .zip; PNGs are compressed already, so they are stored as they are. */
export function zipFrames(files: Record<string, Uint8Array>): Uint8Array {
  return zipSync(files, { level: 0 });
}
