import { MAX_VIDEO_FPS } from '../core/RenderSettings.js';
import {
  BufferTarget,
  CanvasSource,
  Mp4OutputFormat,
  Output,
  Quality,
  type QualityLevel,
  StreamTarget,
  type StreamTargetChunk,
  WebMOutputFormat,
  canEncodeVideo,
} from 'mediabunny';
import { renderStills, type StillRange, type StillSource, stillRangeProblem } from './stills.js';

/** The videos the editor writes: H.264 in MP4, VP9 in WebM. */
export const VIDEO_FORMATS = {
  avc: { label: 'MP4 (H.264)', codecName: 'H.264', extension: '.mp4', mimeType: 'video/mp4' },
  vp9: { label: 'WebM (VP9)', codecName: 'VP9', extension: '.webm', mimeType: 'video/webm' },
} as const;
export type VideoCodecChoice = keyof typeof VIDEO_FORMATS;

export const QUALITY_LEVELS: readonly QualityLevel[] = ['very-low', 'low', 'medium', 'high', 'very-high'];

export interface VideoExportOptions extends StillRange {
  /** Frames per second of the video: the scene's. Frame `start` is at 0 s, each lasts 1/fps. */
  fps: number;
  codec: VideoCodecChoice;
  /** mediabunny's quality level, from which it picks a bitrate for the size and rate, or a bitrate in bits per second. */
  quality: QualityLevel | number;
}

/**
 * Where the video goes. 'memory': it is kept and returned as a Blob (for a download). A WritableStream: the file is
 * written into it as mediabunny's StreamTarget writes, chunks `{ type: 'write', data: Uint8Array, position }` that
 * put `data` at byte `position` of the file. Positions may go back (the MP4 index and the WebM sizes are filled in
 * at the end), so the receiver writes each chunk where it says, as a File System Access writable does. The stream
 * is closed when the video is complete and aborted when it is cancelled or fails, so the receiver keeps the file
 * only after a close. A page script sends the chunks elsewhere the same way, for instance to Node:
 *
 *   // sendToNode: a function the page was given (Playwright's page.exposeFunction) that writes the bytes at the
 *   // position of the file, fs.write(fd, bytes, 0, bytes.length, position); its promise is the backpressure.
 *   const target = new WritableStream({ write: ({ data, position }) => sendToNode(position, Array.from(data)) });
 *   await playground.exportVideo({ start: 0, end: 47, width: 640, height: 360, cameraId: null, fps: 24,
 *     codec: 'avc', quality: 'high', target });
 */
export type VideoTarget = 'memory' | WritableStream<StreamTargetChunk>;

export interface VideoExportRun<T extends VideoTarget> extends VideoExportOptions {
  target: T;
  /** Called after each frame is encoded. */
  onProgress?: (done: number, total: number) => void;
  /** Aborting cancels the export: the output is cancelled, a stream target aborted, nothing returned. */
  signal?: AbortSignal;
}

/** The browser has no encoder for the codec (at the size, or at all): the dialog offers the other codec or PNG frames. */
export class VideoEncoderMissing extends Error {
  constructor(
    readonly codec: VideoCodecChoice,
    /** The size it cannot encode, when it can encode smaller pictures; null when it cannot encode the codec at all. */
    size: { width: number; height: number } | null,
  ) {
    super(
      `This browser cannot encode ${VIDEO_FORMATS[codec].codecName}${size ? ` at ${size.width} × ${size.height}` : ''} here.` +
        // WebCodecs exists only on secure pages.
        (globalThis.isSecureContext === false ? ' Video is encoded only on a secure page (https:// or localhost).' : ''),
    );
    this.name = 'VideoEncoderMissing';
  }
}

/** Why these options cannot be exported as a video, in words for the dialog, or null when they can. */
export function videoExportProblem(options: VideoExportOptions): string | null {
  const problem = stillRangeProblem(options);
  if (problem) return problem;
  const { width, height, fps, codec, quality } = options;
  if (!(codec in VIDEO_FORMATS)) return `The codec must be one of ${Object.keys(VIDEO_FORMATS).join(', ')}.`;
  if (!(Number.isFinite(fps) && fps > 0 && fps <= MAX_VIDEO_FPS)) return `The frame rate of a video must be above 0 and at most ${MAX_VIDEO_FPS} frames a second, not ${fps}.`;
  if (typeof quality === 'number' ? !(Number.isInteger(quality) && quality > 0) : !QUALITY_LEVELS.includes(quality)) {
    return `The quality must be one of ${QUALITY_LEVELS.join(', ')} or a bitrate in bits per second.`;
  }
  if (codec === 'avc' && (width % 2 !== 0 || height % 2 !== 0)) {
    const even = (n: number) => n + (n % 2);
    return `H.264 needs an even width and height, not ${width} × ${height}: try ${even(width)} × ${even(height)}, or WebM (VP9).`;
  }
  return null;
}

/** Whether this browser can encode the codec at the size, rate and quality. */
export async function canEncode(options: Pick<VideoExportOptions, 'codec' | 'width' | 'height' | 'fps' | 'quality'>): Promise<boolean> {
  const { codec, width, height, fps, quality } = options;
  return canEncodeVideo(codec, { width, height, frameRate: fps, quality: new Quality(quality) });
}

/**
 * Refuses options that cannot be exported (an Error with the reason) and a codec the browser cannot encode at that
 * size (VideoEncoderMissing); resolves when the export can start. Ask before a file is picked.
 */
export async function checkVideoExport(options: VideoExportOptions): Promise<void> {
  const problem = videoExportProblem(options);
  if (problem) throw new Error(problem);
  if (await canEncode(options)) return;
  const smaller = await canEncode({ ...options, width: 320, height: 240 });
  throw new VideoEncoderMissing(options.codec, smaller ? options : null);
}

/**
 * Renders frames start..end offscreen from `stills` and encodes them into a video (WebCodecs, through
 * mediabunny): into memory, resolving with the file as a Blob, or into a stream (see VideoTarget). Rejects with
 * VideoEncoderMissing when the browser has no encoder for the codec, with an Error for options it cannot export,
 * with an AbortError when `signal` aborts; then nothing is returned and a stream target is aborted.
 */
export async function exportVideo(stills: StillSource, run: VideoExportRun<'memory'>): Promise<Blob>;
export async function exportVideo(stills: StillSource, run: VideoExportRun<WritableStream<StreamTargetChunk>>): Promise<void>;
export async function exportVideo(stills: StillSource, run: VideoExportRun<VideoTarget>): Promise<Blob | void> {
  const { target, onProgress, signal, fps, codec, quality } = run;
  // mediabunny closes its stream when cancelled too, which would keep half a file: it writes into a stream of its
  // own that passes the chunks on, and the caller's is closed only once the video is complete, aborted otherwise.
  const sink = target === 'memory' ? null : target.getWriter();
  try {
    await checkVideoExport(run);
    const output = new Output({
      format: codec === 'avc' ? new Mp4OutputFormat() : new WebMOutputFormat(),
      target: sink ? new StreamTarget(new WritableStream<StreamTargetChunk>({ write: (chunk) => sink.write(chunk) })) : new BufferTarget(),
    });
    try {
      let source: CanvasSource | null = null;
      for await (const { canvas, done, total } of renderStills(stills, run, signal)) {
        if (!source) {
          source = new CanvasSource(canvas, { codec, quality: new Quality(quality) });
          output.addVideoTrack(source, { frameRate: fps });
          await output.start();
        }
        await source.add((done - 1) / fps, 1 / fps);
        onProgress?.(done, total);
      }
      if (signal?.aborted) throw new DOMException('Export cancelled', 'AbortError');
      await output.finalize();
    } catch (error) {
      await output.cancel();
      throw error;
    }
    if (!sink) return new Blob([(output.target as BufferTarget).buffer!], { type: VIDEO_FORMATS[codec].mimeType });
    await sink.close();
  } catch (error) {
    await sink?.abort(error).catch(() => {});
    throw error;
  }
}
