import type { History } from '../core/History.js';
import type { EditorSession } from '../editor/EditorSession.js';
import { sceneFile } from './backgroundFiles.js';
import { STORES, transact } from './storage.js';

/** One autosave: the scene file at a moment, and whether it held changes not saved to a file. */
export interface AutosaveEntry {
  id?: number;
  /** The tab that wrote it (see tabId); autosaves from before tabs were told apart have none. */
  tab?: string;
  time: number;
  fileName: string | null;
  /**
   * The scene file. A Blob, which IndexedDB keeps apart and hands back as a reference: storing or listing autosaves
   * of a scene of 100 MB then copies nothing through the page.
   */
  file?: Blob;
  /** The scene file's text, as autosaves kept it before they kept a Blob. */
  text?: string;
  /** True when the scene had changes that were not saved to a file: the work a crash would lose. */
  unsaved: boolean;
}

/** Autosaves kept per tab (a ring: the oldest goes when a new one comes). */
export const AUTOSAVE_RING = 5;
/** Autosaves kept of all tabs together: beyond it the oldest go, but never a tab's newest. */
export const AUTOSAVE_LIMIT = 40;

/** Whether autosave works; when it does not, why, in words for the user. */
export type AutosaveStatus = { readonly working: true } | { readonly working: false; readonly reason: string };

const TAB_KEY = 'animation-playground-tab';
const LOCK_PREFIX = 'animation-playground-tab:';

/**
 * This tab's id: kept in sessionStorage, so a reload of the tab keeps it and a new tab gets a new one. A tab
 * duplicated by the browser copies sessionStorage; announceTab gives the copy an id of its own.
 */
export function tabId(): string {
  let id = sessionStorage.getItem(TAB_KEY);
  if (!id) {
    id = crypto.randomUUID();
    sessionStorage.setItem(TAB_KEY, id);
  }
  return id;
}

/**
 * Holds a Web Lock named after this tab for as long as the page lives, so that other tabs can tell its autosaves
 * from those of a tab that is gone. Resolves with the tab's id once the lock is held (a new id when another live tab
 * holds this one's: a duplicated tab). Without Web Locks every other tab looks gone, as before tabs were told apart.
 */
export async function announceTab(): Promise<string> {
  const locks = navigator.locks as LockManager | undefined;
  let id = tabId();
  if (!locks) return id;
  for (;;) {
    const held = await new Promise<boolean>((resolve) => {
      void locks.request(LOCK_PREFIX + id, { ifAvailable: true }, (lock) => {
        resolve(lock !== null);
        // Never released while the page lives: the browser releases it when the page goes.
        return lock ? new Promise<void>(() => {}) : undefined;
      });
    });
    if (held) return id;
    id = crypto.randomUUID();
    sessionStorage.setItem(TAB_KEY, id);
  }
}

/** The ids of the tabs whose page is alive now (they hold their lock), this one included. */
async function liveTabs(): Promise<Set<string>> {
  const locks = navigator.locks as LockManager | undefined;
  if (!locks) return new Set([tabId()]);
  const { held = [] } = await locks.query();
  return new Set(held.flatMap((l) => (l.name?.startsWith(LOCK_PREFIX) ? [l.name.slice(LOCK_PREFIX.length)] : [])));
}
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
  private statusState: AutosaveStatus = { working: true };
  private readonly statusListeners = new Set<(status: AutosaveStatus) => void>();
  /** Tabs whose work this one took over (restored or declined): their autosaves go with this tab's next one. */
  private adopted: string[] = [];
  /** Waiting for the next write to be stored (or to fail): settled(). */
  private readonly storedListeners = new Set<() => void>();

  constructor(
    private readonly session: EditorSession,
    private tab: string = tabId(),
  ) {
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

  /** Writes as this tab from now on (announceTab may have given a duplicated tab an id of its own). */
  useTab(tab: string): void {
    this.tab = tab;
  }

  get status(): AutosaveStatus {
    return this.statusState;
  }

  /** Hears when autosave stops working and when it works again. */
  subscribeStatus(listener: (status: AutosaveStatus) => void): () => void {
    this.statusListeners.add(listener);
    return () => this.statusListeners.delete(listener);
  }

  /**
   * Takes over the work of gone tabs that was offered for recovery: once this tab autosaves (after its next change),
   * their autosaves are deleted, so that what the user restored or declined is not offered again and again.
   */
  adopt(tabs: readonly string[]): void {
    this.adopted.push(...tabs.filter((t) => t !== this.tab));
  }

  /**
   * Resolves once the scene as it is now has been autosaved (or the write failed), without writing it sooner than
   * the delay would: for scripts and tests that must wait for the periodic autosave rather than for a time.
   */
  async settled(): Promise<void> {
    for (;;) {
      await this.writing;
      // Stored, or storage failing (said in the status): nothing more will come of waiting.
      if ((this.timer === null && this.isStored(this.state())) || !this.statusState.working) return;
      await new Promise<void>((resolve) => this.storedListeners.add(resolve));
    }
  }

  /** What an autosave records of the session now. */
  private state() {
    const { history, scene, fileName } = this.session;
    return { history, revision: history.revision, frame: scene.frameCurrent, unsaved: history.isModified, fileName };
  }

  /** Whether the last autosave started holds `state`. */
  private isStored(state: ReturnType<Autosave['state']>): boolean {
    const last = this.last;
    return last !== null && (Object.keys(state) as (keyof typeof state)[]).every((k) => state[k] === last[k]);
  }

  /** Writes now if the scene differs from the last autosave; resolves when IndexedDB has committed it. */
  saveNow(): Promise<void> {
    if (this.timer) clearTimeout(this.timer);
    this.timer = null;
    const { scene, fileName } = this.session;
    const state = this.state();
    if (this.isStored(state)) return this.writing;
    this.last = state;
    // Started now, so a small scene's file is made at once: on pagehide, there is no later. A large one is written
    // in the worker, the page copying its keys there a part at a time. A scene too large to write fails here, and
    // is reported below like any storage failure.
    const file = sceneFile(scene);
    file.catch(() => {});
    const adopted = this.adopted;
    this.writing = this.writing
      .then(async () => {
        await store({ tab: this.tab, time: Date.now(), fileName, file: await file, unsaved: state.unsaved }, adopted);
        this.adopted = this.adopted.filter((t) => !adopted.includes(t));
        this.setStatus({ working: true });
      })
      .catch((error: unknown) => {
        // Storage may be missing, refused or full: the edit stands, and the user hears that the net is gone.
        this.last = null;
        this.setStatus({ working: false, reason: storageProblem(error) });
      })
      .finally(() => {
        const waiting = [...this.storedListeners];
        this.storedListeners.clear();
        for (const resolve of waiting) resolve();
      });
    return this.writing;
  }

  private setStatus(status: AutosaveStatus): void {
    if (status.working === this.statusState.working) return;
    this.statusState = status;
    for (const listener of this.statusListeners) listener(status);
  }

  private schedule(): void {
    if (this.timer) return;
    this.timer = setTimeout(() => void this.saveNow(), AUTOSAVE_DELAY_MS);
  }
}

/** Why storage failed, in words for the user. */
function storageProblem(error: unknown): string {
  const name = (error as { name?: string } | null)?.name;
  if (typeof indexedDB === 'undefined' || name === 'ReferenceError') return 'this browser keeps no data for pages (no IndexedDB)';
  if (name === 'QuotaExceededError') return "the browser's storage for this site is full";
  if (name === 'SecurityError' || name === 'InvalidStateError') return 'the browser refuses to keep data for this page (private mode or site settings)';
  return `the browser could not store it (${name ?? String(error)})`;
}

/**
 * Adds an autosave, then trims: each tab keeps its newest AUTOSAVE_RING, all tabs together AUTOSAVE_LIMIT (the oldest
 * go first, never a tab's newest), and the autosaves of tabs this one took over go. When the storage is full, the
 * tab's own oldest autosaves make room, one at a time, never another tab's (which may be work to recover).
 */
async function store(entry: AutosaveEntry, adopted: readonly string[]): Promise<void> {
  for (;;) {
    try {
      await transact(STORES.autosave, 'readwrite', (s) => s.add(entry));
      break;
    } catch (error) {
      if ((error as { name?: string } | null)?.name !== 'QuotaExceededError') throw error;
      const own = (await autosaves()).filter((e) => e.tab === entry.tab);
      const oldest = own.at(-1);
      if (oldest === undefined) throw error;
      await transact(STORES.autosave, 'readwrite', (s) => s.delete(oldest.id!));
    }
  }
  const all = (await transact(STORES.autosave, 'readonly', (s) => s.getAll())) as AutosaveEntry[];
  const newestFirst = all.sort((a, b) => b.time - a.time || (b.id ?? 0) - (a.id ?? 0));
  const kept = new Map<string, number>();
  const doomed: number[] = [];
  let total = 0;
  for (const e of newestFirst) {
    const tab = e.tab ?? '';
    const count = kept.get(tab) ?? 0;
    const drop = adopted.includes(tab) || count >= AUTOSAVE_RING || (count > 0 && total >= AUTOSAVE_LIMIT);
    if (drop) doomed.push(e.id!);
    else {
      kept.set(tab, count + 1);
      total++;
    }
  }
  for (const key of doomed) await transact(STORES.autosave, 'readwrite', (s) => s.delete(key));
}

/** What a restarted editor offers back: unsaved work that no live tab owns. */
export interface Recoverable {
  /** For each gone tab whose newest autosave holds unsaved work, that autosave; newest first. */
  offers: AutosaveEntry[];
  /** The older autosaves of those tabs, newest first. */
  older: AutosaveEntry[];
}

/**
 * The work a crash, a killed browser or a closed tab left unsaved: tabs that are not alive now (this tab's earlier
 * page included, after a reload) whose newest autosave was unsaved. A live tab's work is its own to keep.
 */
export async function recoverable(tab: string): Promise<Recoverable> {
  const [entries, live] = await Promise.all([autosaves(), liveTabs()]);
  live.delete(tab);
  const newest = new Map<string, AutosaveEntry>();
  for (const e of entries) if (!newest.has(e.tab ?? '')) newest.set(e.tab ?? '', e);
  const offered = new Set([...newest].filter(([t, e]) => !live.has(t) && e.unsaved).map(([t]) => t));
  const offers = entries.filter((e) => newest.get(e.tab ?? '') === e && offered.has(e.tab ?? ''));
  const older = entries.filter((e) => offered.has(e.tab ?? '') && !offers.includes(e));
  return { offers, older };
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

/** The scene file an autosave holds, as text. */
export async function autosaveText(entry: AutosaveEntry): Promise<string> {
  return entry.file ? entry.file.text() : (entry.text ?? '');
}

/** "12 seconds ago", "3 minutes ago", "2 hours ago", "4 days ago". */
export function age(time: number, now = Date.now()): string {
  const seconds = Math.max(0, Math.round((now - time) / 1000));
  const [value, unit] =
    seconds < 60 ? [seconds, 'second'] : seconds < 3600 ? [Math.round(seconds / 60), 'minute'] : seconds < 86400 ? [Math.round(seconds / 3600), 'hour'] : [Math.round(seconds / 86400), 'day'];
  return `${value} ${unit}${value === 1 ? '' : 's'} ago`;
}
