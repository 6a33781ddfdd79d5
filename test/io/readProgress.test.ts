import { describe, expect, it } from 'vitest';
import { MAX_NAME_LENGTH } from '../../src/core/limits.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import { readScene } from '../../src/io/readScene.js';
import { SceneFileError } from '../../src/io/SceneFileError.js';
import { writeScene } from '../../src/io/writeScene.js';

const MB = 1 << 20;

/**
 * A file in which the emoji's two UTF-16 units fall on either side of the first megabyte of characters: enough
 * objects to fill a megabyte, their names (at most MAX_NAME_LENGTH characters) lengthened to put the emoji there,
 * and a Sphere after it.
 */
function fileWithSplitPair(): string {
  const written = (names: string[]) => {
    const scene = new Scene();
    names.forEach((name, i) => scene.insertObject(new SceneObject(i + 1, 'Cube', { name })));
    scene.insertObject(new SceneObject(names.length + 1, 'Sphere'));
    return writeScene(scene);
  };
  // Where the emoji goes with `fillers` objects before it, every name empty.
  const start = (fillers: number) => {
    const text = written(new Array<string>(fillers + 1).fill(''));
    return text.lastIndexOf('Name="', text.indexOf('Type="Sphere"')) + 'Name="'.length;
  };
  let fillers = Math.floor(MB / (start(1) - start(0)));
  while (start(fillers) > MB - 1) fillers--;
  // The characters the names must add before the emoji.
  let missing = MB - 1 - start(fillers);
  const names = Array.from({ length: fillers }, () => {
    const length = Math.min(missing, MAX_NAME_LENGTH);
    missing -= length;
    return 'x'.repeat(length);
  });
  return written([...names, `${'a'.repeat(missing)}😀`]);
}

describe('reading with progress', () => {
  it('reads what a plain read does, a character pair split between pieces included, and reports each piece', () => {
    const text = fileWithSplitPair();
    expect(text.charCodeAt(MB - 1)).toBe(0xd83d);
    const reports: [number, number][] = [];
    const scene = readScene(text, { onProgress: (done, total) => reports.push([done, total]) });
    expect(writeScene(scene)).toBe(text);
    expect(scene.objects.at(-2)!.name.endsWith('😀')).toBe(true);
    expect(reports.length).toBe(Math.ceil(text.length / MB));
    expect(reports.at(-1)).toEqual([text.length, text.length]);
    expect(reports.every(([done], i) => i === 0 || done > reports[i - 1]![0])).toBe(true);
  });

  it('reports an error after the first piece at the line and column a plain read gives', () => {
    const text = fileWithSplitPair().replace('Type="Sphere"', 'Type="Sphear"');
    const error = (options: object) => {
      try {
        readScene(text, options);
      } catch (e) {
        return e as SceneFileError;
      }
      throw new Error('the file was read');
    };
    const plain = error({});
    const pieces = error({ onProgress: () => {} });
    expect(plain).toBeInstanceOf(SceneFileError);
    expect([pieces.line, pieces.column, pieces.message]).toEqual([plain.line, plain.column, plain.message]);
  });
});
