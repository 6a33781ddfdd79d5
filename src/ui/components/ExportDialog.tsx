import { useRef, useState } from 'react';
import { renderCamera } from '../../core/RenderSettings.js';
import type { UiContext } from '../UiContext.js';
import { exportFrames, frameExportProblem, zipFrames } from '../exportFrames.js';
import { download } from '../FileService.js';
import { Dialog } from './Dialog.js';

interface DirectoryPicker {
  showDirectoryPicker?: (options: object) => Promise<FileSystemDirectoryHandle>;
}

/** Render → Export frames: range, size, camera, file names; progress with cancel; a .zip or a chosen folder. */
export function ExportDialog({ app, onClose }: { app: UiContext; onClose: () => void }) {
  const { session } = app;
  const cameras = session.scene.objects.filter((o) => o.type === 'Camera');
  const [start, setStart] = useState(session.viewRange.start);
  const [end, setEnd] = useState(session.viewRange.end);
  // The scene's render settings, which the command-line renderer uses too.
  const [width, setWidth] = useState(session.scene.render.width);
  const [height, setHeight] = useState(session.scene.render.height);
  const [camera, setCamera] = useState<string>(String(renderCamera(session.scene) ?? 'view'));
  const [pattern, setPattern] = useState(`${(session.fileName ?? 'scene').replace(/\.apg\.xml$|\.xml$/, '')}_####.png`);
  const [progress, setProgress] = useState<{ done: number; total: number } | null>(null);
  const [error, setError] = useState<string | null>(null);
  const abort = useRef<AbortController | null>(null);
  const canPickFolder = typeof (window as DirectoryPicker).showDirectoryPicker === 'function';

  const run = async (target: 'zip' | 'folder') => {
    if (!app.viewport) return;
    const problem = frameExportProblem({ start, end, width, height, pattern, cameraId: null });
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
      const options = { start, end, width, height, pattern, cameraId: camera === 'view' ? null : Number(camera) };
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

  const number = (label: string, value: number, set: (n: number) => void, min = -100000) => (
    <label className="row">
      <span>{label}</span>
      <input
        type="number"
        aria-label={label}
        value={Number.isNaN(value) ? '' : value}
        min={min}
        onChange={(e) => set(e.target.value.trim() === '' ? NaN : Number(e.target.value))}
      />
    </label>
  );

  return (
    <Dialog title="Export frames" onClose={() => abort.current?.abort() ?? onClose()}>
      {number('First frame', start, setStart)}
      {number('Last frame', end, setEnd)}
      {number('Width', width, setWidth, 16)}
      {number('Height', height, setHeight, 16)}
      <label className="row">
        <span>Camera</span>
        <select aria-label="Camera" value={camera} onChange={(e) => setCamera(e.target.value)}>
          {cameras.map((c) => (
            <option key={c.id} value={c.id}>
              {c.name}
            </option>
          ))}
          <option value="view">Current view</option>
        </select>
      </label>
      <label className="row">
        <span>File names</span>
        <input aria-label="File names" value={pattern} onChange={(e) => setPattern(e.target.value)} />
      </label>
      {progress && (
        <progress aria-label="Export progress" max={progress.total} value={progress.done}>
          {progress.done} / {progress.total}
        </progress>
      )}
      {error && <p role="alert">{error}</p>}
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
