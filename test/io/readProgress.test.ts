import { describe, expect, it } from 'vitest';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import { readScene } from '../../src/io/readScene.js';
import { SceneFileError } from '../../src/io/SceneFileError.js';
import { writeScene } from '../../src/io/writeScene.js';

const MB = 1 << 20;

/** A file in which the emoji's two UTF-16 units fall on either side of the first megabyte of characters. */
function fileWithSplitPair(): string {
  const named = (name: string) => {
    const scene = new Scene();
    scene.insertObject(new SceneObject(1, 'Cube', { name }));
    scene.insertObject(new SceneObject(2, 'Sphere', { name: 'x'.repeat(MB) }));
    return writeScene(scene);
  };
  const start = named('').indexOf('Name="') + 'Name="'.length;
  return named(`${'a'.repeat(MB - 1 - start)}😀`);
}

describe('reading with progress', () => {
  it('reads what a plain read does, a character pair split between pieces included, and reports each piece', () => {
    const text = fileWithSplitPair();
    expect(text.charCodeAt(MB - 1)).toBe(0xd83d);
    const reports: [number, number][] = [];
    const scene = readScene(text, { onProgress: (done, total) => reports.push([done, total]) });
    expect(writeScene(scene)).toBe(text);
    expect(scene.requireObject(1).name.endsWith('😀')).toBe(true);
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
