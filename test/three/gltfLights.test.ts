import fc from 'fast-check';
import validator from 'gltf-validator';
import { Matrix4, Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { type ObjectType, findChannel } from '../../src/core/kinds.js';
import { verticalFov } from '../../src/core/lens.js';
import type { ChannelType } from '../../src/core/properties.js';
import { Scene } from '../../src/core/Scene.js';
import type { SceneObject } from '../../src/core/SceneObject.js';
import { type Interpolation, ROTATION_MODES } from '../../src/core/types.js';
import { exportGltf } from '../../src/three/gltf/exportGltf.js';
import { type GltfFile, parseGlb, samplerValue } from '../support/gltfFile.js';
import { addObject, editorFrames, lightsAndLensScene, linearColour } from '../support/gltfScene.js';
import '../support/fastCheckSetup.js';

/* eslint-disable @typescript-eslint/no-explicit-any -- the file's JSON, as the spec lays it out */

const ASPECT = 1.5;

/** A node's local matrix at glTF time t: its TRS, with what the animation's channels say of it then. */
function nodeMatrix(file: GltfFile, node: number, t: number): Matrix4 {
  const n = file.json.nodes[node];
  const trs: Record<string, number[]> = { translation: n.translation ?? [0, 0, 0], rotation: n.rotation ?? [0, 0, 0, 1], scale: n.scale ?? [1, 1, 1] };
  const animation = file.json.animations?.[0];
  for (const channel of animation?.channels ?? []) {
    if (channel.target.node === node) trs[channel.target.path] = samplerValue(file, animation.samplers[channel.sampler], t);
  }
  const q = new Quaternion(...(trs.rotation as [number, number, number, number])).normalize();
  return new Matrix4().compose(new Vector3(...trs.translation!), q, new Vector3(...trs.scale!));
}

/** A value the document holds at `pointer` at glTF time t: an animated one's sample, or the document's own. */
function pointerValue(file: GltfFile, pointer: string, t: number): number[] {
  const animation = file.json.animations?.[0];
  const channel = animation?.channels.find((c: any) => c.target.extensions?.KHR_animation_pointer?.pointer === pointer);
  if (channel) return samplerValue(file, animation.samplers[channel.sampler], t);
  const value = pointer.split('/').slice(1).reduce((at: any, key) => at[key], file.json);
  return typeof value === 'number' ? [value] : value;
}

/**
 * Reads the file back and compares it with the editor at every whole frame: each object's node with W·T(p) and what
 * it shows with W, each material's, light's and camera's values with the editor's properties. The largest
 * differences, by kind of value.
 */
function readBack(scene: Scene, bytes: Uint8Array) {
  const file = parseGlb(bytes);
  const editor = editorFrames(scene);
  const worst = { node: 0, content: 0, colour: 0, light: 0, cone: 0, lens: 0 };
  const note = (what: keyof typeof worst, a: readonly number[], b: readonly number[]) => {
    expect(a.length).toBe(b.length);
    a.forEach((x, i) => (worst[what] = Math.max(worst[what], Math.abs(x - b[i]!))));
  };
  const { frameStart, frameEnd, framesPerSecond } = scene.time;
  for (let frame = frameStart; frame <= frameEnd; frame++) {
    const t = (frame - frameStart) / framesPerSecond;
    const now = editor.at(frame);
    scene.objects.forEach((object, i) => {
      const node = file.json.scene !== undefined ? file.json.scenes[file.json.scene].nodes[i] : i;
      const world = now.world(object);
      const placed = nodeMatrix(file, node, t);
      const { x, y, z } = object.localPivot;
      note('node', placed.elements, world.clone().multiply(new Matrix4().makeTranslation(x, y, z)).elements);
      const children: number[] = file.json.nodes[node].children ?? [];
      const content = children.length > 0 ? children[0]! : node;
      note('content', children.length > 0 ? placed.multiply(nodeMatrix(file, content, t)).elements : placed.elements, world.elements);
      const own = file.json.nodes[content];
      const colour = (o: SceneObject) => linearColour(now, o);
      if (own.mesh !== undefined) {
        const material = file.json.meshes[own.mesh].primitives[0].material;
        note('colour', pointerValue(file, `/materials/${material}/pbrMetallicRoughness/baseColorFactor`, t), [...colour(object), 1]);
      }
      if (own.camera !== undefined) {
        const camera = `/cameras/${own.camera}/perspective`;
        note('lens', pointerValue(file, `${camera}/yfov`, t), [(verticalFov(now.value(object, 'lens'), ASPECT) * Math.PI) / 180]);
        note('lens', [...pointerValue(file, `${camera}/znear`, t), ...pointerValue(file, `${camera}/zfar`, t)], [now.value(object, 'clipStart'), now.value(object, 'clipEnd')]);
        expect(file.json.cameras[own.camera].perspective.aspectRatio).toBe(ASPECT);
      }
      const light = own.extensions?.KHR_lights_punctual?.light;
      if (light !== undefined) {
        const path = `/extensions/KHR_lights_punctual/lights/${light}`;
        note('light', pointerValue(file, `${path}/color`, t), colour(object));
        // Relative to its size: an intensity of hundreds of candela is stored in 32 bits.
        const intensity = now.value(object, 'intensity');
        const size = Math.max(1, intensity);
        note('light', pointerValue(file, `${path}/intensity`, t).map((x) => x / size), [intensity / size]);
        if (object.type === 'SpotLight') {
          const outer = ((now.value(object, 'spotSize') / 2) * Math.PI) / 180;
          note('cone', pointerValue(file, `${path}/spot/outerConeAngle`, t), [outer]);
          // glTF asks for an inner cone narrower than the outer: a spot without blend keeps a ten-thousandth of a fade.
          note('cone', pointerValue(file, `${path}/spot/innerConeAngle`, t), [outer * (1 - Math.max(now.value(object, 'spotBlend'), 1e-4))]);
        }
      }
    });
  }
  editor.dispose();
  return { file, worst };
}

/** Keys at distinct frames from 0 to 40 with values between `min` and `max`. */
const keys = (min: number, max: number) =>
  fc
    .array(fc.tuple(fc.integer({ min: 0, max: 40 }), fc.double({ min, max, noNaN: true }), fc.constantFrom<Interpolation>('BEZIER', 'LINEAR', 'CONSTANT', 'SINE', 'BOUNCE')), {
      minLength: 1,
      maxLength: 4,
    })
    .map((ks) => [...new Map(ks.map((k) => [k[0], k] as const)).values()].sort((a, b) => a[0] - b[0]));

/** The channels the random scenes key, with the values they take (scales pass through 0 to mirror). */
const KEYED: Partial<Record<ChannelType, readonly [number, number]>> = {
  TRANSLATE_X: [-3, 3], TRANSLATE_Y: [-3, 3],
  ROTATE_X: [-180, 180], ROTATE_Z: [-180, 180],
  QUATERNION_W: [-1, 1], QUATERNION_X: [-1, 1], QUATERNION_Y: [-1, 1], QUATERNION_Z: [-1, 1],
  SCALE_X: [-2, 2], SCALE_Y: [0.2, 2],
  COLOR_R: [0, 1], COLOR_B: [-0.2, 1.2],
  INTENSITY: [0, 500], SPOT_SIZE: [1, 180], SPOT_BLEND: [0, 1], LENS: [10, 200],
};

/** Random scenes of shapes, lights and cameras (some aimed at a locator), in every rotation mode, with pivots. */
const lightsScene = () =>
  fc
    .array(
      fc.record({
        type: fc.constantFrom<ObjectType>('Cube', 'Plane', 'PointLight', 'SpotLight', 'SunLight', 'Camera'),
        rotationMode: fc.constantFrom(...ROTATION_MODES),
        pivot: fc.oneof(fc.constant({ x: 0, y: 0, z: 0 }), fc.record({ x: fc.double({ min: -1, max: 1, noNaN: true }), y: fc.constant(0.5), z: fc.constant(0) })),
        aimed: fc.boolean(),
        keyed: fc.dictionary(fc.constantFrom(...(Object.keys(KEYED) as ChannelType[])), fc.constant(null), { maxKeys: 6 }),
        seed: fc.array(keys(0, 1), { minLength: 6, maxLength: 6 }),
      }),
      { minLength: 1, maxLength: 4 },
    )
    .map((specs) => {
      const scene = new Scene();
      scene.setTime({ frameStart: 0, frameEnd: 40, framesPerSecond: 24 });
      const target = addObject(scene, 'Locator', { name: 'Target' }, { TRANSLATE_Z: [[0, -2], [40, 2]] });
      specs.forEach((spec, n) => {
        const keyed: Partial<Record<ChannelType, readonly (readonly [number, number, Interpolation])[]>> = {};
        Object.keys(spec.keyed).forEach((channel, k) => {
          if (findChannel(spec.type, channel) === undefined) return;
          const [min, max] = KEYED[channel as ChannelType]!;
          keyed[channel as ChannelType] = spec.seed[k]!.map(([f, v, i]) => [f, min + v * (max - min), i] as const);
        });
        const aim = spec.type === 'Camera' && spec.aimed ? { target: target.id } : {};
        addObject(scene, spec.type, { name: `${spec.type} ${n}`, rotationMode: spec.rotationMode, pivot: spec.pivot, translation: { x: n, y: 1, z: 4 }, ...aim }, keyed);
      });
      return scene;
    });

describe('glTF export of lights, colours and lenses', () => {
  const scene = lightsAndLensScene();
  const { bytes, tracks } = exportGltf(scene, { aspectRatio: ASPECT });

  it('is valid glTF without a warning, with KHR_lights_punctual and KHR_animation_pointer', async () => {
    const report = await validator.validateBytes(bytes, { maxIssues: 20 });
    const problems = report.issues.messages.filter((m) => m.severity <= 1);
    expect({ errors: report.issues.numErrors, warnings: report.issues.numWarnings, problems }).toEqual({ errors: 0, warnings: 0, problems: [] });
    const { json } = parseGlb(bytes);
    expect(json.extensionsUsed).toEqual(['KHR_lights_punctual', 'KHR_animation_pointer']);
    expect(json.extensions.KHR_lights_punctual.lights.map((l: any) => l.type)).toEqual(['point', 'spot', 'directional']);
    expect(json.cameras.map((c: any) => c.name)).toEqual(['Shot', 'Side']);
    expect(tracks.sampled).toBeGreaterThan(0);
  });

  it('reproduces the editor at every whole frame within 1e-4: nodes, what they show, colours, lights, cones and lenses', () => {
    const { worst } = readBack(scene, bytes);
    for (const [what, error] of Object.entries(worst)) expect(error, what).toBeLessThan(1e-4);
  });

  it('random scenes of every kind and rotation mode, mirrored scales and animated lights are valid and read back within 1e-4', async () => {
    await fc.assert(
      fc.asyncProperty(lightsScene(), async (random) => {
        const exported = exportGltf(random, { aspectRatio: ASPECT });
        const report = await validator.validateBytes(exported.bytes, { maxIssues: 20 });
        expect([report.issues.numErrors, report.issues.numWarnings], JSON.stringify(report.issues.messages)).toEqual([0, 0]);
        const { worst } = readBack(random, exported.bytes);
        for (const [what, error] of Object.entries(worst)) expect(error, what).toBeLessThan(1e-4);
      }),
      { numRuns: 30 },
    );
  });

  it('gives an animated colour a material of its own and keeps shared ones for the rest', () => {
    const { file } = readBack(scene, bytes);
    const pointers = file.json.animations[0].channels.flatMap((c: any) => c.target.extensions?.KHR_animation_pointer?.pointer ?? []);
    expect(pointers.filter((p: string) => p.startsWith('/materials/'))).toEqual([
      '/materials/0/pbrMetallicRoughness/baseColorFactor',
      '/materials/1/pbrMetallicRoughness/baseColorFactor',
    ]);
    expect(file.json.materials).toHaveLength(2);
  });
});
