import { useRef, useState } from 'react';
import type { UiContext } from '../UiContext.js';
import { exportFrames, frameExportProblem, zipFrames } from '../exportFrames.js';
import { download } from '../FileService.js';
import { Dialog } from './Dialog.js';
import { ExportProgress } from './ExportProgress.js';
import { StillRangeFields, type StillRangeSettings, initialStillRange, stillRange } from './StillRangeFields.js';

interface DirectoryPicker {
  showDirectoryPicker?: (options: object) => Promise<FileSystemDirectoryHandle>;
}

/** Render → Export frames: range, size, camera, file names; progress with cancel; a .zip or a chosen folder. */
export function ExportDialog({ app, onClose, initial }: { app: UiContext; onClose: () => void; initial?: StillRangeSettings }) {
  const { session } = app;
  const [range, setRange] = useState(() => initial ?? initialStillRange(session));
  const { start, end } = range;
  const [pattern, setPattern] = useState(`${(session.fileName ?? 'scene').replace(/\.apg\.xml$|\.xml$/, '')}_####.png`);
  const [progress, setProgress] = useState<{ done: number; total: number } | null>(null);
  const [error, setError] = useState<string | null>(null);
  const abort = useRef<AbortController | null>(null);
  const canPickFolder = typeof (window as DirectoryPicker).showDirectoryPicker === 'function';

  const run = async (target: 'zip' | 'folder') => {
    if (!app.viewport) return;
    const options = { ...stillRange(range), pattern };
    const problem = frameExportProblem(options);
    setError(problem);
    if (problem) return;
    let folder: FileSystemDirectoryHandle | null = null;
    if (target === 'folder') {
      try {
        folder = await (window as DirectoryPicker).showDirectoryPicker!({ mode: 'readwrite' });
      } catch {
        return;
      }
    }
    abort.current = new AbortController();
    setProgress({ done: 0, total: end - start + 1 });
    try {
      const files = await exportFrames(app.viewport, options, (done, total) => setProgress({ done, total }), abort.current.signal);
      if (folder) {
        for (const [name, bytes] of Object.entries(files)) {
          const writable = await (await folder.getFileHandle(name, { create: true })).createWritable();
          await writable.write(bytes as BufferSource);
          await writable.close();
        }
      } else {
        download(new Blob([zipFrames(files) as BlobPart], { type: 'application/zip' }), pattern.replace(/_?(#+|%(0\d{1,2})?d).*$/, '') + '.zip');
      }
      onClose();
    } catch (e) {
      if ((e as DOMException).name !== 'AbortError') setError(String((e as Error).message));
      setProgress(null);
    }
  };

  return (
    <Dialog title="Export frames" onClose={() => abort.current?.abort() ?? onClose()}>
      <StillRangeFields session={session} value={range} onChange={setRange} />
      <label className="row">
        <span>File names</span>
        <input aria-label="File names" value={pattern} onChange={(e) => setPattern(e.target.value)} />
      </label>
      <ExportProgress progress={progress} error={error} />
      <div className="buttons">
        {progress ? (
          <button type="button" onClick={() => abort.current?.abort()}>
            Cancel
          </button>
        ) : (
          <>
            <button type="button" disabled={end < start} onClick={() => void run('zip')}>
              Export .zip
            </button>
            {canPickFolder && (
              <button type="button" disabled={end < start} onClick={() => void run('folder')}>
                Export to folder…
              </button>
            )}
            <button type="button" onClick={onClose}>
              Close
            </button>
          </>
        )}
      </div>
    </Dialog>
  );
}
