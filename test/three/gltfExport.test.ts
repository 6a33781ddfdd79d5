import { readFileSync } from 'node:fs';
import fc from 'fast-check';
import validator from 'gltf-validator';
import { AnimationMixer, LoopOnce, Matrix4 } from 'three';
import { type GLTF, GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { describe, expect, it } from 'vitest';
import { createChannel } from '../../src/core/Channel.js';
import { propertyOffset } from '../../src/core/kinds.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import { readScene } from '../../src/io/readScene.js';
import { DEFAULT_TOLERANCE, exportGltf, type GltfExportOptions } from '../../src/three/gltf/exportGltf.js';
import { uniqueNames } from '../../src/core/uniqueNames.js';
import { animatedScene, extremeScene } from '../support/animatedScene.js';
import { editorFrames, samplerExtremes, trsError } from '../support/gltfScene.js';
import '../support/fastCheckSetup.js';

async function validate(bytes: Uint8Array) {
  const report = await validator.validateBytes(bytes, { maxIssues: 20 });
  const problems = report.issues.messages.filter((m: { severity: number }) => m.severity <= 1);
  return { errors: report.issues.numErrors, warnings: report.issues.numWarnings, problems };
}

function load(bytes: Uint8Array): Promise<GLTF> {
  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer;
  return new Promise((resolve, reject) => new GLTFLoader().parse(buffer, '', resolve, reject));
}

/**
 * Plays an exported scene with three.js (GLTFLoader and AnimationMixer, as a web page would) beside the editor's
 * world pose, and gives the largest difference of any object's node and any mesh's, camera's or light's world matrix
 * at each frame asked, relative to the scene's extent. An object's node is W·T(p); what it shows is placed by W.
 */
async function compare(scene: Scene, frames: readonly number[], options: GltfExportOptions = {}) {
  const { bytes, tracks, sampling } = exportGltf(scene, options);
  const gltf = await load(bytes);
  const mixer = new AnimationMixer(gltf.scene);
  if (gltf.animations[0]) {
    // Played once and held at its end, as a page plays a shot: a looping action is back at its start at the end.
    const action = mixer.clipAction(gltf.animations[0]).setLoop(LoopOnce, 1);
    action.clampWhenFinished = true;
    action.play();
  }
  const editor = editorFrames(scene);
  const start = options.start ?? scene.time.frameStart;
  const exported = scene.objects.filter((o) => options.includeHidden || o.visible);
  let extent = 1;
  const differences: number[] = [];
  const expected = new Matrix4();
  // The nodes' own translation, rotation and scale against the editor's, relative beyond 1, as the tolerance is.
  let nodeError = 0;
  for (const frame of frames) {
    mixer.setTime((frame - start) / scene.time.framesPerSecond);
    gltf.scene.updateMatrixWorld(true);
    const now = editor.at(frame);
    let worst = 0;
    exported.forEach((object, i) => {
      const node = gltf.scene.children[i]!;
      const world = now.world(object);
      nodeError = Math.max(nodeError, trsError([node.position.toArray(), node.quaternion.toArray(), node.scale.toArray()], now.node(object)));
      extent = Math.max(extent, Math.hypot(world.elements[12]!, world.elements[13]!, world.elements[14]!));
      const { x, y, z } = object.localPivot;
      expected.copy(world).multiply(new Matrix4().makeTranslation(x, y, z));
      worst = Math.max(worst, difference(node.matrixWorld, expected));
      const content = x === 0 && y === 0 && z === 0 ? node : node.children[0];
      if (content) worst = Math.max(worst, difference(content.matrixWorld, world));
    });
    differences.push(worst);
  }
  editor.dispose();
  return { worst: Math.max(0, ...differences) / extent, nodeError, tracks, gltf, bytes, sampling };
}

function difference(a: Matrix4, b: Matrix4): number {
  return Math.max(...a.elements.map((x, i) => Math.abs(x - b.elements[i]!)));
}

const range = (scene: Scene, step: number) => {
  const frames: number[] = [];
  for (let f = scene.time.frameStart; f <= scene.time.frameEnd; f += step) frames.push(f);
  return frames;
};

describe('glTF export', () => {
  it.each(['bouncing-ball', 'teapot-turntable'])('the example %s is valid glTF without a warning, .glb and .gltf', async (name) => {
    const scene = readScene(readFileSync(`examples/${name}.apg.xml`, 'utf8'));
    for (const format of ['glb', 'gltf'] as const) {
      const report = await validate(exportGltf(scene, { name, format }).bytes);
      expect(report, format).toEqual({ errors: 0, warnings: 0, problems: [] });
    }
  });

  it('random scenes are valid glTF and play in three.js as in the editor within 1e-5 at every frame', async () => {
    const seen = { STEP: 0, LINEAR: 0, CUBICSPLINE: 0, sampled: 0 };
    await fc.assert(
      fc.asyncProperty(animatedScene(), fc.boolean(), fc.boolean(), async (scene, includeHidden, exactKeys) => {
        const { worst, tracks, bytes } = await compare(scene, range(scene, 1), { includeHidden, exactKeys, name: 'random' });
        expect(await validate(bytes)).toEqual({ errors: 0, warnings: 0, problems: [] });
        expect(worst).toBeLessThan(1e-5);
        for (const k of Object.keys(seen) as (keyof typeof seen)[]) seen[k] += tracks[k];
      }),
      { numRuns: 40 },
    );
    // The scenes reach every way of writing a track.
    expect(Object.values(seen).every((n) => n > 0), JSON.stringify(seen)).toBe(true);
  });

  // A handle nearly vertical bends its curve like a square root within a thousandth of a frame, which no spline
  // follows at the narrowest interval sampling makes: those intervals are reported as unmet, and only extremes have them.
  it.each([
    ['every curve kind and easing', animatedScene(), false],
    ['with cycles of every mode, near-vertical handles and fast spins', extremeScene(), true],
    ['of a spinning wheel, cycles, steps, ELASTIC and a vertical handle', fc.constant(null).map(samplerExtremes), true],
  ])('between frames, %s: within the tolerance of the editor', async (_, scenes, extreme) => {
    await fc.assert(
      fc.asyncProperty(scenes, async (scene) => {
        const frames = range(scene, 1).flatMap((f) => [f + 0.13, f + 0.37, f + 0.5, f + 0.81]).slice(0, -4);
        const { nodeError, sampling } = await compare(scene, frames);
        expect(nodeError).toBeLessThan(DEFAULT_TOLERANCE);
        if (!extreme) expect(sampling.unmet).toBe(0);
      }),
      { numRuns: 40 },
    );
  });

  it('with exact keys, a CUBICSPLINE track matches the editor at every half frame within 1e-6', async () => {
    // Bezier keys whose time handles sit at thirds, with a pivot and a negative start: written from the keys.
    const scene = new Scene();
    scene.setTime({ frameStart: -10, frameEnd: 30, framesPerSecond: 24 });
    const key = (frame: number, value: number, before: number, after: number, slope: number) =>
      createKeyframe(scene.allocateId(), frame, value, {
        handle: 'FREE',
        inTangent: { x: -before / 3, y: (-before / 3) * slope },
        outTangent: { x: after / 3, y: (after / 3) * slope * 0.5 },
      });
    const channel = createChannel('TRANSLATE_Y', [key(-4, 0, 6, 10, 0.2), key(6, 3, 10, 14, -0.4), key(20, -1, 14, 6, 0.1)], 'LINEAR');
    scene.insertObject(new SceneObject(scene.allocateId(), 'Sphere', { pivot: { x: 0.5, y: -0.25, z: 0 } }, [null, channel]));
    const { worst, tracks } = await compare(scene, range(scene, 0.5), { exactKeys: true });
    expect(tracks).toEqual({ STEP: 0, LINEAR: 0, CUBICSPLINE: 1, sampled: 0 });
    expect(worst).toBeLessThan(1e-6);
    // By default the same curve is sampled at every frame, for importers that drop the tangents (gltfNodes.test.ts
    // plays it in Blender).
    expect(exportGltf(scene).tracks).toEqual({ STEP: 0, LINEAR: 0, CUBICSPLINE: 0, sampled: 1 });
  });

  it('each kind of curve takes the sampler that writes it exactly, and the rest are sampled', () => {
    const scene = new Scene();
    const channel = (type: 'TRANSLATE_X' | 'SCALE_X' | 'SCALE_Y', interpolation: 'LINEAR' | 'CONSTANT' | 'BEZIER' | 'BOUNCE') =>
      createChannel(type, [0, 10, 24].map((f, i) => createKeyframe(scene.allocateId(), f, i % 2, { interpolation })), 'CONSTANT');
    const add = (channels: (ReturnType<typeof channel> | null)[]) => scene.insertObject(new SceneObject(scene.allocateId(), 'Cube', {}, channels));
    add([channel('TRANSLATE_X', 'CONSTANT')]);
    add([channel('TRANSLATE_X', 'LINEAR')]);
    // AUTO_CLAMPED handles on unevenly spaced keys: their time runs unevenly, so the curve is sampled.
    add([channel('TRANSLATE_X', 'BEZIER')]);
    add([channel('TRANSLATE_X', 'BOUNCE')]);
    // A held value on one axis and a straight line on another cannot share a sampler.
    const scale: (ReturnType<typeof channel> | null)[] = new Array<null>(propertyOffset('Cube', 'scale')!).fill(null);
    add([...scale, channel('SCALE_X', 'CONSTANT'), channel('SCALE_Y', 'LINEAR')]);
    expect(exportGltf(scene).tracks).toEqual({ STEP: 1, LINEAR: 1, CUBICSPLINE: 0, sampled: 3 });
  });

  it('names are made unique as Blender does; hidden objects are left out unless asked for', async () => {
    expect(uniqueNames(['Cube', 'Cube', 'Cube.001', 'Cube', 'Ball.001', 'Ball.001'])).toEqual([
      'Cube',
      'Cube.001',
      'Cube.002',
      'Cube.003',
      'Ball.001',
      'Ball.002',
    ]);
    const scene = new Scene();
    for (const visible of [true, false, true]) scene.insertObject(new SceneObject(scene.allocateId(), 'Cube', { name: 'Cube', visible }));
    const names = async (includeHidden: boolean) => {
      const { bytes } = exportGltf(scene, { includeHidden });
      const json = JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + new DataView(bytes.buffer).getUint32(12, true))));
      return json.nodes.map((n: { name: string; extras?: object }) => [n.name, n.extras ?? null]);
    };
    expect(await names(false)).toEqual([
      ['Cube', null],
      ['Cube.001', null],
    ]);
    expect(await names(true)).toEqual([
      ['Cube', null],
      ['Cube.001', { visible: false }],
      ['Cube.002', null],
    ]);
  });

  it('refuses an empty range and a tolerance out of bounds, saying which', () => {
    const scene = new Scene();
    expect(() => exportGltf(scene, { start: 10, end: 5 })).toThrow('the frame range 10:5 is empty: END must be after START');
    expect(() => exportGltf(scene, { tolerance: 0 })).toThrow('the tolerance must be from 0.000001 to 1, not 0');
  });
});
