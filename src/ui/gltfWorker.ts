import type { SceneAssembly } from '../io/sceneTransfer.js';
import { exportGltf } from '../three/gltf/exportGltf.js';
import { type SceneMessage, receiveSceneMessage } from './sceneMessages.js';

/**
 * The editor's worker for File → Export glTF: it receives a scene (sceneMessages.ts) and exports it, telling how far
 * it has come, so that sampling a large scene does not block the page; the page ends it to cancel. A worker of its
 * own, so that the file worker, which opens scenes, does not load three.js.
 */
export type GltfWorkerRequest = SceneMessage | { readonly kind: 'export-gltf'; readonly name: string };

export type GltfWorkerReply =
  | { readonly kind: 'export-progress'; readonly fraction: number }
  | { readonly kind: 'exported'; readonly bytes: Uint8Array }
  | { readonly kind: 'error'; readonly message: string };

/** What this script sees of its worker scope (the DOM library types `self` as a window). */
interface WorkerScope {
  onmessage: ((event: MessageEvent<GltfWorkerRequest>) => void) | null;
  postMessage(message: GltfWorkerReply, transfer?: Transferable[]): void;
}
const scope = self as unknown as WorkerScope;

let assembly: SceneAssembly | null = null;

scope.onmessage = (event) => {
  const request = event.data;
  try {
    if (request.kind !== 'export-gltf') {
      assembly = receiveSceneMessage(assembly, request);
      return;
    }
    if (!assembly) throw new Error('no scene to export');
    const scene = assembly.scene();
    assembly = null;
    // Progress in hundredths: a message for each call would outnumber the work.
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
  } catch (error) {
    assembly = null;
    scope.postMessage({ kind: 'error', message: error instanceof Error ? error.message : String(error) });
  }
};
