import { readFileSync } from 'node:fs';
import fc from 'fast-check';
import validator from 'gltf-validator';
import { AnimationMixer, LoopOnce, Matrix4 } from 'three';
import { type GLTF, GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { describe, expect, it } from 'vitest';
import { createChannel } from '../../src/core/Channel.js';
import { Evaluator } from '../../src/core/Evaluator.js';
import { propertyOffset } from '../../src/core/kinds.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import { INTERPOLATIONS, type Interpolation } from '../../src/core/types.js';
import { worldMatrices } from '../../src/core/worldPose.js';
import { readScene } from '../../src/io/readScene.js';
import { exportGltf, type GltfExportOptions } from '../../src/three/gltf/exportGltf.js';
import { uniqueNames } from '../../src/core/uniqueNames.js';
import { animatedScene } from '../support/animatedScene.js';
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
  const { bytes, tracks } = exportGltf(scene, options);
  const gltf = await load(bytes);
  const mixer = new AnimationMixer(gltf.scene);
  if (gltf.animations[0]) {
    // Played once and held at its end, as a page plays a shot: a looping action is back at its start at the end.
    const action = mixer.clipAction(gltf.animations[0]).setLoop(LoopOnce, 1);
    action.clampWhenFinished = true;
    action.play();
  }
  const pose = editorPose(scene);
  const start = options.start ?? scene.time.frameStart;
  const exported = scene.objects.filter((o) => options.includeHidden || o.visible);
  let extent = 1;
  const differences: number[] = [];
  const expected = new Matrix4();
  for (const frame of frames) {
    mixer.setTime((frame - start) / scene.time.framesPerSecond);
    gltf.scene.updateMatrixWorld(true);
    let worst = 0;
    exported.forEach((object, i) => {
      const node = gltf.scene.children[i]!;
      const world = pose.world(frame, object);
      extent = Math.max(extent, Math.hypot(world.elements[12]!, world.elements[13]!, world.elements[14]!));
      const { x, y, z } = object.localPivot;
      expected.copy(world).multiply(new Matrix4().makeTranslation(x, y, z));
      worst = Math.max(worst, difference(node.matrixWorld, expected));
      const content = x === 0 && y === 0 && z === 0 ? node : node.children[0];
      if (content) worst = Math.max(worst, difference(content.matrixWorld, world));
    });
    differences.push(worst);
  }
  pose.dispose();
  return { worst: Math.max(0, ...differences) / extent, tracks, gltf, bytes };
}

/** The editor's world matrix of an object at a frame: the Evaluator's values through the world pose. */
function editorPose(scene: Scene) {
  const evaluator = new Evaluator(scene);
  const objects = evaluator.objectIds.map((id) => scene.requireObject(id));
  const values = new Float64Array(evaluator.outputLength);
  const matrices = new Float64Array(objects.length * 16);
  const index = new Map(objects.map((o, i) => [o.id, i]));
  let posed = NaN;
  return {
    world(frame: number, object: SceneObject): Matrix4 {
      if (frame !== posed) {
        evaluator.evaluate(frame, values);
        worldMatrices(objects, values, evaluator.objectOffsets, matrices);
        posed = frame;
      }
      return new Matrix4().fromArray(matrices, index.get(object.id)! * 16);
    },
    dispose: () => evaluator.dispose(),
  };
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

  // Between frames a sampled track is as good as its samples are dense. One sample a frame follows Beziers, straight
  // and held pieces and most easings to a few thousandths (the worst of 1,500 random scenes: 1.5e-3, a Bezier whose
  // handles bend its time hard); one subframe brings them within 1e-4. ELASTIC's wobble (a 4.1-frame period),
  // BOUNCE's landings and EXPO's steep end take three.
  const steep: Interpolation[] = ['ELASTIC', 'BOUNCE', 'EXPO'];
  const gentle = INTERPOLATIONS.filter((i) => !steep.includes(i));
  it.each([
    ['Bezier, linear, constant and the gentler easings, one sample a frame: within 5e-3', gentle, 0, 5e-3],
    ['the same with 1 subframe: within 1e-3', gentle, 1, 1e-3],
    ['ELASTIC, BOUNCE and EXPO with 3 subframes: within 1e-3', steep, 3, 1e-3],
  ])('between frames, %s', async (_, interpolations, subframes, tolerance) => {
    await fc.assert(
      fc.asyncProperty(animatedScene(interpolations), async (scene) => {
        const frames = range(scene, 1).map((f) => f + 0.37).slice(0, -1);
        expect((await compare(scene, frames, { subframes })).worst).toBeLessThan(tolerance);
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

  it('refuses an empty range and subframes out of bounds, saying which', () => {
    const scene = new Scene();
    expect(() => exportGltf(scene, { start: 10, end: 5 })).toThrow('the frame range 10:5 is empty: END must be after START');
    expect(() => exportGltf(scene, { subframes: 1.5 })).toThrow('subframes must be a whole number from 0 to 15, not 1.5');
  });
});
