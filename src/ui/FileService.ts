import { Scene } from '../core/Scene.js';
import { readScene } from '../io/readScene.js';
import { SceneFileError } from '../io/SceneFileError.js';
import { ExportCancelled, type Exporting, ReadCancelled, type ReadProgress, type Reading, exportGltfInBackground, readSceneFile, sceneFile } from './backgroundFiles.js';
import { type RecentFile, rememberFile } from './recentFiles.js';
import type { EditorSession } from '../editor/EditorSession.js';

const FILE_TYPES = [{ description: 'Animation Playground scene', accept: { 'application/xml': ['.apg.xml', '.xml'] } }];
const GLB_TYPES = [{ description: 'glTF binary', accept: { 'model/gltf-binary': ['.glb'] } }];

interface FilePickers {
  showOpenFilePicker?: (options: object) => Promise<FileSystemFileHandle[]>;
  showSaveFilePicker?: (options: object) => Promise<FileSystemFileHandle>;
}
/** The browser's File System Access pickers, where it has them. */
const pickers = (): FilePickers => window as unknown as FilePickers;

/**
 * Asks a file picker for a file. A cancel (the picker's AbortError) answers null and says nothing; any other failure
 * (a SecurityError, NotAllowedError: the browser refused the picker) is reported as `title`, and answers null.
 */
async function pick<T>(picker: () => Promise<T>, report: (title: string, message: string) => void, title: string): Promise<T | null> {
  try {
    return await picker();
  } catch (error) {
    if (!(error instanceof DOMException && error.name === 'AbortError')) report(title, describeError(error));
    return null;
  }
}

/** An error as a user reads it: a DOMException's name says what kind of failure it was. */
function describeError(error: unknown): string {
  if (error instanceof DOMException) return `${error.name}: ${error.message}`;
  return error instanceof Error ? error.message : String(error);
}

/**
 * New, open, save and save as: through the File System Access API where the browser has it, otherwise by upload
 * and download. A file that fails to load reports what and where, and the open scene stays as it was.
 */
/** A file being opened, for the progress bar. */
export interface Opening extends ReadProgress {
  readonly name: string;
}

/** A glTF file being exported, for the progress bar: its name and the fraction done. */
export interface ExportProgress {
  readonly name: string;
  readonly fraction: number;
}

export class FileService {
  private handle: FileSystemFileHandle | null = null;
  private reading: Reading | null = null;
  private openingState: Opening | null = null;
  private exporting: Exporting | null = null;
  private exportState: ExportProgress | null = null;
  /** Listeners to the files being opened and exported. */
  private readonly progressListeners = new Set<() => void>();

  constructor(private readonly session: EditorSession) {}

  /** Says an error on the session's notices, where the editor shows it. */
  private readonly report = (title: string, message: string): void => {
    this.session.notices.sayError(title, message);
  };

  /** Asks before throwing away unsaved changes. */
  confirmDiscard(): boolean {
    return !this.session.history.isModified || window.confirm('The scene has unsaved changes. Discard them?');
  }

  newScene(): void {
    if (!this.confirmDiscard()) return;
    this.handle = null;
    this.session.open(new Scene(), null);
  }

  async open(): Promise<void> {
    if (!this.confirmDiscard()) return;
    if (pickers().showOpenFilePicker) {
      const picked = await pick(() => pickers().showOpenFilePicker!({ types: FILE_TYPES }), this.report, 'Cannot open a file');
      const handle = picked?.[0];
      if (!handle) return;
      let file: File;
      try {
        file = await handle.getFile();
      } catch (error) {
        this.report(`${handle.name} could not be opened`, describeError(error));
        return;
      }
      await this.openFile(file, handle);
      return;
    }
    const input = document.createElement('input');
    input.type = 'file';
    input.accept = '.xml,.apg.xml';
    input.onchange = () => {
      const file = input.files?.[0];
      if (file) void this.openFile(file);
    };
    input.click();
  }

  async openRecent(recent: RecentFile): Promise<void> {
    if (!recent.handle) {
      this.report('Cannot reopen', `${recent.name} was not opened through a file picker; use File → Open….`);
      return;
    }
    if (!this.confirmDiscard()) return;
    const handle = recent.handle as FileSystemFileHandle & { requestPermission?: (o: object) => Promise<string> };
    let file: File;
    try {
      if (handle.requestPermission && (await handle.requestPermission({ mode: 'readwrite' })) !== 'granted') return;
      file = await handle.getFile();
    } catch (error) {
      // Deleted or moved since, or the permission could not be asked for: said, and the open scene stays.
      this.report(`${recent.name} could not be opened`, describeError(error));
      return;
    }
    await this.openFile(file, recent.handle);
  }

  /** The file being opened, or null. */
  get opening(): Opening | null {
    return this.openingState;
  }

  /** The glTF file being exported, or null. */
  get exportProgress(): ExportProgress | null {
    return this.exportState;
  }

  /** Hears when the file being opened or exported, or how far it has come, changes. */
  subscribeProgress(listener: () => void): () => void {
    this.progressListeners.add(listener);
    return () => this.progressListeners.delete(listener);
  }

  /**
   * Opens a dropped or picked file. It is read in a worker, with progress, while the open scene stays usable and
   * unchanged; the whole editor changes to the new scene only when it is complete. The current scene stays if the
   * file cannot be read or the reading is cancelled.
   */
  async openFile(file: File, handle?: FileSystemFileHandle): Promise<boolean> {
    const scene = await this.readInBackground(file, file.name);
    if (!scene) return false;
    this.session.open(scene, file.name);
    this.handle = handle ?? null;
    await rememberFile(file.name, handle);
    return true;
  }

  /**
   * Opens the scene file of an autosave, named as the file it came from (null for a scene never saved), read in a
   * worker as a file is; it is not a file on disk, so it is not remembered among the recent files.
   */
  async openAutosaved(file: Blob, name: string | null): Promise<boolean> {
    const scene = await this.readInBackground(file, name ?? 'The restored scene');
    if (!scene) return false;
    this.session.open(scene, name);
    this.handle = null;
    return true;
  }

  /** A scene file read in a worker with progress, or null when it could not be read (said) or was cancelled. */
  private async readInBackground(file: Blob, name: string): Promise<Scene | null> {
    this.cancelOpen();
    const reading = readSceneFile(file, (progress) => {
      if (this.reading === reading) this.setOpening({ name, ...progress });
    });
    this.reading = reading;
    this.setOpening({ name, phase: 'loading', fraction: 0 });
    try {
      return await reading.scene;
    } catch (error) {
      if (!(error instanceof ReadCancelled)) this.report(`${name} could not be opened`, (error as Error).message);
      return null;
    } finally {
      if (this.reading === reading) {
        this.reading = null;
        this.setOpening(null);
      }
    }
  }

  /** Stops opening a file; the open scene stays as it was. */
  cancelOpen(): void {
    this.reading?.cancel();
  }

  private setOpening(opening: Opening | null): void {
    this.openingState = opening;
    for (const listener of this.progressListeners) listener();
  }

  private setExportProgress(progress: ExportProgress | null): void {
    this.exportState = progress;
    for (const listener of this.progressListeners) listener();
  }

  /** Stops the glTF export under way; nothing is written. */
  cancelExport(): void {
    this.exporting?.cancel();
  }

  /** Reads scene text and makes it the open scene; reports the error and keeps the scene otherwise. */
  openText(text: string, name: string | null): boolean {
    let scene: Scene;
    try {
      scene = readScene(text);
    } catch (error) {
      const message = error instanceof SceneFileError ? error.message : String(error);
      this.report(`${name ?? 'The file'} could not be opened`, message);
      return false;
    }
    this.session.open(scene, name);
    return true;
  }

  async save(): Promise<void> {
    if (this.handle) {
      await this.write(this.handle);
      return;
    }
    await this.saveAs();
  }

  async saveAs(): Promise<void> {
    const suggested = this.session.fileName ?? 'scene.apg.xml';
    if (pickers().showSaveFilePicker) {
      const handle = await pick(() => pickers().showSaveFilePicker!({ suggestedName: suggested, types: FILE_TYPES }), this.report, 'Cannot save');
      if (!handle) return;
      if (await this.write(handle)) this.handle = handle;
      return;
    }
    const saving = this.startSave();
    download(await saving.file, suggested);
    saving.done(suggested);
  }

  /**
   * File → Export glTF Binary: the scene's range, hidden objects left out, cameras with the render settings'
   * aspect. Like Save, through the save picker where the browser has one (a cancel does nothing), otherwise as a
   * download. The export runs in a worker with progress and Cancel, while the editor stays usable; it exports the
   * scene as it was when asked. A failure is reported, and a failed or cancelled export leaves no file.
   */
  async exportGltf(): Promise<void> {
    const name = `${(this.session.fileName ?? 'scene').replace(/(\.apg)?\.xml$/i, '')}.glb`;
    let handle: FileSystemFileHandle | null = null;
    if (pickers().showSaveFilePicker) {
      handle = await pick(() => pickers().showSaveFilePicker!({ suggestedName: name, types: GLB_TYPES }), this.report, 'Cannot export');
      if (!handle) return;
    }
    this.cancelExport();
    const exporting = exportGltfInBackground(this.session.scene, name.slice(0, -4), (fraction) => {
      if (this.exporting === exporting) this.setExportProgress({ name, fraction });
    });
    this.exporting = exporting;
    this.setExportProgress({ name, fraction: 0 });
    let file: Blob;
    try {
      file = new Blob([(await exporting.bytes) as Uint8Array<ArrayBuffer>], { type: 'model/gltf-binary' });
    } catch (error) {
      if (!(error instanceof ExportCancelled)) this.report('Export failed', error instanceof Error ? error.message : String(error));
      return;
    } finally {
      if (this.exporting === exporting) {
        this.exporting = null;
        this.setExportProgress(null);
      }
    }
    if (!handle) {
      download(file, name);
      return;
    }
    let writable: FileSystemWritableFileStream;
    try {
      writable = await handle.createWritable();
    } catch (error) {
      this.report('Export failed', describeError(error));
      return;
    }
    try {
      await writable.write(file);
      await writable.close();
    } catch (error) {
      await writable.abort();
      this.report('Export failed', String(error));
    }
  }

  /** Writes the scene into a picked file; false, with the failure reported, when it could not. */
  private async write(handle: FileSystemFileHandle): Promise<boolean> {
    const saving = this.startSave();
    // The writable stream replaces the file only when it closes: a failed save never leaves half a file.
    let writable: FileSystemWritableFileStream;
    try {
      writable = await handle.createWritable();
    } catch (error) {
      // Permission to write refused, or the file gone.
      this.report('Saving failed', describeError(error));
      return false;
    }
    try {
      await writable.write(await saving.file);
      await writable.close();
    } catch (error) {
      await writable.abort();
      this.report('Saving failed', String(error));
      return false;
    }
    saving.done(handle.name);
    await rememberFile(handle.name, handle);
    return true;
  }

  /**
   * Saves the scene as it is now: a large one is written in a worker while the editor goes on. When the file is
   * written, the state it holds is marked saved, not later edits, and not another document opened meanwhile.
   */
  private startSave(): { file: Promise<Blob>; done: (name: string) => void } {
    const { history, scene } = this.session;
    const point = history.savePoint();
    return {
      file: sceneFile(scene),
      done: (name) => {
        if (this.session.history !== history) return;
        this.session.setFileName(name);
        history.markSaved(point);
      },
    };
  }
}

export function download(blob: Blob, name: string): void {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}
