import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { NullEngine } from '@babylonjs/core/Engines/nullEngine.js';
import { AppendSceneAsync } from '@babylonjs/core/Loading/sceneLoader.js';
import { Matrix } from '@babylonjs/core/Maths/math.vector.js';
import type { TransformNode } from '@babylonjs/core/Meshes/transformNode.js';
import { Scene as BabylonScene } from '@babylonjs/core/scene.js';
import '@babylonjs/loaders/glTF/index.js';
import fc from 'fast-check';
import { Matrix4 } from 'three';
import { describe, expect, it } from 'vitest';
import type { Scene } from '../../src/core/Scene.js';
import type { SceneObject } from '../../src/core/SceneObject.js';
import { BLENDER_NAME_BYTES, uniqueNames } from '../../src/core/uniqueNames.js';
import { DEFAULT_TOLERANCE, exportGltf } from '../../src/three/gltf/exportGltf.js';
import { KIND_VIEWS } from '../../src/three/kindViews.js';
import { extremeScene } from '../support/animatedScene.js';
import { blenderReference } from '../support/blender.js';
import { editorFrames, samplerExtremes, trsError } from '../support/gltfScene.js';
import '../support/fastCheckSetup.js';

/** Babylon's animation groups run at this many frames a second of glTF time. */
const BABYLON_FPS = 60;

/** The exported objects with their nodes' names: those shown, named as the export names them. */
function exportedObjects(scene: Scene): { object: SceneObject; name: string }[] {
  const shown = scene.objects.filter((o) => o.visible);
  const names = uniqueNames(shown.map((o) => o.name), BLENDER_NAME_BYTES);
  return shown.map((object, i) => ({ object, name: names[i]! }));
}

/** The editor's matrix of an object's node: its world matrix W·T(p), with the pivot, as the file's node carries it. */
function nodeMatrix(world: Matrix4, object: SceneObject): number[] {
  const { x, y, z } = object.localPivot;
  return world.clone().multiply(new Matrix4().makeTranslation(x, y, z)).elements;
}

/**
 * How far a whole frame's matrix may be off for a 32-bit time: the matrix's rate of change on either side times the
 * 32-bit step of the frame's time (the file rounds a time down, so that a key is never late), per element. `editor`
 * is one of its own: it evaluates other frames.
 */
function timeFloor(scene: Scene, editor: ReturnType<typeof editorFrames>, object: SceneObject, frame: number): number {
  const { frameStart, framesPerSecond: fps } = scene.time;
  const seconds = (frame - frameStart) / fps;
  if (seconds === 0) return 0;
  const timeStep = 2 ** (Math.floor(Math.log2(seconds)) - 23);
  const step = 1e-4;
  const at = nodeMatrix(editor.at(frame).world(object), object);
  const before = nodeMatrix(editor.at(frame - step).world(object), object);
  const after = nodeMatrix(editor.at(frame + step).world(object), object);
  const rate = Math.max(...at.map((m, k) => Math.max(Math.abs(after[k]! - m), Math.abs(m - before[k]!)))) / step;
  return rate * fps * timeStep * 1.5;
}

/** Whether an object's own node holds its camera or light (no pivot puts it on a child of its own). */
function holdsCameraOrLight(object: SceneObject): boolean {
  const { x, y, z } = object.localPivot;
  const content = KIND_VIEWS[object.type].gltf.content;
  return (content === 'camera' || content === 'light') && x === 0 && y === 0 && z === 0;
}

function largest(a: readonly number[], b: readonly number[]): number {
  return Math.max(...a.map((x, i) => Math.abs(x - b[i]!)));
}

/** Scenes with every curve kind, easing, cycle mode and extrapolation, near-vertical handles and fast spins. */
const scenes = extremeScene().filter((scene) => scene.objects.some((o) => o.visible));

describe('exports of random scenes in other engines', () => {
  it('play in Babylon.js as in the editor: at whole frames within 1e-5, between frames within the tolerance', async () => {
    await fc.assert(
      fc.asyncProperty(fc.oneof(scenes, fc.constant(null).map(samplerExtremes)), async (scene) => {
        const engine = new NullEngine();
        const babylon = new BabylonScene(engine);
        const editor = editorFrames(scene);
        const rates = editorFrames(scene);
        try {
          await AppendSceneAsync(exportGltf(scene).bytes, babylon, { pluginExtension: '.glb' });
          const group = babylon.animationGroups[0];
          const root = babylon.getMeshByName('__root__')!;
          const objects = exportedObjects(scene);
          const nodeOf = (name: string) => (babylon.getTransformNodeByName(name) ?? babylon.getMeshByName(name)) as TransformNode;
          const poseAt = (frame: number) => {
            if (group) {
              group.start(false, 1, group.from, group.to);
              group.goToFrame(((frame - scene.time.frameStart) / scene.time.framesPerSecond) * BABYLON_FPS);
              group.pause();
            }
            for (const { name } of objects) nodeOf(name).computeWorldMatrix(true);
          };
          const { frameStart, frameEnd } = scene.time;
          for (let frame = frameStart; frame <= frameEnd; frame++) {
            poseAt(frame);
            const fromRoot = Matrix.Invert(root.computeWorldMatrix(true));
            const now = editor.at(frame);
            for (const { object, name } of objects) {
              const expected = nodeMatrix(now.world(object), object);
              // A node that holds a camera gets a scale of −1 on X from Babylon's loader, so that the mirroring root
              // does not flip the camera's view; that is Babylon's, not the file's.
              const node = nodeOf(name);
              const own = babylon.cameras.some((c) => c.parent === node) ? Matrix.Scaling(-1, 1, 1) : Matrix.Identity();
              const played = Array.from(own.multiply(node.getWorldMatrix()).multiply(fromRoot).asArray());
              const bound = 1e-5 * Math.max(1, ...expected.map(Math.abs)) + timeFloor(scene, rates, object, frame);
              expect(largest(played, expected), `${name} at frame ${frame}`).toBeLessThan(bound);
            }
            if (frame === frameEnd) break;
            for (const between of [0.13, 0.37, 0.5, 0.81].map((d) => frame + d)) {
              poseAt(between);
              const then = editor.at(between);
              for (const { object, name } of objects) {
                const node = nodeOf(name);
                const mirrored = babylon.cameras.some((c) => c.parent === node);
                const scaling = node.scaling.asArray().map((s, k) => (mirrored && k === 0 ? -s : s));
                const played = [node.position.asArray(), (node.rotationQuaternion ?? { asArray: () => [0, 0, 0, 1] }).asArray(), scaling];
                expect(trsError(played, then.node(object)), `${name} at frame ${between}`).toBeLessThan(DEFAULT_TOLERANCE);
              }
            }
          }
        } finally {
          editor.dispose();
          rates.dispose();
          babylon.dispose();
          engine.dispose();
        }
      }),
      { numRuns: 25 },
    );
  });

  it('show every whole frame in Blender 3.4 as in the editor, within 1e-5', () => {
    // Fixed scenes, so that the values Blender gave are checked in for machines without it.
    const samples = [samplerExtremes(), ...fc.sample(scenes, { seed: 20261220, numRuns: 4 })];
    const dir = mkdtempSync(join(tmpdir(), 'apg-engines-'));
    const files = samples.map((scene, i) => {
      const file = join(dir, `random-${i}.glb`);
      writeFileSync(file, exportGltf(scene).bytes);
      return { file, scene };
    });
    const { data } = blenderReference<Record<string, Record<string, number[][]>>>(
      'scripts/blender-gltf-world.py',
      'test/reference/blender-gltf-random.json',
      files.map(({ file, scene }) => `${file}:${scene.time.framesPerSecond}:${scene.time.frameEnd - scene.time.frameStart}`),
    );
    files.forEach(({ scene }, i) => {
      const imported = data[`random-${i}`]!;
      const editor = editorFrames(scene);
      const rates = editorFrames(scene);
      for (const { object, name } of exportedObjects(scene)) {
        const frames = imported[name];
        expect(frames, name).toBeDefined();
        // Blender turns what a camera or light node holds to its own conventions: of those, where it is.
        const compared = (m: readonly number[]) => (holdsCameraOrLight(object) ? m.slice(12, 15) : m);
        frames!.forEach((matrix, f) => {
          const frame = scene.time.frameStart + f;
          const expected = nodeMatrix(editor.at(frame).world(object), object);
          const bound = 1e-5 * Math.max(1, ...expected.map(Math.abs)) + timeFloor(scene, rates, object, frame);
          expect(largest(compared(matrix), compared(expected)), `scene ${i}: ${name} at frame ${frame}`).toBeLessThan(bound);
        });
      }
      editor.dispose();
      rates.dispose();
    });
  });
});
