import { DEFAULT_MAX_BYTES } from '../io/fileFormat.js';
import { readSceneBytes } from '../io/readScene.js';
import { SceneFileError } from '../io/SceneFileError.js';
import { SceneAssembly, type TransferredScene, transferableScene } from '../io/sceneTransfer.js';
import { writeSceneChunks } from '../io/writeScene.js';
import { exportGltf } from '../three/gltf/exportGltf.js';

/**
 * The editor's worker for large files: it reads a file into a scene, reporting how far it has come, writes scenes
 * into files and exports them as glTF, so that none of it blocks the page. Scenes cross between the threads as
 * sceneTransfer's data; a scene to write or export comes as its outline, then its keys in parts, then the word to
 * write or export it.
 */
export type SceneWorkerRequest =
  | { readonly kind: 'read'; readonly file: Blob }
  | { readonly kind: 'write-outline'; readonly outline: TransferredScene; readonly lengths: readonly number[] }
  /** Keys of channels: (channel, offset, count) triples saying where each run of `keys` goes. */
  | { readonly kind: 'write-keys'; readonly runs: readonly number[]; readonly keys: Float64Array }
  | { readonly kind: 'write' }
  /** Export the scene sent as a .glb named `name` (the animation's name). */
  | { readonly kind: 'export-gltf'; readonly name: string };

export type SceneWorkerReply =
  | { readonly kind: 'progress'; readonly phase: 'loading' | 'reading'; readonly done: number; readonly total: number }
  | { readonly kind: 'export-progress'; readonly fraction: number }
  | { readonly kind: 'scene'; readonly scene: TransferredScene }
  | { readonly kind: 'written'; readonly file: Blob }
  | { readonly kind: 'exported'; readonly bytes: Uint8Array }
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
      assembly = new SceneAssembly(request.outline, request.lengths);
      return;
    case 'write-keys': {
      if (!assembly) throw new Error('keys came without a scene to write');
      const { runs, keys } = request;
      for (let i = 0, at = 0; i < runs.length; at += runs[i + 2]!, i += 3) assembly.add(runs[i]!, runs[i + 1]!, keys.subarray(at, at + runs[i + 2]!));
      return;
    }
    case 'export-gltf': {
      if (!assembly) throw new Error('no scene to export');
      const scene = assembly.scene();
      assembly = null;
      // Progress in hundredths: a message for each would outnumber the work.
      let said = -1;
      const { bytes } = exportGltf(scene, {
        name: request.name,
        onProgress: (fraction) => {
          const percent = Math.floor(fraction * 100);
          if (percent === said) return;
          said = percent;
          scope.postMessage({ kind: 'export-progress', fraction });
        },
      });
      scope.postMessage({ kind: 'exported', bytes }, [bytes.buffer]);
      return;
    }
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
