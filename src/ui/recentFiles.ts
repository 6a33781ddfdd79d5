/**
 * The last opened or saved files, kept in IndexedDB: their names and, where the browser has the File System Access
 * API, their handles, so a recent file opens again without a picker.
 */
export interface RecentFile {
  name: string;
  handle?: FileSystemFileHandle;
  time: number;
}

const DB = 'animation-playground';
const STORE = 'recent';
const KEEP = 6;

function database(): Promise<IDBDatabase> {
  return new Promise((resolve, reject) => {
    const request = indexedDB.open(DB, 1);
    request.onupgradeneeded = () => request.result.createObjectStore(STORE);
    request.onsuccess = () => resolve(request.result);
    request.onerror = () => reject(request.error);
  });
}

async function transact<T>(mode: IDBTransactionMode, work: (store: IDBObjectStore) => IDBRequest<T>): Promise<T> {
  const db = await database();
  return new Promise((resolve, reject) => {
    const request = work(db.transaction(STORE, mode).objectStore(STORE));
    request.onsuccess = () => resolve(request.result);
    request.onerror = () => reject(request.error);
  });
}

export async function recentFiles(): Promise<RecentFile[]> {
  try {
    return ((await transact('readonly', (s) => s.get('list'))) as RecentFile[] | undefined) ?? [];
  } catch {
    return [];
  }
}

export async function rememberFile(name: string, handle?: FileSystemFileHandle): Promise<void> {
  try {
    const list = (await recentFiles()).filter((f) => f.name !== name);
    list.unshift({ name, handle, time: Date.now() });
    await transact('readwrite', (s) => s.put(list.slice(0, KEEP), 'list'));
  } catch {
    // A browser without storage (private mode) simply has no recent files.
  }
}
