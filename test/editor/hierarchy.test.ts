import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createChannel } from '../../src/core/Channel.js';
import { DeleteObjectsCommand, DuplicateObjectsCommand } from '../../src/core/commands/ObjectCommands.js';
import { Evaluator } from '../../src/core/Evaluator.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import { Scene, SceneError } from '../../src/core/Scene.js';
import { SceneObject, placeChannels } from '../../src/core/SceneObject.js';
import { ROTATION_MODES } from '../../src/core/types.js';
import { worldMatrices } from '../../src/core/worldPose.js';
import { ACTIONS } from '../../src/editor/actions.js';
import { EditorSession } from '../../src/editor/EditorSession.js';
import { readScene } from '../../src/io/readScene.js';
import { writeScene } from '../../src/io/writeScene.js';

/**
 * Parenting as Blender's operators do it: Ctrl+P's Keep Transform and Alt+P's Clear and Keep Transformation leave
 * every object where it is at the current frame, deleting a parent keeps its children where they are, duplicating
 * copies a hierarchy, loops are refused with their names, and undo gives back the file exactly.
 */

const number = (size: number) => fc.double({ min: -size, max: size, noNaN: true });
const vec = (size: number) => fc.record({ x: number(size), y: number(size), z: number(size) });
/**
 * An invertible affine matrix with shear, as three columns and a translation (12 numbers): upper triangular, its
 * diagonal away from 0 (nothing is parented through a flat matrix).
 */
const affine = fc
  .tuple(scaleValueOf(0.3, 2), scaleValueOf(0.3, 2), scaleValueOf(0.3, 2), number(1.5), number(1.5), number(1.5), vec(3))
  .map(([a, e, i, d, g, h, t]) => [a, 0, 0, d, e, 0, g, h, i, t.x, t.y, t.z]);
function scaleValueOf(min: number, max: number) {
  return fc.double({ min, max, noNaN: true }).chain((s) => fc.constantFrom(s, -s));
}
const scaleValue = scaleValueOf(0.3, 2.5);

/** A random object: its kind, transform, a keyed channel and its parent among the objects before it. */
const objectSpec = (uniform: boolean) =>
  fc.record({
    type: uniform ? fc.constant('Cube' as const) : fc.constantFrom('Cube' as const, 'Cube' as const, 'Locator' as const, 'Camera' as const),
    mode: fc.constantFrom(...ROTATION_MODES),
    translation: vec(5),
    rotation: vec(180),
    quaternion: fc.record({ w: number(1), x: number(1), y: number(1), z: number(1) }).filter((q) => Math.hypot(q.w, q.x, q.y, q.z) > 0.1),
    scale: uniform ? scaleValue.map((s) => ({ x: s, y: s, z: s })) : fc.record({ x: scaleValue, y: scaleValue, z: scaleValue }),
    pivot: vec(2),
    keyed: fc.option(fc.tuple(number(5), number(5)), { nil: undefined }),
    parent: fc.option(fc.nat(), { nil: undefined }),
    // A parent inverse of any affine matrix (with shear), or none.
    inverse: uniform ? fc.constant(undefined) : fc.option(affine, { nil: undefined }),
  });

const sceneSpec = (uniform: boolean) =>
  fc.record({
    objects: fc.array(objectSpec(uniform), { minLength: 3, maxLength: 8 }),
    // The order the objects stand in the list: children may come before their parents.
    order: fc.array(fc.nat(), { minLength: 8, maxLength: 8 }),
    frame: fc.integer({ min: 0, max: 20 }),
  });

type ObjectSpec = ReturnType<typeof objectSpec> extends fc.Arbitrary<infer O> ? O : never;
type SceneSpec = { objects: ObjectSpec[]; order: number[]; frame: number };

function buildScene(spec: SceneSpec): Scene {
  const scene = new Scene();
  const ids = spec.objects.map((_, i) => i + 1);
  const placed = [...ids].sort((a, b) => (spec.order[a - 1] ?? 0) - (spec.order[b - 1] ?? 0));
  for (const id of placed) {
    const o = spec.objects[id - 1]!;
    const channels = o.keyed && o.type !== 'Locator' ? [createChannel('ROTATE_Y', [createKeyframe(100 + id * 2, 0, o.keyed[0] * 30), createKeyframe(101 + id * 2, 20, o.keyed[1] * 30)], 'CONSTANT')] : [];
    if (o.keyed && o.type === 'Locator') channels.push(createChannel('TRANSLATE_X', [createKeyframe(100 + id * 2, 0, o.keyed[0]), createKeyframe(101 + id * 2, 20, o.keyed[1])], 'CONSTANT'));
    const properties = { name: `o${id}`, rotationMode: o.mode, translation: o.translation, rotation: o.rotation, quaternion: o.quaternion, scale: o.scale, pivot: o.pivot };
    scene.insertObject(new SceneObject(id, o.type, properties, placeChannels(o.type, channels)));
  }
  spec.objects.forEach((o, i) => {
    if (o.parent === undefined || i === 0) return;
    const inverse = o.inverse && [o.inverse[0]!, o.inverse[1]!, o.inverse[2]!, 0, o.inverse[3]!, o.inverse[4]!, o.inverse[5]!, 0, o.inverse[6]!, o.inverse[7]!, o.inverse[8]!, 0, o.inverse[9]!, o.inverse[10]!, o.inverse[11]!, 1];
    scene.setObjectProperties(i + 1, { parent: (o.parent % i) + 1, parentInverse: inverse ?? null });
  });
  return scene;
}

/** Every object's world matrix at the session's frame as shown, by id. */
function worlds(session: EditorSession): Map<number, number[]> {
  const pose = session.pose();
  return new Map(session.scene.objects.map((o) => [o.id, Array.from(pose.world(o.id))]));
}

function expectSameWorlds(before: Map<number, number[]>, after: Map<number, number[]>, tolerance: number): void {
  for (const [id, m] of before) {
    const n = after.get(id)!;
    const scale = Math.max(1, ...m.map(Math.abs));
    for (let k = 0; k < 16; k++) if (Math.abs(m[k]! - n[k]!) > tolerance * scale) throw new Error(`object ${id}, element ${k}: ${n[k]} instead of ${m[k]}`);
  }
}

/** The ids above `id` in the hierarchy, and itself. */
function ancestorsAndSelf(scene: Scene, id: number): Set<number> {
  const out = new Set<number>();
  for (let o = scene.object(id); o !== undefined; o = o.parent === null ? undefined : scene.object(o.parent)) out.add(o.id);
  return out;
}

describe('parenting keeps what it says it keeps', () => {
  it('Ctrl+P → Object (Keep Transform) moves nothing at the current frame, with shear and pivots, and undo restores the file exactly', () => {
    fc.assert(
      fc.property(sceneSpec(false), fc.nat(), fc.array(fc.nat(), { minLength: 1, maxLength: 4 }), (spec, parentPick, childPicks) => {
        const scene = buildScene(spec);
        const session = new EditorSession(scene);
        session.setFrame(spec.frame);
        const file = writeScene(scene);
        const parent = scene.objects[parentPick % scene.objects.length]!.id;
        const barred = ancestorsAndSelf(scene, parent);
        const children = [...new Set(childPicks.map((c) => scene.objects[c % scene.objects.length]!.id))].filter((id) => !barred.has(id));
        fc.pre(children.length > 0);
        const before = worlds(session);
        session.parent(children, parent, 'keep-transform');
        for (const id of children) expect(scene.requireObject(id).parent).toBe(parent);
        expectSameWorlds(before, worlds(session), 1e-9);
        // And it reads back from the file as it is.
        const reread = readScene(writeScene(scene));
        const evaluator = new Evaluator(reread);
        const values = new Float64Array(evaluator.outputLength);
        evaluator.evaluate(spec.frame, values);
        const matrices = worldMatrices(reread.objects, values, evaluator.objectOffsets, new Float64Array(reread.objects.length * 16));
        expectSameWorlds(before, new Map(reread.objects.map((o, i) => [o.id, Array.from(matrices.subarray(i * 16, i * 16 + 16))])), 1e-9);
        session.history.undo();
        expect(writeScene(scene)).toBe(file);
      }),
      { numRuns: 150 },
    );
  });

  it('Alt+P → Clear and Keep Transformation moves nothing at the current frame (without shear, which no transform holds), keyed channels included', () => {
    fc.assert(
      fc.property(sceneSpec(true), fc.array(fc.nat(), { minLength: 1, maxLength: 4 }), (spec, picks) => {
        const scene = buildScene(spec);
        const session = new EditorSession(scene);
        session.setFrame(spec.frame);
        const file = writeScene(scene);
        const ids = [...new Set(picks.map((c) => scene.objects[c % scene.objects.length]!.id))].filter((id) => scene.requireObject(id).parent !== null);
        fc.pre(ids.length > 0);
        const before = worlds(session);
        session.clearParent(ids, 'keep-transform');
        for (const id of ids) expect(scene.requireObject(id).parent).toBeNull();
        expectSameWorlds(before, worlds(session), 1e-9);
        session.history.undo();
        expect(writeScene(scene)).toBe(file);
      }),
      { numRuns: 150 },
    );
  });

  it('deleting a parent keeps its children where they are at the current frame, under its own parent; undo restores the file', () => {
    fc.assert(
      fc.property(sceneSpec(false), fc.array(fc.nat(), { minLength: 1, maxLength: 3 }), (spec, picks) => {
        const scene = buildScene(spec);
        const session = new EditorSession(scene);
        session.setFrame(spec.frame);
        const doomed = [...new Set(picks.map((c) => scene.objects[c % scene.objects.length]!.id))];
        // Only children under a remaining parent keep their place exactly: at the top of the scene, shear is lost.
        const grandparents = new Map(doomed.map((id) => [id, scene.requireObject(id).parent]));
        const orphans = scene.objects.filter((o) => o.parent !== null && doomed.includes(o.parent) && !doomed.includes(o.id)).map((o) => ({ id: o.id, parent: o.parent! }));
        fc.pre(orphans.length > 0 && doomed.every((id) => grandparents.get(id) !== null && !doomed.includes(grandparents.get(id)!)));
        const file = writeScene(scene);
        const before = worlds(session);
        session.execute(new DeleteObjectsCommand(doomed, session.pose()));
        for (const o of orphans) expect(scene.requireObject(o.id).parent).toBe(grandparents.get(o.parent));
        const after = worlds(session);
        for (const id of doomed) before.delete(id);
        expectSameWorlds(before, after, 1e-9);
        session.history.undo();
        expect(writeScene(scene)).toBe(file);
        session.history.redo();
        expectSameWorlds(before, worlds(session), 1e-9);
      }),
      { numRuns: 150 },
    );
  });
});

describe('the hierarchy', () => {
  const chain = () => {
    const scene = new Scene();
    scene.insertObject(new SceneObject(1, 'Cube', { name: 'Car' }));
    scene.insertObject(new SceneObject(2, 'Cube', { name: 'Wheel', parent: 1 }));
    scene.insertObject(new SceneObject(3, 'Cube', { name: 'Hubcap', parent: 2 }));
    return scene;
  };

  it('refuses a loop with the names on it, and changes nothing', () => {
    const scene = chain();
    const session = new EditorSession(scene);
    const file = writeScene(scene);
    expect(() => session.parent([1], 3, 'keep-transform')).toThrow(new SceneError('parenting Car to Hubcap makes a loop: Car → Hubcap → Wheel → Car'));
    expect(() => session.parent([2], 2, 'keep-transform')).toThrow(SceneError);
    expect(writeScene(scene)).toBe(file);
    expect(session.history.canUndo).toBe(false);
  });

  it("refuses a camera's target that follows the camera, and a camera that aims at its own child", () => {
    const scene = new Scene();
    scene.insertObject(new SceneObject(1, 'Locator', { name: 'Aim' }));
    scene.insertObject(new SceneObject(2, 'Camera', { name: 'Shot', target: 1 }));
    const session = new EditorSession(scene);
    expect(() => session.parent([1], 2, 'keep-transform')).toThrow('parenting Aim to Shot makes a loop: Aim → Shot → Aim');
    scene.insertObject(new SceneObject(3, 'Locator', { name: 'Ahead', parent: 2 }));
    expect(() => scene.setObjectProperties(2, { target: 3 })).toThrow('Shot cannot look at Ahead, which follows it: Shot → Ahead → Shot');
    expect(scene.requireObject(2).target).toBe(1);
  });

  it('Object (Without Inverse) puts the child at its parent’s origin, in its axes, as Blender does', () => {
    const scene = new Scene();
    scene.insertObject(new SceneObject(1, 'Cube', { name: 'Dolly', translation: { x: 1, y: 2, z: 3 }, scale: { x: 2, y: 1, z: 1 } }));
    scene.insertObject(new SceneObject(2, 'Locator', { name: 'Rig', translation: { x: 5, y: 0, z: 0 } }));
    const session = new EditorSession(scene);
    session.parent([2], 1, 'without-inverse');
    const rig = scene.requireObject(2);
    expect(rig.parentInverse).toBeNull();
    expect(rig.translation).toEqual({ x: 0, y: 0, z: 0 });
    expect(Array.from(session.pose().world(2)).slice(12, 15)).toEqual([1, 2, 3]);
  });

  it('Clear Parent lets the child jump to its own transform; Clear Parent Inverse keeps the parent', () => {
    const scene = new Scene();
    scene.insertObject(new SceneObject(1, 'Cube', { name: 'Arm', translation: { x: 4, y: 0, z: 0 } }));
    scene.insertObject(new SceneObject(2, 'Cube', { name: 'Hand', translation: { x: 1, y: 0, z: 0 } }));
    const session = new EditorSession(scene);
    session.parent([2], 1, 'keep-transform');
    expect(Array.from(session.pose().world(2)).slice(12, 15)).toEqual([1, 0, 0]);
    session.clearParent([2], 'clear-inverse');
    expect(scene.requireObject(2).parent).toBe(1);
    expect(Array.from(session.pose().world(2)).slice(12, 15)).toEqual([5, 0, 0]);
    session.clearParent([2], 'clear');
    expect(scene.requireObject(2).parent).toBeNull();
    expect(Array.from(session.pose().world(2)).slice(12, 15)).toEqual([1, 0, 0]);
    expect(() => session.clearParent([2], 'clear')).toThrow('none of the selected objects has a parent');
  });

  it('duplicating an object duplicates what is below it, re-parented to the copies; undo takes them all away', () => {
    const scene = chain();
    scene.insertObject(new SceneObject(4, 'Cube', { name: 'Other' }));
    const file = writeScene(scene);
    const session = new EditorSession(scene);
    const duplicate = new DuplicateObjectsCommand(scene, [2]);
    session.execute(duplicate);
    const names = scene.objects.map((o) => o.name);
    expect(names).toEqual(['Car', 'Wheel', 'Hubcap', 'Wheel.001', 'Hubcap.001', 'Other']);
    const [wheel, hubcap] = [scene.objects[3]!, scene.objects[4]!];
    expect(duplicate.objectIds).toEqual([wheel.id]);
    expect(wheel.parent).toBe(1);
    expect(hubcap.parent).toBe(wheel.id);
    session.history.undo();
    expect(writeScene(scene)).toBe(file);
    session.history.redo();
    expect(scene.objects.map((o) => o.name)).toEqual(names);
  });

  it('poses parents before their children whatever their order in the list', () => {
    const scene = new Scene();
    scene.insertObject(new SceneObject(2, 'Locator', { name: 'Child', translation: { x: 1, y: 0, z: 0 } }));
    scene.insertObject(new SceneObject(1, 'Cube', { name: 'Parent', translation: { x: 0, y: 3, z: 0 }, rotation: { x: 0, y: 0, z: 90 } }));
    scene.setObjectProperties(2, { parent: 1 });
    const evaluator = new Evaluator(scene);
    const values = new Float64Array(evaluator.outputLength);
    evaluator.evaluate(0, values);
    const m = worldMatrices(scene.objects, values, evaluator.objectOffsets, new Float64Array(32));
    // The child's x is the parent's y after its quarter turn about Z.
    expect(m[12]).toBeCloseTo(0, 12);
    expect(m[13]).toBeCloseTo(4, 12);
    expect(scene.removeObject.bind(scene, 1)).toThrow('Parent is the parent of Child');
  });
});

describe('what follows a pose follows the world', () => {
  /** A cart that drives along X over frames 0–10, a flag on it (1 up), and a camera that watches the flag. */
  const cart = () => {
    const scene = new Scene();
    const drive = createChannel('TRANSLATE_X', [createKeyframe(10, 0, 0, { interpolation: 'LINEAR' }), createKeyframe(11, 10, 5, { interpolation: 'LINEAR' })], 'CONSTANT');
    scene.insertObject(new SceneObject(1, 'Cube', { name: 'Cart' }, placeChannels('Cube', [drive])));
    scene.insertObject(new SceneObject(2, 'Locator', { name: 'Flag', translation: { x: 0, y: 1, z: 0 }, parent: 1 }));
    scene.insertObject(new SceneObject(3, 'Camera', { name: 'Watcher', translation: { x: 0, y: 1, z: 10 }, target: 2 }));
    return scene;
  };

  it("a child's motion path is its world path, its parent's motion in it", () => {
    const session = new EditorSession(cart());
    session.motionPaths.setShown(true);
    session.motionPaths.setRange({ kind: 'scene' });
    session.select([2]);
    const path = session.motionPaths.paths()[0]!;
    // Frame 10 lies 10 frames into the path: the flag is over the cart, 5 along X.
    const at = (frame: number) => Array.from(path.points.subarray((frame - path.start) * 3, (frame - path.start) * 3 + 3));
    expect(at(0)).toEqual([0, 1, 0]);
    expect(at(10)).toEqual([5, 1, 0]);
  });

  it("a camera aims at its target's world position, the target's parent's motion in it", () => {
    const scene = cart();
    const evaluator = new Evaluator(scene);
    const values = new Float64Array(evaluator.outputLength);
    evaluator.evaluate(10, values);
    const m = worldMatrices(scene.objects, values, evaluator.objectOffsets, new Float64Array(48));
    // −Z of the camera (its third column negated) points from (0, 1, 10) at (5, 1, 0).
    const look = [-m[40]!, -m[41]!, -m[42]!];
    const toward = [5, 0, -10].map((v) => v / Math.hypot(5, 0, 10));
    look.forEach((v, i) => expect(v).toBeCloseTo(toward[i]!, 12));
  });

  it('Select Grouped selects the children, the immediate ones or the parent, the active object staying active', () => {
    const session = new EditorSession(cart());
    session.scene.insertObject(new SceneObject(4, 'Cube', { name: 'Pennant', parent: 2 }));
    const run = (id: string) => ACTIONS.find((a) => a.id === id)!.run({ session } as never);
    session.select([1]);
    run('select-immediate-children');
    expect(session.selection.all).toEqual([2, 1]);
    session.select([1]);
    run('select-children');
    expect(new Set(session.selection.all)).toEqual(new Set([1, 2, 4]));
    expect(session.selection.active).toBe(1);
    session.select([4]);
    run('select-parent');
    expect(session.selection.all).toEqual([2, 4]);
  });
});
