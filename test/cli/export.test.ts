import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import validator from 'gltf-validator';
import { beforeAll, describe, expect, it } from 'vitest';

/** Runs the built command, as `npx animation-playground` does (`npm test` builds it first). */
const BIN = 'dist/cli/main.js';
function run(...args: string[]) {
  const result = spawnSync(process.execPath, [BIN, ...args], { encoding: 'utf8' });
  return { code: result.status, stdout: result.stdout, stderr: result.stderr };
}

const BALL = 'examples/bouncing-ball.apg.xml';
const dir = mkdtempSync(join(tmpdir(), 'apg-export-'));

function gltfJson(file: string) {
  const bytes = readFileSync(file);
  if (file.endsWith('.gltf')) return JSON.parse(bytes.toString('utf8'));
  return JSON.parse(bytes.subarray(20, 20 + bytes.readUInt32LE(12)).toString('utf8'));
}

describe('animation-playground export', () => {
  beforeAll(() => {
    if (!existsSync(BIN)) throw new Error(`${BIN} is missing: run npm run build (npm test does)`);
  });

  it('writes a valid .glb and a .gltf with the buffer inside, animation named after the file', async () => {
    for (const name of ['ball.glb', 'ball.gltf']) {
      const out = join(dir, name);
      const r = run('export', BALL, out);
      expect(r.code, r.stderr).toBe(0);
      expect(r.stdout).toMatch(/frames 0\.\.48, \d+ bytes; tracks from keys: \d+ STEP, \d+ LINEAR, \d+ CUBICSPLINE; sampled: \d+ \(\d+ samples, \d+ intervals split to the tolerance\)\n$/);
      const report = await validator.validateBytes(new Uint8Array(readFileSync(out)));
      expect([report.issues.numErrors, report.issues.numWarnings]).toEqual([0, 0]);
      const json = gltfJson(out);
      expect(json.animations[0].name).toBe('bouncing-ball');
      expect(json.nodes.map((n: { name: string }) => n.name)).toEqual(['Floor', 'Ball', 'Ball.mesh', 'Camera target', 'Camera']);
      if (name.endsWith('.gltf')) expect(json.buffers[0].uri).toMatch(/^data:application\/octet-stream;base64,/);
    }
  });

  it('--frames with negative frames sets glTF time 0 at the first; --include-hidden adds hidden objects', () => {
    const scene = readFileSync(BALL, 'utf8').replace('Name="Ball" Visible="1"', 'Name="Ball" Visible="0"');
    const hidden = join(dir, 'hidden.apg.xml');
    writeFileSync(hidden, scene);
    const out = join(dir, 'range.glb');
    const r = run('export', hidden, out, '--frames=-12-24');
    expect(r.code, r.stderr).toBe(0);
    expect(r.stdout).toContain(': frames -12..24, ');
    const json = gltfJson(out);
    const input = json.accessors[json.animations[0].samplers[0].input];
    expect([input.min[0], input.max[0]]).toEqual([0, Math.fround(36 / 24)]);
    const all = join(dir, 'all.glb');
    expect(run('export', hidden, all, '--include-hidden').code).toBe(0);
    expect(gltfJson(all).nodes.length).toBeGreaterThan(json.nodes.length);
  });

  it('refuses an empty range, a bad range, a bad extension and an unwritable output in one line, leaving no file', () => {
    const cases: [string[], RegExp][] = [
      // --frames as every command reads it, where export takes one range of frames that follow one another.
      [['--frames', '10-5'], /^--frames "10-5": export takes one range of frames that follow one another, such as 5-10\n$/],
      [['--frames', '0-48x2'], /^--frames "0-48x2": export takes one range of frames that follow one another, such as 0-48\n$/],
      [['--frames', '0-10,20-30'], /^--frames "0-10,20-30": export takes one range of frames that follow one another, such as 0-30\n$/],
      [['--frames', '0-10y2'], /^--frames "0-10y2": export takes one range/],
      [['--frames', '0-10:2'], /^--frames "0-10:2": export takes one range/],
      [['--frames', '0.5-10'], /^--frames "0.5-10": "0.5-10" has a fraction: export takes a range of whole frames\n$/],
      // One frame would make samplers of one sample, which the validator refuses; a million, more than is written.
      [['--frames=5'], /^--frames "5": export takes a range of two frames or more, such as 5-6\n$/],
      [['--frames=5-5'], /^--frames "5-5": export takes a range of two frames or more, such as 5-6\n$/],
      [['--frames=0-1000000'], /^frames 0:1000000 take 1000002 samples a track, more than the 1000000 a file holds here\n$/],
      [['--frames=0-2000000'], /^--frames "0-2000000": frame 2000000 in "0-2000000" lies beyond Blender's frame range ±1048574\n$/],
      [['--frames', 'ten'], /^--frames "ten": "ten" is not a frame \(5\), a range \(1-10\) or a range with a step \(1-10x2, 1-10y2, 1-10:2\)\n$/],
      // The form export took before.
      [['--frames=-12:24'], /^--frames "-12:24": "-12:24" is not a frame .*: START:END is written -12-24\n$/],
      [['--tolerance', '2'], /^the tolerance must be from 0.000001 to 1, not 2\n$/],
      [['--tolerance', 'fine'], /^--tolerance wants a number, not "fine"\n$/],
    ];
    for (const [options, message] of cases) {
      const r = run('export', BALL, join(dir, 'refused.glb'), ...options);
      expect(r.code).toBe(1);
      expect(r.stderr).toMatch(message);
    }
    expect(run('export', BALL, join(dir, 'scene.obj')).stderr).toBe('export writes .glb or .gltf, not "scene.obj"\n');
    const r = run('export', BALL, join(dir, 'missing-folder', 'x.glb'));
    expect([r.code, r.stderr]).toEqual([1, `${join(dir, 'missing-folder', 'x.glb')}: cannot be written: no such file or directory (ENOENT)\n`]);
    // A rate that validate takes, whose samples no 32-bit time tells apart.
    const fast = join(dir, 'fast.apg.xml');
    writeFileSync(fast, readFileSync(BALL, 'utf8').replace(/FramesPerSecond="[^"]*"/, 'FramesPerSecond="1e300"'));
    expect(run('validate', fast).code).toBe(0);
    const refused = run('export', fast, join(dir, 'refused.glb'));
    expect([refused.code, refused.stderr]).toEqual([1, 'at 1e+300 frames a second, the frames of 0:48 are closer in time than a glTF file\'s 32-bit times tell apart\n']);
    // Nor is it a video's rate: said before a browser starts.
    const video = run('render', fast, '--video', join(dir, 'refused.webm'));
    expect([video.code, video.stderr]).toEqual([1, "--video plays at most 1000 frames a second, not the scene's 1e+300: convert it with retime --fps\n"]);
    const bad = join(dir, 'bad.apg.xml');
    writeFileSync(bad, readFileSync(BALL, 'utf8').replace('Value="4"', 'Value="NaN"'));
    expect(run('export', bad, join(dir, 'refused.glb')).code).toBe(1);
    expect(readdirSync(dir).filter((f) => f.startsWith('refused') || f.includes('.partial'))).toEqual([]);
  });

  it('--frames takes a range however it is written, as long as its frames follow one another', () => {
    for (const [spec, range] of [['0-24', '0..24'], ['0-10,11-24', '0..24'], ['0-24x1', '0..24'], ['-0-24', '0..24'], ['3,4', '3..4']]) {
      const r = run('export', BALL, join(dir, 'range.glb'), `--frames=${spec}`);
      expect(r.code, r.stderr).toBe(0);
      expect(r.stdout).toContain(`: frames ${range}, `);
    }
  });
});
