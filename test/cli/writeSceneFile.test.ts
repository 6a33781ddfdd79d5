import fc from 'fast-check';
import { existsSync, mkdtempSync, readdirSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { writeSceneFile } from '../../src/cli/writeSceneFile.js';
import { createChannel } from '../../src/core/Channel.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import { writeScene, writeSceneBytes } from '../../src/io/writeScene.js';
import { randomScene } from '../support/randomScene.js';

const dir = mkdtempSync(join(tmpdir(), 'apg-save-'));

describe('writeSceneFile', () => {
  it('writes exactly the bytes of writeScene, for random scenes with any names', () => {
    let n = 0;
    fc.assert(
      fc.property(randomScene, (scene) => {
        const path = join(dir, `s${n++}.apg.xml`);
        writeSceneFile(scene, path);
        expect(readFileSync(path, 'utf8')).toBe(writeScene(scene));
        expect(new Uint8Array(readFileSync(path))).toEqual(writeSceneBytes(scene));
      }),
      { numRuns: 100 },
    );
  });

  it('handles a channel larger than its buffer, and leaves no partial file behind', () => {
    const scene = new Scene();
    const keys = Array.from({ length: 6000 }, (_, i) => createKeyframe(i + 10, i, Math.sin(i) * 1e3, { handle: 'AUTO' }));
    const object = new SceneObject(1, 'Cube', { name: 'Größe ✓' });
    object.channels[0] = createChannel('TRANSLATE_X', keys, 'CONSTANT');
    scene.insertObject(object);
    const path = join(dir, 'big.apg.xml');
    writeSceneFile(scene, path);
    expect(readFileSync(path, 'utf8')).toBe(writeScene(scene));
    expect(readdirSync(dir).filter((f) => f.endsWith('.partial'))).toEqual([]);
    expect(() => writeSceneFile(scene, join(dir, 'no-such-folder', 'x.apg.xml'))).toThrow();
    expect(existsSync(join(dir, 'no-such-folder'))).toBe(false);
  });
});
