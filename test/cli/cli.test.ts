import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { Evaluator } from '../../src/core/Evaluator.js';
import { kindChannels } from '../../src/core/kinds.js';
import { worldMatrices } from '../../src/core/worldPose.js';
import { FILE_VERSION } from '../../src/io/fileFormat.js';
import { readScene } from '../../src/io/readScene.js';

/** Runs the built command, as `npx animation-playground` does (`npm test` builds it first). */
const BIN = 'dist/cli/main.js';
function run(...args: string[]) {
  const result = spawnSync(process.execPath, [BIN, ...args], { encoding: 'utf8' });
  return { code: result.status, stdout: result.stdout, stderr: result.stderr };
}

const BALL = 'examples/bouncing-ball.apg.xml';
const STAGE = 'examples/stage-lights.apg.xml';
const dir = mkdtempSync(join(tmpdir(), 'apg-cli-'));

describe('animation-playground command', () => {
  beforeAll(() => {
    if (!existsSync(BIN)) throw new Error(`${BIN} is missing: run npm run build (npm test does)`);
  });

  it('validate: exit 0 with a one-line summary', () => {
    const r = run('validate', BALL);
    expect(r.code).toBe(0);
    expect(r.stdout).toMatch(/^examples\/bouncing-ball\.apg\.xml: valid, 4 objects, 38 keys, frames 0\.\.48 at 24 fps\n$/);
  });

  it('validate: exit 1 with the error, naming line and element', () => {
    const bad = join(dir, 'bad.apg.xml');
    writeFileSync(bad, readFileSync(BALL, 'utf8').replace('Value="4"', 'Value="NaN"'));
    const r = run('validate', bad);
    expect(r.code).toBe(1);
    expect(r.stderr).toMatch(/bad\.apg\.xml: line \d+, <Keyframe>: Value="NaN" is not a finite number/);
  });

  it('validate: refuses a file over --max-bytes before reading it', () => {
    const r = run('validate', BALL, '--max-bytes', '100');
    expect(r.code).toBe(1);
    expect(r.stderr).toMatch(/larger than the limit of 100 bytes/);
  });

  it('info: objects, channels with key counts, frame range', () => {
    const r = run('info', BALL);
    expect(r.code).toBe(0);
    expect(r.stdout).toContain('2 Sphere "Ball"');
    expect(r.stdout).toMatch(/TRANSLATE_Y\s+5 keys, frames 0\.\.48/);
    expect(r.stdout).toMatch(/Camera "Camera", looks at \d+/);
  });

  it('info and eval: easing and cycles, evaluated as the core evaluates them', () => {
    // The ball's height bounces out of every key and repeats, mirrored, after its last key.
    const file = join(dir, 'eased.apg.xml');
    const text = readFileSync(BALL, 'utf8')
      .replace(/(<Channel Type="TRANSLATE_Y" Extrapolation="CONSTANT">)/, '$1<Cycles Before="NONE" After="MIRROR" BeforeCount="0" AfterCount="2"/>')
      .replace(/(<Keyframe Id="\d+" Frame="0" Value="4" Handle="\w+" Interpolation=")BEZIER"/, '$1BOUNCE" Easing="EASE_IN_OUT"');
    writeFileSync(file, text);
    const r = run('info', file);
    expect(r.code).toBe(0);
    expect(r.stdout).toMatch(/TRANSLATE_Y\s+5 keys, frames 0\.\.48, eased: BOUNCE \(EASE_IN_OUT\), cycles: NONE×0 before, MIRROR×2 after/);
    const ball = readScene(text).objects.find((o) => o.name === 'Ball')!;
    const evaluated = run('eval', file, '--frames=0:150:0.5', `--object=${ball.id}`);
    expect(evaluated.code).toBe(0);
    const heights: number[] = JSON.parse(evaluated.stdout).objects[ball.id].TRANSLATE_Y;
    const evaluator = new Evaluator(readScene(text));
    heights.forEach((h, i) => expect(h).toBe(evaluator.evaluateChannel(ball.id, 'TRANSLATE_Y', i * 0.5)));
    // Mirrored after the last key: frame 48 + d shows frame 48 - d, up to two cycles.
    expect(heights[2 * 60]).toBeCloseTo(heights[2 * 36]!, 12);
  });

  it("eval: JSON of all the object's channels at negative and fractional frames", () => {
    const r = run('eval', BALL, '--frames=-20:70:0.125', '--object', '2');
    expect(r.code).toBe(0);
    const json = JSON.parse(r.stdout);
    expect(json.frames[0]).toBe(-20);
    expect(json.frames.at(-1)).toBe(70);
    expect(json.frames.length).toBe(721);
    expect(Object.keys(json.objects)).toEqual(['2']);
    expect(Object.keys(json.objects['2'])).toEqual(kindChannels('Sphere').map((s) => s.type));
    expect(json.objects['2'].WORLD).toBeUndefined();
    // The same numbers as the library gives.
    const evaluator = new Evaluator(readScene(readFileSync(BALL, 'utf8')));
    json.frames.forEach((f: number, i: number) =>
      expect(json.objects['2'].TRANSLATE_Y[i]).toBe(evaluator.evaluateChannel(2, 'TRANSLATE_Y', f)),
    );
  });

  it("eval --world: each object's world matrix per frame, from the one world pose", () => {
    const r = run('eval', STAGE, '--frames=0:72:4.5', '--world');
    expect(r.code).toBe(0);
    const json = JSON.parse(r.stdout);
    const scene = readScene(readFileSync(STAGE, 'utf8'));
    const evaluator = new Evaluator(scene);
    const values = new Float64Array(evaluator.outputLength);
    const matrices = new Float64Array(scene.objects.length * 16);
    expect(Object.keys(json.objects).length).toBe(scene.objects.length);
    json.frames.forEach((f: number, i: number) => {
      evaluator.evaluate(f, values);
      worldMatrices(scene.objects, values, evaluator.objectOffsets, matrices);
      scene.objects.forEach((o, n) => {
        // JSON has no −0.
        expect(json.objects[o.id].WORLD[i]).toEqual(Array.from(matrices.subarray(n * 16, n * 16 + 16), (v) => v + 0));
      });
    });
    // The ball turns half a turn about Y in quaternions: at the end its X axis points along −X.
    const ball = scene.objects.find((o) => o.name === 'Ball')!;
    const last = json.objects[ball.id].WORLD.at(-1);
    expect(last[0]).toBeCloseTo(-1, 12);
    expect(last.slice(12, 15)).toEqual([0, 1, 0]);
  });

  it('eval: a bad --frames or --object is a usage error', () => {
    expect(run('eval', BALL, '--frames=5:1:1').code).toBe(2);
    expect(run('eval', BALL, '--object', '999').stderr).toMatch(/no object with that id/);
  });

  it('convert: rewrites a seed file in the current version', () => {
    const seed = join(dir, 'seed.xml');
    writeFileSync(
      seed,
      '<AnimationPlaygroundFile><Scene><Time FrameStart="0" FrameEnd="24" FrameCurrent="0"/><ObjectIndex>' +
        '<Object Type="Cube" Id="1"><KeyframeIndex><Channel Type="TRANSLATE_X"><Keyframe Id="2" Frame="0" Value="1"/>' +
        '</Channel></KeyframeIndex></Object></ObjectIndex></Scene></AnimationPlaygroundFile>',
    );
    const out = join(dir, 'converted.apg.xml');
    expect(run('convert', seed, out).code).toBe(0);
    const text = readFileSync(out, 'utf8');
    expect(text).toContain(`<AnimationPlaygroundFile Version="${FILE_VERSION}">`);
    expect(text).toContain('Handle="AUTO_CLAMPED"');
    expect(run('validate', out).code).toBe(0);
  });

  it('a missing file or unknown command fails clearly', () => {
    expect(run('validate', join(dir, 'nope.xml')).stderr).toMatch(/ENOENT|no such file/);
    expect(run('frobnicate').code).toBe(2);
  });
});
