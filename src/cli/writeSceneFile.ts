import { closeSync, openSync, renameSync, rmSync, writeSync } from 'node:fs';
import type { Scene } from '../core/Scene.js';
import { writeSceneChunks } from '../io/writeScene.js';

const BUFFER_BYTES = 1 << 20;

/**
 * Saves a scene to a file, streamed: chunks are encoded into one reused 1 MiB buffer and written out as it fills.
 * The file is written beside the target and renamed over it at the end, so a failed save never leaves half a file.
 */
export function writeSceneFile(scene: Scene, path: string): number {
  const temporary = `${path}.${process.pid}.partial`;
  const fd = openSync(temporary, 'w');
  const buffer = new Uint8Array(BUFFER_BYTES);
  const encoder = new TextEncoder();
  let used = 0;
  let total = 0;
  const flush = () => {
    let offset = 0;
    while (offset < used) offset += writeSync(fd, buffer, offset, used - offset);
    total += used;
    used = 0;
  };
  try {
    writeSceneChunks(scene, (chunk) => {
      // A chunk takes at most three bytes per UTF-16 unit.
      if (used + chunk.length * 3 > BUFFER_BYTES) flush();
      if (chunk.length * 3 > BUFFER_BYTES) {
        const bytes = encoder.encode(chunk);
        let offset = 0;
        while (offset < bytes.length) offset += writeSync(fd, bytes, offset, bytes.length - offset);
        total += bytes.length;
        return;
      }
      used += encoder.encodeInto(chunk, buffer.subarray(used)).written;
    });
    flush();
    closeSync(fd);
    renameSync(temporary, path);
    return total;
  } catch (error) {
    try {
      closeSync(fd);
    } catch {
      // already closed
    }
    rmSync(temporary, { force: true });
    throw error;
  }
}
