import { STORES, transact } from './storage.js';

/**
 * The last opened or saved files, kept in IndexedDB: their names and, where the browser has the File System Access
 * API, their handles, so a recent file opens again without a picker.
 */
export interface RecentFile {
  name: string;
  handle?: FileSystemFileHandle;
  time: number;
}

const KEEP = 6;

export async function recentFiles(): Promise<RecentFile[]> {
  try {
    return ((await transact(STORES.recent, 'readonly', (s) => s.get('list'))) as RecentFile[] | undefined) ?? [];
  } catch {
    return [];
  }
}

export async function rememberFile(name: string, handle?: FileSystemFileHandle): Promise<void> {
  try {
    const list = (await recentFiles()).filter((f) => f.name !== name);
    list.unshift({ name, handle, time: Date.now() });
    await transact(STORES.recent, 'readwrite', (s) => s.put(list.slice(0, KEEP), 'list'));
  } catch {
    // A browser without storage (private mode) simply has no recent files.
  }
}
