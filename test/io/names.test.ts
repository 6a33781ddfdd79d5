import fc from 'fast-check';
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { CreateObjectCommand, DuplicateObjectsCommand, SetObjectPropertiesCommand } from '../../src/core/commands/ObjectCommands.js';
import { History } from '../../src/core/History.js';
import { MAX_NAME_LENGTH } from '../../src/core/limits.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import { readScene } from '../../src/io/readScene.js';
import { SceneFileError } from '../../src/io/SceneFileError.js';
import { writeScene } from '../../src/io/writeScene.js';

/** Any UTF-16 units: control characters, U+FFFE and U+FFFF, halves of surrogate pairs, and whole pairs. */
const anyUnits = fc.string({
  unit: fc.oneof(
    fc.integer({ min: 0, max: 0xffff }).map((c) => String.fromCharCode(c)),
    fc.constantFrom('\u0000', '\u0001', '\u001f', '\t', '\n', '\r', '\ufffe', '\uffff', '\ud800', '\udfff', '😀', '&', '<', '"', '>'),
  ),
  maxLength: 20,
});

describe('names a file cannot hold are refused where they enter; all others round-trip (finding 5)', () => {
  it('the commands either refuse a name, changing nothing, or the file written reads back with it', () => {
    fc.assert(
      fc.property(anyUnits, anyUnits, (created, renamed) => {
        const scene = new Scene();
        const history = new History(scene);
        const attempt = (run: () => void) => {
          const before = writeScene(scene);
          try {
            run();
            return true;
          } catch (error) {
            expect(error).toBeInstanceOf(Error);
            expect(writeScene(scene)).toBe(before);
            return false;
          }
        };
        const create = new CreateObjectCommand(scene, 'Cube', { name: created });
        const made = attempt(() => history.execute(create));
        if (made) attempt(() => history.execute(new SetObjectPropertiesCommand(create.objectId, { name: renamed })));
        const text = writeScene(scene);
        const loaded = readScene(text);
        expect(loaded.objects.map((o) => o.name)).toEqual(scene.objects.map((o) => o.name));
        expect(writeScene(loaded)).toBe(text);
      }),
      { numRuns: 2000 },
    );
  });

  it('refuses control characters, U+FFFE and a lone surrogate by their code, in commands and in the Scene', () => {
    for (const [name, code] of [
      ['a\u0001b', 'U+0001'],
      ['\ufffe', 'U+FFFE'],
      ['x\ud800', 'U+D800'],
      ['\udc00y', 'U+DC00'],
    ] as const) {
      const scene = new Scene();
      expect(() => new History(scene).execute(new CreateObjectCommand(scene, 'Cube', { name }))).toThrow(code);
      expect(() => scene.insertObject(new SceneObject(1, 'Cube', { name }))).toThrow(code);
      expect(scene.objects).toEqual([]);
      scene.insertObject(new SceneObject(1, 'Cube', { name: 'ok' }));
      expect(() => new SetObjectPropertiesCommand(1, { name }).apply(scene)).toThrow(code);
      expect(scene.requireObject(1).name).toBe('ok');
    }
    // Tab, line feed and carriage return a file can carry, as character references.
    const scene = new Scene();
    scene.insertObject(new SceneObject(1, 'Cube', { name: 'a\tb\nc\rd 😀' }));
    expect(readScene(writeScene(scene)).requireObject(1).name).toBe('a\tb\nc\rd 😀');
  });

  it('refuses a name longer than the limit, in the reader with its line', () => {
    const ball = readFileSync('examples/bouncing-ball.apg.xml', 'utf8');
    const long = ball.replace('Name="Ball"', `Name="${'b'.repeat(MAX_NAME_LENGTH + 1)}"`);
    const error = (() => {
      try {
        readScene(long);
      } catch (e) {
        return e as SceneFileError;
      }
      throw new Error('the file was read');
    })();
    expect(error).toBeInstanceOf(SceneFileError);
    expect(error.message).toMatch(`a name may have at most ${MAX_NAME_LENGTH} characters, not ${MAX_NAME_LENGTH + 1}`);
    expect(error.line).toBe(ball.slice(0, ball.indexOf('Name="Ball"')).split('\n').length);
    expect(readScene(ball.replace('Name="Ball"', `Name="${'b'.repeat(MAX_NAME_LENGTH)}"`)).requireObject(2).name.length).toBe(MAX_NAME_LENGTH);
  });

  it('a duplicate of an object whose name is at the limit gets a name within it, never half a character pair', () => {
    const scene = new Scene();
    const history = new History(scene);
    // The cut for ".001" would fall between the two halves of the first emoji.
    const name = `${'x'.repeat(MAX_NAME_LENGTH - 5)}😀😀y`;
    const create = new CreateObjectCommand(scene, 'Cube', { name });
    history.execute(create);
    const copy = new DuplicateObjectsCommand(scene, [create.objectId]);
    history.execute(copy);
    const copied = scene.requireObject(copy.objectIds[0]!).name;
    expect(copied).toBe(`${'x'.repeat(MAX_NAME_LENGTH - 5)}.001`);
    expect(readScene(writeScene(scene)).requireObject(copy.objectIds[0]!).name).toBe(copied);
  });
});
