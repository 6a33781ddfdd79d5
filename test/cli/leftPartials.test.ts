import { mkdtempSync, readdirSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { removeLeftPartials } from '../../src/cli/files.js';

describe('removeLeftPartials', () => {
  it('removes the partial files that killed writes of the given paths left, whatever process wrote them, and nothing else', () => {
    const dir = mkdtempSync(join(tmpdir(), 'apg-partials-'));
    const names = [
      '.ball_0001.png.4242.partial', // a killed write of frame 1
      '.ball_0002.png.1.partial', // of frame 2, by another process
      '.ball_0003.png.77.partial', // of a frame not asked for: another task's
      '.ball_0001.png.partial', // not of the shape replaceFile writes
      'ball_0001.png', // a frame
    ];
    for (const name of names) writeFileSync(join(dir, name), 'x');
    removeLeftPartials([join(dir, 'ball_0001.png'), join(dir, 'ball_0002.png'), join(dir, 'missing', 'ball.png')]);
    expect(readdirSync(dir).sort()).toEqual(['.ball_0001.png.partial', '.ball_0003.png.77.partial', 'ball_0001.png']);
  });
});
