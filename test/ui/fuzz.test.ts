import { describe, expect, it } from 'vitest';
import { Evaluator } from '../../src/core/Evaluator.js';
import type { Scene } from '../../src/core/Scene.js';
import { readScene, readSceneBytes } from '../../src/io/readScene.js';
import { SceneFileError } from '../../src/io/SceneFileError.js';
import { writeScene, writeSceneBytes } from '../../src/io/writeScene.js';
import { FileService } from '../../src/ui/FileService.js';
import { EditorSession } from '../../src/editor/EditorSession.js';
import { fuzzCorpus } from '../support/fuzzCorpus.js';
import { mulberry32, mutate, mutateBytes } from '../support/mutate.js';

const CASES = 2500;

/** Every channel of a scene that reads evaluates to finite numbers at its range's ends and on its keys. */
function expectFiniteOnKeys(scene: Scene, about: string): void {
  const evaluator = new Evaluator(scene);
  const values = new Float64Array(evaluator.outputLength);
  const frames = [scene.time.frameStart, scene.time.frameEnd, scene.frameCurrent];
  for (const o of scene.objects) for (const c of o.channels) for (let i = 0; i < Math.min(c.keyCount, 20); i++) frames.push(c.frame(i));
  for (const frame of frames) {
    evaluator.evaluate(frame, values);
    expect(values.every(Number.isFinite), `${about}: at frame ${frame}`).toBe(true);
  }
}

/** A refused file: the file-format error, which says what is wrong and on which line of the file. */
function expectFileError(error: unknown, lines: number, about: string): void {
  // Anything else thrown (a TypeError, a stack overflow) is a bug the user would see as a crash.
  expect(error, about).toBeInstanceOf(SceneFileError);
  const { reason, line, column } = error as SceneFileError;
  // The user is told what is wrong and where: a line of this file, not a placeholder.
  expect(reason.trim(), about).not.toBe('');
  expect(line, `${about}: line ${line} of ${lines}`).toSatisfy((n: number) => Number.isInteger(n) && n >= 1 && n <= lines);
  expect(column, about).toSatisfy((n: number) => Number.isInteger(n) && n >= 0);
}

describe('fuzzing the scene reader (fixed seed)', () => {
  it(`${CASES} mutated files, as text and as bytes, each give a valid scene (finite on its keys, written and read back the same) or the file-format error, quickly, and never harm the open scene`, () => {
    const corpus = fuzzCorpus();
    const random = mulberry32(20061214);
    const open = readScene(corpus[0]!);
    const session = new EditorSession(open, 'open.apg.xml');
    const before = writeScene(session.scene);
    const files = new FileService(session);
    let valid = 0;
    let refused = 0;
    for (let i = 0; i < CASES; i++) {
      const { text, applied } = mutate(corpus[i % corpus.length]!, random);
      const about = `case ${i} (${applied.join(', ')})`;
      let scene: Scene | undefined;
      let error: unknown;
      try {
        scene = readScene(text);
      } catch (thrown) {
        error = thrown;
      }
      const lines = text.split(/\r\n?|\n/).length;
      if (scene) {
        valid++;
        // A file that reads is a real scene: it writes and reads back to the same file. Outside the try above, so a
        // written file that fails to read back is a failure, not a refused case.
        const written = writeScene(scene);
        expect(writeScene(readScene(written)), about).toBe(written);
        expectFiniteOnKeys(scene, about);
      } else {
        refused++;
        expectFileError(error, lines, about);
      }
      // The same file as bytes on a disk, now and then in another encoding or with bytes that are no text: read
      // as the command line and the editor's worker read files, and written back and read again when it reads.
      const { bytes, applied: onDisk } = mutateBytes(new TextEncoder().encode(text), random);
      const asBytes = `${about}${onDisk.length > 0 ? ` as bytes (${onDisk.join(', ')})` : ' as bytes'}`;
      let fromBytes: Scene | undefined;
      try {
        fromBytes = readSceneBytes(bytes);
      } catch (thrown) {
        // A byte mutation may add a line (a CR) or end one early; the error is still within the file.
        expectFileError(thrown, lines + 1, asBytes);
      }
      if (fromBytes) {
        const written = writeSceneBytes(fromBytes);
        expect(writeSceneBytes(readSceneBytes(written)), asBytes).toEqual(written);
      }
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
    expect(session.notices.all.filter((n) => n.kind === 'error').length).toBeGreaterThan(10);
  });
});
