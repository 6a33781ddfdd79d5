import fc from 'fast-check';
import { Matrix4, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { Evaluator } from '../../src/core/Evaluator.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import { createPlayer } from '../../src/three/Player.js';
import { animatedScene } from '../support/animatedScene.js';

const DEGREES = Math.PI / 180;

/** The editor's world matrix of an object's shape, T(t)·T(p)·R·S·T(−p), built axis by axis in the named order. */
function expectedMatrix(values: Float64Array, offset: number, order: string, pivot: { x: number; y: number; z: number }): Matrix4 {
  const [tx, ty, tz, rx, ry, rz, sx, sy, sz] = Array.from(values.subarray(offset, offset + 9));
  const angle = { X: rx!, Y: ry!, Z: rz! };
  const rotate = { X: (a: number) => new Matrix4().makeRotationX(a), Y: (a: number) => new Matrix4().makeRotationY(a), Z: (a: number) => new Matrix4().makeRotationZ(a) };
  // 'XYZ' turns about X first: R = Rz·Ry·Rx.
  const r = new Matrix4();
  for (const axis of order.split('') as ('X' | 'Y' | 'Z')[]) r.premultiply(rotate[axis](angle[axis] * DEGREES));
  return new Matrix4()
    .makeTranslation(tx! + pivot.x, ty! + pivot.y, tz! + pivot.z)
    .multiply(r)
    .multiply(new Matrix4().makeScale(sx!, sy!, sz!))
    .multiply(new Matrix4().makeTranslation(-pivot.x, -pivot.y, -pivot.z));
}

describe('the three.js player', () => {
  it("poses every shape at T(t)·T(p)·R·S·T(−p) in its rotation order, and aims cameras at their targets", () => {
    fc.assert(
      fc.property(animatedScene(), fc.double({ min: -20, max: 60, noNaN: true }), (scene, frame) => {
        const player = createPlayer(scene);
        player.setFrame(frame);
        const evaluator = new Evaluator(scene);
        const values = new Float64Array(evaluator.outputLength);
        evaluator.evaluate(frame, values);
        scene.objects.forEach((object, i) => {
          const node = player.node(object.id)!;
          if (object.usesRotationAndScale) {
            const expected = expectedMatrix(values, i * 9, object.rotationOrder, object.pivot);
            node.body.matrixWorld.elements.forEach((e, k) => expect(e).toBeCloseTo(expected.elements[k]!, 9));
          }
          if (object.type === 'Camera' && object.target !== null) {
            const eye = node.root.getWorldPosition(new Vector3());
            const at = player.node(object.target)!.root.getWorldPosition(new Vector3());
            const looking = new Vector3(0, 0, -1).transformDirection(node.root.matrixWorld);
            expect(looking.dot(at.sub(eye).normalize())).toBeCloseTo(1, 9);
          }
        });
        player.dispose();
      }),
      { numRuns: 60 },
    );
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
    expect(player.node(cube.id)!.root.position.x).toBe(8);
    expect(player.node(sphere.id)!.root.position.y).toBe(2);
    expect(player.root.children).toHaveLength(2);
    player.dispose();
  });
});
