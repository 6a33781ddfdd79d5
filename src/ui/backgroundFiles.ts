import type { Scene } from '../core/Scene.js';
import { outlinedScene, receiveScene } from '../io/sceneTransfer.js';
import { writeSceneChunks } from '../io/writeScene.js';
import type { GltfWorkerReply, GltfWorkerRequest } from './gltfWorker.js';
import type { SceneMessage } from './sceneMessages.js';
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

/** A glTF export under way in a worker: its bytes when it is complete, or cancel to stop at once. */
export interface Exporting {
  readonly bytes: Promise<Uint8Array>;
  cancel(): void;
}

export class ExportCancelled extends Error {
  constructor() {
    super('the export was cancelled');
    this.name = 'ExportCancelled';
  }
}

/**
 * Exports a scene as a .glb in a worker of its own, which cancel ends wherever it is: sampling a large scene takes
 * seconds, and the page must keep answering meanwhile. `onProgress` hears the fraction done, 0 to 1.
 */
export function exportGltfInBackground(scene: Scene, name: string, onProgress: (fraction: number) => void): Exporting {
  const worker = new Worker(new URL('./gltfWorker.ts', import.meta.url), { type: 'module' });
  let stopped = false;
  let settle: { resolve: (bytes: Uint8Array) => void; reject: (error: Error) => void };
  const bytes = new Promise<Uint8Array>((resolve, reject) => (settle = { resolve, reject }));
  const finish = () => {
    stopped = true;
    worker.terminate();
  };
  worker.onmessage = (event: MessageEvent<GltfWorkerReply>) => {
    const reply = event.data;
    if (reply.kind === 'export-progress') onProgress(reply.fraction);
    else if (reply.kind === 'exported') {
      finish();
      settle.resolve(reply.bytes);
    } else if (reply.kind === 'error') {
      finish();
      settle.reject(new Error(reply.message));
    }
  };
  worker.onerror = (event) => {
    finish();
    settle.reject(new Error(event.message || 'the scene could not be exported'));
  };
  sendScene(worker, outlinedScene(scene), () => stopped, { kind: 'export-gltf', name }).catch((error: Error) => {
    finish();
    settle.reject(error);
  });
  return {
    bytes,
    cancel: () => {
      finish();
      settle.reject(new ExportCancelled());
    },
  };
}

/** Scenes with more keys than this are written in the worker; smaller ones faster on the page itself. */
const BACKGROUND_WRITE_KEYS = 100_000;
/**
 * Numbers of keys copied into one message to the writer worker (2 MB), and copied on the page between two of its
 * tasks (8 MB, a few milliseconds): a scene of a million keys holds 88 MB of them, whose copy in one message would
 * hold the page still for a tenth of a second and more.
 */
export const WRITE_PART_NUMBERS = 262_144;
export const WRITE_TASK_NUMBERS = 4 * WRITE_PART_NUMBERS;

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
  const parts = outlinedScene(scene);
  const result = writing.then(
    () =>
      new Promise<Blob>((resolve, reject) => {
        writer ??= startWorker();
        const worker = writer;
        let failed = false;
        worker.onmessage = (event: MessageEvent<SceneWorkerReply>) => {
          const reply = event.data;
          if (reply.kind === 'written') resolve(reply.file);
          else if (reply.kind === 'error') {
            failed = true;
            reject(new Error(reply.message));
          }
        };
        worker.onerror = (event) => {
          failed = true;
          writer = null;
          worker.terminate();
          reject(new Error(event.message || 'the scene could not be written'));
        };
        sendScene(worker, parts, () => failed, { kind: 'write' }).catch(reject);
      }),
  );
  writing = result.catch(() => {});
  return result;
}

/**
 * Sends a scene to a worker: its outline, then its keys copied WRITE_PART_NUMBERS to a message (moved, not copied
 * again), the page drawing a frame after every WRITE_TASK_NUMBERS, then `then`, the word to write or export it.
 */
async function sendScene(
  worker: Worker,
  { outline, keys }: ReturnType<typeof outlinedScene>,
  stopped: () => boolean,
  then: Extract<SceneWorkerRequest, { kind: 'write' }> | Extract<GltfWorkerRequest, { kind: 'export-gltf' }>,
): Promise<void> {
  worker.postMessage({ kind: 'write-outline', outline, lengths: keys.map((k) => k.length) } satisfies SceneMessage);
  let part = new Float64Array(WRITE_PART_NUMBERS);
  let filled = 0;
  let runs: number[] = [];
  let sinceYield = 0;
  const send = async () => {
    if (filled === 0) return;
    const message = { kind: 'write-keys', runs, keys: part.subarray(0, filled) } satisfies SceneMessage;
    worker.postMessage(message, [part.buffer]);
    sinceYield += filled;
    part = new Float64Array(WRITE_PART_NUMBERS);
    filled = 0;
    runs = [];
    if (sinceYield >= WRITE_TASK_NUMBERS) {
      sinceYield = 0;
      await afterNextFrame();
    }
  };
  for (let channel = 0; channel < keys.length; channel++) {
    const data = keys[channel]!;
    for (let at = 0; at < data.length; ) {
      if (stopped()) return;
      const count = Math.min(data.length - at, WRITE_PART_NUMBERS - filled);
      part.set(data.subarray(at, at + count), filled);
      runs.push(channel, at, count);
      filled += count;
      at += count;
      if (filled === WRITE_PART_NUMBERS) await send();
    }
  }
  await send();
  if (!stopped()) worker.postMessage(then);
}

/**
 * Resolves once the page has drawn its next frame (or after two frames' time, when it draws none: a hidden page).
 * Yielding to other tasks alone is not enough: tasks queued one after another can hold back the page's rendering.
 */
function afterNextFrame(): Promise<void> {
  return new Promise((resolve) => {
    const fallback = setTimeout(resolve, 32);
    requestAnimationFrame(() => {
      clearTimeout(fallback);
      setTimeout(resolve, 0);
    });
  });
}

function keyCount(scene: Scene): number {
  let keys = 0;
  for (const o of scene.objects) for (const c of o.channels) keys += c.keyCount;
  return keys;
}
