import fc from 'fast-check';
import { Matrix4, Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { createChannel } from '../../src/core/Channel.js';
import { Evaluator } from '../../src/core/Evaluator.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import { findChannel, kind } from '../../src/core/kinds.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import type { ChannelType } from '../../src/core/types.js';
import { createPlayer } from '../../src/three/Player.js';
import { animatedScene } from '../support/animatedScene.js';

const DEGREES = Math.PI / 180;

/**
 * The editor's world matrix of an object's shape, T(t)·T(p)·R·S·T(−p), built with three.js from the object's channels
 * by name: R axis by axis in the named order, or from the normalised quaternion.
 */
function expectedMatrix(object: SceneObject, values: Float64Array, offset: number): Matrix4 {
  const value = (name: ChannelType, fallback: number) => {
    const c = findChannel(object.type, name);
    return c === undefined ? fallback : values[offset + c]!;
  };
  const r = new Matrix4();
  if (object.rotationMode === 'QUATERNION') {
    const q = new Quaternion(value('QUATERNION_X', 0), value('QUATERNION_Y', 0), value('QUATERNION_Z', 0), value('QUATERNION_W', 1));
    r.makeRotationFromQuaternion(q.normalize());
  } else {
    const rotate = { X: (a: number) => new Matrix4().makeRotationX(a), Y: (a: number) => new Matrix4().makeRotationY(a), Z: (a: number) => new Matrix4().makeRotationZ(a) };
    // 'XYZ' turns about X first: R = Rz·Ry·Rx.
    for (const axis of object.rotationMode.split('') as ('X' | 'Y' | 'Z')[]) r.premultiply(rotate[axis](value(`ROTATE_${axis}`, 0) * DEGREES));
  }
  // A shape turns about its pivot; the other kinds stand at theirs.
  const p = object.pivot;
  const about = object.localPivot;
  return new Matrix4()
    .makeTranslation(value('TRANSLATE_X', 0) + p.x, value('TRANSLATE_Y', 0) + p.y, value('TRANSLATE_Z', 0) + p.z)
    .multiply(r)
    .multiply(new Matrix4().makeScale(value('SCALE_X', 1), value('SCALE_Y', 1), value('SCALE_Z', 1)))
    .multiply(new Matrix4().makeTranslation(-about.x, -about.y, -about.z));
}

function expectMatrix(actual: Matrix4, expected: Matrix4): void {
  actual.elements.forEach((e, k) => expect(e).toBeCloseTo(expected.elements[k]!, 8));
}

describe('the three.js player', () => {
  it('poses every object at T(t)·T(p)·R·S·T(−p) in its rotation mode, and aims cameras at their targets', () => {
    fc.assert(
      fc.property(animatedScene(), fc.double({ min: -20, max: 60, noNaN: true }), (scene, frame) => {
        const player = createPlayer(scene);
        player.setFrame(frame);
        const evaluator = new Evaluator(scene);
        const values = new Float64Array(evaluator.outputLength);
        evaluator.evaluate(frame, values);
        scene.objects.forEach((object, i) => {
          const node = player.node(object.id)!;
          if (!(kind(object.type).aims && object.target !== null)) {
            expectMatrix(node.root.matrixWorld, expectedMatrix(object, values, evaluator.objectOffsets[i]!));
            return;
          }
          // From its pivot at the target's pivot, +Y up: the camera's −Z points there and its X lies level.
          const camera = player.camera(object.id)!;
          const eye = node.pivotWorld();
          const at = player.node(object.target)!.pivotWorld();
          const looking = new Vector3(0, 0, -1).transformDirection(camera.matrixWorld);
          expect(looking.dot(at.sub(eye).normalize())).toBeCloseTo(1, 9);
          expect(new Vector3(1, 0, 0).transformDirection(camera.matrixWorld).y).toBeCloseTo(0, 9);
        });
        player.dispose();
      }),
      { numRuns: 60 },
    );
  });

  it('turns an object in QUATERNION mode by its normalised quaternion channels', () => {
    const scene = new Scene();
    const cube = new SceneObject(scene.allocateId(), 'Cube', { rotationMode: 'QUATERNION', pivot: { x: 0.5, y: 0, z: 0 } });
    scene.insertObject(cube);
    const keys = (values: number[]) => values.map((v, k) => createKeyframe(scene.allocateId(), k * 10, v, { interpolation: 'LINEAR' }));
    scene.setChannel(cube.id, createChannel('QUATERNION_W', keys([1, 0]), 'CONSTANT'));
    scene.setChannel(cube.id, createChannel('QUATERNION_Z', keys([0, 1]), 'CONSTANT'));
    const player = createPlayer(scene);
    const evaluator = new Evaluator(scene);
    const values = new Float64Array(evaluator.outputLength);
    for (const frame of [0, 5, 10]) {
      player.setFrame(frame);
      evaluator.evaluate(frame, values);
      expectMatrix(player.node(cube.id)!.root.matrixWorld, expectedMatrix(cube, values, 0));
    }
    // Half way the quaternion is (0.5, 0, 0, 0.5): normalised, a turn of 90° about Z.
    player.setFrame(5);
    expect(new Vector3(1, 0, 0).transformDirection(player.node(cube.id)!.root.matrixWorld).y).toBeCloseTo(1, 9);
    player.dispose();
  });

  it('follows the scene: changed properties and new objects show at the next frame posed', () => {
    const scene = new Scene();
    const cube = new SceneObject(scene.allocateId(), 'Cube', { pivot: { x: 1, y: 0, z: 0 } });
    scene.insertObject(cube);
    const player = createPlayer(scene);
    scene.setObjectProperties(cube.id, { translation: { x: 7, y: 0, z: 0 } });
    const sphere = new SceneObject(scene.allocateId(), 'Sphere', { translation: { x: 0, y: 2, z: 0 } });
    scene.insertObject(sphere);
    player.setFrame(0);
    expect(player.node(cube.id)!.pivotWorld().x).toBe(8);
    expect(player.node(sphere.id)!.root.matrixWorld.elements[13]).toBe(2);
    expect(player.root.children).toHaveLength(2);
    player.dispose();
  });

  it('shines a spot and a sun down their −Z axes, and keeps the helpers of lights out of the picture', () => {
    const scene = new Scene();
    const spot = new SceneObject(scene.allocateId(), 'SpotLight', { translation: { x: 1, y: 4, z: 0 }, rotation: { x: -90, y: 0, z: 0 } });
    const sun = new SceneObject(scene.allocateId(), 'SunLight', { rotation: { x: 0, y: 90, z: 0 } });
    const point = new SceneObject(scene.allocateId(), 'PointLight', { translation: { x: 0, y: 0, z: 3 } });
    for (const o of [spot, sun, point]) scene.insertObject(o);
    const player = createPlayer(scene);
    const direction = (id: number) => {
      const { light } = player.node(id)!.parts;
      const target = light && 'target' in light ? light.target.getWorldPosition(new Vector3()) : new Vector3();
      return target.sub(light!.getWorldPosition(new Vector3())).normalize();
    };
    // Turned −90° about X, −Z points down; turned 90° about Y, −Z points along −X.
    expect(direction(spot.id).distanceTo(new Vector3(0, -1, 0))).toBeLessThan(1e-9);
    expect(direction(sun.id).distanceTo(new Vector3(-1, 0, 0))).toBeLessThan(1e-9);
    expect(player.node(spot.id)!.parts.light!.getWorldPosition(new Vector3()).distanceTo(new Vector3(1, 4, 0))).toBeLessThan(1e-9);
    expect(player.node(point.id)!.parts.light!.getWorldPosition(new Vector3()).z).toBeCloseTo(3, 12);
    for (const o of [spot, sun, point]) {
      const { helper, light } = player.node(o.id)!.parts;
      expect(helper!.visible).toBe(false);
      expect(light!.visible).toBe(true);
      expect(light!.castShadow).toBe(true);
    }
    player.dispose();
  });
});
