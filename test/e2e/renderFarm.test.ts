import { type ChildProcess } from 'node:child_process';
import { mkdtempSync, readFileSync, readdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { runCli } from '../support/runCli.js';

/**
 * The command-line renderer as a render farm runs it: tasks that each render a chunk of the frame list, started at
 * once, killed and retried. Small pictures, so that four browsers at once fit on a small machine.
 */
const BALL = 'examples/bouncing-ball.apg.xml';
const FRAMES = '0-11';
const root = mkdtempSync(join(tmpdir(), 'apg-farm-'));
const render = (out: string, ...more: string[]) => ['render', BALL, '--frames', FRAMES, '--size', '64x36', '--output', `${out}/ball_####.png`, ...more];

/** Every file of a folder with its bytes. */
function contents(dir: string): Map<string, Buffer> {
  return new Map(readdirSync(dir).sort().map((name) => [name, readFileSync(join(dir, name))]));
}

let reference: Map<string, Buffer>;

/**
 * Resolves when the render says it has written its `count`-th frame (its progress line on stderr, written once the
 * frame's file is complete): the moment to stop it, told by the render itself rather than found by polling.
 */
function framesWritten(child: ChildProcess, count: number): Promise<void> {
  return new Promise((resolve) => {
    let said = '';
    const heard = (data: Buffer) => {
      said += data.toString();
      if (!new RegExp(`\\(${count}/\\d+\\)`).test(said)) return;
      child.stderr!.off('data', heard);
      resolve();
    };
    child.stderr!.on('data', heard);
  });
}

beforeAll(async () => {
  const r = await runCli(render(join(root, 'one')));
  expect(r.code, r.stderr).toBe(0);
  reference = contents(join(root, 'one'));
  expect(reference.size).toBe(12);
}, 120_000);

describe('render on a farm', () => {
  it('four tasks started at once with JOB_COMPLETION_INDEX 0..3 write exactly the files of one run, byte for byte', async () => {
    const out = join(root, 'tasks');
    const results = await Promise.all([0, 1, 2, 3].map((index) => runCli(render(out, '--chunk-size', '3'), { JOB_COMPLETION_INDEX: String(index) })));
    for (const [index, r] of results.entries()) {
      expect(r.code, r.stderr).toBe(0);
      expect(r.stderr).toContain(`chunk ${index} of 4 (3 of 12 frames)`);
    }
    expect(contents(out)).toEqual(reference);
  }, 240_000);

  it('a task killed while rendering leaves no partial file, and its retry with --skip-existing renders only the rest', async () => {
    const out = join(root, 'killed');
    let child: ChildProcess | undefined;
    let third: Promise<void> | undefined;
    const first = runCli(render(out), {}, (c) => {
      child = c;
      third = framesWritten(c, 3);
    });
    // Kill it without warning the moment it says its third frame is written: some frames, not all.
    await third;
    child!.kill('SIGKILL');
    expect((await first).signal).toBe('SIGKILL');
    const written = readdirSync(out).filter((n) => n.endsWith('.png'));
    expect(written.length).toBeLessThan(12);
    // What is there under a frame's name is complete: the same bytes as the whole run's.
    for (const name of written) expect(readFileSync(join(out, name)).equals(reference.get(name)!), name).toBe(true);

    const retry = await runCli(render(out, '--skip-existing'));
    expect(retry.code, retry.stderr).toBe(0);
    expect(retry.stderr).toContain(`${12 - written.length} to render, ${written.length} already there`);
    // Nothing beside the frames: a partial file the kill left behind is gone too.
    expect(contents(out)).toEqual(reference);

    // Once all is there, a retry has nothing to do and starts no browser.
    const again = await runCli(render(out, '--skip-existing'), { CHROMIUM_PATH: '/nonexistent/chromium' });
    expect(again.code, again.stderr).toBe(0);
    expect(again.stderr).toContain('0 to render, 12 already there');
  }, 240_000);

  it("a pattern's folder that cannot be made is said before a browser starts, even on procfs", async () => {
    // Node's recursive mkdir never returns there; the folders are made one at a time, the first refusal said.
    const r = await runCli(['render', BALL, '--output', '/proc/self/x/y_####.png'], { CHROMIUM_PATH: '/nonexistent/chromium' });
    expect(r.code).toBe(1);
    expect(r.stderr.trim().split('\n').at(-1)).toMatch(/^\/proc\/self\/x: cannot be made: /);
  }, 60_000);

  it('a task stopped with SIGTERM, sent to it and its browser as a farm sends it, exits 143 and leaves no partial file', async () => {
    const out = join(root, 'stopped');
    let child: ChildProcess | undefined;
    let second: Promise<void> | undefined;
    const run = runCli(render(out), {}, (c) => {
      child = c;
      second = framesWritten(c, 2);
    }, true);
    await second;
    process.kill(-child!.pid!, 'SIGTERM');
    const stopped = await run;
    expect([stopped.code, stopped.signal], stopped.stderr).toEqual([143, null]);
    expect(readdirSync(out).filter((n) => n.includes('.partial'))).toEqual([]);
  }, 120_000);

  it.each([
    [['--frames', '1-10x0'], /^--frames "1-10x0": .*step may not be 0/],
    [['--frames', '1-'], /^--frames "1-": "1-" is not a frame/],
    [['--camera', 'Nobody'], /--camera "Nobody" is no camera of the scene \(its cameras: "Camera"\)/],
    [['--chunk-size', '5', '--task-index', '10'], /there is no task 10: 49 frames in chunks of 5 make 10 chunks, tasks 0 to 9/],
    [['--size', '640-480'], /--size wants WIDTHxHEIGHT/],
    [['--size', '8x8'], /render width must be a whole number of pixels from 16/],
    [['--output', 'out/ball.png'], /has no place for the frame number/],
    // The number in a folder that '..' leaves: every frame would be one file.
    [['--output', 'o/####/../x.png'], /--output "o\/####\/..\/x.png" names frames 0 and 1 both .*o\/x.png/],
    [['--video', 'out/ball.avi'], /--video writes \.mp4 \(H\.264\) or \.webm \(VP9\), not "ball\.avi"/],
    [['--video', 'out/ball.mp4', '--chunk-size', '4'], /--video takes no --chunk-size: a video is one file/],
    [['--video', 'out/ball.mp4', '--frames', '1-10x2'], /--video renders frames that follow one another \(such as 1-5\), not "1-10x2"/],
  ])('refuses %j in one line, before Chromium starts', async (args, message) => {
    const r = await runCli(['render', BALL, ...args], { CHROMIUM_PATH: '/nonexistent/chromium' });
    expect(r.code).toBe(1);
    expect(r.stderr).toMatch(message);
    expect(r.stderr.trim().split('\n')).toHaveLength(1);
  });
});
