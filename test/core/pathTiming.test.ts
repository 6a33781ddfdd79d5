import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createChannel } from '../../src/core/Channel.js';
import { BakePathCommand } from '../../src/core/commands/BakePathCommand.js';
import { BAKE_SUBSTEPS } from '../../src/core/keyReduction.js';
import { History } from '../../src/core/History.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import { constantSpeed, placeKeys } from '../../src/core/keyEdits.js';
import { PathFromMotionCommand } from '../../src/core/commands/PathFromMotionCommand.js';
import { Evaluator } from '../../src/core/Evaluator.js';
import { arcLengthOf, DEFAULT_FOLLOW } from '../../src/core/path/FollowPath.js';
import { type PathPoint, PathSpline } from '../../src/core/path/PathSpline.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import { objectPoses } from '../../src/core/scenePose.js';

/**
 * Shaping the speed along a path: Constant Speed retimes a distance curve to one speed, and Bake turns a path
 * animation into translation and rotation keys that reproduce it.
 */

const coordinate = fc.double({ min: -20, max: 20, noNaN: true });
const vec = fc.record({ x: coordinate, y: coordinate, z: coordinate });
const point = fc.record({ position: vec, handleIn: vec, handleOut: vec });
const spline = fc.tuple(fc.array(point, { minLength: 2, maxLength: 12 }), fc.boolean()).map(([points, closed]) => new PathSpline(points as PathPoint[], closed));

/** A scene of a path (turned, moved, scaled) and a cube following it, its distance keyed at `keys` (frame, value). */
function followScene(path: PathSpline, keys: readonly [number, number][], bank: readonly [number, number][] = []) {
  const scene = new Scene();
  scene.setTime({ frameStart: 0, frameEnd: 48, framesPerSecond: 24 });
  const pathObject = new SceneObject(scene.allocateId(), 'Path', { spline: path, translation: { x: 1, y: 2, z: -3 }, rotation: { x: 10, y: 30, z: -5 } });
  scene.insertObject(pathObject);
  const cube = new SceneObject(scene.allocateId(), 'Cube', { follow: { ...DEFAULT_FOLLOW, path: pathObject.id }, translation: { x: 0, y: 0.5, z: 0 } });
  scene.insertObject(cube);
  const distance = createChannel('PATH_DISTANCE', keys.map(([f, v]) => createKeyframe(scene.allocateId(), f, v)), 'CONSTANT');
  scene.setChannel(cube.id, distance);
  if (bank.length > 0) scene.setChannel(cube.id, createChannel('PATH_BANK', bank.map(([f, v]) => createKeyframe(scene.allocateId(), f, v)), 'CONSTANT'));
  return { scene, path: pathObject, cube };
}

/** Strictly increasing keys: frames and distances, from 0 to the path's length. */
const distanceKeys = (length: number) =>
  fc
    .array(fc.tuple(fc.double({ min: 0.5, max: 8, noNaN: true }), fc.double({ min: 0.05, max: 1, noNaN: true })), { minLength: 1, maxLength: 6 })
    .map((steps) => {
      const total = steps.reduce((s, [, d]) => s + d, 0);
      let frame = 2;
      let distance = 0;
      const keys: [number, number][] = [[frame, 0]];
      for (const [gap, d] of steps) {
        frame += gap;
        distance += (d / total) * length;
        keys.push([frame, distance]);
      }
      keys[keys.length - 1]![1] = length;
      return keys;
    });

const largest = (a: ArrayLike<number>, b: ArrayLike<number>, offset = 0) => {
  let m = 0;
  for (let k = 0; k < 16; k++) m = Math.max(m, Math.abs(a[offset + k]! - b[offset + k]!));
  return m;
};

describe('Constant Speed', () => {
  it('retimes a distance curve so that the object covers the same distance every frame, to 1e-9 of the length', () => {
    fc.assert(
      fc.property(
        spline.chain((path) => fc.tuple(fc.constant(path), distanceKeys(arcLengthOf(path).length))),
        ([path, keys]) => {
          const length = arcLengthOf(path).length;
          fc.pre(length > 1e-3);
          const { scene, cube } = followScene(path, keys);
          const channel = cube.channel('PATH_DISTANCE');
          scene.setChannel(cube.id, constantSpeed(channel, new Set(channel.keys.map((k) => k.id))));
          const retimed = cube.channel('PATH_DISTANCE');
          // The ends stay; the keys between keep their values.
          expect(retimed.keys.map((k) => k.value)).toEqual(keys.map(([, v]) => v));
          expect(retimed.keys[0]!.frame).toBe(keys[0]![0]);
          expect(retimed.keys.at(-1)!.frame).toBe(keys.at(-1)![0]);
          const evaluator = new Evaluator(scene);
          const [from, to] = [keys[0]![0], keys.at(-1)![0]];
          const speed = length / (to - from);
          for (let f = from; f + 1 <= to; f++) {
            const covered = evaluator.evaluateChannel(cube.id, 'PATH_DISTANCE', f + 1) - evaluator.evaluateChannel(cube.id, 'PATH_DISTANCE', f);
            expect(Math.abs(covered - speed)).toBeLessThanOrEqual(1e-9 * length);
          }
          evaluator.dispose();
        },
      ),
      { numRuns: 60 },
    );
  });

  it('refuses a curve that turns back or stops, naming the frames', () => {
    const path = new PathSpline([
      { position: { x: 0, y: 0, z: 0 }, handleIn: { x: 0, y: 0, z: 0 }, handleOut: { x: 1, y: 0, z: 0 } },
      { position: { x: 3, y: 0, z: 0 }, handleIn: { x: 2, y: 0, z: 0 }, handleOut: { x: 3, y: 0, z: 0 } },
    ]);
    const { cube } = followScene(path, [[0, 0], [10, 2], [20, 1]]);
    const channel = cube.channel('PATH_DISTANCE');
    expect(() => constantSpeed(channel, new Set(channel.keys.map((k) => k.id)))).toThrow('turns back between frames 10 and 20');
    const { cube: still } = followScene(path, [[0, 0], [10, 0], [20, 0]]);
    const flat = still.channel('PATH_DISTANCE');
    expect(() => constantSpeed(flat, new Set(flat.keys.map((k) => k.id)))).toThrow('same value at frames 0 and 20');
  });
});

describe('Bake', () => {
  const tolerance = 1e-4;
  const times = Float64Array.from({ length: 48 * BAKE_SUBSTEPS + 1 }, (_, j) => j / BAKE_SUBSTEPS);

  it('gives keys that reproduce the follower’s world matrices at every frame within 1e-6 and at every eighth of a frame within the tolerance', () => {
    fc.assert(
      fc.property(spline, fc.double({ min: -90, max: 90, noNaN: true }), (path, bank) => {
        const length = arcLengthOf(path).length;
        const { scene, cube } = followScene(path, [[0, 0], [40, length]], [[0, 0], [48, bank]]);
        const evaluator = new Evaluator(scene);
        const before = objectPoses(scene, evaluator, cube, times).worlds;
        const history = new History(scene);
        history.execute(new BakePathCommand([cube.id], { start: 0, end: 48, tolerance }));
        expect(cube.follow).toBeNull();
        const after = objectPoses(scene, evaluator, cube, times).worlds;
        for (let j = 0; j < times.length; j++) {
          const error = largest(before, after, j * 16);
          expect(error).toBeLessThanOrEqual(j % BAKE_SUBSTEPS === 0 ? 1e-6 : 3 * tolerance);
        }
        history.undo();
        expect(cube.follow).not.toBeNull();
        expect(largest(objectPoses(scene, evaluator, cube, times).worlds, before, 0)).toBe(0);
        evaluator.dispose();
      }),
      { numRuns: 30 },
    );
  });

  it('keys a straight, steady stretch with two keys, not one a frame', () => {
    const straight: PathPoint[] = [
      { position: { x: 0, y: 0, z: 0 }, handleIn: { x: 0, y: 0, z: 0 }, handleOut: { x: 1, y: 0, z: 0 } },
      { position: { x: 6, y: 0, z: 0 }, handleIn: { x: 5, y: 0, z: 0 }, handleOut: { x: 6, y: 0, z: 0 } },
    ];
    const { scene, cube } = followScene(new PathSpline(straight), [[0, 0], [48, 6]]);
    const linear = cube.channel('PATH_DISTANCE');
    scene.setChannel(cube.id, constantSpeed(linear, new Set(linear.keys.map((k) => k.id))));
    new History(scene).execute(new BakePathCommand([cube.id], { start: 0, end: 48, tolerance }));
    for (const channel of ['TRANSLATE_X', 'TRANSLATE_Y', 'TRANSLATE_Z', 'ROTATE_X', 'ROTATE_Y', 'ROTATE_Z'] as const) {
      expect(cube.channel(channel).keyCount, channel).toBe(2);
    }
  });

  it('refuses an object that follows no path, and changes nothing', () => {
    const scene = new Scene();
    const cube = new SceneObject(scene.allocateId(), 'Cube');
    scene.insertObject(cube);
    const history = new History(scene);
    expect(() => history.execute(new BakePathCommand([cube.id], { start: 0, end: 48, tolerance }))).toThrow('follows no path');
    expect(history.canUndo).toBe(false);
  });
});


describe('Path from Motion', () => {
  const tolerance = 1e-4;
  /** Translation keys on each channel: some frames shared, some not, Bezier with auto handles or linear. */
  const keysOf = fc.array(
    fc.record({ frame: fc.integer({ min: 0, max: 40 }), value: fc.double({ min: -5, max: 5, noNaN: true }), linear: fc.boolean() }),
    { minLength: 1, maxLength: 5 },
  );

  it('makes a path through the places at the keys and a distance curve that keeps the motion, and then a retime changes when, not where', () => {
    fc.assert(
      fc.property(fc.tuple(keysOf, keysOf, keysOf), fc.constantFrom('Cube', 'Locator', 'Camera'), (channels, type) => {
        const scene = new Scene();
        scene.setTime({ frameStart: 0, frameEnd: 48, framesPerSecond: 24 });
        const object = new SceneObject(scene.allocateId(), type as 'Cube');
        scene.insertObject(object);
        (['TRANSLATE_X', 'TRANSLATE_Y', 'TRANSLATE_Z'] as const).forEach((channel, c) => {
          const byFrame = new Map(channels[c]!.map((k) => [k.frame, k]));
          const keys = [...byFrame.values()].map((k) => createKeyframe(scene.allocateId(), k.frame, k.value, { interpolation: k.linear ? 'LINEAR' : 'BEZIER' }));
          scene.setChannel(object.id, createChannel(channel, keys, 'CONSTANT'));
        });
        const keyFrames = [...new Set(object.channels.slice(0, 3).flatMap((c) => c.keys.map((k) => k.frame)))].sort((a, b) => a - b);
        fc.pre(keyFrames.length >= 2);
        const evaluator = new Evaluator(scene);
        const times = Float64Array.from({ length: 48 * BAKE_SUBSTEPS + 1 }, (_, j) => j / BAKE_SUBSTEPS);
        const before = objectPoses(scene, evaluator, object, times).worlds;
        const history = new History(scene);
        const command = new PathFromMotionCommand(scene, object.id, tolerance);
        history.execute(command);
        expect(object.follow?.path).toBe(command.pathId);
        expect(object.channels.slice(0, 3).every((c) => c.keyCount === 0)).toBe(true);
        // Through the places at the keys.
        const points = scene.requireObject(command.pathId).spline!.points();
        for (const frame of keyFrames) {
          const at = before.subarray(frame * BAKE_SUBSTEPS * 16, frame * BAKE_SUBSTEPS * 16 + 16);
          const nearest = Math.min(...points.map((p) => Math.hypot(p.position.x - at[12]!, p.position.y - at[13]!, p.position.z - at[14]!)));
          expect(nearest).toBeLessThan(1e-6);
        }
        // The same motion, frame by frame and between, within the tolerance.
        const after = objectPoses(scene, evaluator, object, times).worlds;
        for (let j = 0; j < times.length; j++) expect(largest(before, after, j * 16)).toBeLessThanOrEqual(tolerance);
        // Twice as slow from the first key: the same places, twice as late.
        const distance = object.channel('PATH_DISTANCE');
        const start = keyFrames[0]!;
        scene.setChannel(object.id, placeKeys(distance, new Set(distance.keys.map((k) => k.id)), { frame: start, value: 0, ff: 2, fv: 0, vf: 0, vv: 1 }));
        const slower = objectPoses(scene, evaluator, object, Float64Array.from(times, (t) => start + 2 * (t - start))).worlds;
        for (let j = start * BAKE_SUBSTEPS; j < times.length; j++) expect(largest(before, slower, j * 16)).toBeLessThanOrEqual(tolerance);
        // Undo: the keys back, the path gone.
        history.undo();
        expect(scene.object(command.pathId)).toBeUndefined();
        expect(object.follow).toBeNull();
        expect(largest(objectPoses(scene, evaluator, object, times).worlds, before, 0)).toBe(0);
        evaluator.dispose();
      }),
      { numRuns: 40 },
    );
  });
});
