import { kind, propertyOffset } from './kinds.js';
import { aimRotation, composeMatrix, eulerRotation, quaternionRotation, transformPoint } from './matrix.js';
import type { PropertyName } from './properties.js';
import type { SceneObject } from './SceneObject.js';
import { isEuler } from './types.js';

/**
 * The one world pose: from the Evaluator's values of a frame to each object's world matrix, the matrix that places
 * its mesh, light or camera: world = T(t)·T(p)·R·S·T(−p), with t the translation, p the pivot, R the rotation (its
 * Euler order, or the normalised quaternion) and S the scale. A kind that stands at its pivot rather than turning
 * about it (a camera, a light, a locator: kinds.ts) has T(t)·T(p)·R·S, so its eye, light or point is at the pivot.
 * Then the constraint step: an object that looks at a target (a camera at its locator) has R replaced by the
 * rotation that points its −Z axis from its pivot at the target's pivot, +Y up. The player, the viewport, motion paths, the glTF sampler, the manipulators and `eval
 * --world` all read this, so that every view of the scene agrees.
 *
 * Matrices are 16 numbers each, column-major (three.js's Matrix4.elements order), object i's at 16 · i, objects in
 * the order the values were written (Evaluator.objectIds).
 */
export function worldMatrices(objects: readonly SceneObject[], values: Float64Array, offsets: Int32Array, out: Float64Array): Float64Array {
  if (out.length < objects.length * 16) throw new RangeError(`the matrices need ${objects.length * 16} numbers, not ${out.length}`);
  let aims = false;
  for (let i = 0; i < objects.length; i++) {
    const object = objects[i]!;
    if (kind(object.type).aims && object.target !== null) aims = true;
    else localMatrix(object, values, offsets[i]!, null, out, i * 16);
  }
  if (!aims) return out;
  // Targets are never aimers, so theirs are all known now. Only the targets are looked up (the pose runs every
  // frame of playback: no map of every object per frame).
  TARGETS.clear();
  for (const object of objects) if (kind(object.type).aims && object.target !== null) TARGETS.set(object.target, -1);
  for (let i = 0; i < objects.length; i++) if (TARGETS.has(objects[i]!.id)) TARGETS.set(objects[i]!.id, i);
  for (let i = 0; i < objects.length; i++) {
    const object = objects[i]!;
    if (!kind(object.type).aims || object.target === null) continue;
    const found = TARGETS.get(object.target)!;
    const t = found < 0 ? undefined : found;
    const target = t === undefined ? undefined : objects[t];
    if (target === undefined) {
      localMatrix(object, values, offsets[i]!, null, out, i * 16);
      continue;
    }
    const pivot = target.localPivot;
    const at = transformPoint(out, t! * 16, pivot.x, pivot.y, pivot.z, AT);
    localMatrix(object, values, offsets[i]!, at, out, i * 16);
  }
  return out;
}

/** The matrix of one object alone, into `out` at `o`; aimed at the point `at` when it is given. */
function localMatrix(object: SceneObject, values: Float64Array, offset: number, at: Float64Array | null, out: Float64Array, o: number): void {
  const p = object.pivot;
  const t = read3(object, values, offset, 'translation', 0);
  const tx = t[0]! + p.x, ty = t[1]! + p.y, tz = t[2]! + p.z;
  let rotation: Float64Array;
  if (at !== null) {
    rotation = aimRotation(tx, ty, tz, at[0]!, at[1]!, at[2]!, ROTATION);
  } else if (isEuler(object.rotationMode)) {
    const r = read3(object, values, offset, 'rotation', 0);
    rotation = eulerRotation(r[0]!, r[1]!, r[2]!, object.rotationMode, ROTATION);
  } else {
    const q = propertyOffset(object.type, 'quaternion');
    rotation = q === undefined ? quaternionRotation(1, 0, 0, 0, ROTATION)
      : quaternionRotation(values[offset + q]!, values[offset + q + 1]!, values[offset + q + 2]!, values[offset + q + 3]!, ROTATION);
  }
  const s = read3(object, values, offset, 'scale', 1);
  const turn = object.localPivot;
  composeMatrix(out, o, tx, ty, tz, rotation, s[0]!, s[1]!, s[2]!, turn.x, turn.y, turn.z);
}

/** A three-component property's values of a frame, or `fallback` in each for a kind without it. */
function read3(object: SceneObject, values: Float64Array, offset: number, property: PropertyName, fallback: number): Float64Array {
  const at = propertyOffset(object.type, property);
  const out = property === 'translation' ? T : property === 'scale' ? S : R;
  if (at === undefined) out.fill(fallback);
  else for (let k = 0; k < 3; k++) out[k] = values[offset + at + k]!;
  return out;
}

/** Scratch, reused on every call: the pose runs every frame of playback. */
const T = new Float64Array(3);
const R = new Float64Array(3);
const S = new Float64Array(3);
const AT = new Float64Array(3);
const ROTATION = new Float64Array(9);
/** The aimers' targets, by id: their index among the objects (−1 while not found). */
const TARGETS = new Map<number, number>();
