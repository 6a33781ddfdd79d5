import { NullEngine } from '@babylonjs/core/Engines/nullEngine.js';
import { AppendSceneAsync } from '@babylonjs/core/Loading/sceneLoader.js';
import { Matrix } from '@babylonjs/core/Maths/math.vector.js';
import type { TransformNode } from '@babylonjs/core/Meshes/transformNode.js';
import { Scene as BabylonScene } from '@babylonjs/core/scene.js';
import '@babylonjs/loaders/glTF/index.js';
import fc from 'fast-check';
import validator from 'gltf-validator';
import { AnimationMixer, LoopOnce, Matrix4, Quaternion, Vector3 } from 'three';
import { type GLTF, GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { Evaluator } from '../../src/core/Evaluator.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import { worldMatrices } from '../../src/core/worldPose.js';
import { exportGltf } from '../../src/three/gltf/exportGltf.js';
import { affineNodes } from '../../src/three/gltf/nodePose.js';
import { gltfTime } from '../../src/three/gltf/sampledTracks.js';
import { hierarchyReference, hierarchyScene } from '../support/hierarchyReference.js';

/**
 * Hierarchies in glTF: nested nodes, a parent inverse as nodes (two where it shears), played by three.js
 * (GLTFLoader and AnimationMixer) and by Babylon.js beside the editor's world pose, at whole frames. The scenes are
 * Blender's random hierarchies (tests/core/blenderHierarchy.test.ts) and a rotated child of a non-uniformly scaled
 * parent, where one TRS node per object cannot be exact. Frames are played at the times the file gives them
 * (32-bit floats): a steep curve moves within the rounding of a time, which is the file's, not the hierarchy's.
 */

/** The editor's world matrices at a frame, by object id. */
function editorWorlds(scene: Scene) {
  const evaluator = new Evaluator(scene);
  const objects = evaluator.objectIds.map((id) => scene.requireObject(id));
  const values = new Float64Array(evaluator.outputLength);
  const matrices = new Float64Array(objects.length * 16);
  return {
    at(frame: number): Map<number, Matrix4> {
      evaluator.evaluate(frame, values);
      worldMatrices(objects, values, evaluator.objectOffsets, matrices);
      return new Map(objects.map((o, i) => [o.id, new Matrix4().fromArray(matrices, i * 16)]));
    },
    dispose: () => evaluator.dispose(),
  };
}

/** An object's node is W·T(p): what it shows hangs below it at T(−p). */
function nodeMatrix(world: Matrix4, object: SceneObject): Matrix4 {
  const { x, y, z } = object.localPivot;
  return world.clone().multiply(new Matrix4().makeTranslation(x, y, z));
}

function load(bytes: Uint8Array): Promise<GLTF> {
  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer;
  return new Promise((resolve, reject) => new GLTFLoader().parse(buffer, '', resolve, reject));
}

/** The largest difference of two matrices, relative to the larger of 1 and their largest entry. */
function difference(a: readonly number[], b: readonly number[]): number {
  const scale = Math.max(1, ...b.map(Math.abs));
  return Math.max(...a.map((x, i) => Math.abs(x - b[i]!))) / scale;
}

/** The scene played by three.js: the largest difference of any object's node from the editor's, over `frames`. */
async function threeDifference(scene: Scene, frames: readonly number[]): Promise<number> {
  const gltf = await load(exportGltf(scene).bytes);
  const mixer = new AnimationMixer(gltf.scene);
  if (gltf.animations[0]) {
    const action = mixer.clipAction(gltf.animations[0]).setLoop(LoopOnce, 1);
    action.clampWhenFinished = true;
    action.play();
  }
  const editor = editorWorlds(scene);
  let worst = 0;
  for (const frame of frames) {
    mixer.setTime(gltfTime(frame, scene.time.frameStart, scene.time.framesPerSecond));
    gltf.scene.updateMatrixWorld(true);
    const worlds = editor.at(frame);
    for (const object of scene.objects) {
      const node = gltf.scene.getObjectByName(object.name);
      if (!node) throw new Error(`no node ${object.name}`);
      worst = Math.max(worst, difference(node.matrixWorld.elements, nodeMatrix(worlds.get(object.id)!, object).elements));
    }
  }
  editor.dispose();
  return worst;
}

/** A rotated child of a non-uniformly scaled, rotated parent, and its own child: a product of TRS nodes that shears. */
function shearedScene(): Scene {
  const scene = new Scene();
  scene.insertObject(new SceneObject(1, 'Cube', { name: 'Body', translation: { x: 1, y: 2, z: 0 }, rotation: { x: 0, y: 0, z: 30 }, scale: { x: 3, y: 1, z: 0.5 }, pivot: { x: 0.5, y: 0, z: 0 } }));
  scene.insertObject(new SceneObject(2, 'Cube', { name: 'Arm', translation: { x: 1, y: 0, z: 0 }, rotation: { x: 0, y: 0, z: 45 }, parent: 1 }));
  scene.insertObject(new SceneObject(3, 'Sphere', { name: 'Hand', translation: { x: 0, y: 1, z: 0 }, rotation: { x: 20, y: 0, z: 0 }, scale: { x: 1, y: 2, z: 1 }, parent: 2 }));
  // Parented keeping its place: the inverse of a sheared world.
  const pose = editorWorlds(scene).at(0);
  scene.insertObject(new SceneObject(4, 'Locator', { name: 'Tip', parent: 3, parentInverse: Array.from(pose.get(3)!.clone().invert().elements) }));
  return scene;
}

describe('hierarchies in glTF', () => {
  const { source, data } = hierarchyReference();
  const scene = hierarchyScene(data);
  const frames = Array.from({ length: 41 }, (_, f) => f);

  it('writes any affine matrix as TRS nodes whose product it is: one without shear, two with it', () => {
    const entry = fc.double({ min: -3, max: 3, noNaN: true });
    const rotation = fc.tuple(entry, entry, entry, entry).filter((q) => Math.hypot(...q) > 0.1).map(([x, y, z, w]) => new Quaternion(x, y, z, w).normalize());
    const factor = fc.double({ min: 0.05, max: 3, noNaN: true }).chain((f) => fc.constantFrom(f, -f));
    fc.assert(
      fc.property(rotation, rotation, fc.tuple(factor, factor, factor), fc.tuple(entry, entry, entry), fc.boolean(), (u, v, [a, b, c], [x, y, z], rigid) => {
        // T·U·Σ·V: any invertible affine matrix, with shear unless V is the identity.
        const m = new Matrix4().compose(new Vector3(x, y, z), u, new Vector3(a, b, c));
        if (!rigid) m.multiply(new Matrix4().makeRotationFromQuaternion(v));
        const nodes = affineNodes(m.elements);
        const product = new Matrix4();
        for (const n of nodes) product.multiply(new Matrix4().compose(new Vector3(...n.translation), new Quaternion(...n.rotation), new Vector3(...n.scale)));
        expect(difference(product.elements, m.elements)).toBeLessThan(1e-9);
        if (rigid) expect(nodes).toHaveLength(1);
      }),
      { numRuns: 1000 },
    );
  });

  it(`is valid glTF with unique node names (${source})`, async () => {
    const { bytes } = exportGltf(scene);
    const report = await validator.validateBytes(bytes, { maxIssues: 20 });
    expect(report.issues.numErrors, JSON.stringify(report.issues.messages)).toBe(0);
    expect(report.issues.numWarnings, JSON.stringify(report.issues.messages)).toBe(0);
    const gltf = await load(bytes);
    const names: string[] = [];
    gltf.scene.traverse((o) => o !== gltf.scene && names.push(o.name));
    expect(new Set(names).size).toBe(names.length);
    // The hierarchy is nested, not flattened: a child's node is below its parent's.
    const child = scene.objects.find((o) => o.parent !== null)!;
    const parentNode = gltf.scene.getObjectByName(scene.requireObject(child.parent!).name)!;
    expect(parentNode.getObjectByName(child.name)).toBeTruthy();
  });

  it('plays in three.js as the editor poses it, within 1e-5 at whole frames, Blender’s random hierarchies six deep', async () => {
    expect(await threeDifference(scene, frames)).toBeLessThan(1e-5);
  });

  it('plays a rotated child of a non-uniformly scaled parent exactly in three.js', async () => {
    expect(await threeDifference(shearedScene(), [0])).toBeLessThan(1e-9);
  });

  describe('in Babylon.js', () => {
    const engine = new NullEngine();
    const babylon = new BabylonScene(engine);
    const BABYLON_FPS = 60;
    beforeAll(async () => {
      await AppendSceneAsync(exportGltf(scene).bytes, babylon, { pluginExtension: '.glb' });
    });
    afterAll(() => {
      babylon.dispose();
      engine.dispose();
    });

    it('plays them as the editor poses them, within 1e-5 at whole frames', () => {
      const editor = editorWorlds(scene);
      const group = babylon.animationGroups[0]!;
      const root = babylon.getMeshByName('__root__')!;
      let worst = 0;
      for (const frame of frames.filter((f) => f % 4 === 0)) {
        group.start(false, 1, group.from, group.to);
        group.goToFrame(gltfTime(frame, scene.time.frameStart, scene.time.framesPerSecond) * BABYLON_FPS);
        group.pause();
        // Babylon is left-handed: its loader puts the file under a root that mirrors Z, taken out here.
        const fromRoot = Matrix.Invert(root.computeWorldMatrix(true));
        const worlds = editor.at(frame);
        for (const object of scene.objects) {
          const node = (babylon.getTransformNodeByName(object.name) ?? babylon.getMeshByName(object.name)) as TransformNode | null;
          expect(node, object.name).toBeTruthy();
          const chain: TransformNode[] = [];
          for (let n: TransformNode | null = node; n; n = n.parent as TransformNode | null) chain.unshift(n);
          for (const n of chain) n.computeWorldMatrix(true);
          const ours = Array.from(node!.getWorldMatrix().multiply(fromRoot).asArray());
          worst = Math.max(worst, difference(ours, nodeMatrix(worlds.get(object.id)!, object).elements));
        }
      }
      editor.dispose();
      expect(worst).toBeLessThan(1e-5);
    });
  });
});
