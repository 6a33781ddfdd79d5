/**
 * File benchmark: a scene of 1,000 objects × 9 channels × 100 keys (900,000 keys, about 165 MB of XML).
 * Reading (parse, build, validate) is compared with saxes alone tokenizing the same text in the same run;
 * writing is reported in MB/s.
 *
 * Run: npm run bench:file  (or node --expose-gc --max-old-space-size=8192 --import tsx bench/file.ts [objects] [keys])
 */
import { SaxesParser } from 'saxes';
import { readScene } from '../src/io/readScene.js';
import { Evaluator } from '../src/core/Evaluator.js';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { writeSceneFile } from '../src/cli/writeSceneFile.js';
import { writeScene, writeSceneBytes } from '../src/io/writeScene.js';
import { largeScene } from '../test/support/largeScene.js';
import { format, median } from './stats.js';

const OBJECTS = Number(process.argv[2] ?? 1000);
const KEYS = Number(process.argv[3] ?? 100);
const ROUNDS = 5;

const buildScene = () => largeScene(OBJECTS, KEYS);

function time<T>(work: () => T): { ms: number; result: T } {
  const t0 = performance.now();
  const result = work();
  return { ms: performance.now() - t0, result };
}

function tokenize(text: string): number {
  // saxes doing only its own work: the tokens are produced and dropped.
  let tags = 0;
  const parser = new SaxesParser({ xmlns: false, position: true });
  parser.on('opentag', () => tags++);
  parser.write(text).close();
  return tags;
}

/** Collects garbage between runs (node --expose-gc), so one run does not pay for the previous one's heap. */
const collect = (globalThis as { gc?: () => void }).gc ?? (() => {});

/** Heap and array-buffer bytes in use after a full collection: what a model holds, typed arrays included. */
function memoryInUse(): number {
  collect();
  collect();
  const { heapUsed, arrayBuffers } = process.memoryUsage();
  return heapUsed + arrayBuffers;
}

const KEY_TOTAL = OBJECTS * 9 * KEYS;
const before = memoryInUse();
const scene = buildScene();
const modelBytes = memoryInUse() - before;
const evaluator = new Evaluator(scene);
const evaluatorBytes = evaluator.byteLength;
evaluator.dispose();
let text = writeScene(scene);
const megabytes = Buffer.byteLength(text) / 1e6;
const saves: number[] = [];
const writes: number[] = [];
const textWrites: number[] = [];
const folder = mkdtempSync(join(tmpdir(), 'apg-bench-'));
const tokenizing: number[] = [];
const reading: number[] = [];
// Interleaved rounds, so that a slow phase of the machine touches reference and subject alike.
for (let r = 0; r < ROUNDS; r++) {
  collect();
  // Saving streams chunks through a small buffer into the file (what `convert` does).
  saves.push(time(() => writeSceneFile(scene, join(folder, 'scene.apg.xml'))).ms);
  collect();
  // The whole file in one buffer, and as one string (what readScene takes).
  writes.push(time(() => writeSceneBytes(scene)).ms);
  collect();
  const written = time(() => writeScene(scene));
  textWrites.push(written.ms);
  text = written.result;
  collect();
  tokenizing.push(time(() => tokenize(text)).ms);
  collect();
  const run = time(() => readScene(text));
  reading.push(run.ms);
  if (run.result.objects.length !== OBJECTS) throw new Error('the scene did not read back');
}

const write = median(writes);
const tokens = median(tokenizing);
const read = median(reading);
console.log(`Files: ${OBJECTS} objects × 9 channels × ${KEYS} keys = ${OBJECTS * 9 * KEYS} keys, ${megabytes.toFixed(1)} MB`);
rmSync(folder, { recursive: true, force: true });
const save = median(saves);
const textWrite = median(textWrites);
console.log(`save to a file   ${format(save).padStart(8)} ms  ${(megabytes / (save / 1000)).toFixed(0)} MB/s  (streamed)`);
console.log(`write (bytes)    ${format(write).padStart(8)} ms  ${(megabytes / (write / 1000)).toFixed(0)} MB/s`);
console.log(`write (text)     ${format(textWrite).padStart(8)} ms  ${(megabytes / (textWrite / 1000)).toFixed(0)} MB/s`);
console.log(`saxes tokenize   ${format(tokens).padStart(8)} ms  ${(megabytes / (tokens / 1000)).toFixed(0)} MB/s  (reference)`);
console.log(`readScene        ${format(read).padStart(8)} ms  ${(megabytes / (read / 1000)).toFixed(0)} MB/s  ${(read / tokens).toFixed(2)}× saxes`);
console.log(`memory           model ${(modelBytes / KEY_TOTAL).toFixed(1)} bytes/key (heap and array buffers, after collection); compiled Evaluator ${(evaluatorBytes / KEY_TOTAL).toFixed(1)} bytes/key`);
