import validator from 'gltf-validator';
import { AnimationMixer, LoopOnce, Matrix4 } from 'three';
import { type GLTF, GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { describe, expect, it } from 'vitest';
import { createChannel } from '../../src/core/Channel.js';
import { Evaluator } from '../../src/core/Evaluator.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import { DEFAULT_FOLLOW } from '../../src/core/path/FollowPath.js';
import { PathSpline } from '../../src/core/path/PathSpline.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import type { ChannelType } from '../../src/core/types.js';
import { worldMatrices } from '../../src/core/worldPose.js';
import { exportGltf } from '../../src/three/gltf/exportGltf.js';
import { gltfTime } from '../../src/three/gltf/sampledTracks.js';

/**
 * Objects on paths in glTF: a follower's place and turn come from the world pose, sampled within the export's
 * tolerance, and three.js plays the file as the editor poses the scene, at whole frames and between them.
 */

const v = (x: number, y: number, z: number) => ({ x, y, z });

function keys(scene: Scene, id: number, channel: ChannelType, pairs: [number, number][]): void {
  scene.setChannel(id, createChannel(channel, pairs.map(([f, value]) => createKeyframe(scene.allocateId(), f, value)), 'CONSTANT'));
}

/**
 * A closed loop of a path carried by an animated locator, a cube going round it banking, a sphere on it with a
 * quarter-turn offset and its own lift, not turning, and a camera that rides it looking at the locator.
 */
function loopScene(): Scene {
  const scene = new Scene();
  scene.setTime({ frameStart: 0, frameEnd: 48, framesPerSecond: 24 });
  scene.insertObject(new SceneObject(1, 'Locator', { name: 'Rig' }));
  keys(scene, 1, 'TRANSLATE_X', [[0, 0], [48, 3]]);
  const loop = new PathSpline(
    [
      { position: v(4, 0, 0), handleIn: v(4, 0, 2), handleOut: v(4, 0, -2) },
      { position: v(0, 1, -4), handleIn: v(2, 1, -4), handleOut: v(-2, 1, -4) },
      { position: v(-4, 0, 0), handleIn: v(-4, 0, -2), handleOut: v(-4, 0, 2) },
      { position: v(0, -1, 4), handleIn: v(-2, -1, 4), handleOut: v(2, -1, 4) },
    ],
    true,
  );
  scene.insertObject(new SceneObject(2, 'Path', { name: 'Loop', spline: loop, parent: 1, rotation: v(0, 20, 0) }));
  scene.insertObject(new SceneObject(3, 'Cube', { name: 'Car', follow: { ...DEFAULT_FOLLOW, path: 2 }, scale: v(0.5, 0.5, 1) }));
  keys(scene, 3, 'PATH_DISTANCE', [[0, 0], [48, 40]]);
  keys(scene, 3, 'PATH_BANK', [[0, -30], [24, 30], [48, -30]]);
  scene.insertObject(new SceneObject(4, 'Sphere', { name: 'Ball', follow: { ...DEFAULT_FOLLOW, path: 2, orient: false, offset: 6 }, translation: v(0, 0.5, 0) }));
  keys(scene, 4, 'PATH_DISTANCE', [[0, 0], [48, 40]]);
  scene.insertObject(new SceneObject(5, 'Camera', { name: 'Rider', follow: { ...DEFAULT_FOLLOW, path: 2, offset: 3 }, target: 1, translation: v(0, 1, 0) }));
  keys(scene, 5, 'PATH_DISTANCE', [[0, 20], [48, 0]]);
  return scene;
}

function load(bytes: Uint8Array): Promise<GLTF> {
  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer;
  return new Promise((resolve, reject) => new GLTFLoader().parse(buffer, '', resolve, reject));
}

describe('objects on paths in glTF', () => {
  const scene = loopScene();

  it('is valid glTF', async () => {
    const report = await validator.validateBytes(exportGltf(scene).bytes, { maxIssues: 20 });
    expect(report.issues.numErrors, JSON.stringify(report.issues.messages)).toBe(0);
    expect(report.issues.numWarnings, JSON.stringify(report.issues.messages)).toBe(0);
  });

  it('plays in three.js as the editor poses the followers, at whole and half frames, within the export’s tolerance', async () => {
    const tolerance = 1e-4;
    const gltf = await load(exportGltf(scene, { tolerance }).bytes);
    const mixer = new AnimationMixer(gltf.scene);
    const action = mixer.clipAction(gltf.animations[0]!).setLoop(LoopOnce, 1);
    action.clampWhenFinished = true;
    action.play();
    const evaluator = new Evaluator(scene);
    const objects = evaluator.objectIds.map((id) => scene.requireObject(id));
    const values = new Float64Array(evaluator.outputLength);
    const worlds = new Float64Array(objects.length * 16);
    let worst = 0;
    let moved = 0;
    for (let frame = 0; frame <= 48; frame += 0.5) {
      evaluator.evaluate(frame, values);
      worldMatrices(objects, values, evaluator.objectOffsets, worlds);
      mixer.setTime(gltfTime(frame, 0, 24));
      gltf.scene.updateMatrixWorld(true);
      for (const [i, object] of objects.entries()) {
        if (object.follow === null) continue;
        const node = gltf.scene.getObjectByName(object.name)!;
        const ours = new Matrix4().fromArray(worlds, i * 16);
        worst = Math.max(worst, ...node.matrixWorld.elements.map((x, k) => Math.abs(x - ours.elements[k]!)));
        moved = Math.max(moved, Math.hypot(ours.elements[12]!, ours.elements[13]!, ours.elements[14]!));
      }
    }
    evaluator.dispose();
    // Something moved, far: a follower left at its own place would be caught.
    expect(moved).toBeGreaterThan(3);
    expect(worst).toBeLessThan(10 * tolerance);
  });
});
