import fc from 'fast-check';
import { Euler, Matrix4, Object3D, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { createChannel } from '../../src/core/Channel.js';
import { Evaluator } from '../../src/core/Evaluator.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import { propertyOffset } from '../../src/core/kinds.js';
import { ArcLength } from '../../src/core/path/ArcLength.js';
import { FORWARD_AXES, type FollowPath, type ForwardAxis, UP_AXES, type UpAxis, followProblem } from '../../src/core/path/FollowPath.js';
import { type PathPoint, PathSpline } from '../../src/core/path/PathSpline.js';
import { Scene, SceneError } from '../../src/core/Scene.js';
import { SceneObject, placeChannels } from '../../src/core/SceneObject.js';
import type { Vec3 } from '../../src/core/types.js';
import { worldMatrices } from '../../src/core/worldPose.js';

// ---------------------------------------------------------------------------------------------------------------
// Expectations computed here on their own: the path's world matrix by three.js's node tree, the unit tangent from
// a fresh ArcLength, the up axis by projecting +Y (or +Z) off the tangent and turning it with three.js's
// applyAxisAngle, and the follower's world as P · T(point) · O · W with its axes' lengths set back to W's.
// ---------------------------------------------------------------------------------------------------------------

const vec = (x: number, y: number, z: number): Vec3 => ({ x, y, z });
const DEG = Math.PI / 180;

/** A wiggly 3D path: its tangent turns in every direction. */
const WIGGLE: PathPoint[] = [
  { position: vec(0, 0, 0), handleIn: vec(-1, 0, 0), handleOut: vec(1, 0.5, 0.3) },
  { position: vec(3, 1, -1), handleIn: vec(2, 2, -1.5), handleOut: vec(4, 0, -0.5) },
  { position: vec(5, -2, 2), handleIn: vec(4.5, -3, 1), handleOut: vec(5.5, -1, 3) },
  { position: vec(2, 3, 4), handleIn: vec(3, 3.5, 4.5), handleOut: vec(1, 2.5, 3.5) },
];

/** A transform for three.js's node tree: T(t)·R·S, the Euler angles in degrees applied X first (our 'XYZ'). */
interface Pose {
  translation: Vec3;
  rotation: Vec3;
  scale: Vec3;
}
const IDENTITY: Pose = { translation: vec(0, 0, 0), rotation: vec(0, 0, 0), scale: vec(1, 1, 1) };
const PARENT: Pose = { translation: vec(1, -2, 0.5), rotation: vec(15, -25, 35), scale: vec(1.5, 1.5, 1.5) };
const PATH_POSE: Pose = { translation: vec(-0.5, 2, 3), rotation: vec(40, 10, -30), scale: vec(2, 2, 2) };

function node(pose: Pose): Object3D {
  const o = new Object3D();
  o.position.set(pose.translation.x, pose.translation.y, pose.translation.z);
  o.rotation.copy(new Euler(pose.rotation.x * DEG, pose.rotation.y * DEG, pose.rotation.z * DEG, 'ZYX'));
  o.scale.set(pose.scale.x, pose.scale.y, pose.scale.z);
  return o;
}

/** The path's world matrix by three.js: its pose, under its parent's when it has one. */
function pathWorld(path: Pose, parent: Pose | null): Matrix4 {
  const p = node(path);
  if (parent !== null) node(parent).add(p);
  p.updateWorldMatrix(true, false);
  return p.matrixWorld.clone();
}

interface Built {
  scene: Scene;
  spline: PathSpline;
  arc: ArcLength;
  /** The path's world matrix (three.js's). */
  P: Matrix4;
}

const PATH_ID = 2;
const PARENT_ID = 1;

/** A scene with a path (id 2, posed by `path`, under a Cube of id 1 posed by `parent` when given). */
function pathScene(points: readonly PathPoint[], closed: boolean, path: Pose = PATH_POSE, parent: Pose | null = PARENT): Built {
  const scene = new Scene();
  if (parent !== null) scene.insertObject(new SceneObject(PARENT_ID, 'Cube', { ...parent }));
  const spline = new PathSpline(points, closed);
  scene.insertObject(new SceneObject(PATH_ID, 'Path', { ...path, spline, parent: parent === null ? null : PARENT_ID }));
  return { scene, spline, arc: new ArcLength(spline), P: pathWorld(path, parent) };
}

function follow(fields: Partial<FollowPath> = {}): FollowPath {
  return { path: PATH_ID, offset: 0, orient: true, forward: 'X', up: 'Y', ...fields };
}

/** The world matrices of every object at `frame`, by id. */
function pose(scene: Scene, frame = 0): (id: number) => Matrix4 {
  const evaluator = new Evaluator(scene);
  const values = new Float64Array(evaluator.outputLength);
  evaluator.evaluate(frame, values);
  const out = worldMatrices(scene.objects, values, evaluator.objectOffsets, new Float64Array(scene.objects.length * 16));
  return (id) => new Matrix4().fromArray(out, 16 * scene.objects.findIndex((o) => o.id === id));
}

const point = (arc: ArcLength, d: number) => new Vector3().fromArray(arc.pointAt(d));
const tangent = (arc: ArcLength, d: number) => new Vector3().fromArray(arc.tangentAt(d));
/** A pose's matrix on its own, T(t)·R·S, by three.js. */
function matrixOf(pose: Pose): Matrix4 {
  const o = node(pose);
  o.updateMatrix();
  return o.matrix.clone();
}
const column = (m: Matrix4, k: number) => new Vector3().fromArray(m.elements, 4 * k);
const translationOf = (m: Matrix4) => column(m, 3);

/** The up direction, independently: +Y less its part along the tangent (+Z where the tangent is upright), banked. */
function expectedUp(t: Vector3, bankDegrees = 0): Vector3 {
  const y = new Vector3(0, 1, 0);
  let up = y.clone().sub(t.clone().multiplyScalar(t.dot(y)));
  if (up.length() < 1e-6) {
    const z = new Vector3(0, 0, 1);
    up = z.clone().sub(t.clone().multiplyScalar(t.dot(z)));
  }
  return up.normalize().applyAxisAngle(t, bankDegrees * DEG);
}

const axisIndex = (axis: ForwardAxis | UpAxis) => 'XYZ'.indexOf(axis.slice(-1));

/** The orientation O, independently: forward along ±t, up as expectedUp, the third axis whichever makes det +1. */
function expectedOrientation(t: Vector3, forward: ForwardAxis, up: UpAxis, bank = 0): Matrix4 {
  const columns: Vector3[] = [new Vector3(), new Vector3(), new Vector3()];
  const f = axisIndex(forward), u = axisIndex(up), third = 3 - f - u;
  columns[f] = t.clone().multiplyScalar(forward.startsWith('-') ? -1 : 1);
  columns[u] = expectedUp(t, bank);
  columns[third] = columns[(third + 1) % 3]!.clone().cross(columns[(third + 2) % 3]!);
  const m = new Matrix4().makeBasis(columns[0]!, columns[1]!, columns[2]!);
  expect(m.determinant()).toBeCloseTo(1, 12);
  return m;
}

/** P · T(point) · O · W with the axes' lengths set back to W's: the follower's world as the task states it. */
function expectedWorld(P: Matrix4, arc: ArcLength, d: number, O: Matrix4 | null, W: Matrix4): Matrix4 {
  const frame = new Matrix4().makeTranslation(point(arc, d)).multiply(O ?? new Matrix4());
  const m = P.clone().multiply(frame).multiply(W);
  const e = m.elements;
  for (let k = 0; k < 3; k++) {
    const ratio = column(W, k).length() / column(m, k).length();
    for (let r = 0; r < 3; r++) e[4 * k + r] = e[4 * k + r]! * ratio;
  }
  return m;
}

function expectMatrixClose(actual: Matrix4, expected: Matrix4, digits = 10): void {
  for (let k = 0; k < 16; k++) expect(actual.elements[k]).toBeCloseTo(expected.elements[k]!, digits);
}

function expectVectorClose(actual: Vector3, expected: Vector3, digits = 10): void {
  expect(actual.x).toBeCloseTo(expected.x, digits);
  expect(actual.y).toBeCloseTo(expected.y, digits);
  expect(actual.z).toBeCloseTo(expected.z, digits);
}

describe('following a path', () => {
  it('puts a follower with no transform of its own at the path point in world space, its forward axis along the world tangent', () => {
    const built = pathScene(WIGGLE, false);
    const { scene, arc, P } = built;
    const distances = [0, 0.7, 2.5, arc.length / 2, arc.length * 0.8, arc.length];
    distances.forEach((d, i) => scene.insertObject(new SceneObject(10 + i, 'Cube', { follow: follow({ forward: 'X', up: 'Y' }), pathDistance: d })));
    const world = pose(scene);
    distances.forEach((d, i) => {
      const m = world(10 + i);
      expectVectorClose(translationOf(m), point(arc, d).applyMatrix4(P));
      // The world tangent: the path's linear part applied to the path-local tangent.
      const worldTangent = tangent(arc, d).transformDirection(P);
      expectVectorClose(column(m, 0), worldTangent, 12);
      // Unit axes (the path's scale of 2 and its parent's 1.5 are taken back out), at right angles.
      for (let k = 0; k < 3; k++) expect(column(m, k).length()).toBeCloseTo(1, 12);
      expect(m.determinant()).toBeCloseTo(1, 12);
      expectMatrixClose(m, expectedWorld(P, arc, d, expectedOrientation(tangent(arc, d), 'X', 'Y'), new Matrix4()));
    });
  });

  it('with orient off moves only the place: no turn along the tangent, the path’s own turn alone', () => {
    const built = pathScene(WIGGLE, false);
    const { scene, arc, P } = built;
    const own: Pose = { translation: vec(0, 0, 0), rotation: vec(10, 20, 30), scale: vec(1, 2, 3) };
    scene.insertObject(new SceneObject(10, 'Cube', { ...own, follow: follow({ orient: false }), pathDistance: 3 }));
    const W = matrixOf(own);
    expectMatrixClose(pose(scene)(10), expectedWorld(P, arc, 3, null, W));

    // On a path that does not turn, the follower keeps its own rotation and scale exactly as they were.
    const flat = pathScene(WIGGLE, false, { translation: vec(1, 2, 3), rotation: vec(0, 0, 0), scale: vec(3, 3, 3) }, null);
    flat.scene.insertObject(new SceneObject(10, 'Cube', { ...own, follow: follow({ orient: false }), pathDistance: 3 }));
    const m = pose(flat.scene)(10);
    const expected = W.clone().setPosition(point(flat.arc, 3).multiplyScalar(3).add(new Vector3(1, 2, 3)));
    expectMatrixClose(m, expected, 12);
  });

  it('holds the up axis at right angles to the tangent and as near +Y as it can, or +Z where the tangent is upright', () => {
    const { scene, arc } = pathScene(WIGGLE, false, IDENTITY, null);
    const distances = Array.from({ length: 41 }, (_, i) => (arc.length * i) / 40);
    distances.forEach((d, i) => scene.insertObject(new SceneObject(10 + i, 'Locator', { follow: follow({ forward: 'Z', up: 'Y' }), pathDistance: d })));
    const world = pose(scene);
    distances.forEach((d, i) => {
      const m = world(10 + i);
      const t = tangent(arc, d);
      const up = column(m, 1);
      expect(Math.abs(up.dot(t))).toBeLessThan(1e-12);
      expectVectorClose(up, expectedUp(t), 12);
      // As near +Y as it can be: no unit vector perpendicular to t is nearer.
      expect(up.y).toBeCloseTo(Math.sqrt(1 - t.y * t.y), 12);
    });

    // Straight up and straight down: +Z.
    for (const sign of [1, -1]) {
      const upright: PathPoint[] = [
        { position: vec(0, 0, 0), handleIn: vec(0, -sign, 0), handleOut: vec(0, sign, 0) },
        { position: vec(0, 3 * sign, 0), handleIn: vec(0, 2 * sign, 0), handleOut: vec(0, 4 * sign, 0) },
      ];
      const built = pathScene(upright, false, IDENTITY, null);
      built.scene.insertObject(new SceneObject(10, 'Locator', { follow: follow({ forward: 'Z', up: 'Y' }), pathDistance: 1 }));
      const m = pose(built.scene)(10);
      expectVectorClose(column(m, 2), new Vector3(0, sign, 0), 14);
      expectVectorClose(column(m, 1), new Vector3(0, 0, 1), 14);
    }
    // Nearly upright (within 1e-6 of ±Y): +Z less its part along the tangent.
    for (const sign of [1, -1]) {
      const lean = (s: number) => vec(1e-7 * s, s, -2e-7 * s);
      const leaning: PathPoint[] = [
        { position: vec(0, 0, 0), handleIn: lean(-sign), handleOut: lean(sign) },
        { position: lean(3 * sign), handleIn: lean(2 * sign), handleOut: lean(4 * sign) },
      ];
      const built = pathScene(leaning, false, IDENTITY, null);
      built.scene.insertObject(new SceneObject(10, 'Locator', { follow: follow({ forward: 'Z', up: 'Y' }), pathDistance: 1 }));
      const m = pose(built.scene)(10);
      const t = tangent(built.arc, 1);
      expect(Math.abs(t.y)).toBeGreaterThan(1 - 1e-12);
      const z = new Vector3(0, 0, 1);
      expectVectorClose(column(m, 1), z.clone().sub(t.clone().multiplyScalar(t.z)).normalize(), 14);
      expect(column(m, 1).dot(t)).toBeCloseTo(0, 15);
    }
  });

  it('banks the up axis about the tangent by the right-hand rule', () => {
    const { scene, arc } = pathScene(WIGGLE, false, IDENTITY, null);
    const cases: [number, number, ForwardAxis][] = [[90, 2, 'X'], [90, 5, '-Z'], [-90, 5, 'Y'], [30, 7, 'X'], [180, 1, '-Y']];
    cases.forEach(([bank, d, forward], i) =>
      scene.insertObject(new SceneObject(10 + i, 'Cube', { follow: follow({ forward, up: forward.endsWith('Y') ? 'Z' : 'Y' }), pathDistance: d, pathBank: bank })),
    );
    const world = pose(scene);
    cases.forEach(([bank, d, forward], i) => {
      const m = world(10 + i);
      const t = tangent(arc, d);
      const unbanked = expectedUp(t);
      const up = column(m, axisIndex(forward.endsWith('Y') ? 'Z' : 'Y'));
      expectVectorClose(up, unbanked.clone().applyAxisAngle(t, bank * DEG), 12);
      // 90° takes up to tangent × up, whichever way the forward axis points along the tangent.
      if (bank === 90) expectVectorClose(up, t.clone().cross(unbanked), 12);
      if (bank === -90) expectVectorClose(up, unbanked.clone().cross(t), 12);
    });
  });

  it('makes a right-handed orthonormal frame for every forward and up axis, and refuses an up axis on the forward axis', () => {
    const { scene, arc } = pathScene(WIGGLE, false, IDENTITY, null);
    const pairs: [ForwardAxis, UpAxis][] = [];
    for (const forward of FORWARD_AXES) {
      for (const up of UP_AXES) {
        if (axisIndex(forward) === axisIndex(up)) {
          expect(followProblem(follow({ forward, up }))).toMatch(/cannot be the forward axis/);
          expect(() => scene.insertObject(new SceneObject(99, 'Cube', { follow: follow({ forward, up }) }))).toThrow(SceneError);
        } else {
          expect(followProblem(follow({ forward, up }))).toBeNull();
          pairs.push([forward, up]);
        }
      }
    }
    expect(pairs).toHaveLength(12);
    const d = 4.2;
    const bank = 25;
    pairs.forEach(([forward, up], i) => scene.insertObject(new SceneObject(10 + i, 'Cube', { follow: follow({ forward, up }), pathDistance: d, pathBank: bank })));
    const world = pose(scene);
    const t = tangent(arc, d);
    pairs.forEach(([forward, up], i) => {
      const m = world(10 + i);
      for (let a = 0; a < 3; a++) {
        for (let b = 0; b < 3; b++) expect(column(m, a).dot(column(m, b))).toBeCloseTo(a === b ? 1 : 0, 13);
      }
      expect(m.determinant()).toBeCloseTo(1, 13);
      expectVectorClose(column(m, axisIndex(forward)), t.clone().multiplyScalar(forward.startsWith('-') ? -1 : 1), 13);
      expectMatrixClose(m, expectedWorld(new Matrix4(), arc, d, expectedOrientation(t, forward, up, bank), new Matrix4()), 12);
    });
  });

  it("takes the follower's own transform as an offset in the path's frame and keeps its scale", () => {
    // A path scaled unevenly: it carries the follower along but must not stretch it.
    const stretched: Pose = { translation: vec(1, 0, -2), rotation: vec(30, 45, 60), scale: vec(2, 3, 4) };
    const { scene, arc, P } = pathScene(WIGGLE, false, stretched);
    const own: Pose = { translation: vec(0.5, 1, -0.25), rotation: vec(10, -20, 5), scale: vec(1, 2, 3) };
    scene.insertObject(new SceneObject(10, 'Cube', { ...own, follow: follow({ forward: '-Z', up: 'Y' }), pathDistance: 2 }));
    const W = matrixOf(own);
    const O = expectedOrientation(tangent(arc, 2), '-Z', 'Y');
    const m = pose(scene)(10);
    expectMatrixClose(m, expectedWorld(P, arc, 2, O, W));
    // Its place: the own translation turned by O from the point on the path, then the path's world matrix.
    const place = new Vector3(0.5, 1, -0.25).applyMatrix4(O).add(point(arc, 2)).applyMatrix4(P);
    expectVectorClose(translationOf(m), place);
    for (let k = 0; k < 3; k++) expect(column(m, k).length()).toBeCloseTo([1, 2, 3][k]!, 12);

    // Under a parent of its own, W is the follower's world: parent · local.
    const parented = pathScene(WIGGLE, false);
    parented.scene.insertObject(new SceneObject(20, 'Cube', { ...PARENT }));
    parented.scene.insertObject(new SceneObject(21, 'Cube', { ...own, parent: 20, follow: follow(), pathDistance: 2 }));
    const parentNode = node(PARENT);
    const child = node(own);
    parentNode.add(child);
    child.updateWorldMatrix(true, false);
    const expected = expectedWorld(parented.P, parented.arc, 2, expectedOrientation(tangent(parented.arc, 2), 'X', 'Y'), child.matrixWorld);
    expectMatrixClose(pose(parented.scene)(21), expected);
  });

  it('wraps distances round a closed path and clamps them to an open one, the offset added to the distance', () => {
    const closed = pathScene(WIGGLE, true, IDENTITY, null);
    const L = closed.arc.length;
    expect(L).toBeGreaterThan(new ArcLength(new PathSpline(WIGGLE, false)).length);
    const pairs: [number, number][] = [[L + 1.25, 1.25], [3 * L + 4, 4], [-1, L - 1], [-2 * L - 0.5, L - 0.5], [L, 0]];
    pairs.forEach(([beyond, within], i) => {
      closed.scene.insertObject(new SceneObject(10 + 2 * i, 'Cube', { follow: follow(), pathDistance: beyond }));
      closed.scene.insertObject(new SceneObject(11 + 2 * i, 'Cube', { follow: follow(), pathDistance: within }));
    });
    let world = pose(closed.scene);
    pairs.forEach((_, i) => expectMatrixClose(world(10 + 2 * i), world(11 + 2 * i), 9));

    const open = pathScene(WIGGLE, false, IDENTITY, null);
    const l = open.arc.length;
    const clamps: [number, Vec3][] = [[-5, WIGGLE[0]!.position], [-1e6, WIGGLE[0]!.position], [l + 3, WIGGLE[3]!.position], [1e6, WIGGLE[3]!.position]];
    clamps.forEach(([d], i) => open.scene.insertObject(new SceneObject(10 + i, 'Cube', { follow: follow(), pathDistance: d })));
    open.scene.insertObject(new SceneObject(20, 'Cube', { follow: follow(), pathDistance: 0 }));
    open.scene.insertObject(new SceneObject(21, 'Cube', { follow: follow(), pathDistance: l }));
    world = pose(open.scene);
    clamps.forEach(([, at], i) => {
      expectVectorClose(translationOf(world(10 + i)), new Vector3(at.x, at.y, at.z), 12);
      expectMatrixClose(world(10 + i), world(i < 2 ? 20 : 21), 12);
    });

    // The offset: distance d with offset o stands where distance d + o stands; on a closed path round the end too.
    const offsets = pathScene(WIGGLE, true);
    const L2 = offsets.arc.length;
    const cases: [number, number][] = [[1, 0.5], [2, -1.5], [L2 - 1, 3], [0, -2]];
    cases.forEach(([d, offset], i) => {
      offsets.scene.insertObject(new SceneObject(10 + 2 * i, 'Cube', { follow: follow({ offset }), pathDistance: d }));
      offsets.scene.insertObject(new SceneObject(11 + 2 * i, 'Cube', { follow: follow(), pathDistance: d + offset }));
    });
    world = pose(offsets.scene);
    cases.forEach(([d, offset], i) => {
      expectMatrixClose(world(10 + 2 * i), world(11 + 2 * i), 12);
      expectVectorClose(translationOf(world(10 + 2 * i)), point(offsets.arc, d + offset).applyMatrix4(offsets.P));
    });
    expect(translationOf(world(10)).distanceTo(translationOf(world(11)))).toBe(0);
  });

  it('moves along the path as keys on PATH_DISTANCE say: a distance-time curve through the Evaluator', () => {
    const { scene, arc, P } = pathScene(WIGGLE, false);
    const L = arc.length;
    // Linear keys: distance L/24 a frame, from 0 at frame 0 to L at frame 24, held after.
    const linear = createChannel('PATH_DISTANCE', [createKeyframe(101, 0, 0, { interpolation: 'LINEAR' }), createKeyframe(102, 24, L, { interpolation: 'LINEAR' })], 'CONSTANT');
    // Bezier keys that ease in and out, and a bank from 0° to 90°.
    const eased = createChannel('PATH_DISTANCE', [createKeyframe(103, 0, 0), createKeyframe(104, 12, L / 4), createKeyframe(105, 24, L)], 'CONSTANT');
    const banked = createChannel('PATH_BANK', [createKeyframe(106, 0, 0, { interpolation: 'LINEAR' }), createKeyframe(107, 24, 90, { interpolation: 'LINEAR' })], 'CONSTANT');
    // The static distances are overridden by the keys.
    scene.insertObject(new SceneObject(10, 'Locator', { follow: follow({ forward: '-Z' }), pathDistance: 99 }, placeChannels('Locator', [linear, banked])));
    scene.insertObject(new SceneObject(11, 'Cube', { follow: follow(), pathDistance: 99 }, placeChannels('Cube', [eased])));
    const evaluator = new Evaluator(scene);
    const values = new Float64Array(evaluator.outputLength);
    const out = new Float64Array(scene.objects.length * 16);
    const distanceAt = propertyOffset('Cube', 'pathDistance')!;
    const seen: number[] = [];
    for (const frame of [0, 3, 6, 9.5, 12, 18, 24, 30]) {
      evaluator.evaluate(frame, values);
      worldMatrices(scene.objects, values, evaluator.objectOffsets, out);
      const at = (id: number) => new Matrix4().fromArray(out, 16 * scene.objects.findIndex((o) => o.id === id));
      const d = (L * Math.min(frame, 24)) / 24;
      const locator = at(10);
      expectVectorClose(translationOf(locator), point(arc, d).applyMatrix4(P), 9);
      const bank = (90 * Math.min(frame, 24)) / 24;
      const t = tangent(arc, d);
      expectMatrixClose(locator, expectedWorld(P, arc, d, expectedOrientation(t, '-Z', 'Y', bank), new Matrix4()), 9);
      const curve = values[evaluator.offsetOf(11) + distanceAt]!;
      seen.push(curve);
      expectVectorClose(translationOf(at(11)), point(arc, curve).applyMatrix4(P), 9);
    }
    // The eased curve is the distance-time curve: it starts at 0, passes L/4 at frame 12 and ends at L.
    expect(seen[0]).toBe(0);
    expect(seen[4]).toBeCloseTo(L / 4, 12);
    expect(seen[6]).toBeCloseTo(L, 12);
    expect(seen[1]).toBeLessThan(L / 8);
  });

  it('refuses a follow of a non-Path, a Path that follows, one that follows itself, loops and removing a followed path', () => {
    const { scene } = pathScene(WIGGLE, false, IDENTITY, null);
    scene.insertObject(new SceneObject(3, 'Cube'));
    scene.insertObject(new SceneObject(4, 'Locator'));
    // Not a Path, or not there.
    expect(() => scene.insertObject(new SceneObject(10, 'Cube', { follow: follow({ path: 3 }) }))).toThrow(/not a Path/);
    expect(() => scene.insertObject(new SceneObject(10, 'Cube', { follow: follow({ path: 3 }) }))).toThrow(SceneError);
    expect(() => scene.setObjectProperties(4, { follow: follow({ path: 3 }) })).toThrow(SceneError);
    expect(() => scene.setObjectProperties(4, { follow: follow({ path: 77 }) })).toThrow(/not in the scene/);
    // A Path does not follow.
    const other = new PathSpline(WIGGLE);
    expect(() => scene.insertObject(new SceneObject(11, 'Path', { spline: other, follow: follow() }))).toThrow(SceneError);
    scene.insertObject(new SceneObject(11, 'Path', { spline: other }));
    expect(() => scene.setObjectProperties(11, { follow: follow() })).toThrow(/cannot follow a path/);
    expect(() => scene.setObjectProperties(PATH_ID, { follow: follow({ path: 11 }) })).toThrow(SceneError);
    // Nor anything itself.
    expect(() => scene.setObjectProperties(3, { follow: follow({ path: 3 }) })).toThrow(/itself/);
    expect(scene.objects.every((o) => o.follow === null)).toBe(true);

    // A loop: the path parented to its follower, either way round.
    scene.setObjectProperties(3, { follow: follow() });
    expect(() => scene.setObjectProperties(PATH_ID, { parent: 3 })).toThrow(SceneError);
    expect(() => scene.setObjectProperties(PATH_ID, { parent: 3 })).toThrow(/loop: Path 2 → Cube 3 → Path 2/);
    expect(scene.object(PATH_ID)!.parent).toBeNull();
    scene.setObjectProperties(11, { parent: 4 });
    expect(() => scene.setObjectProperties(4, { follow: follow({ path: 11 }) })).toThrow(/Locator 4 cannot follow Path 11, which moves with it: Locator 4 → Path 11 → Locator 4/);
    // Through a longer chain: the path under a child of the follower.
    scene.insertObject(new SceneObject(5, 'Cube', { parent: 4 }));
    scene.setObjectProperties(11, { parent: 5 });
    expect(() => scene.setObjectProperties(4, { follow: follow({ path: 11 }) })).toThrow(/Locator 4 → Path 11 → Cube 5 → Locator 4/);
    expect(scene.object(4)!.follow).toBeNull();

    // A path someone follows stays until they stop following it.
    expect(() => scene.removeObject(PATH_ID)).toThrow(SceneError);
    expect(() => scene.removeObject(PATH_ID)).toThrow(/Path 2 is the path Cube 3 follows/);
    scene.setObjectProperties(3, { follow: null });
    scene.removeObject(PATH_ID);
    expect(scene.object(PATH_ID)).toBeUndefined();
  });

  it('poses a follower listed before its path (and its path’s parent) as one listed after', () => {
    const after = pathScene(WIGGLE, false);
    after.scene.insertObject(new SceneObject(10, 'Cube', { follow: follow(), pathDistance: 5, translation: vec(0, 1, 0) }));
    const before = pathScene(WIGGLE, false);
    before.scene.insertObject(new SceneObject(10, 'Cube', { follow: follow(), pathDistance: 5, translation: vec(0, 1, 0) }), 0);
    expect(before.scene.objects.map((o) => o.id)).toEqual([10, PARENT_ID, PATH_ID]);
    const expected = pose(after.scene)(10);
    expectMatrixClose(pose(before.scene)(10), expected, 14);
    expectVectorClose(translationOf(expected), new Vector3(0, 1, 0).applyMatrix4(expectedOrientation(tangent(after.arc, 5), 'X', 'Y')).add(point(after.arc, 5)).applyMatrix4(after.P));
  });

  it('puts a follower at the world transform of pointAt for random paths, path poses and distances (1e-9 relative)', () => {
    const coordinate = fc.double({ min: -10, max: 10, noNaN: true });
    const v3 = fc.record({ x: coordinate, y: coordinate, z: coordinate });
    const pathPoint = fc.record({ position: v3, handleIn: v3, handleOut: v3 });
    const angle = fc.double({ min: -180, max: 180, noNaN: true });
    const factor = fc.double({ min: 0.1, max: 4, noNaN: true });
    const sign = fc.constantFrom(-1, 1);
    const pose3 = fc.record({
      translation: v3,
      rotation: fc.record({ x: angle, y: angle, z: angle }),
      scale: fc.record({ x: factor, y: factor, z: factor }).chain((s) => fc.tuple(sign, sign, sign).map(([a, b, c]) => vec(a * s.x, b * s.y, c * s.z))),
    });
    fc.assert(
      fc.property(
        fc.array(pathPoint, { minLength: 2, maxLength: 8 }),
        fc.boolean(),
        pose3,
        fc.option(pose3, { nil: null }),
        fc.array(fc.double({ min: -1.5, max: 2.5, noNaN: true }), { minLength: 1, maxLength: 6 }),
        fc.double({ min: -5, max: 5, noNaN: true }),
        fc.constantFrom<ForwardAxis>(...FORWARD_AXES),
        fc.boolean(),
        (points, closed, path, parent, shares, offset, forward, orient) => {
          const { scene, arc, P } = pathScene(points, closed, path, parent);
          const up: UpAxis = axisIndex(forward) === 1 ? 'Z' : 'Y';
          // The follower listed first, so that the pose must reorder.
          shares.forEach((share, i) => scene.insertObject(new SceneObject(10 + i, i % 2 ? 'Locator' : 'Cube', { follow: follow({ offset, forward, up, orient }), pathDistance: share * arc.length }), 0));
          const world = pose(scene);
          const size = Math.max(1, ...P.elements.map(Math.abs)) * 40;
          shares.forEach((share, i) => {
            const expected = point(arc, share * arc.length + offset).applyMatrix4(P);
            const actual = translationOf(world(10 + i));
            expect(actual.distanceTo(expected)).toBeLessThanOrEqual(1e-9 * size);
            if (!orient) return;
            // Its forward axis points along the world tangent, where the path has one.
            const worldTangent = tangent(arc, share * arc.length + offset).transformDirection(P);
            if (arc.length === 0 || worldTangent.length() === 0) return;
            const axis = column(world(10 + i), axisIndex(forward)).normalize().multiplyScalar(forward.startsWith('-') ? -1 : 1);
            expect(axis.distanceTo(worldTangent)).toBeLessThan(1e-9);
          });
        },
      ),
      { numRuns: 100 },
    );
  });
});
