import { type ChildProcess, execFileSync, spawn, spawnSync } from 'node:child_process';
import { closeSync, existsSync, mkdirSync, mkdtempSync, openSync, readFileSync, readdirSync, truncateSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { setTimeout as sleep } from 'node:timers/promises';
import { beforeAll, describe, expect, it } from 'vitest';
import { writeSceneFile } from '../../src/cli/writeSceneFile.js';
import { largeScene } from '../support/largeScene.js';

/** Runs the built command, as `npx animation-playground` does (`npm test` builds it first). */
const BIN = 'dist/cli/main.js';
function run(args: string[], options: { nodeOptions?: string[]; stdout?: 'pipe' | 'ignore' } = {}) {
  const result = spawnSync(process.execPath, [...(options.nodeOptions ?? []), BIN, ...args], {
    encoding: 'utf8',
    stdio: ['ignore', options.stdout ?? 'pipe', 'pipe'],
    // A hang is a failure of its own, not a test that never ends; a busy machine three times slower still finishes.
    timeout: 150_000,
    maxBuffer: 1 << 26,
  });
  return { code: result.status, signal: result.signal, stdout: result.stdout ?? '', stderr: result.stderr };
}

/** One line on stderr, no stack trace, exit 1. */
function expectOneLine(r: ReturnType<typeof run>, message: RegExp): void {
  expect([r.code, r.signal]).toEqual([1, null]);
  expect(r.stderr).toMatch(message);
  expect(r.stderr.trimEnd().split('\n')).toHaveLength(1);
  expect(r.stderr).not.toMatch(/\n\s+at /);
}

const BALL = 'examples/bouncing-ball.apg.xml';
const dir = mkdtempSync(join(tmpdir(), 'apg-robust-'));
const partials = () => readdirSync(dir).filter((f) => f.endsWith('.partial'));

describe('the command line on hostile input and output', () => {
  beforeAll(() => {
    if (!existsSync(BIN)) throw new Error(`${BIN} is missing: run npm run build (npm test does)`);
  });

  it('reads a FIFO or a device with the limit, instead of trusting the size it reports', async () => {
    const fifo = join(dir, 'endless.fifo');
    execFileSync('mkfifo', [fifo]);
    // A writer that never stops: the command must refuse at the limit, not read on.
    const writer = spawn(process.execPath, ['-e', `const fs = require('fs'); const fd = fs.openSync(${JSON.stringify(fifo)}, 'w'); const b = Buffer.alloc(65536, 32); try { for (;;) fs.writeSync(fd, b); } catch {}`]);
    const r = run(['validate', fifo, '--max-bytes=1000000']);
    writer.kill();
    expectOneLine(r, /endless\.fifo: the file is larger than the limit of 1000000 bytes\n$/);
    expectOneLine(run(['validate', '/dev/zero', '--max-bytes', '10000000']), /^\/dev\/zero: the file is larger than the limit of 10000000 bytes\n$/);
  });

  it('eval streams its JSON: a million frames in little memory, beside their list', () => {
    for (const frames of ['--frames=0-1000000', '--frames=0-100000x0.1']) {
      const r = run(['eval', BALL, frames, '--object=2'], { nodeOptions: ['--max-old-space-size=64'], stdout: 'ignore' });
      expect([r.code, r.signal, r.stderr]).toEqual([0, null, '']);
    }
    // The same JSON as before, for a range small enough to check.
    const small = JSON.parse(run(['eval', BALL, '--frames=-2-2x0.5', '--object=2', '--object=1']).stdout);
    expect(Object.keys(small)).toEqual(['frames', 'objects']);
    expect(small.frames).toEqual([-2, -1.5, -1, -0.5, 0, 0.5, 1, 1.5, 2]);
    expect(Object.keys(small.objects)).toEqual(['1', '2']);
    expect(small.objects['2'].TRANSLATE_X).toHaveLength(9);
  }, 400_000);

  it('says in one line what is wrong with a file it cannot read or write, naming the file', () => {
    mkdirSync(join(dir, 'a-directory'));
    expectOneLine(run(['validate', join(dir, 'a-directory')]), /a-directory: cannot be read: it is a directory\n$/);
    expectOneLine(run(['info', join(dir, 'missing.apg.xml')]), /missing\.apg\.xml: cannot be read: no such file or directory \(ENOENT\)\n$/);
    expectOneLine(run(['info', join(BALL, 'inside')]), /inside: cannot be read: not a directory \(ENOTDIR\)\n$/);
    expectOneLine(run(['convert', BALL, join(dir, 'no-folder', 'out.apg.xml')]), /out\.apg\.xml: cannot be written: no such file or directory \(ENOENT\)\n$/);
    expectOneLine(run(['convert', BALL, join(dir, 'a-directory')]), /a-directory: cannot be written: it is a directory, not a regular file\n$/);
    const long = join(dir, `${'n'.repeat(300)}.apg.xml`);
    expectOneLine(run(['convert', BALL, long]), /cannot be written: name too long \(ENAMETOOLONG\)\n$/);
    // A name just within the system's 255 bytes is written, though its partial file would be longer than that.
    const longest = join(dir, `${'n'.repeat(255 - '.apg.xml'.length)}.apg.xml`);
    expect(run(['convert', BALL, longest]).code).toBe(0);
    expect(partials()).toEqual([]);
  });

  it('a file longer than the longest string JavaScript holds is read in pieces, and refused for what it holds', () => {
    const huge = join(dir, 'huge.apg.xml');
    // A sparse file of NUL bytes, 540 MB: more than V8's 2^29 - 24 characters.
    closeSync(openSync(huge, 'w'));
    truncateSync(huge, 540_000_000);
    expectOneLine(run(['validate', huge, '--max-bytes=600000000']), /huge\.apg\.xml: line 1: disallowed character\.?\n$/);
  });

  it('refuses option values that are none, and names the file an error is in, whatever the order of arguments', () => {
    expectOneLine(run(['validate', BALL, '--max-bytes=abc']), /^--max-bytes wants a whole number, not "abc"\n$/);
    expectOneLine(run(['validate', BALL, '--max-bytes=-5']), /^--max-bytes wants a whole number, not "-5"\n$/);
    expectOneLine(run(['eval', BALL, '--object=abc']), /^--object abc: no object with that id\n$/);
    const bad = join(dir, 'bad.apg.xml');
    writeFileSync(bad, readFileSync(BALL, 'utf8').replace('Value="4"', 'Value="NaN"'));
    expectOneLine(run(['eval', '--frames=0-1', bad]), new RegExp(`^${bad.replace(/[.]/g, '\\.')}: line \\d+, <Keyframe>: Value="NaN" is not a finite number\n$`));
    expectOneLine(run(['eval', BALL, '--frames=0-2000000']), /^--frames "0-2000000": frame 2000000 in "0-2000000" lies beyond Blender's frame range ±1048574\n$/);
    // validate checks every file it is given, and says which ones fail.
    const both = run(['validate', BALL, bad]);
    expect(both.code).toBe(1);
    expect(both.stdout).toMatch(/^examples\/bouncing-ball\.apg\.xml: valid, /);
    expect(both.stderr).toMatch(/bad\.apg\.xml: line \d+, <Keyframe>: Value="NaN"/);
    // The other commands take as many files as they use.
    expect(run(['info', BALL, bad]).code).toBe(2);
  });

  it('Ctrl+C or SIGTERM during convert remove the partial file and exit 130 or 143', async () => {
    const big = join(dir, 'big.apg.xml');
    writeSceneFile(largeScene(300, 100), big);
    for (const [signal, code] of [
      ['SIGINT', 130],
      ['SIGTERM', 143],
    ] as const) {
      const out = join(dir, `interrupted-${signal}.apg.xml`);
      const child: ChildProcess = spawn(process.execPath, [BIN, 'convert', big, out], { stdio: 'ignore' });
      const exited = new Promise<[number | null, string | null]>((resolve) => child.on('exit', (c, s) => resolve([c, s])));
      // Interrupt it while it writes: once its partial file is there.
      while (partials().length === 0 && child.exitCode === null) await sleep(2);
      child.kill(signal);
      expect(await exited).toEqual([code, null]);
      expect(partials()).toEqual([]);
      expect(existsSync(out)).toBe(false);
    }
  });
});
