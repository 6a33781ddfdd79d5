import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { Evaluator } from '../../src/core/Evaluator.js';
import { kindChannels } from '../../src/core/kinds.js';
import { worldMatrices } from '../../src/core/worldPose.js';
import { FILE_VERSION } from '../../src/io/fileFormat.js';
import { readScene } from '../../src/io/readScene.js';
import { writeScene } from '../../src/io/writeScene.js';
import { createChannel } from '../../src/core/Channel.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import { DEFAULT_FOLLOW, arcLengthOf } from '../../src/core/path/FollowPath.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';

/** Runs the built command, as `npx animation-playground` does (`npm test` builds it first). */
const BIN = 'dist/cli/main.js';
function run(...args: string[]) {
  // A render that got past its checks would fail to start a browser here, rather than render.
  const result = spawnSync(process.execPath, [BIN, ...args], { encoding: 'utf8', env: { ...process.env, CHROMIUM_PATH: '/nonexistent/chromium' } });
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
    const evaluated = run('eval', file, '--frames=0-150x0.5', `--object=${ball.id}`);
    expect(evaluated.code).toBe(0);
    const heights: number[] = JSON.parse(evaluated.stdout).objects[ball.id].TRANSLATE_Y;
    const evaluator = new Evaluator(readScene(text));
    heights.forEach((h, i) => expect(h).toBe(evaluator.evaluateChannel(ball.id, 'TRANSLATE_Y', i * 0.5)));
    // Mirrored after the last key: frame 48 + d shows frame 48 - d, up to two cycles.
    expect(heights[2 * 60]).toBeCloseTo(heights[2 * 36]!, 12);
  });

  it("eval: JSON of all the object's channels at negative and fractional frames", () => {
    const r = run('eval', BALL, '--frames=-20-70x0.125', '--object', '2');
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

  it('eval --world and info: an object on a path is where the path puts it at its keyed distance', () => {
    const scene = new Scene();
    scene.insertObject(new SceneObject(1, 'Path', { name: 'Rail', translation: { x: 0, y: 2, z: 0 }, rotation: { x: 0, y: 90, z: 0 } }));
    const cart = new SceneObject(2, 'Cube', { name: 'Cart', follow: { ...DEFAULT_FOLLOW, path: 1 } });
    scene.insertObject(cart);
    const length = arcLengthOf(scene.requireObject(1).spline!).length;
    scene.setChannel(2, createChannel('PATH_DISTANCE', [createKeyframe(10, 0, 0), createKeyframe(11, 48, length)], 'CONSTANT'));
    const file = join(dir, 'rail.apg.xml');
    writeFileSync(file, writeScene(scene));
    expect(run('info', file).stdout).toMatch(/2 Cube "Cart", follows 1\n/);
    const r = run('eval', file, '--frames=0-48x12', '--world', '--object', '2');
    expect(r.code).toBe(0);
    const json = JSON.parse(r.stdout);
    const arc = arcLengthOf(scene.requireObject(1).spline!);
    json.frames.forEach((f: number, i: number) => {
      const d = json.objects['2'].PATH_DISTANCE[i];
      const [x, , z] = arc.pointAt(d);
      // The rail turned a quarter about Y and lifted by 2: (x, y, z) of the spline goes to (z, y + 2, −x).
      const at = json.objects['2'].WORLD[i].slice(12, 15);
      expect(at[0]).toBeCloseTo(z!, 12);
      expect(at[1]).toBeCloseTo(2, 12);
      expect(at[2]).toBeCloseTo(-x!, 12);
      expect(f).toBe(i * 12);
    });
  });

  it("eval --world: each object's world matrix per frame, from the one world pose", () => {
    const r = run('eval', STAGE, '--frames=0-72x4.5', '--world');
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

  it('eval --frames takes the frame spec of render: a list, descending, negative, with decimals', () => {
    const evaluator = new Evaluator(readScene(readFileSync(BALL, 'utf8')));
    for (const [spec, frames] of [
      ['0,12.5,24,-3', [0, 12.5, 24, -3]],
      ['3-1,10-12x2', [3, 2, 1, 10, 12]],
      ['-2--1x0.25', [-2, -1.75, -1.5, -1.25, -1]],
      // Each frame as typed, not a sum's rounding error (0.30000000000000004).
      ['0-1x0.1', [0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1]],
      ['1-10:3', [1, 4, 7, 10, 3, 5, 9, 2, 6, 8]],
    ] as const) {
      const r = run('eval', BALL, `--frames=${spec}`, '--object=2');
      expect(r.code, r.stderr).toBe(0);
      const json = JSON.parse(r.stdout);
      expect(json.frames).toStrictEqual(frames);
      expect(json.objects['2'].TRANSLATE_Y).toStrictEqual(frames.map((f) => evaluator.evaluateChannel(2, 'TRANSLATE_Y', f)));
    }
  });

  it('a bad --frames is input it cannot use, said alike by eval, export and render: exit 1, the option, the spec and the part', () => {
    const commands = [['eval', BALL], ['export', BALL, join(dir, 'refused.glb')], ['render', BALL, '--output', join(dir, 'refused_####.png')]];
    const cases: [string, string][] = [
      ['1-', '"1-" is not a frame'],
      ['1,5-1x0', '"5-1x0": the step may not be 0'],
      ['0-2000000', `frame 2000000 in "0-2000000" lies beyond Blender's frame range ±1048574`],
      [' , ', 'it names no frames'],
      // The form eval took before, which every command now says in the one grammar.
      ['5:1:1', '"5:1:1" is not a frame'],
    ];
    for (const command of commands) {
      for (const [spec, said] of cases) {
        const r = run(...command, `--frames=${spec}`);
        expect([r.code, r.stdout], `${command[0]} --frames=${spec}`).toStrictEqual([1, '']);
        expect(r.stderr.startsWith(`--frames "${spec}": `), r.stderr).toBe(true);
        expect(r.stderr).toContain(said);
        expect(r.stderr.split('\n')).toHaveLength(2);
      }
    }
    expect(run('eval', BALL, '--frames=5:1:1').stderr).toMatch(/: START:END:STEP is written 5-1x1\n$/);
    expect(readdirSync(dir).filter((f) => f.startsWith('refused'))).toStrictEqual([]);
  });

  it('eval takes decimals in --frames, as many frames as it evaluates; render refuses them, saying why', () => {
    const fine = run('eval', BALL, '--frames=0-10x0.0000001');
    expect([fine.code, fine.stdout, fine.stderr]).toStrictEqual([1, '', '--frames "0-10x0.0000001": "0-10x0.0000001" names 100000001 frames, 10000000 at most\n']);
    const render = run('render', BALL, '--frames=1-2x0.5', '--output', join(dir, 'refused_####.png'));
    expect([render.code, render.stderr]).toStrictEqual([1, '--frames "1-2x0.5": "1-2x0.5" has a fraction: a render draws whole frames\n']);
    expect(run('render', BALL, '--frames=12.5').stderr).toBe('--frames "12.5": "12.5" has a fraction: a render draws whole frames\n');
  });

  it('eval: an --object that is not in the scene is refused', () => {
    expect(run('eval', BALL, '--object', '999').stderr).toMatch(/no object with that id/);
  });

  it('the usage gives --frames SPEC to every command that takes frames, and says what SPEC is once', () => {
    const usage = run('--help').stdout;
    for (const command of ['eval FILE [--frames SPEC]', 'export IN OUT.glb|OUT.gltf [--frames SPEC]', 'render FILE [--frames SPEC]']) expect(usage).toContain(command);
    expect(usage).not.toMatch(/START:END/);
    expect(usage).toMatch(/^ {9}--frames SPEC {10}frames as render farms write them \(fileseq's FrameSet\): 5, 1-100, 10-1,$/m);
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
