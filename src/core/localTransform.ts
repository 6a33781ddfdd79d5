import { hasProperty } from './kinds.js';
import { rotationProperty, eulerFromMatrix, quaternionFromMatrix } from './rotationModes.js';
import type { ObjectProperties, SceneObject } from './SceneObject.js';
import { isEuler } from './types.js';

/**
 * The static translation, rotation and scale that give `object` the local matrix at `o` of `m` (worldPose.ts:
 * L = T(t)·T(p)·R·S·T(−p), its pivot p as it is), as Blender's matrix_basis is set from a matrix: L·T(p) is split
 * into a translation, the lengths of its axes and a rotation. Shear, which no object's own transform holds, is lost;
 * so is what a kind lacks (a locator's rotation). Angles come nearest those of `near` (the object's own unless
 * given: a bake passes the previous frame's), a quaternion in the hemisphere of its, and an axis is mirrored where
 * its scale is when the matrix mirrors.
 */
export function transformValues(
  object: SceneObject,
  m: ArrayLike<number>,
  o: number,
  near: Pick<ObjectProperties, 'rotation' | 'quaternion' | 'scale'> = object,
): Partial<ObjectProperties> {
  const { x: px, y: py, z: pz } = object.localPivot;
  const out: Partial<ObjectProperties> = {};
  // The translation column of L·T(p) is where L puts the pivot: t + p.
  const at = (r: number) => m[o + r]! * px + m[o + 4 + r]! * py + m[o + 8 + r]! * pz + m[o + 12 + r]!;
  out.translation = { x: at(0) - object.pivot.x, y: at(1) - object.pivot.y, z: at(2) - object.pivot.z };
  const lengths = [0, 1, 2].map((axis) => Math.hypot(m[o + axis * 4]!, m[o + axis * 4 + 1]!, m[o + axis * 4 + 2]!));
  const signs: number[] = [near.scale.x, near.scale.y, near.scale.z].map((s) => (s < 0 ? -1 : 1));
  const determinant =
    m[o]! * (m[o + 5]! * m[o + 10]! - m[o + 6]! * m[o + 9]!) -
    m[o + 4]! * (m[o + 1]! * m[o + 10]! - m[o + 2]! * m[o + 9]!) +
    m[o + 8]! * (m[o + 1]! * m[o + 6]! - m[o + 2]! * m[o + 5]!);
  if (determinant < 0 !== signs[0]! * signs[1]! * signs[2]! < 0) signs[0] = -signs[0]!;
  if (hasProperty(object.type, 'scale')) {
    out.scale = { x: lengths[0]! * signs[0]!, y: lengths[1]! * signs[1]!, z: lengths[2]! * signs[2]! };
  }
  const property = rotationProperty(object.rotationMode);
  if (!hasProperty(object.type, property)) return out;
  const rotation = new Float64Array(9);
  for (let axis = 0; axis < 3; axis++) {
    const length = lengths[axis]! * signs[axis]!;
    for (let r = 0; r < 3; r++) rotation[axis * 3 + r] = length === 0 ? (axis === r ? 1 : 0) : m[o + axis * 4 + r]! / length;
  }
  const mode = object.rotationMode;
  if (isEuler(mode)) {
    const [x, y, z] = eulerFromMatrix(rotation, mode, [near.rotation.x, near.rotation.y, near.rotation.z]) as [number, number, number];
    out.rotation = { x, y, z };
  } else {
    const q = near.quaternion;
    const [w, x, y, z] = quaternionFromMatrix(rotation, [q.w, q.x, q.y, q.z]) as [number, number, number, number];
    out.quaternion = { w, x, y, z };
  }
  return out;
}
