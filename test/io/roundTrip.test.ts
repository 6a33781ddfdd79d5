import fc from 'fast-check';
import { readFileSync, readdirSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { readScene } from '../../src/io/readScene.js';
import { writeScene } from '../../src/io/writeScene.js';
import { EXAMPLES } from '../../scripts/examples.js';
import { randomScene } from '../support/randomScene.js';

describe('save → load → save', () => {
  it('is byte-identical for random scenes, and every number survives exactly', () => {
    fc.assert(
      fc.property(randomScene, (scene) => {
        const text = writeScene(scene);
        const loaded = readScene(text);
        expect(writeScene(loaded)).toBe(text);
        scene.objects.forEach((o, i) => {
          const l = loaded.objects[i]!;
          expect(l.translation).toEqual(o.translation);
          expect(l.name).toBe(o.name);
          o.channels.forEach((c, k) => expect(l.channels[k]!.keys).toEqual(c.keys));
        });
      }),
      { numRuns: 300 },
    );
  });

  it('is byte-identical for the shipped examples, which are what scripts/examples.ts builds', () => {
    const files = readdirSync('examples').filter((f) => f.endsWith('.apg.xml'));
    expect(files.sort()).toEqual(Object.keys(EXAMPLES).sort());
    for (const file of files) {
      const text = readFileSync(`examples/${file}`, 'utf8');
      expect(writeScene(readScene(text))).toBe(text);
      expect(writeScene(EXAMPLES[file]!())).toBe(text);
    }
  });

  it('escapes markup and whitespace in names', () => {
    const scene = readScene(readFileSync('examples/bouncing-ball.apg.xml', 'utf8'));
    const name = '<b>"Ball" & co</b>\ttab\nline';
    scene.setObjectProperties(scene.objects[1]!.id, { name });
    const text = writeScene(scene);
    expect(text).toContain('Name="&lt;b&gt;&quot;Ball&quot; &amp; co&lt;/b&gt;&#9;tab&#10;line"');
    expect(readScene(text).objects[1]!.name).toBe(name);
  });
});
