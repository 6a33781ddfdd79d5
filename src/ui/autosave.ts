import type { History } from '../core/History.js';
import type { EditorSession } from '../editor/EditorSession.js';
import { sceneText } from './backgroundFiles.js';
import { STORES, transact } from './storage.js';

/** One autosave: the scene file at a moment, and whether it held changes not saved to a file. */
export interface AutosaveEntry {
  id?: number;
  time: number;
  fileName: string | null;
  text: string;
  /** True when the scene had changes that were not saved to a file: the work a crash would lose. */
  unsaved: boolean;
}

/** Autosaves kept (a ring: the oldest goes when a new one comes). */
export const AUTOSAVE_RING = 5;
/** A change is in IndexedDB this long after it at the latest (plus the write itself). */
export const AUTOSAVE_DELAY_MS = 1000;

/**
 * Writes the open scene to IndexedDB shortly after every change, and at once when the page is hidden or closed, so
 * a crashed tab or a killed browser loses at most the last second or two of work.
 */
export class Autosave {
  private timer: ReturnType<typeof setTimeout> | null = null;
  /** What the last autosave held; the file is the same while none of it changes. */
  private last: { history: History; revision: number; frame: number; unsaved: boolean; fileName: string | null } | null = null;
  private writing: Promise<void> = Promise.resolve();
  private readonly stop: () => void;

  constructor(private readonly session: EditorSession) {
    // Every edit is a command, so the history's revision says when the document changed; opening a file gives the
    // session a new history.
    let history = session.history;
    let revision = history.revision;
    const offSession = session.subscribe(() => {
      if (session.history === history && session.history.revision === revision) return;
      history = session.history;
      revision = history.revision;
      // Just saved to a file: record that at once, so a reload right after it offers no work to restore.
      if (!history.isModified) void this.saveNow();
      else this.schedule();
    });
    // Hidden or closed: write what is pending at once. Nothing pending, nothing written, so an autosave the user
    // declined to restore stays the newest until the next change.
    const flush = () => {
      if (document.visibilityState === 'hidden' && this.timer) void this.saveNow();
    };
    const onHide = () => {
      if (this.timer) void this.saveNow();
    };
    document.addEventListener('visibilitychange', flush);
    window.addEventListener('pagehide', onHide);
    this.stop = () => {
      offSession();
      document.removeEventListener('visibilitychange', flush);
      window.removeEventListener('pagehide', onHide);
    };
  }

  dispose(): void {
    this.stop();
    if (this.timer) clearTimeout(this.timer);
  }

  /** Writes now if the scene differs from the last autosave; resolves when IndexedDB has committed it. */
  saveNow(): Promise<void> {
    if (this.timer) clearTimeout(this.timer);
    this.timer = null;
    const { history, scene, fileName } = this.session;
    const state = { history, revision: history.revision, frame: scene.frameCurrent, unsaved: history.isModified, fileName };
    const last = this.last;
    if (last && (Object.keys(state) as (keyof typeof state)[]).every((k) => state[k] === last[k])) return this.writing;
    this.last = state;
    // Started now, so a small scene's text is made at once: on pagehide, there is no later.
    const text = sceneText(scene);
    this.writing = this.writing
      .then(async () => store({ time: Date.now(), fileName, text: await text, unsaved: state.unsaved }))
      .catch(() => {
        // Storage may be full or unavailable (private mode): autosave is a safety net, not a failure of the edit.
        this.last = null;
      });
    return this.writing;
  }

  private schedule(): void {
    if (this.timer) return;
    this.timer = setTimeout(() => void this.saveNow(), AUTOSAVE_DELAY_MS);
  }
}

async function store(entry: AutosaveEntry): Promise<void> {
  await transact(STORES.autosave, 'readwrite', (s) => s.add(entry));
  const keys = (await transact(STORES.autosave, 'readonly', (s) => s.getAllKeys())) as number[];
  for (const key of keys.slice(0, Math.max(0, keys.length - AUTOSAVE_RING))) {
    await transact(STORES.autosave, 'readwrite', (s) => s.delete(key));
  }
}

/** The autosaves, newest first. */
export async function autosaves(): Promise<AutosaveEntry[]> {
  try {
    const all = (await transact(STORES.autosave, 'readonly', (s) => s.getAll())) as AutosaveEntry[];
    return all.sort((a, b) => b.time - a.time || (b.id ?? 0) - (a.id ?? 0));
  } catch {
    return [];
  }
}

/** "12 seconds ago", "3 minutes ago", "2 hours ago", "4 days ago". */
export function age(time: number, now = Date.now()): string {
  const seconds = Math.max(0, Math.round((now - time) / 1000));
  const [value, unit] =
    seconds < 60 ? [seconds, 'second'] : seconds < 3600 ? [Math.round(seconds / 60), 'minute'] : seconds < 86400 ? [Math.round(seconds / 3600), 'hour'] : [Math.round(seconds / 86400), 'day'];
  return `${value} ${unit}${value === 1 ? '' : 's'} ago`;
}
