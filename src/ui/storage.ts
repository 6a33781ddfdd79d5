/**
 * The editor's IndexedDB database: recent files and autosaves. Kept by the browser with the profile, so it survives
 * a crashed tab or a killed browser.
 */
const NAME = 'animation-playground';
const VERSION = 2;
export const STORES = { recent: 'recent', autosave: 'autosave' } as const;

let opening: Promise<IDBDatabase> | null = null;

export function database(): Promise<IDBDatabase> {
  opening ??= new Promise<IDBDatabase>((resolve, reject) => {
    const request = indexedDB.open(NAME, VERSION);
    request.onupgradeneeded = () => {
      const db = request.result;
      if (!db.objectStoreNames.contains(STORES.recent)) db.createObjectStore(STORES.recent);
      if (!db.objectStoreNames.contains(STORES.autosave)) db.createObjectStore(STORES.autosave, { keyPath: 'id', autoIncrement: true });
    };
    request.onsuccess = () => resolve(request.result);
    request.onerror = () => reject(request.error);
  }).catch((error: unknown) => {
    // Not kept: storage refused now may be granted later, and autosave tries again with the next change.
    opening = null;
    throw error;
  });
  return opening;
}

/** Runs one request in its own transaction and resolves when the transaction has committed. */
export async function transact<T>(store: string, mode: IDBTransactionMode, work: (store: IDBObjectStore) => IDBRequest<T>): Promise<T> {
  const db = await database();
  return new Promise((resolve, reject) => {
    const transaction = db.transaction(store, mode);
    const request = work(transaction.objectStore(store));
    transaction.oncomplete = () => resolve(request.result);
    transaction.onerror = () => reject(transaction.error);
    transaction.onabort = () => reject(transaction.error);
  });
}
