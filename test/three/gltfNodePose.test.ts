import { Matrix4, Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { composeMatrix, eulerRotation } from '../../src/core/matrix.js';
import { nodeRotation, nodeScale, nodeTranslation } from '../../src/three/gltf/nodePose.js';

/** A world matrix T(t)·T(p)·R·S·T(−p) as the world pose makes it, R from Euler angles in degrees (order XYZ). */
function world(t: number[], degrees: number[], s: number[], p: number[]): Float64Array {
  const out = new Float64Array(16);
  composeMatrix(out, 0, t[0]! + p[0]!, t[1]! + p[1]!, t[2]! + p[2]!, eulerRotation(degrees[0]!, degrees[1]!, degrees[2]!, 'XYZ', new Float64Array(9)), s[0]!, s[1]!, s[2]!, p[0]!, p[1]!, p[2]!);
  return out;
}

/** The node's matrix T·R·S from what nodePose gives. */
function node(m: Float64Array, pivot: { x: number; y: number; z: number }, signs: number[]): Matrix4 {
  const [t, q, s] = [[0, 0, 0], [0, 0, 0, 0], [0, 0, 0]];
  nodeTranslation(m, 0, pivot, t, 0);
  nodeRotation(m, 0, signs, q, 0);
  nodeScale(m, 0, signs, s, 0);
  return new Matrix4().compose(new Vector3(...t), new Quaternion(...q), new Vector3(...s));
}

describe("a node's transform from the world matrix", () => {
  it('is W·T(p), with the scale and its signs the object\'s, mirrored or not', () => {
    const p = { x: 0.5, y: -0.25, z: 1 };
    for (const s of [[1, 2, 0.5], [-1, 2, 0.5], [-1, -1, 1], [-0.5, -2, -3]]) {
      const m = world([1, 2, 3], [30, -50, 110], s, [p.x, p.y, p.z]);
      const signs = s.map(Math.sign);
      const expected = new Matrix4().fromArray(m).multiply(new Matrix4().makeTranslation(p.x, p.y, p.z));
      node(m, p, signs).elements.forEach((e, i) => expect(e).toBeCloseTo(expected.elements[i]!, 12));
      const scale = [0, 0, 0];
      nodeScale(m, 0, signs, scale, 0);
      scale.forEach((v, i) => expect(v).toBeCloseTo(s[i]!, 12));
    }
  });

  it('keeps the rotation of an axis scaled to nothing, and takes none when two are', () => {
    const m = world([0, 0, 0], [30, -50, 110], [1, 0, 2], [0, 0, 0]);
    const q = [0, 0, 0, 0];
    nodeRotation(m, 0, [1, 1, 1], q, 0);
    const expected = new Quaternion().setFromRotationMatrix(new Matrix4().fromArray(world([0, 0, 0], [30, -50, 110], [1, 1, 1], [0, 0, 0])));
    expect(Math.abs(new Quaternion(...q).dot(expected))).toBeCloseTo(1, 12);
    nodeRotation(world([0, 0, 0], [30, -50, 110], [0, 0, 2], [0, 0, 0]), 0, [1, 1, 1], q, 0);
    expect(q).toEqual([0, 0, 0, 1]);
  });
});
