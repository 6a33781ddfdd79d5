import fc from 'fast-check';
import { Euler, Matrix4, Object3D, Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { Evaluator } from '../../src/core/Evaluator.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import { ROTATION_MODES, type RotationMode } from '../../src/core/types.js';
import { worldMatrices } from '../../src/core/worldPose.js';

/** three.js's composition of the same pose, as a node tree: T(t + p)·R·S, then the body at −p. */
function threeMatrix(o: SceneObject, aim: Vector3 | null): Matrix4 {
  const root = new Object3D();
  const body = new Object3D();
  root.add(body);
  root.position.set(o.translation.x + o.pivot.x, o.translation.y + o.pivot.y, o.translation.z + o.pivot.z);
  if (aim) root.quaternion.setFromRotationMatrix(new Matrix4().lookAt(root.position, aim, new Vector3(0, 1, 0)));
  else if (o.rotationMode === 'QUATERNION') root.quaternion.copy(new Quaternion(o.quaternion.x, o.quaternion.y, o.quaternion.z, o.quaternion.w).normalize());
  else {
    const d = Math.PI / 180;
    // 'XYZ' (X first, Rz·Ry·Rx) is three.js's 'ZYX'.
    root.rotation.copy(new Euler(o.rotation.x * d, o.rotation.y * d, o.rotation.z * d, o.rotationMode.split('').reverse().join('') as 'XYZ'));
  }
  if (o.slots.some((s) => s.property.name === 'scale')) root.scale.set(o.scale.x, o.scale.y, o.scale.z);
  body.position.set(-o.pivot.x, -o.pivot.y, -o.pivot.z);
  root.updateMatrixWorld(true);
  return body.matrixWorld;
}

const v = fc.record({ x: fc.double({ min: -10, max: 10, noNaN: true }), y: fc.double({ min: -10, max: 10, noNaN: true }), z: fc.double({ min: -10, max: 10, noNaN: true }) });

describe('the world pose', () => {
  it('composes T(t)·T(p)·R·S·T(−p) as three.js composes the node tree, in every rotation mode', () => {
    fc.assert(
      fc.property(v, v, v, v, fc.constantFrom<RotationMode>(...ROTATION_MODES), fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true })), (t, r, s, p, mode, [qw, qy]) => {
        const scene = new Scene();
        const object = new SceneObject(1, 'Teapot', { translation: t, rotation: r, scale: s, pivot: p, rotationMode: mode, quaternion: { w: qw, x: 0.3, y: qy, z: -0.2 } });
        scene.insertObject(object);
        const evaluator = new Evaluator(scene);
        const values = new Float64Array(evaluator.outputLength);
        evaluator.evaluate(0, values);
        const ours = worldMatrices(scene.objects, values, evaluator.objectOffsets, new Float64Array(16));
        const theirs = threeMatrix(object, null).elements;
        for (let k = 0; k < 16; k++) expect(ours[k]).toBeCloseTo(theirs[k]!, 9);
      }),
      { numRuns: 300 },
    );
  });

  it("aims a camera's −Z at its target's pivot, +Y up, as Matrix4.lookAt does, and a camera without one turns by its rotation", () => {
    fc.assert(
      fc.property(v, v, v, (eye, at, pivot) => {
        // Where the eye meets the target, or looks straight up or down, both nudge the view, each its own way
        // (three.js's falls apart when the horizontal distance is near the smallest double).
        fc.pre(Math.hypot(eye.x - at.x - pivot.x, eye.z - at.z - pivot.z) > 1e-6);
        const scene = new Scene();
        scene.insertObject(new SceneObject(1, 'Locator', { translation: at, pivot }));
        const camera = new SceneObject(2, 'Camera', { translation: eye, target: 1, rotation: { x: 30, y: 40, z: 50 } });
        scene.insertObject(camera);
        const free = new SceneObject(3, 'Camera', { translation: eye, rotation: { x: 30, y: 40, z: 50 } });
        scene.insertObject(free);
        const evaluator = new Evaluator(scene);
        const values = new Float64Array(evaluator.outputLength);
        evaluator.evaluate(0, values);
        const ours = worldMatrices(scene.objects, values, evaluator.objectOffsets, new Float64Array(48));
        const target = new Vector3(at.x + pivot.x, at.y + pivot.y, at.z + pivot.z);
        const aimed = threeMatrix(camera, target).elements;
        const turned = threeMatrix(free, null).elements;
        for (let k = 0; k < 16; k++) {
          expect(ours[16 + k]).toBeCloseTo(aimed[k]!, 9);
          expect(ours[32 + k]).toBeCloseTo(turned[k]!, 9);
        }
      }),
      { numRuns: 300 },
    );
  });

  it('treats a zero quaternion as no rotation, as Blender normalises it', () => {
    const scene = new Scene();
    scene.insertObject(new SceneObject(1, 'Cube', { rotationMode: 'QUATERNION', quaternion: { w: 0, x: 0, y: 0, z: 0 }, scale: { x: 2, y: 3, z: 4 } }));
    const evaluator = new Evaluator(scene);
    const values = new Float64Array(evaluator.outputLength);
    evaluator.evaluate(0, values);
    expect(Array.from(worldMatrices(scene.objects, values, evaluator.objectOffsets, new Float64Array(16)))).toEqual([2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 0, 0, 0, 1]);
  });

  it('gives a light without rotation or scale its position alone', () => {
    const scene = new Scene();
    scene.insertObject(new SceneObject(1, 'PointLight', { translation: { x: 1, y: 2, z: 3 }, rotation: { x: 90, y: 0, z: 0 }, scale: { x: 5, y: 5, z: 5 } }));
    const evaluator = new Evaluator(scene);
    const values = new Float64Array(evaluator.outputLength);
    evaluator.evaluate(0, values);
    expect(Array.from(worldMatrices(scene.objects, values, evaluator.objectOffsets, new Float64Array(16)))).toEqual([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1]);
  });
});
