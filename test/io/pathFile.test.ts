import { describe, expect, it } from 'vitest';
import { createChannel } from '../../src/core/Channel.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import { findChannel } from '../../src/core/kinds.js';
import { MAX_PATH_POINTS, type PathPoint, PathSpline } from '../../src/core/path/PathSpline.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import type { ObjectType } from '../../src/core/types.js';
import { FILE_VERSION } from '../../src/io/fileFormat.js';
import { readScene, readSceneBytes } from '../../src/io/readScene.js';
import { receiveScene, transferableScene } from '../../src/io/sceneTransfer.js';
import { writeScene, writeSceneBytes } from '../../src/io/writeScene.js';
import { lineOf, readError } from '../support/readRefusal.js';

/**
 * Paths in the scene file (version 7): a Path's points in `<Spline Closed="0|1">`, one <Point> each with its
 * handles, and a follower's `<FollowPath Path="ID" Offset="n" Orient="0|1" Forward="-Z" Up="Y"/>`. A path that
 * is not there or is no Path, a loop through a path, a bad point or bad settings are refused with their lines.
 */

const v = (x: number, y: number, z: number) => ({ x, y, z });
const OPEN_POINTS: PathPoint[] = [
  { position: v(0, 0, 0), handleIn: v(-1, 0, 0), handleOut: v(1, 0.5, 0), handle: 'FREE' },
  { position: v(4, 1.25, -2), handleIn: v(3, 1, -1), handleOut: v(5, 1.5, -3), handle: 'FREE' },
  { position: v(0.1, -0, 1e-7), handleIn: v(Math.PI, -1e15, 1e15), handleOut: v(1 / 3, 2 / 3, -0.000123), handle: 'FREE' },
];
const CLOSED_POINTS: PathPoint[] = [
  { position: v(-3, 0, 0), handleIn: v(-3, 0, 2), handleOut: v(-3, 0, -2), handle: 'ALIGNED' },
  { position: v(3, 0, 0), handleIn: v(3, 0, -2), handleOut: v(3, 0, 2), handle: 'ALIGNED' },
];
/** A path of every handle type: the derived ones (VECTOR, AUTO) read back as the writer wrote them. */
const TYPED_POINTS: PathPoint[] = [
  { position: v(0, 0, 0), handleIn: v(0, 0, 0), handleOut: v(0, 0, 0), handle: 'AUTO' },
  { position: v(2, 1, 0), handleIn: v(0, 0, 0), handleOut: v(0, 0, 0), handle: 'VECTOR' },
  { position: v(5, 0, 1), handleIn: v(4, 0, 1), handleOut: v(6, 0.5, 1), handle: 'ALIGNED' },
  { position: v(7, -1, 3), handleIn: v(6, -1, 2), handleOut: v(9, 1, 3), handle: 'FREE' },
];

/** A follower before its path, one after it, keys on the distance: all a file of paths holds. */
function pathsScene(): Scene {
  const scene = new Scene();
  scene.insertObject(new SceneObject(1, 'Path', { name: 'Track', spline: new PathSpline(OPEN_POINTS) }));
  scene.insertObject(new SceneObject(2, 'Path', { name: 'Loop', spline: new PathSpline(CLOSED_POINTS, true) }));
  const cube = new SceneObject(3, 'Cube', {
    name: 'Cart',
    pathBank: 15,
    follow: { path: 1, offset: 2.5, orient: false, forward: 'Y', up: 'Z' },
  });
  cube.channels[findChannel('Cube', 'PATH_DISTANCE')!] = createChannel('PATH_DISTANCE', [
    createKeyframe(10, 1, 0),
    createKeyframe(11, 24, 8.75, { handle: 'FREE', inTangent: { x: -3, y: -1 }, outTangent: { x: 3, y: 1 } }),
    createKeyframe(12, 48, 12.5, { interpolation: 'LINEAR' }),
  ], 'CONSTANT', null);
  // First in the file, before the path it follows.
  scene.insertObject(cube, 0);
  scene.insertObject(new SceneObject(4, 'Camera', { name: 'Eye', pathDistance: 1.5, follow: { path: 2, offset: -0.5, orient: true, forward: '-Z', up: 'Y' } }));
  scene.insertObject(new SceneObject(5, 'Path', { name: 'Typed', spline: new PathSpline(TYPED_POINTS) }));
  return scene;
}

/** An object of the file, its children on lines of their own. */
function object(type: ObjectType, id: number, name: string, attributes = '', children: string[] = []): string {
  return [
    `<Object Type="${type}" Id="${id}" Name="${name}" Visible="1" RotationMode="XYZ"${attributes}>`,
    '<CurrentTransformation><Vector3D x="0" y="0" z="0"/></CurrentTransformation>',
    ...children,
    '<KeyframeIndex/></Object>',
  ].join('\n');
}
const file = (objects: string[], version = FILE_VERSION) =>
  `<?xml version="1.0" encoding="UTF-8"?>\n<AnimationPlaygroundFile Version="${version}"><Scene><Time FrameStart="0" FrameEnd="48" FrameCurrent="0" FramesPerSecond="24"/><ObjectIndex>\n` +
  `${objects.join('\n')}\n</ObjectIndex></Scene></AnimationPlaygroundFile>`;
const point = (x: number | string, attributes = 'y="0" z="0" InX="0" InY="0" InZ="0" OutX="0" OutY="0" OutZ="0"') => `<Point x="${x}" ${attributes}/>`;
const spline = (points: string[], closed = '0') => [`<Spline Closed="${closed}">`, ...points, '</Spline>'];
const path = (id = 1, name = 'P', attributes = '') => object('Path', id, name, attributes, spline([point(0), point(1)]));
const follower = (followPath: string, id = 2, name = 'C') => object('Cube', id, name, '', [followPath]);



/** Expects the file refused with `reason` at the line of `needle`. */
function expectRefused(text: string, needle: string, reason: string | RegExp, options = {}): void {
  const error = readError(text, options);
  expect(error.reason).toMatch(reason);
  expect(error.line).toBe(lineOf(text, needle));
}

describe('paths and followers in the file', () => {
  it('save → load → save is byte-identical: open and closed paths, followers with offsets, axes and keys on the distance', () => {
    const scene = pathsScene();
    const text = writeScene(scene);
    expect(text).toContain(`Version="${FILE_VERSION}"`);
    expect(text).toContain('        <Spline Closed="0">\n          <Point x="0" y="0" z="0" InX="-1" InY="0" InZ="0" OutX="1" OutY="0.5" OutZ="0" Handle="FREE"/>\n');
    expect(text).toContain('<Point x="0.1" y="-0" z="1e-7" InX="3.141592653589793" InY="-1000000000000000" InZ="1000000000000000" OutX="0.3333333333333333" OutY="0.6666666666666666" OutZ="-0.000123" Handle="FREE"/>');
    expect(text).toContain('        <Spline Closed="1">\n');
    expect(text).toContain('        <FollowPath Path="1" Offset="2.5" Orient="0" Forward="Y" Up="Z"/>\n');
    expect(text).toContain('        <FollowPath Path="2" Offset="-0.5" Orient="1" Forward="-Z" Up="Y"/>\n');
    expect(text).toContain('<Value Channel="PATH_BANK" Value="15"/>');
    expect(text).toContain('<Value Channel="PATH_DISTANCE" Value="1.5"/>');
    // The spline after the static values and before the channels.
    expect(text).toMatch(/<CurrentScale>[^]*<Pivot>[^]*<\/Pivot>\n {8}<Spline Closed="0">[^]*<\/Spline>\n {8}<KeyframeIndex>/);

    const loaded = readScene(text);
    expect(writeScene(loaded)).toBe(text);
    expect(new TextDecoder().decode(writeSceneBytes(readSceneBytes(writeSceneBytes(scene))))).toBe(text);
    const [cube, track, loop, camera] = [3, 1, 2, 4].map((id) => loaded.requireObject(id));
    expect(track!.spline!.points()).toEqual(OPEN_POINTS);
    expect(track!.spline!.closed).toBe(false);
    expect(loop!.spline!.points()).toEqual(CLOSED_POINTS);
    expect(loop!.spline!.closed).toBe(true);
    expect(cube!.follow).toEqual({ path: 1, offset: 2.5, orient: false, forward: 'Y', up: 'Z' });
    expect(cube!.pathBank).toBe(15);
    expect(cube!.channels[findChannel('Cube', 'PATH_DISTANCE')!]!.keys).toEqual(scene.requireObject(3).channels[findChannel('Cube', 'PATH_DISTANCE')!]!.keys);
    expect(camera!.follow).toEqual({ path: 2, offset: -0.5, orient: true, forward: '-Z', up: 'Y' });
    expect(camera!.pathDistance).toBe(1.5);
    expect(loaded.objects.map((o) => o.id)).toEqual([3, 1, 2, 4, 5]);
    // Handle types kept, the derived handles as the spline derives them.
    const typed = loaded.requireObject(5).spline!.points();
    expect(typed.map((p) => p.handle)).toEqual(['AUTO', 'VECTOR', 'ALIGNED', 'FREE']);
    expect(typed).toEqual(scene.requireObject(5).spline!.points());
    expect(typed[1]!.handleOut).toEqual({ x: 2 + (5 - 2) / 3, y: 1 + (0 - 1) / 3, z: 0 + (1 - 0) / 3 });
  });

  it('reads what a follower leaves out as the defaults, and a spline without Closed as open', () => {
    const scene = readScene(file([follower('<FollowPath Path="1"/>'), object('Path', 1, 'P', '', ['<Spline>', point(0), point(1), '</Spline>'])]));
    expect(scene.requireObject(2).follow).toEqual({ path: 1, offset: 0, orient: true, forward: '-Z', up: 'Y' });
    expect(scene.requireObject(1).spline!.closed).toBe(false);
  });

  it('a path with the most points reads and writes back as it was', () => {
    const points = Array.from({ length: MAX_PATH_POINTS }, (_, i) => ({ position: v(i, Math.sin(i), 0), handleIn: v(i - 0.25, 0, 1), handleOut: v(i + 0.25, 0, -1) }));
    const scene = new Scene();
    scene.insertObject(new SceneObject(1, 'Path', { spline: new PathSpline(points, true) }));
    const text = writeScene(scene);
    expect(writeScene(readScene(text))).toBe(text);
  });

  it('a scene with paths crosses to another thread, its splines rebuilt, its followers following', () => {
    const scene = pathsScene();
    const text = writeScene(scene);
    const { scene: data, buffers } = transferableScene(scene);
    const received = receiveScene(structuredClone(data, { transfer: buffers }));
    expect(writeScene(received)).toBe(text);
    expect(received.requireObject(2).spline).toBeInstanceOf(PathSpline);
    // The points sent were a copy: the sender's paths are as they were (its moved keys are gone, as always).
    expect(scene.requireObject(1).spline!.points()).toEqual(OPEN_POINTS);
  });
});

describe('a broken path or follower is refused with its line', () => {
  it('a Path without <Spline>, and a <Spline> on another kind', () => {
    const bare = file([object('Path', 1, 'P')]);
    expectRefused(bare, '<Object Type="Path"', 'a Path needs a <Spline> of its points');
    expect(readError(bare).element).toBe('Object');
    const cube = file([object('Cube', 1, 'A', '', spline([point(0), point(1)]))]);
    expectRefused(cube, '<Spline', 'a Cube has no <Spline>: only a Path has one');
    expectRefused(file([object('Path', 1, 'P', '', [...spline([point(0), point(1)]), ...spline([point(0), point(1)], '1')])]), '<Spline Closed="1">', /a second <Spline> inside <Object>/);
  });

  it('a bad point, named by its index and its line', () => {
    const far = file([object('Path', 1, 'P', '', spline([point(0), point(1), point(2, 'y="0" z="0" InX="0" InY="1e16" InZ="0" OutX="0" OutY="0" OutZ="0"')]))]);
    expectRefused(far, '<Point x="2"', 'point 2: handle in y 10000000000000000 lies beyond ±1e+15, the largest coordinate');
    expect(readError(far).element).toBe('Point');
    const text = file([object('Path', 1, 'P', '', spline([point(0), point(1, 'y="0" z="0" InX="abc" InY="0" InZ="0" OutX="0" OutY="0" OutZ="0"')]))]);
    expectRefused(text, '<Point x="1"', 'InX="abc" is not a finite number');
    const typed = file([object('Path', 1, 'P', '', spline([point(0), point(1, 'y="0" z="0" InX="0" InY="0" InZ="0" OutX="0" OutY="0" OutZ="0" Handle="SMOOTH"')]))]);
    expectRefused(typed, '<Point x="1"', /Handle.*SMOOTH/);
    const missing = file([object('Path', 1, 'P', '', spline([point(0), point(1, 'y="0" z="0" InX="0" InY="0" InZ="0" OutX="0" OutY="0"')]))]);
    expectRefused(missing, '<Point x="1"', 'attribute OutZ is missing');
    expectRefused(file([object('Path', 1, 'P', '', spline([point(0)]))]), '<Spline', 'a path needs at least 2 points, not 1');
    expectRefused(file([object('Path', 1, 'P', '', spline([point(0), point(1)], '2'))]), '<Spline', 'Closed must be 1 or 0, not "2"');
    expectRefused(file([object('Path', 1, 'P', '', spline([point(0), point(1).replace('/>', ' W="1"/>')]))]), '<Point x="1"', 'unknown attribute W');
  });

  it('a path of more than MAX_PATH_POINTS points, at the first too many', () => {
    const points = Array.from({ length: MAX_PATH_POINTS + 1 }, (_, i) => point(i));
    const text = file([object('Path', 1, 'P', '', spline(points))]);
    expectRefused(text, `<Point x="${MAX_PATH_POINTS}"`, `a path may have at most ${MAX_PATH_POINTS} points, not ${MAX_PATH_POINTS + 1}`);
  });

  it("a path's points count against the keys a scene may have", () => {
    const text = file([object('Path', 1, 'P', '', spline([point(0), point(1), point(2), point(3)]))]);
    expectRefused(text, '<Point x="3"', "the scene has more than 3 keys, the most a scene may have (a path's points count as keys)", { maxKeys: 3 });
    expect(readScene(text, { maxKeys: 4 }).requireObject(1).spline!.pointCount).toBe(4);
  });

  it('a follower of a path that is not there or is no Path, at its <FollowPath>', () => {
    const missing = file([follower('<FollowPath Path="9"/>'), path()]);
    expectRefused(missing, '<FollowPath', 'object 2 follows 9, which is not in the scene');
    expect(readError(missing).element).toBe('FollowPath');
    expectRefused(file([object('Cube', 1, 'A'), follower('<FollowPath Path="1"/>')]), '<FollowPath', 'object 2 follows 1, which is a Cube, not a Path');
    expectRefused(file([object('Path', 2, 'P', '', ['<FollowPath Path="1"/>', ...spline([point(0), point(1)])]), path()]), '<FollowPath', 'a Path cannot follow a path');
    expectRefused(file([follower('<FollowPath Path="2"/>')]), '<FollowPath', 'Cube 2 cannot follow itself');
    expectRefused(file([follower('<FollowPath Path="1"/><FollowPath Path="1"/>'), path()]), '<FollowPath', /a second <FollowPath> inside <Object>/);
  });

  it('a loop through a path, as a loop of parents is refused', () => {
    // The path is parented to its follower: the follower would move with itself.
    const loop = file([follower('<FollowPath Path="1"/>', 2, 'Cart'), path(1, 'Track', ' Parent="2"')]);
    expectRefused(loop, '<FollowPath', 'Cart cannot follow Track, which moves with it: Cart → Track → Cart');
  });

  it('bad settings of a follower, each with a clear message', () => {
    const cases: [string, string | RegExp][] = [
      ['Path="0"', 'a follow path names its path by id, not 0'],
      ['Path="one"', 'Path="one" is not a whole number'],
      ['Offset="x"', 'Offset="x" is not a finite number'],
      ['Offset="1e16"', 'the path offset 10000000000000000 lies beyond ±1e+15, the largest value'],
      ['Orient="yes"', 'Orient must be 1 or 0, not "yes"'],
      ['Forward="W"', 'unknown Forward "W" (expected X, Y, Z, -X, -Y, -Z)'],
      ['Up="-Y"', 'unknown Up "-Y" (expected X, Y, Z)'],
      ['Forward="-Y"', 'the up axis Y cannot be the forward axis -Y'],
      ['Bank="3"', 'unknown attribute Bank'],
    ];
    for (const [attribute, reason] of cases) {
      const settings = attribute.startsWith('Path=') ? attribute : `Path="1" ${attribute}`;
      expectRefused(file([path(), follower(`<FollowPath ${settings}/>`)]), '<FollowPath', reason);
    }
  });
});
