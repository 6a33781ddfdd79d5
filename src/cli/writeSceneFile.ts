import type { Scene } from '../core/Scene.js';
import { sceneChunks } from '../io/writeScene.js';
import { isStandardOutput, replaceFile, replaceFileSync, writeAllSync } from './files.js';

/** What a save writes at a time; it holds any chunk of sceneChunks (MAX_CHUNK_CHARACTERS, at most 3 bytes each). */
const BUFFER_BYTES = 1 << 20;

/**
 * The scene's file as UTF-8, encoded into one reused buffer that is handed out each time it fills and at the end:
 * the caller writes it out before asking for the next.
 */
function* sceneBlocks(scene: Scene): Generator<Uint8Array, void, undefined> {
  const buffer = new Uint8Array(BUFFER_BYTES);
  const encoder = new TextEncoder();
  let used = 0;
  for (const chunk of sceneChunks(scene)) {
    if (used + chunk.length * 3 > BUFFER_BYTES) {
      yield buffer.subarray(0, used);
      used = 0;
    }
    used += encoder.encodeInto(chunk, buffer.subarray(used)).written;
  }
  yield buffer.subarray(0, used);
}

/**
 * Saves a scene to a file, streamed in 1 MiB pieces. The file is written beside the target and renamed over it at
 * the end, so a failed save never leaves half a file; an existing file keeps its mode, a link its target. Returns
 * the bytes written.
 */
export function writeSceneFile(scene: Scene, path: string): number {
  let total = 0;
  replaceFileSync(path, (fd) => {
    for (const block of sceneBlocks(scene)) {
      writeAllSync(fd, block);
      total += block.length;
    }
  });
  return total;
}

/**
 * writeSceneFile for the command line: the event loop has a turn between the pieces, so that Ctrl+C or SIGTERM stop
 * the save and remove the partial file (see replaceFile).
 */
export async function saveSceneFile(scene: Scene, path: string): Promise<number> {
  if (isStandardOutput(path)) return writeSceneFile(scene, path);
  let total = 0;
  await replaceFile(path, async (file) => {
    for (const block of sceneBlocks(scene)) {
      for (let offset = 0; offset < block.length; ) offset += (await file.write(block, offset)).bytesWritten;
      total += block.length;
    }
  });
  return total;
}
