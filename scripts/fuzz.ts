/**
 * The long fuzzing run: 100,000 mutated scene files (or as many as asked), fixed seed, read from their bytes. Every
 * file that reads is written back and read again, which must give the same file, and evaluates to finite numbers
 * on its keys. Reports how many read as valid
 * scenes, how many were refused with the file-format error, the slowest case, and any other exception.
 * Run: node --import tsx scripts/fuzz.ts [cases] [seed]
 */
import { Evaluator } from '../src/core/Evaluator.js';
import { readSceneBytes } from '../src/io/readScene.js';
import { SceneFileError } from '../src/io/SceneFileError.js';
import { writeSceneBytes } from '../src/io/writeScene.js';
import { fuzzCorpus } from '../test/support/fuzzCorpus.js';
import { mulberry32, mutate, mutateBytes } from '../test/support/mutate.js';

const cases = Number(process.argv[2] ?? 100_000);
const seed = Number(process.argv[3] ?? 20061214);
const corpus = fuzzCorpus();
const random = mulberry32(seed);
const counts = { valid: 0, refused: 0, other: 0 };
const reasons = new Map<string, number>();
let slowest = { ms: 0, case: -1, applied: [] as string[] };
const start = performance.now();
for (let i = 0; i < cases; i++) {
  const { text, applied: textMutations } = mutate(corpus[i % corpus.length]!, random);
  // As the command line and the editor's worker read files: bytes, now and then in another encoding or broken.
  const { bytes, applied: byteMutations } = mutateBytes(new TextEncoder().encode(text), random);
  const applied = [...textMutations, ...byteMutations];
  const t0 = performance.now();
  try {
    const scene = readSceneBytes(bytes);
    const written = writeSceneBytes(scene);
    if (!Buffer.from(writeSceneBytes(readSceneBytes(written))).equals(written)) throw new Error('a valid scene did not read back the same');
    const evaluator = new Evaluator(scene);
    const values = new Float64Array(evaluator.outputLength);
    for (const frame of [scene.time.frameStart, scene.time.frameEnd, ...scene.objects.flatMap((o) => o.channels.flatMap((c) => c.keys.map((k) => k.frame)))]) {
      evaluator.evaluate(frame, values);
      if (!values.every(Number.isFinite)) throw new Error(`a valid scene evaluates to a number that is not finite at frame ${frame}`);
    }
    counts.valid++;
  } catch (error) {
    if (error instanceof SceneFileError) {
      counts.refused++;
      const reason = error.reason.replace(/"[^"]*"/g, '"…"').replace(/\d+/g, 'N');
      reasons.set(reason, (reasons.get(reason) ?? 0) + 1);
    } else {
      counts.other++;
      console.error(`case ${i} (${applied.join(', ')}): ${String(error)}`);
    }
  }
  const ms = performance.now() - t0;
  if (ms > slowest.ms) slowest = { ms, case: i, applied };
}
const seconds = (performance.now() - start) / 1000;
console.log(`${cases} cases (seed ${seed}) in ${seconds.toFixed(1)} s, ${(cases / seconds).toFixed(0)} per second`);
console.log(`valid ${counts.valid}, refused with a file-format error ${counts.refused}, other exceptions ${counts.other}`);
console.log(`slowest case ${slowest.case} (${slowest.applied.join(', ')}): ${slowest.ms.toFixed(1)} ms`);
console.log('most frequent refusals:');
for (const [reason, n] of [...reasons].sort((a, b) => b[1] - a[1]).slice(0, 12)) console.log(`  ${String(n).padStart(6)}  ${reason}`);
process.exitCode = counts.other > 0 ? 1 : 0;
