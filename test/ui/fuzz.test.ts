import { describe, expect, it } from 'vitest';
import { readScene } from '../../src/io/readScene.js';
import { SceneFileError } from '../../src/io/SceneFileError.js';
import { writeScene } from '../../src/io/writeScene.js';
import { FileService } from '../../src/ui/FileService.js';
import { EditorSession } from '../../src/editor/EditorSession.js';
import { fuzzCorpus } from '../support/fuzzCorpus.js';
import { mulberry32, mutate } from '../support/mutate.js';

const CASES = 2500;

describe('fuzzing the scene reader (fixed seed)', () => {
  it(`${CASES} mutated files each give a valid scene or the file-format error, quickly, and never harm the open scene`, () => {
    const corpus = fuzzCorpus();
    const random = mulberry32(20061214);
    const open = readScene(corpus[0]!);
    const session = new EditorSession(open, 'open.apg.xml');
    const before = writeScene(session.scene);
    const reports: string[] = [];
    const files = new FileService(session, (_, message) => reports.push(message));
    let valid = 0;
    let refused = 0;
    let slowest = 0;
    for (let i = 0; i < CASES; i++) {
      const { text, applied } = mutate(corpus[i % corpus.length]!, random);
      const t0 = performance.now();
      let outcome: 'valid' | 'refused';
      try {
        const scene = readScene(text);
        // A file that reads is a real scene: it writes and reads back to the same file.
        const written = writeScene(scene);
        expect(writeScene(readScene(written))).toBe(written);
        outcome = 'valid';
      } catch (error) {
        if (!(error instanceof SceneFileError)) {
          throw new Error(`case ${i} (${applied.join(', ')}) threw ${String(error)}`, { cause: error });
        }
        expect(error.message).toMatch(/^line \d+/);
        outcome = 'refused';
      }
      slowest = Math.max(slowest, performance.now() - t0);
      if (outcome === 'valid') valid++;
      else {
        refused++;
        // The editor's open path: the error is reported and the open scene stays as it was.
        if (refused % 25 === 0) {
          expect(files.openText(text, `case-${i}.apg.xml`)).toBe(false);
          expect(writeScene(session.scene)).toBe(before);
          expect(session.fileName).toBe('open.apg.xml');
        }
      }
    }
    expect(valid + refused).toBe(CASES);
    expect(refused).toBeGreaterThan(CASES / 3);
    expect(valid).toBeGreaterThan(20);
    expect(reports.length).toBeGreaterThan(10);
    // Not a timing assertion on the machine's speed: a hang or a quadratic blow-up is what this catches.
    expect(slowest).toBeLessThan(1000);
  });
});
