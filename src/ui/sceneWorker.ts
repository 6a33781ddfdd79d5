import { DEFAULT_MAX_BYTES } from '../io/fileFormat.js';
import { readSceneBytes } from '../io/readScene.js';
import { SceneFileError } from '../io/SceneFileError.js';
import { type SceneAssembly, type TransferredScene, transferableScene } from '../io/sceneTransfer.js';
import { writeSceneChunks } from '../io/writeScene.js';
import { type SceneMessage, receiveSceneMessage } from './sceneMessages.js';

/**
 * The editor's worker for large files: it reads a file into a scene, reporting how far it has come, and writes
 * scenes into files, so that neither blocks the page. Scenes cross between the threads as sceneTransfer's data; a
 * scene to write comes as sceneMessages.ts says, then the word to write it.
 */
export type SceneWorkerRequest = { readonly kind: 'read'; readonly file: Blob } | SceneMessage | { readonly kind: 'write' };

export type SceneWorkerReply =
  | { readonly kind: 'progress'; readonly phase: 'loading' | 'reading'; readonly done: number; readonly total: number }
  | { readonly kind: 'scene'; readonly scene: TransferredScene }
  | { readonly kind: 'written'; readonly file: Blob }
  | { readonly kind: 'error'; readonly message: string };

/** What this script sees of its worker scope (the DOM library types `self` as a window). */
interface WorkerScope {
  onmessage: ((event: MessageEvent<SceneWorkerRequest>) => void) | null;
  postMessage(message: SceneWorkerReply, transfer?: Transferable[]): void;
}
const scope = self as unknown as WorkerScope;

/** The scene being received for writing. */
let assembly: SceneAssembly | null = null;

scope.onmessage = (event) => {
  const request = event.data;
  const work = handle(request);
  work.catch((error: unknown) => {
    assembly = null;
    const message = error instanceof SceneFileError || error instanceof Error ? error.message : String(error);
    scope.postMessage({ kind: 'error', message });
  });
};

async function handle(request: SceneWorkerRequest): Promise<void> {
  switch (request.kind) {
    case 'read':
      return read(request.file);
    case 'write-outline':
    case 'write-keys':
      assembly = receiveSceneMessage(assembly, request);
      return;
    case 'write': {
      if (!assembly) throw new Error('no scene to write');
      const scene = assembly.scene();
      assembly = null;
      const chunks: string[] = [];
      writeSceneChunks(scene, (chunk) => chunks.push(chunk));
      scope.postMessage({ kind: 'written', file: new Blob(chunks, { type: 'application/xml' }) });
    }
  }
}

async function read(file: Blob): Promise<void> {
  if (file.size > DEFAULT_MAX_BYTES) {
    throw new Error(`the file has ${file.size.toLocaleString('en')} bytes, more than the limit of ${DEFAULT_MAX_BYTES.toLocaleString('en')}`);
  }
  // The bytes as they are: the reader decodes them in the encoding the file declares, refusing invalid ones.
  const bytes = new Uint8Array(file.size);
  const reader = file.stream().getReader();
  let loaded = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    bytes.set(value, loaded);
    loaded += value.byteLength;
    scope.postMessage({ kind: 'progress', phase: 'loading', done: loaded, total: file.size });
  }
  const scene = readSceneBytes(bytes, {
    onProgress: (done, total) => scope.postMessage({ kind: 'progress', phase: 'reading', done, total }),
  });
  // This worker keeps nothing of the scene: its key buffers move to the editor instead of being copied.
  const { scene: data, buffers } = transferableScene(scene);
  scope.postMessage({ kind: 'scene', scene: data }, buffers);
}
