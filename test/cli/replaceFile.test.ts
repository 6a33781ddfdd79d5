import { spawnSync } from 'node:child_process';
import { chmodSync, existsSync, lstatSync, mkdirSync, mkdtempSync, readFileSync, readdirSync, readlinkSync, statSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { writeSceneFile } from '../../src/cli/writeSceneFile.js';
import { readScene } from '../../src/io/readScene.js';

const BIN = 'dist/cli/main.js';
const run = (...args: string[]) => spawnSync(process.execPath, [BIN, ...args], { encoding: 'utf8' });
const BALL = 'examples/bouncing-ball.apg.xml';
const ball = readFileSync(BALL, 'utf8');
const dir = mkdtempSync(join(tmpdir(), 'apg-replace-'));
const mode = (path: string) => statSync(path).mode & 0o777;

describe('writing onto an existing path writes through a link and keeps the mode (finding 9)', () => {
  beforeAll(() => {
    if (!existsSync(BIN)) throw new Error(`${BIN} is missing: run npm run build (npm test does)`);
  });

  it('convert onto a symbolic link replaces the file it points to; the link stays a link', () => {
    mkdirSync(join(dir, 'real'));
    const target = join(dir, 'real', 'scene.apg.xml');
    writeFileSync(target, 'old');
    const link = join(dir, 'link.apg.xml');
    symlinkSync(join('real', 'scene.apg.xml'), link);
    // A link to a link, and a link whose file is yet to be made.
    const chained = join(dir, 'chained.apg.xml');
    symlinkSync('link.apg.xml', chained);
    const dangling = join(dir, 'dangling.apg.xml');
    symlinkSync(join('real', 'new.apg.xml'), dangling);

    expect(run('convert', BALL, chained).status).toBe(0);
    expect(lstatSync(chained).isSymbolicLink() && lstatSync(link).isSymbolicLink()).toBe(true);
    expect(readlinkSync(link)).toBe(join('real', 'scene.apg.xml'));
    expect(readFileSync(target, 'utf8')).toBe(ball);
    expect(run('convert', BALL, dangling).status).toBe(0);
    expect(lstatSync(dangling).isSymbolicLink()).toBe(true);
    expect(readFileSync(join(dir, 'real', 'new.apg.xml'), 'utf8')).toBe(ball);
    expect(readdirSync(join(dir, 'real')).sort()).toEqual(['new.apg.xml', 'scene.apg.xml']);
  });

  it('a file replaced keeps its mode: a private file stays private', () => {
    const file = join(dir, 'private.apg.xml');
    writeFileSync(file, 'old');
    chmodSync(file, 0o600);
    expect(run('convert', BALL, file).status).toBe(0);
    expect(mode(file)).toBe(0o600);
    chmodSync(file, 0o640);
    expect(run('retime', BALL, file, '--scale', '2').status).toBe(0);
    expect(mode(file)).toBe(0o640);
    expect(readScene(readFileSync(file, 'utf8')).objects.length).toBe(4);
    // The library's writer as well.
    chmodSync(file, 0o604);
    writeSceneFile(readScene(ball), file);
    expect(mode(file)).toBe(0o604);
    expect(readdirSync(dir).filter((f) => f.endsWith('.partial'))).toEqual([]);
  });
});
