import { spawn, spawnSync } from 'node:child_process';
import { chmodSync, existsSync, lstatSync, mkdirSync, mkdtempSync, readFileSync, readdirSync, readlinkSync, statSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { basename, join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { partialName, removeLeftPartials } from '../../src/cli/files.js';
import { writeSceneFile } from '../../src/cli/writeSceneFile.js';
import { readScene } from '../../src/io/readScene.js';

const BIN = 'dist/cli/main.js';
const run = (...args: string[]) => spawnSync(process.execPath, [BIN, ...args], { encoding: 'utf8' });
const BALL = 'examples/bouncing-ball.apg.xml';
const ball = readFileSync(BALL, 'utf8');
const dir = mkdtempSync(join(tmpdir(), 'apg-replace-'));
const mode = (path: string) => statSync(path).mode & 0o777;

describe('writing onto an existing path writes through a link and keeps the mode', () => {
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

describe('what an output path is, the kernel says', () => {
  beforeAll(() => {
    if (!existsSync(BIN)) throw new Error(`${BIN} is missing: run npm run build (npm test does)`);
  });

  it('a link through a linked folder and ".." replaces the file the kernel resolves to, not the one its text names', () => {
    const root = mkdtempSync(join(tmpdir(), 'apg-kernel-'));
    mkdirSync(join(root, 'a'));
    mkdirSync(join(root, 'other', 'deep'), { recursive: true });
    symlinkSync('../other/deep', join(root, 'a', 'sub'));
    writeFileSync(join(root, 'a', 'scene.xml'), 'unrelated');
    writeFileSync(join(root, 'other', 'scene.xml'), 'old');
    symlinkSync('sub/../scene.xml', join(root, 'a', 'out.xml'));
    // a/sub/../scene.xml is other/deep/../scene.xml: other/scene.xml.
    expect(run('convert', BALL, join(root, 'a', 'out.xml')).status).toBe(0);
    expect(readFileSync(join(root, 'other', 'scene.xml'), 'utf8')).toBe(ball);
    expect(readFileSync(join(root, 'a', 'scene.xml'), 'utf8')).toBe('unrelated');
    expect(lstatSync(join(root, 'a', 'out.xml')).isSymbolicLink()).toBe(true);
    // Read and written through the same path: the same file.
    writeFileSync(join(root, 'other', 'scene.xml'), ball);
    const retimed = spawnSync(process.execPath, [join(process.cwd(), BIN), 'retime', 'sub/../scene.xml', 'sub/../scene.xml', '--scale', '2'], { cwd: join(root, 'a'), encoding: 'utf8' });
    expect(retimed.status, retimed.stderr).toBe(0);
    expect(readFileSync(join(root, 'a', 'scene.xml'), 'utf8')).toBe('unrelated');
    expect(run('retime', BALL, join(root, 'expected.xml'), '--scale', '2').status).toBe(0);
    expect(readFileSync(join(root, 'other', 'scene.xml'), 'utf8')).toBe(readFileSync(join(root, 'expected.xml'), 'utf8'));
  });

  it('a pipe or /dev/stdout is written into, never replaced by a file; a directory is refused', () => {
    const root = mkdtempSync(join(tmpdir(), 'apg-pipe-'));
    const fifo = join(root, 'pipe');
    expect(spawnSync('mkfifo', [fifo]).status).toBe(0);
    // A reader at the other end, as a shell's `cat pipe > copy` is.
    const reader = spawn('sh', ['-c', `cat "${fifo}" > "${join(root, 'copy')}"`]);
    const done = new Promise((resolve) => reader.on('exit', resolve));
    expect(run('convert', BALL, fifo).status).toBe(0);
    return done.then(() => {
      expect(lstatSync(fifo).isFIFO()).toBe(true);
      expect(readFileSync(join(root, 'copy'), 'utf8')).toBe(ball);
      // A character device is written into, and stays one (as root, /dev/null would otherwise become a file).
      expect(run('convert', BALL, '/dev/null').status).toBe(0);
      expect(statSync('/dev/null').isCharacterDevice()).toBe(true);
      const out = run('convert', BALL, '/dev/stdout');
      expect(out.status, out.stderr).toBe(0);
      expect(out.stdout).toBe(ball);
      const folder = run('convert', BALL, root);
      expect(folder.status).toBe(1);
      expect(folder.stderr).toMatch(/cannot be written: it is a directory, not a regular file/);
    });
  });

  it('a stale partial of the output (a run killed in a container, as PID 1) is replaced, not in the way', () => {
    const root = mkdtempSync(join(tmpdir(), 'apg-stale-'));
    writeFileSync(join(root, '.out.apg.xml.1.partial'), 'half');
    expect(run('convert', BALL, join(root, 'out.apg.xml')).status).toBe(0);
    expect(readdirSync(root)).toEqual(['out.apg.xml']);
  });

  it('two long names that begin alike have partial files of their own: clearing one leaves the other', () => {
    const root = mkdtempSync(join(tmpdir(), 'apg-long-'));
    const long = 'frame_'.repeat(20);
    const [a, b] = [join(root, `${long}0007.png`), join(root, `${long}0100.png`)];
    const partialOfA = partialName(a, 4242);
    writeFileSync(partialOfA, 'another task is writing this');
    writeFileSync(partialName(b, 4243), 'left by a killed run');
    removeLeftPartials([b]);
    expect(readdirSync(root)).toEqual([basename(partialOfA)]);
    expect(basename(partialOfA).length).toBeLessThan(100);
  });
});
