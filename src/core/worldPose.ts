import { kind, propertyOffset } from './kinds.js';
import { type FollowPath, arcLengthOf, followFrame } from './path/FollowPath.js';
import type { PathSpline } from './path/PathSpline.js';
import { aimRotation, composeMatrix, eulerRotation, invertAffine, multiplyAffine, quaternionRotation, transformPoint } from './matrix.js';
import type { PropertyName } from './properties.js';
import type { SceneObject } from './SceneObject.js';
import { isEuler } from './types.js';

/**
 * The one world pose: from the Evaluator's values of a frame to each object's world matrix, the matrix that places
 * its mesh, light or camera. An object's own matrix (its local matrix) is L = T(t)·T(p)·R·S·T(−p), with t the
 * translation, p the pivot, R the rotation (its Euler order, or the normalised quaternion) and S the scale. A kind
 * that stands at its pivot rather than turning about it (a camera, a light, a locator: kinds.ts) has T(t)·T(p)·R·S,
 * so its eye, light or point is at the pivot. An object with a parent is in its parent's world, as Blender parents
 * objects: world = parent's world · parent inverse · L, so that a child follows its parent's whole transform, pivot
 * included; parents are posed before their children.
 * Then the constraints, in Blender's order: an object that follows a path has the path's frame at its distance put
 * before its world matrix (path/FollowPath.ts); then an object that looks at a target (a camera at its locator)
 * keeps where its world matrix puts it and the lengths of its axes, and has its rotation replaced by the one that
 * points its −Z axis from there at the target's pivot, +Y up. The player, the viewport, motion paths, the glTF sampler, the manipulators and `eval
 * --world` all read this, so that every view of the scene agrees.
 *
 * Matrices are 16 numbers each, column-major (three.js's Matrix4.elements order), object i's at 16 · i, objects in
 * the order the values were written (Evaluator.objectIds). Every object's parent, target and path must be among the
 * objects (withDependencies finds them); `locals`, when given, receives each object's L, or the matrix the
 * constraints gave it in its parent's frame.
 */
export function worldMatrices(
  objects: readonly SceneObject[],
  values: Float64Array,
  offsets: Int32Array,
  out: Float64Array,
  locals?: Float64Array,
): Float64Array {
  if (out.length < objects.length * 16) throw new RangeError(`the matrices need ${objects.length * 16} numbers, not ${out.length}`);
  const plan = posePlan(objects);
  const { order, parents, targets, paths } = plan;
  for (let n = 0; n < order.length; n++) {
    const i = order[n]!;
    const object = objects[i]!;
    const o = i * 16;
    localMatrix(object, values, offsets[i]!, out, o);
    if (locals !== undefined) copy(out, o, locals, o);
    const parent = parents[i]!;
    if (parent >= 0) {
      const inverse = object.parentInverse;
      if (inverse === null) multiplyAffine(out, parent * 16, out, o, out, o);
      else multiplyAffine(out, parent * 16, multiplyAffine(inverse, 0, out, o, SPACE, 0), 0, out, o);
    }
    const path = paths[i]!;
    if (path >= 0) {
      const v = offsets[i]!;
      followPath(out, o, object.follow!, values[v + plan.distanceAt[i]!]!, values[v + plan.bankAt[i]!]!, objects[path]!.spline!, path * 16);
    }
    const target = targets[i]!;
    if (target >= 0) aim(out, o, objects[i]!.localPivot, objects[target]!.localPivot, target * 16);
    if (locals !== undefined && (path >= 0 || target >= 0)) localOfConstrained(out, o, parent, object, locals);
  }
  return out;
}

/**
 * The objects with all they are posed from: their parents, their parents' parents, the targets they aim at, the
 * paths they follow and theirs, found by `lookup`; the objects given first, in their order.
 */
export function withDependencies(objects: readonly SceneObject[], lookup: (id: number) => SceneObject | undefined): SceneObject[] {
  const all = new Map<number, SceneObject>();
  const visit = (object: SceneObject) => {
    if (all.has(object.id)) return;
    all.set(object.id, object);
    const parent = object.parent === null ? undefined : lookup(object.parent);
    if (parent) visit(parent);
    const target = aimsAt(object) ? lookup(object.target!) : undefined;
    if (target) visit(target);
    const path = object.follow === null ? undefined : lookup(object.follow.path);
    if (path) visit(path);
  };
  for (const object of objects) all.set(object.id, object);
  for (const object of objects) {
    all.delete(object.id);
    visit(object);
  }
  const given = new Set(objects.map((o) => o.id));
  return [...objects, ...[...all.values()].filter((o) => !given.has(o.id))];
}

/** Whether an object's rotation is replaced by aiming at its target. */
function aimsAt(object: SceneObject): boolean {
  return kind(object.type).aims && object.target !== null;
}

/**
 * The order objects are posed in (parents, targets and paths first), each one's parent, target and path as indices
 * (−1 for none). It holds what it was built from, to tell when the objects changed.
 */
interface PosePlan {
  readonly objects: SceneObject[];
  readonly parentIds: (number | null)[];
  readonly targetIds: (number | null)[];
  readonly pathIds: (number | null)[];
  readonly order: Int32Array;
  readonly parents: Int32Array;
  readonly targets: Int32Array;
  readonly paths: Int32Array;
  /** Where a follower's distance and bank are among its channels (looked up once: the pose runs every frame). */
  readonly distanceAt: Int32Array;
  readonly bankAt: Int32Array;
}

/**
 * The plan for these objects, from the cache while they and their parents and targets are as they were: the pose
 * runs every frame of playback, and checking costs a comparison per object where a new plan needs a map of them.
 */
function posePlan(objects: readonly SceneObject[]): PosePlan {
  const cached = PLANS.get(objects);
  if (cached !== undefined && unchanged(cached, objects)) return cached;
  const plan = buildPlan(objects);
  PLANS.set(objects, plan);
  return plan;
}

/** Plans by the array they were built for (the scene's list, the Evaluator's, a sampler's), held no longer than it. */
const PLANS = new WeakMap<readonly SceneObject[], PosePlan>();

function unchanged(plan: PosePlan, objects: readonly SceneObject[]): boolean {
  if (plan.objects.length !== objects.length) return false;
  for (let i = 0; i < objects.length; i++) {
    const object = objects[i]!;
    if (plan.objects[i] !== object || plan.parentIds[i] !== object.parent || plan.targetIds[i] !== (aimsAt(object) ? object.target : null)) return false;
    if (plan.pathIds[i] !== (object.follow?.path ?? null)) return false;
  }
  return true;
}

function buildPlan(objects: readonly SceneObject[]): PosePlan {
  const index = new Map<number, number>();
  objects.forEach((o, i) => index.set(o.id, i));
  const n = objects.length;
  const parents = new Int32Array(n).fill(-1);
  const targets = new Int32Array(n).fill(-1);
  const paths = new Int32Array(n).fill(-1);
  const distanceAt = new Int32Array(n);
  const bankAt = new Int32Array(n);
  for (let i = 0; i < n; i++) {
    const object = objects[i]!;
    if (object.parent !== null) {
      const p = index.get(object.parent);
      if (p === undefined) throw new RangeError(`${object.name}'s parent ${object.parent} is not among the objects posed`);
      parents[i] = p;
    }
    // A target not among them (a camera posed without its locator) leaves the camera turned by its rotation.
    if (aimsAt(object)) targets[i] = index.get(object.target!) ?? -1;
    // So does a path not among them: the object stands where its own transform puts it.
    if (object.follow !== null) {
      paths[i] = index.get(object.follow.path) ?? -1;
      distanceAt[i] = propertyOffset(object.type, 'pathDistance')!;
      bankAt[i] = propertyOffset(object.type, 'pathBank')!;
    }
  }
  // Depth first, so that an object comes after its parent and its target; the scene refuses loops, this stops them.
  const order = new Int32Array(n);
  const state = new Uint8Array(n);
  let placed = 0;
  const stack: number[] = [];
  for (let start = 0; start < n; start++) {
    if (state[start] !== 0) continue;
    stack.push(start);
    while (stack.length > 0) {
      const i = stack[stack.length - 1]!;
      if (state[i] === 0) {
        state[i] = 1;
        for (const dependency of [parents[i]!, targets[i]!, paths[i]!]) {
          if (dependency < 0) continue;
          if (state[dependency] === 1) throw new RangeError(`${objects[i]!.name} depends on itself through its parents, targets and paths`);
          if (state[dependency] === 0) stack.push(dependency);
        }
      } else {
        stack.pop();
        if (state[i] === 1) {
          state[i] = 2;
          order[placed++] = i;
        }
      }
    }
  }
  return {
    objects: [...objects],
    parentIds: objects.map((o) => o.parent),
    targetIds: objects.map((o) => (aimsAt(o) ? o.target : null)),
    pathIds: objects.map((o) => o.follow?.path ?? null),
    order,
    parents,
    targets,
    paths,
    distanceAt,
    bankAt,
  };
}

/** The matrix of one object alone, L, into `out` at `o`. */
function localMatrix(object: SceneObject, values: Float64Array, offset: number, out: Float64Array, o: number): void {
  const p = object.pivot;
  const t = read3(object, values, offset, 'translation', 0);
  const tx = t[0]! + p.x, ty = t[1]! + p.y, tz = t[2]! + p.z;
  let rotation: Float64Array;
  if (isEuler(object.rotationMode)) {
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

/**
 * Turns the world matrix at `o` of `m` to look at the target's pivot (its world matrix at `t`): the object's pivot
 * stays where it is, its axes keep their lengths, and −Z points at the target, +Y up.
 */
function aim(m: Float64Array, o: number, pivot: { x: number; y: number; z: number }, targetPivot: { x: number; y: number; z: number }, t: number): void {
  const eye = transformPoint(m, o, pivot.x, pivot.y, pivot.z, EYE);
  const at = transformPoint(m, t, targetPivot.x, targetPivot.y, targetPivot.z, AT);
  const rotation = aimRotation(eye[0]!, eye[1]!, eye[2]!, at[0]!, at[1]!, at[2]!, ROTATION);
  const sx = Math.hypot(m[o]!, m[o + 1]!, m[o + 2]!);
  const sy = Math.hypot(m[o + 4]!, m[o + 5]!, m[o + 6]!);
  const sz = Math.hypot(m[o + 8]!, m[o + 9]!, m[o + 10]!);
  composeMatrix(m, o, eye[0]!, eye[1]!, eye[2]!, rotation, sx, sy, sz, pivot.x, pivot.y, pivot.z);
}

/**
 * Puts the frame of the path (its world matrix at `p`) at the object's distance before the object's world matrix
 * at `o`, keeping the lengths of its axes (FollowPath.ts).
 */
function followPath(m: Float64Array, o: number, follow: FollowPath, distance: number, bank: number, spline: PathSpline, p: number): void {
  followFrame(arcLengthOf(spline), follow, distance, bank, FRAME, 0);
  multiplyAffine(m, p, FRAME, 0, PLACE, 0);
  for (let axis = 0; axis < 3; axis++) LENGTHS[axis] = columnLength(m, o + axis * 4);
  multiplyAffine(PLACE, 0, m, o, m, o);
  for (let axis = 0; axis < 3; axis++) {
    const c = o + axis * 4;
    const length = columnLength(m, c);
    if (length === 0) continue;
    const k = LENGTHS[axis]! / length;
    m[c] = m[c]! * k;
    m[c + 1] = m[c + 1]! * k;
    m[c + 2] = m[c + 2]! * k;
  }
}

/**
 * The length of the column at `c`: the square root of the sum of squares, which is what Math.hypot gives at a
 * fraction of its cost (the pose runs for every follower every frame), but where the squares would overflow or
 * vanish.
 */
function columnLength(m: Float64Array, c: number): number {
  const x = m[c]!, y = m[c + 1]!, z = m[c + 2]!;
  const squares = x * x + y * y + z * z;
  return squares > 1e-290 && squares < 1e290 ? Math.sqrt(squares) : Math.hypot(x, y, z);
}

/**
 * The world frame a follower's path puts it in at one frame, P · T(point) · O (FollowPath.ts), into `out` at `o`:
 * what stands before its own world matrix. `object` follows `path`, whose world matrix is at `p` of `pathWorld`;
 * its channels start at `offset` of `values`.
 */
export function pathFrame(
  object: SceneObject,
  values: Float64Array,
  offset: number,
  path: SceneObject,
  pathWorld: Float64Array,
  p: number,
  out: Float64Array,
  o: number,
): Float64Array {
  const distance = values[offset + propertyOffset(object.type, 'pathDistance')!]!;
  const bank = values[offset + propertyOffset(object.type, 'pathBank')!]!;
  followFrame(arcLengthOf(path.spline!), object.follow!, distance, bank, FRAME, 0);
  return multiplyAffine(pathWorld, p, FRAME, 0, out, o);
}

/** The constrained world matrix at `o` said in the object's parent's frame (parent world · parent inverse), into `locals`. */
function localOfConstrained(world: Float64Array, o: number, parent: number, object: SceneObject, locals: Float64Array): void {
  if (parent < 0) {
    copy(world, o, locals, o);
    return;
  }
  const frame = object.parentInverse === null ? copy(world, parent * 16, SPACE, 0) : multiplyAffine(world, parent * 16, object.parentInverse, 0, SPACE, 0);
  // A parent scaled to nothing has no frame to say it in: the local matrix stays the unconstrained one.
  if (invertAffine(frame, 0, INVERSE) !== null) multiplyAffine(INVERSE, 0, world, o, locals, o);
}

function copy(from: Float64Array, f: number, to: Float64Array, t: number): Float64Array {
  for (let k = 0; k < 16; k++) to[t + k] = from[f + k]!;
  return to;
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
const EYE = new Float64Array(3);
const AT = new Float64Array(3);
const ROTATION = new Float64Array(9);
const SPACE = new Float64Array(16);
const INVERSE = new Float64Array(16);
const FRAME = new Float64Array(16);
const PLACE = new Float64Array(16);
const LENGTHS = new Float64Array(3);
