import { zipSync } from 'fflate';
import { framePatternName } from '../core/framePattern.js';
import { canvasPng, renderStills, type StillRange, type StillSource, stillRangeProblem } from './stills.js';

export interface FrameExportOptions extends StillRange {
  /** '#' runs become the zero-padded absolute frame number: "ball_####.png" → "ball_0012.png". */
  pattern: string;
}

/** At most this many frames in one export: they are kept in memory until the zip is made. */
export const MAX_EXPORT_FRAMES = 10_000;

/** Why these options cannot be exported, in words for the dialog, or null when they can. */
export function frameExportProblem(options: FrameExportOptions): string | null {
  const count = options.end - options.start + 1;
  return stillRangeProblem(options) ?? (count > MAX_EXPORT_FRAMES ? `That is ${count} frames; one export takes at most ${MAX_EXPORT_FRAMES}.` : null);
}

/**
 * The file name of a frame: the pattern's run of '#' (or printf %0Nd) becomes the frame number (see framePatternName);
 * a pattern with neither is the start of the name, the number and ".png" follow, as the field names PNG files.
 */
export function frameFileName(pattern: string, frame: number): string {
  return framePatternName(pattern, frame) ?? `${pattern}${frame}.png`;
}

/**
 * Renders each frame of the range offscreen to PNG and returns the files by name. Reports progress after each frame
 * and stops when `signal` aborts (the promise then rejects with an AbortError). The editor is untouched afterwards.
 */
export async function exportFrames(
  stills: StillSource,
  options: FrameExportOptions,
  onProgress: (done: number, total: number) => void,
  signal: AbortSignal,
): Promise<Record<string, Uint8Array>> {
  const problem = frameExportProblem(options);
  if (problem) throw new Error(problem);
  const files: Record<string, Uint8Array> = {};
  for await (const { canvas, frame, done, total } of renderStills(stills, options, signal)) {
    files[frameFileName(options.pattern, frame)] = await canvasPng(canvas);
    onProgress(done, total);
  }
  return files;
}

/** The frames as one .zip; PNGs are compressed already, so they are stored as they are. */
export function zipFrames(files: Record<string, Uint8Array>): Uint8Array {
  return zipSync(files, { level: 0 });
}
