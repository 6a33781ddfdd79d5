import type { Scene } from '../core/Scene.js';
import { receiveScene, transferableScene } from '../io/sceneTransfer.js';
import { writeScene, writeSceneChunks } from '../io/writeScene.js';
import type { SceneWorkerReply, SceneWorkerRequest } from './sceneWorker.js';

/**
 * Reading and writing scene files off the page's thread, in sceneWorker: a large file takes seconds to parse or to
 * write, and the editor must keep drawing and answering meanwhile.
 */

export interface ReadProgress {
  /** Loading the file's bytes, then reading (parsing and checking) its text. */
  readonly phase: 'loading' | 'reading';
  /** 0 to 1, over both phases. */
  readonly fraction: number;
}

/** A file being read: its scene when it is complete, or cancel to stop at once. */
export interface Reading {
  readonly scene: Promise<Scene>;
  cancel(): void;
}

export class ReadCancelled extends Error {
  constructor() {
    super('reading was cancelled');
    this.name = 'ReadCancelled';
  }
}

/** Loading bytes is quick next to parsing them: the share of the progress bar it takes. */
const LOADING_SHARE = 0.1;

const startWorker = () => new Worker(new URL('./sceneWorker.ts', import.meta.url), { type: 'module' });

/** Reads a scene file in a worker of its own, which cancel ends wherever it is. */
export function readSceneFile(file: Blob, onProgress: (progress: ReadProgress) => void): Reading {
  const worker = startWorker();
  let settle: { resolve: (scene: Scene) => void; reject: (error: Error) => void };
  const scene = new Promise<Scene>((resolve, reject) => (settle = { resolve, reject }));
  const finish = () => worker.terminate();
  worker.onmessage = (event: MessageEvent<SceneWorkerReply>) => {
    const reply = event.data;
    if (reply.kind === 'progress') {
      const part = reply.total > 0 ? reply.done / reply.total : 1;
      onProgress({ phase: reply.phase, fraction: reply.phase === 'loading' ? part * LOADING_SHARE : LOADING_SHARE + part * (1 - LOADING_SHARE) });
    } else if (reply.kind === 'scene') {
      finish();
      try {
        settle.resolve(receiveScene(reply.scene));
      } catch (error) {
        settle.reject(error as Error);
      }
    } else if (reply.kind === 'error') {
      finish();
      settle.reject(new Error(reply.message));
    }
  };
  worker.onerror = (event) => {
    finish();
    settle.reject(new Error(event.message || 'the file could not be read'));
  };
  worker.postMessage({ kind: 'read', file } satisfies SceneWorkerRequest);
  return {
    scene,
    cancel: () => {
      finish();
      settle.reject(new ReadCancelled());
    },
  };
}

/** Scenes with more keys than this are written in the worker; smaller ones faster on the page itself. */
const BACKGROUND_WRITE_KEYS = 100_000;

let writer: Worker | null = null;
/** Writes queue in the one writer worker, each waiting for the one before. */
let writing: Promise<unknown> = Promise.resolve();

/** The scene as a file (a Blob of its XML): written in the worker when the scene is large. */
export function sceneFile(scene: Scene): Promise<Blob> {
  if (keyCount(scene) <= BACKGROUND_WRITE_KEYS) {
    const chunks: string[] = [];
    writeSceneChunks(scene, (chunk) => chunks.push(chunk));
    return Promise.resolve(new Blob(chunks, { type: 'application/xml' }));
  }
  // The scene as it is now: channels and properties are immutable values, so later edits do not reach the file.
  const { scene: data } = transferableScene(scene);
  const result = writing.then(
    () =>
      new Promise<Blob>((resolve, reject) => {
        writer ??= startWorker();
        const worker = writer;
        worker.onmessage = (event: MessageEvent<SceneWorkerReply>) => {
          const reply = event.data;
          if (reply.kind === 'written') resolve(reply.file);
          else if (reply.kind === 'error') reject(new Error(reply.message));
        };
        worker.onerror = (event) => {
          writer = null;
          worker.terminate();
          reject(new Error(event.message || 'the scene could not be written'));
        };
        worker.postMessage({ kind: 'write', scene: data } satisfies SceneWorkerRequest);
      }),
  );
  writing = result.catch(() => {});
  return result;
}

/** The scene's file text: on the page for small scenes, in the worker for large ones. */
export async function sceneText(scene: Scene): Promise<string> {
  return keyCount(scene) <= BACKGROUND_WRITE_KEYS ? writeScene(scene) : (await sceneFile(scene)).text();
}

function keyCount(scene: Scene): number {
  let keys = 0;
  for (const o of scene.objects) for (const c of o.channels) keys += c.keyCount;
  return keys;
}
