import { describe, expect, it } from 'vitest';
import type { Scene } from '../../src/core/Scene.js';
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
      const about = `case ${i} (${applied.join(', ')})`;
      const t0 = performance.now();
      let scene: Scene | undefined;
      let error: unknown;
      try {
        scene = readScene(text);
      } catch (thrown) {
        error = thrown;
      }
      if (scene) {
        valid++;
        // A file that reads is a real scene: it writes and reads back to the same file. Outside the try above, so a
        // written file that fails to read back is a failure, not a refused case.
        const written = writeScene(scene);
        expect(writeScene(readScene(written)), about).toBe(written);
      } else {
        refused++;
        // Anything else thrown (a TypeError, a stack overflow) is a bug the user would see as a crash.
        expect(error, about).toBeInstanceOf(SceneFileError);
        const { reason, line, column } = error as SceneFileError;
        // The user is told what is wrong and where: a line of this file, not a placeholder.
        expect(reason.trim(), about).not.toBe('');
        const lines = text.split(/\r\n?|\n/).length;
        expect(line, `${about}: line ${line} of ${lines}`).toSatisfy((n: number) => Number.isInteger(n) && n >= 1 && n <= lines);
        expect(column, about).toSatisfy((n: number) => Number.isInteger(n) && n >= 0);
      }
      slowest = Math.max(slowest, performance.now() - t0);
      // The editor's open path: the error is reported and the open scene stays as it was.
      if (!scene && refused % 25 === 0) {
        expect(files.openText(text, `case-${i}.apg.xml`)).toBe(false);
        expect(writeScene(session.scene)).toBe(before);
        expect(session.fileName).toBe('open.apg.xml');
      }
    }
    // Both outcomes are exercised in numbers, so the checks above are not vacuous.
    expect(refused).toBeGreaterThan(CASES / 3);
    expect(valid).toBeGreaterThan(20);
    expect(reports.length).toBeGreaterThan(10);
    // Not a timing assertion on the machine's speed: a hang or a quadratic blow-up is what this catches.
    expect(slowest).toBeLessThan(1000);
  });
});
