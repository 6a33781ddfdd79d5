import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, readdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { Evaluator } from '../../src/core/Evaluator.js';
import type { Scene } from '../../src/core/Scene.js';
import { readScene } from '../../src/io/readScene.js';

/** Runs the built command, as `npx animation-playground` does (`npm test` builds it first). */
const BIN = 'dist/cli/main.js';
function run(...args: string[]) {
  const result = spawnSync(process.execPath, [BIN, ...args], { encoding: 'utf8' });
  return { code: result.status, stdout: result.stdout, stderr: result.stderr };
}

const BALL = 'examples/bouncing-ball.apg.xml';
const dir = mkdtempSync(join(tmpdir(), 'apg-retime-'));
const load = (file: string): Scene => readScene(readFileSync(file, 'utf8'));

/** Every channel of every object of `after` at frame `map(f)` equals `before` at f, over the scene's range and beyond. */
function expectSameAnimation(before: Scene, after: Scene, map: (frame: number) => number, objectIds?: readonly number[]): void {
  const was = new Evaluator(before);
  const now = new Evaluator(after);
  const a = new Float64Array(was.outputLength);
  const b = new Float64Array(now.outputLength);
  const ids = objectIds ?? was.objectIds;
  for (let f = before.time.frameStart - 20; f <= before.time.frameEnd + 20; f += 0.25) {
    was.evaluate(f, a);
    now.evaluate(map(f), b);
    for (const id of ids) {
      const from = was.offsetOf(id);
      const to = now.offsetOf(id);
      const count = before.requireObject(id).channels.length;
      for (let c = 0; c < count; c++) expect(Math.abs(b[to + c]! - a[from + c]!)).toBeLessThan(1e-9);
    }
  }
}

describe('animation-playground retime', () => {
  beforeAll(() => {
    if (!existsSync(BIN)) throw new Error(`${BIN} is missing: run npm run build (npm test does)`);
  });

  it('--scale K: all keys scale in time about frame 0, each curve keeping its shape; the range stays', () => {
    const out = join(dir, 'slow.apg.xml');
    const r = run('retime', BALL, out, '--scale', '2');
    expect(r.code).toBe(0);
    expect(r.stdout).toBe(`${BALL} → ${out}: keys of all objects scaled in time by 2 about frame 0\n`);
    const before = load(BALL);
    const after = load(out);
    expect(after.time).toEqual(before.time);
    expectSameAnimation(before, after, (f) => 2 * f);
  });

  it('--about FRAME and --object ID: only the given objects, about that frame', () => {
    const out = join(dir, 'ball-fast.apg.xml');
    const r = run('retime', BALL, out, '--scale=0.5', '--about=-12', '--object', '2');
    expect(r.code).toBe(0);
    expect(r.stdout).toContain('keys of object 2 scaled in time by 0.5 about frame -12');
    const before = load(BALL);
    const after = load(out);
    expectSameAnimation(before, after, (f) => -12 + (f + 12) * 0.5, [2]);
    const others = before.objects.map((o) => o.id).filter((id) => id !== 2);
    expectSameAnimation(before, after, (f) => f, others);
  });

  it('--fps N: keys, range and current frame scale by N / fps; the animation plays the same in seconds', () => {
    const out = join(dir, 'thirty.apg.xml');
    const r = run('retime', BALL, out, '--fps', '30');
    expect(r.code).toBe(0);
    expect(r.stdout).toContain('converted from 24 to 30 fps');
    const before = load(BALL);
    const after = load(out);
    expect(after.time).toEqual({ frameStart: 0, frameEnd: 60, framesPerSecond: 30 });
    expectSameAnimation(before, after, (f) => (f / 24) * 30);
    // Back to 24: the same animation.
    const back = join(dir, 'back.apg.xml');
    expect(run('retime', out, back, '--fps=24').code).toBe(0);
    expectSameAnimation(before, load(back), (f) => f);
  });

  it('bad values and refused edits: one line on stderr, exit 1, no output file', () => {
    const cases: [string[], RegExp][] = [
      [['--scale', '0'], /^a time scale must be a positive finite number, not 0\n$/],
      [['--scale=-2'], /^a time scale must be a positive finite number, not -2\n$/],
      [['--scale', 'fast'], /^--scale wants a number, not "fast"\n$/],
      [['--scale', '2', '--about', 'x'], /^--about wants a number, not "x"\n$/],
      [['--scale', '2', '--object', '999'], /^--object 999: no object with that id\n$/],
      // All keys onto one frame: 1e6 + (f - 1e6) · 1e-17 rounds to 1e6 for every key.
      [['--scale', '1e-17', '--about', '1000000'], /^object 2 "Ball", TRANSLATE_X: two keys on frame 1000000\n$/],
      [['--scale', '100000'], /^object 2 "Ball", TRANSLATE_X: key \d+ would move from frame \d+ to \d+, beyond Blender's frame range ±1048574\n$/],
      [['--fps', '0'], /^frames per second must be a positive number, not 0\n$/],
      [['--fps', 'PAL'], /^--fps wants a number, not "PAL"\n$/],
    ];
    for (const [args, message] of cases) {
      const out = join(dir, `refused-${args.join('_').replace(/\W/g, '')}.apg.xml`);
      const r = run('retime', BALL, out, ...args);
      expect(r.code, args.join(' ')).toBe(1);
      expect(r.stderr).toMatch(message);
      expect(existsSync(out)).toBe(false);
    }
    expect(readdirSync(dir).filter((f) => f.includes('.partial'))).toEqual([]);
  });

  it('usage mistakes exit 2 with the usage', () => {
    const out = join(dir, 'usage.apg.xml');
    for (const args of [[], ['--scale', '2', '--fps', '30'], ['--fps', '30', '--about', '3'], ['--fps', '30', '--object', '2']]) {
      const r = run('retime', BALL, out, ...args);
      expect(r.code, args.join(' ')).toBe(2);
      expect(r.stderr).toMatch(/retime (needs exactly one of --scale K and --fps N|--fps takes no --about or --object)\n/);
      expect(r.stderr).toContain('retime IN OUT --scale K [--about FRAME] [--object ID ...]');
    }
    expect(run('retime', BALL, '--scale', '2').code).toBe(2);
    expect(existsSync(out)).toBe(false);
  });
});
