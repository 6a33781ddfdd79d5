import { useRef, useState } from 'react';
import type { QualityLevel } from 'mediabunny';
import type { UiContext } from '../UiContext.js';
import { download } from '../FileService.js';
import { VIDEO_FORMATS, type VideoCodecChoice, VideoEncoderMissing, canEncode, checkVideoExport, exportVideo } from '../exportVideo.js';
import { Dialog } from './Dialog.js';
import { ExportProgress } from './ExportProgress.js';
import { StillRangeFields, type StillRangeSettings, initialStillRange, stillRange } from './StillRangeFields.js';

interface SavePicker {
  showSaveFilePicker?: (options: object) => Promise<FileSystemFileHandle>;
}
/** Chromium can delete a file it let the page create (not yet in TypeScript's DOM types). */
type RemovableFile = FileSystemFileHandle & { remove?: () => Promise<void> };

const QUALITIES: [QualityLevel, string][] = [
  ['low', 'Low'],
  ['medium', 'Medium'],
  ['high', 'High'],
  ['very-high', 'Very high'],
];

/** What to say when the browser has no encoder for the chosen codec, and whether the other codec would do. */
interface NoEncoder {
  message: string;
  other: VideoCodecChoice | null;
}

/**
 * Render → Export video: range, size, camera, format, quality and file name; progress with cancel. Through the save
 * picker where the browser has one (written as it is encoded), otherwise kept in memory and downloaded. When the
 * browser cannot encode the format it says so and offers the other format or PNG frames.
 */
export function ExportVideoDialog({
  app,
  onClose,
  onExportFrames,
}: {
  app: UiContext;
  onClose: () => void;
  /** Closes this dialog and opens Export frames with these settings. */
  onExportFrames: (range: StillRangeSettings) => void;
}) {
  const { session } = app;
  const fps = session.scene.time.framesPerSecond;
  const baseName = (session.fileName ?? 'scene').replace(/(\.apg)?\.xml$/i, '');
  const [range, setRange] = useState(() => initialStillRange(session));
  const [codec, setCodec] = useState<VideoCodecChoice>('avc');
  const [quality, setQuality] = useState<QualityLevel>('high');
  const [fileName, setFileName] = useState(baseName + VIDEO_FORMATS.avc.extension);
  const [progress, setProgress] = useState<{ done: number; total: number } | null>(null);
  const [error, setError] = useState<string | null>(null);
  const [noEncoder, setNoEncoder] = useState<NoEncoder | null>(null);
  const abort = useRef<AbortController | null>(null);
  const picker = (window as SavePicker).showSaveFilePicker;

  const chooseCodec = (next: VideoCodecChoice) => {
    const { extension } = VIDEO_FORMATS[codec];
    if (fileName.endsWith(extension)) setFileName(fileName.slice(0, -extension.length) + VIDEO_FORMATS[next].extension);
    setCodec(next);
    setNoEncoder(null);
    setError(null);
  };

  const refuse = async (error: unknown, options: Parameters<typeof canEncode>[0]) => {
    if (error instanceof VideoEncoderMissing) {
      const other: VideoCodecChoice = options.codec === 'avc' ? 'vp9' : 'avc';
      setNoEncoder({ message: error.message, other: (await canEncode({ ...options, codec: other })) ? other : null });
    } else {
      setError((error as Error).message);
    }
  };

  const run = async () => {
    if (!app.viewport) return;
    setError(null);
    setNoEncoder(null);
    const options = { ...stillRange(range), fps, codec, quality };
    const format = VIDEO_FORMATS[codec];
    const name = fileName.endsWith(format.extension) ? fileName : fileName + format.extension;
    try {
      await checkVideoExport(options);
    } catch (e) {
      await refuse(e, options);
      return;
    }
    let handle: RemovableFile | null = null;
    if (picker) {
      try {
        handle = await picker({ suggestedName: name, types: [{ description: format.label, accept: { [format.mimeType]: [format.extension] } }] });
      } catch {
        return; // no file chosen
      }
    }
    abort.current = new AbortController();
    setProgress({ done: 0, total: range.end - range.start + 1 });
    const job = { ...options, onProgress: (done: number, total: number) => setProgress({ done, total }), signal: abort.current.signal };
    try {
      if (handle) {
        // The picker creates the file it is given: one that was new goes again when no video comes into it.
        const fresh = (await handle.getFile()).size === 0;
        const writable = await handle.createWritable();
        try {
          await exportVideo(app.viewport, { ...job, target: writable });
        } catch (e) {
          if (fresh) await handle.remove?.().catch(() => {});
          throw e;
        }
      } else {
        download(await exportVideo(app.viewport, { ...job, target: 'memory' }), name);
      }
      onClose();
    } catch (e) {
      if ((e as DOMException).name !== 'AbortError') await refuse(e, options);
      setProgress(null);
    }
  };

  return (
    <Dialog title="Export video" onClose={() => abort.current?.abort() ?? onClose()}>
      <StillRangeFields session={session} value={range} onChange={setRange} />
      <label className="row">
        <span>Format</span>
        <select aria-label="Format" value={codec} onChange={(e) => chooseCodec(e.target.value as VideoCodecChoice)}>
          {Object.entries(VIDEO_FORMATS).map(([id, { label }]) => (
            <option key={id} value={id}>
              {label}
            </option>
          ))}
        </select>
      </label>
      <label className="row">
        <span>Quality</span>
        <select aria-label="Quality" value={quality} onChange={(e) => setQuality(e.target.value as QualityLevel)}>
          {QUALITIES.map(([id, label]) => (
            <option key={id} value={id}>
              {label}
            </option>
          ))}
        </select>
      </label>
      <div className="row">
        <span>Frame rate</span>
        <span aria-label="Frame rate">{fps} fps, the scene’s</span>
      </div>
      <label className="row">
        <span>File name</span>
        <input aria-label="File name" value={fileName} onChange={(e) => setFileName(e.target.value)} />
      </label>
      <ExportProgress progress={progress} error={error} />
      {noEncoder && (
        <div role="alert">
          <p>{noEncoder.message}</p>
          <div className="buttons">
            {noEncoder.other && (
              <button type="button" onClick={() => chooseCodec(noEncoder.other!)}>
                Use {VIDEO_FORMATS[noEncoder.other].label}
              </button>
            )}
            <button type="button" onClick={() => onExportFrames(range)}>
              Export PNG frames…
            </button>
          </div>
        </div>
      )}
      <div className="buttons">
        {progress ? (
          <button type="button" onClick={() => abort.current?.abort()}>
            Cancel
          </button>
        ) : (
          <>
            <button type="button" disabled={range.end < range.start} onClick={() => void run()}>
              {picker ? 'Export…' : 'Export'}
            </button>
            <button type="button" onClick={onClose}>
              Close
            </button>
          </>
        )}
      </div>
    </Dialog>
  );
}
