import { Scene } from '../core/Scene.js';
import { readScene } from '../io/readScene.js';
import { SceneFileError } from '../io/SceneFileError.js';
import { writeSceneChunks } from '../io/writeScene.js';
import { type RecentFile, rememberFile } from './recentFiles.js';
import type { EditorSession } from '../editor/EditorSession.js';

const FILE_TYPES = [{ description: 'Animation Playground scene', accept: { 'application/xml': ['.apg.xml', '.xml'] } }];

interface FilePickers {
  showOpenFilePicker?: (options: object) => Promise<FileSystemFileHandle[]>;
  showSaveFilePicker?: (options: object) => Promise<FileSystemFileHandle>;
}
/** The browser's File System Access pickers, where it has them. */
const pickers = (): FilePickers => window as unknown as FilePickers;

/**
 * New, open, save and save as: through the File System Access API where the browser has it, otherwise by upload
 * and download. A file that fails to load reports what and where, and the open scene stays as it was.
 */
export class FileService {
  private handle: FileSystemFileHandle | null = null;

  constructor(
    private readonly session: EditorSession,
    private readonly report: (title: string, message: string) => void,
  ) {}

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
      let handle: FileSystemFileHandle;
      try {
        [handle] = (await pickers().showOpenFilePicker!({ types: FILE_TYPES })) as [FileSystemFileHandle];
      } catch {
        return; // cancelled
      }
      await this.openFile(await handle.getFile(), handle);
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
    if (handle.requestPermission && (await handle.requestPermission({ mode: 'readwrite' })) !== 'granted') return;
    await this.openFile(await handle.getFile(), recent.handle);
  }

  /** Opens a dropped or picked file; the current scene stays if it cannot be read. */
  async openFile(file: File, handle?: FileSystemFileHandle): Promise<boolean> {
    const ok = this.openText(await file.text(), file.name);
    if (ok) {
      this.handle = handle ?? null;
      await rememberFile(file.name, handle);
    }
    return ok;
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
      let handle: FileSystemFileHandle;
      try {
        handle = await pickers().showSaveFilePicker!({ suggestedName: suggested, types: FILE_TYPES });
      } catch {
        return;
      }
      await this.write(handle);
      this.handle = handle;
      return;
    }
    download(sceneBlob(this.session), suggested);
    this.saved(suggested);
  }

  private async write(handle: FileSystemFileHandle): Promise<void> {
    // The writable stream replaces the file only when it closes: a failed save never leaves half a file.
    const writable = await handle.createWritable();
    try {
      await writable.write(sceneBlob(this.session));
      await writable.close();
    } catch (error) {
      await writable.abort();
      this.report('Saving failed', String(error));
      return;
    }
    this.saved(handle.name);
    await rememberFile(handle.name, handle);
  }

  private saved(name: string): void {
    this.session.setFileName(name);
    this.session.history.markSaved();
  }
}

/** The file as a Blob built from the writer's chunks: the browser encodes them, no whole-file string is made. */
function sceneBlob(session: EditorSession): Blob {
  const chunks: string[] = [];
  writeSceneChunks(session.scene, (chunk) => chunks.push(chunk));
  return new Blob(chunks, { type: 'application/xml' });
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
