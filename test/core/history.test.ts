import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { ChannelCommand } from '../../src/core/commands/ChannelCommand.js';
import { type Command, CompositeCommand } from '../../src/core/commands/Command.js';
import {
  CreateObjectCommand,
  DeleteObjectsCommand,
  DuplicateObjectsCommand,
  SetObjectPropertiesCommand,
} from '../../src/core/commands/ObjectCommands.js';
import { SetTimeCommand } from '../../src/core/commands/SetTimeCommand.js';
import { History } from '../../src/core/History.js';
import * as edits from '../../src/core/keyEdits.js';
import { Scene, SceneError } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import { HANDLE_TYPES, INTERPOLATIONS, OBJECT_TYPES } from '../../src/core/types.js';
import { writeScene } from '../../src/io/writeScene.js';
import { randomScene } from '../support/randomScene.js';

/**
 * A step of a random editing session. Indices pick an object or key modulo what exists when the step runs, so
 * every generated sequence is meaningful whatever happened before it.
 */
const small = fc.integer({ min: 0, max: 1000 });
const num = fc.double({ min: -1000, max: 1000, noNaN: true });
const step = fc.oneof(
  fc.record({ kind: fc.constant('create' as const), type: fc.constantFrom(...OBJECT_TYPES.filter((t) => t !== 'Camera')) }),
  fc.record({ kind: fc.constant('createCamera' as const) }),
  fc.record({ kind: fc.constant('delete' as const), object: small, count: fc.integer({ min: 1, max: 2 }) }),
  fc.record({ kind: fc.constant('duplicate' as const), object: small }),
  fc.record({
    kind: fc.constant('setProperty' as const),
    object: small,
    field: fc.constantFrom('translation', 'rotation', 'scale', 'pivot', 'name', 'visible', 'color'),
    value: num,
  }),
  fc.record({ kind: fc.constant('insertKey' as const), object: small, channel: small, frame: fc.integer({ min: -50, max: 150 }), value: num }),
  fc.record({ kind: fc.constant('moveKeys' as const), object: small, channel: small, key: small, frame: fc.integer({ min: -20, max: 20 }), value: num }),
  fc.record({ kind: fc.constant('deleteKey' as const), object: small, channel: small, key: small }),
  fc.record({ kind: fc.constant('setTangent' as const), object: small, channel: small, key: small, side: fc.constantFrom('in' as const, 'out' as const), x: num, y: num }),
  fc.record({ kind: fc.constant('setHandle' as const), object: small, channel: small, key: small, handle: fc.constantFrom(...HANDLE_TYPES) }),
  fc.record({ kind: fc.constant('setInterpolation' as const), object: small, channel: small, key: small, interpolation: fc.constantFrom(...INTERPOLATIONS) }),
  fc.record({ kind: fc.constant('setExtrapolation' as const), object: small, channel: small, linear: fc.boolean() }),
  fc.record({ kind: fc.constant('setTime' as const), start: fc.integer({ min: -10, max: 10 }), end: fc.integer({ min: -5, max: 200 }), fps: fc.constantFrom(12, 24, 30) }),
  fc.record({ kind: fc.constant('undo' as const) }),
  fc.record({ kind: fc.constant('redo' as const) }),
);
type Step = typeof step extends fc.Arbitrary<infer T> ? T : never;

function commandFor(scene: Scene, s: Step): Command | 'undo' | 'redo' | null {
  if (s.kind === 'undo' || s.kind === 'redo') return s.kind;
  if (s.kind === 'create') return new CreateObjectCommand(scene, s.type);
  if (s.kind === 'createCamera') {
    const locator = new CreateObjectCommand(scene, 'Locator');
    const camera = new CreateObjectCommand(scene, 'Camera', { target: locator.objectId });
    return new CompositeCommand('Create camera', [locator, camera]);
  }
  if (s.kind === 'setTime') return new SetTimeCommand({ frameStart: s.start, frameEnd: s.end, framesPerSecond: s.fps });
  const objects = scene.objects;
  if (objects.length === 0) return null;
  const object = objects[s.object % objects.length]!;
  switch (s.kind) {
    case 'delete':
      return new DeleteObjectsCommand(objects.slice(s.object % objects.length, (s.object % objects.length) + s.count).map((o) => o.id));
    case 'duplicate':
      return new DuplicateObjectsCommand(scene, [object.id]);
    case 'setProperty': {
      const v = { x: s.value, y: -s.value, z: s.value / 2 };
      const value =
        s.field === 'name' ? `name ${s.value}` : s.field === 'visible' ? s.value > 0 : s.field === 'color' ? { r: Math.abs(s.value) / 1000, g: 0.5, b: 1 } : v;
      return new SetObjectPropertiesCommand(object.id, { [s.field]: value });
    }
    default:
      break;
  }
  const channel = object.slots[s.channel % object.slots.length]!.type;
  const keys = object.channel(channel).keys;
  if (s.kind === 'insertKey') {
    return new ChannelCommand('Insert key', object.id, channel, (c, sc) => edits.insertKey(c, sc.allocateId(), s.frame, s.value));
  }
  if (s.kind === 'setExtrapolation') {
    return new ChannelCommand('Extrapolation', object.id, channel, (c) => edits.setExtrapolation(c, s.linear ? 'LINEAR' : 'CONSTANT'));
  }
  if (keys.length === 0) return null;
  const key = keys[s.key % keys.length]!;
  const ids = new Set([key.id]);
  switch (s.kind) {
    case 'moveKeys':
      return new ChannelCommand('Move keys', object.id, channel, (c) => edits.moveKeys(c, ids, s.frame, s.value));
    case 'deleteKey':
      return new ChannelCommand('Delete keys', object.id, channel, (c) => edits.deleteKeys(c, ids));
    case 'setTangent':
      return new ChannelCommand('Tangent', object.id, channel, (c) => edits.setTangent(c, key.id, s.side, { x: s.x, y: s.y }));
    case 'setHandle':
      return new ChannelCommand('Handle type', object.id, channel, (c) => edits.setHandleType(c, ids, s.handle));
    case 'setInterpolation':
      return new ChannelCommand('Interpolation', object.id, channel, (c) => edits.setInterpolation(c, ids, s.interpolation));
  }
}

/** How many steps the history can undo and redo, counted by undoing and redoing; leaves it as it was. */
function stackDepths(history: History): { undo: number; redo: number } {
  let undo = 0;
  while (history.undo()) undo++;
  let all = 0;
  while (history.redo()) all++;
  for (let i = undo; i < all; i++) history.undo();
  return { undo, redo: all - undo };
}

describe('History', () => {
  it('1,000 random sessions of up to 200 commands: undo all gives the start file, redo all the end file', () => {
    let executed = 0;
    let refused = 0;
    fc.assert(
      fc.property(randomScene, fc.array(step, { maxLength: 200, size: 'max' }), (scene, steps) => {
        const history = new History(scene);
        const start = writeScene(scene);
        for (const s of steps) {
          const command = commandFor(scene, s);
          if (command === 'undo') history.undo();
          else if (command === 'redo') history.redo();
          else if (command) {
            const before = history.canUndo ? null : writeScene(scene);
            try {
              history.execute(command);
              executed++;
            } catch {
              // A refused command (two keys on a frame, a camera's rotation...) changes nothing.
              refused++;
              if (before !== null) expect(writeScene(scene)).toBe(before);
            }
          }
        }
        const end = writeScene(scene);
        let depth = 0;
        while (history.undo()) depth++;
        expect(writeScene(scene)).toBe(start);
        // Redo as many steps as were undone (the session may itself have left some undone steps to redo).
        for (let i = 0; i < depth; i++) history.redo();
        expect(writeScene(scene)).toBe(end);
      }),
      { numRuns: 1000 },
    );
    expect(executed).toBeGreaterThan(40_000);
    expect(refused).toBeGreaterThan(0);
  });

  it('a refused command leaves scene and history as they were, with steps to undo and to redo', () => {
    let refusedWithUndo = 0;
    let refusedWithRedo = 0;
    fc.assert(
      fc.property(randomScene, fc.array(step, { maxLength: 60 }), (scene, steps) => {
        const history = new History(scene);
        /** Executes `command`; if it is refused, checks that nothing changed. */
        const attempt = (command: Command): void => {
          const stacks = stackDepths(history);
          const before = writeScene(scene);
          const { revision, undoLabel, redoLabel } = history;
          try {
            history.execute(command);
          } catch {
            if (stacks.undo > 0) refusedWithUndo++;
            if (stacks.redo > 0) refusedWithRedo++;
            expect(writeScene(scene)).toBe(before);
            // Nothing pushed, dropped or announced: the redo stack in particular survives a refused command.
            expect(history.revision).toBe(revision);
            expect([history.undoLabel, history.redoLabel]).toEqual([undoLabel, redoLabel]);
            expect(stackDepths(history)).toEqual(stacks);
          }
        };
        for (const s of steps) {
          const command = commandFor(scene, s);
          if (command === 'undo') history.undo();
          else if (command === 'redo') history.redo();
          else if (command) {
            // Random commands are seldom refused, so each is also tried as the first part of one that is (no object
            // has id -1): refused after a part went through, at whatever depth of undo and redo the session is.
            attempt(new CompositeCommand('Refused', [command, new DeleteObjectsCommand([-1])]));
            attempt(command);
          }
        }
      }),
      { numRuns: 200 },
    );
    expect(refusedWithUndo).toBeGreaterThan(0);
    expect(refusedWithRedo).toBeGreaterThan(0);
  });

  it('a drag is one step: updates replace each other, commit pushes one command, cancel restores', () => {
    const scene = fc.sample(randomScene, { numRuns: 1, seed: 7 })[0]!;
    const history = new History(scene);
    const create = new CreateObjectCommand(scene, 'Cube');
    history.execute(create);
    const start = writeScene(scene);
    const move = (x: number) => new SetObjectPropertiesCommand(create.objectId, { translation: { x, y: 0, z: 0 } });

    expect(history.dragging).toBe(false);
    const drag = history.beginDrag();
    for (let x = 1; x <= 10; x++) drag.update(move(x));
    expect(scene.object(create.objectId)!.translation.x).toBe(10);
    expect(history.dragging).toBe(true);
    expect(() => history.execute(move(3))).toThrow(/drag is in progress/);
    drag.commit();
    expect(history.dragging).toBe(false);
    expect(history.undoLabel).toBe('Set translation');
    history.undo();
    expect(writeScene(scene)).toBe(start);
    history.redo();
    expect(scene.object(create.objectId)!.translation.x).toBe(10);

    const cancelled = history.beginDrag();
    cancelled.update(move(99));
    cancelled.cancel();
    expect(history.dragging).toBe(false);
    expect(scene.object(create.objectId)!.translation.x).toBe(10);
    expect(history.undoLabel).toBe('Set translation');
  });

  it('an undo during a drag cancels the drag and nothing else; a redo cancels it and redoes', () => {
    const scene = fc.sample(randomScene, { numRuns: 1, seed: 7 })[0]!;
    const history = new History(scene);
    const create = new CreateObjectCommand(scene, 'Cube');
    history.execute(create);
    const move = (x: number) => new SetObjectPropertiesCommand(create.objectId, { translation: { x, y: 0, z: 0 } });
    history.execute(move(1));
    const start = writeScene(scene);
    const revision = history.revision;

    const drag = history.beginDrag();
    const heard: string[] = [];
    drag.onCancel(() => heard.push('cancelled'));
    drag.update(move(5));
    expect(history.undo()).toBe(true);
    expect(heard).toEqual(['cancelled']);
    expect(writeScene(scene)).toBe(start);
    // Nothing was done or undone: autosave and the unsaved mark see no change.
    expect(history.revision).toBe(revision);
    expect(stackDepths(history)).toEqual({ undo: 2, redo: 0 });
    expect(history.undoLabel).toBe('Set translation');
    expect(() => drag.update(move(6))).toThrow(/ended/);

    // With nothing else to undo, an undo still means the drag.
    const empty = new History(scene);
    const only = empty.beginDrag();
    expect(empty.canUndo).toBe(true);
    only.update(move(7));
    expect(empty.undo()).toBe(true);
    expect(writeScene(scene)).toBe(start);
    expect(empty.canUndo).toBe(false);

    history.undo();
    const redoing = history.beginDrag();
    redoing.update(move(8));
    expect(history.redo()).toBe(true);
    expect(writeScene(scene)).toBe(start);
    expect(stackDepths(history)).toEqual({ undo: 2, redo: 0 });
  });

  it('a drag update replaces the last one: relative edits do not add up, and a refused update keeps the last shown', () => {
    const scene = fc.sample(randomScene, { numRuns: 1, seed: 7 })[0]!;
    const history = new History(scene);
    const create = new CreateObjectCommand(scene, 'Cube');
    history.execute(create);
    history.execute(
      new ChannelCommand('Insert keys', create.objectId, 'TRANSLATE_X', (c, s) =>
        edits.insertKey(edits.insertKey(c, s.allocateId(), 10, 0), s.allocateId(), 20, 5),
      ),
    );
    const start = writeScene(scene);
    const keys = () => scene.object(create.objectId)!.channel('TRANSLATE_X').keys.map((k) => [k.frame, k.value]);
    const moved = new Set([scene.object(create.objectId)!.channel('TRANSLATE_X').keys[0]!.id]);
    // As a graph editor drag builds them: the key moves by the pointer's offset from where the drag began, an edit
    // of the channel it finds, so each update must find the channel as it was before the drag.
    const moveBy = (frames: number, value: number) =>
      new ChannelCommand('Move keys', create.objectId, 'TRANSLATE_X', (c) => edits.moveKeys(c, moved, frames, value));

    const drag = history.beginDrag();
    drag.update(moveBy(1, 1));
    drag.update(moveBy(2, 2));
    expect(keys()).toEqual([
      [12, 2],
      [20, 5],
    ]);
    const shown = writeScene(scene);
    // Onto the other key's frame: refused, and the scene goes on showing the update before it.
    expect(() => drag.update(moveBy(10, 0))).toThrow(/frame/);
    expect(writeScene(scene)).toBe(shown);
    drag.update(moveBy(3, 3));
    expect(keys()).toEqual([
      [13, 3],
      [20, 5],
    ]);
    drag.commit();
    expect(stackDepths(history)).toEqual({ undo: 3, redo: 0 });
    history.undo();
    expect(writeScene(scene)).toBe(start);
  });

  it('tracks unsaved changes', () => {
    const scene = fc.sample(randomScene, { numRuns: 1, seed: 3 })[0]!;
    const history = new History(scene);
    expect(history.isModified).toBe(false);
    history.execute(new CreateObjectCommand(scene, 'Cube'));
    expect(history.isModified).toBe(true);
    history.markSaved();
    expect(history.isModified).toBe(false);
    history.undo();
    expect(history.isModified).toBe(true);
    history.redo();
    expect(history.isModified).toBe(false);
    history.undo();
    history.execute(new CreateObjectCommand(scene, 'Sphere'));
    expect(history.isModified).toBe(true);
  });

  it('a save that completes after more edits marks the state it began with as saved, not the edits', () => {
    const scene = fc.sample(randomScene, { numRuns: 1, seed: 4 })[0]!;
    const history = new History(scene);
    history.execute(new CreateObjectCommand(scene, 'Cube'));
    const point = history.savePoint();
    history.execute(new CreateObjectCommand(scene, 'Sphere'));
    history.markSaved(point);
    expect(history.isModified).toBe(true);
    history.undo();
    expect(history.isModified).toBe(false);
    // Saved, then undone and replaced while the file was written: no state on the stacks is the saved one.
    const replaced = history.savePoint();
    history.undo();
    history.execute(new CreateObjectCommand(scene, 'Plane'));
    history.markSaved(replaced);
    expect(history.isModified).toBe(true);
    history.undo();
    expect(history.isModified).toBe(true);
  });
});

describe('object commands', () => {
  it('refuse properties out of bounds with the scene\'s own error, and change nothing', () => {
    const scene = fc.sample(randomScene, { numRuns: 1, seed: 11 })[0]!;
    const history = new History(scene);
    const cube = new CreateObjectCommand(scene, 'Cube', { name: 'Box' });
    history.execute(cube);
    const before = scene.requireObject(cube.objectId).properties();
    const refused = () => history.execute(new SetObjectPropertiesCommand(cube.objectId, { name: 'Box', translation: { x: Infinity, y: 0, z: 0 } }));
    expect(refused).toThrow(SceneError);
    expect(scene.requireObject(cube.objectId).properties()).toEqual(before);
    expect(history.undoLabel).toBe(cube.label);
  });

  it('deleting a locator drops the target of its camera, and undo restores it', () => {
    const scene = fc.sample(randomScene, { numRuns: 1, seed: 11 })[0]!;
    const history = new History(scene);
    const locator = new CreateObjectCommand(scene, 'Locator');
    const camera = new CreateObjectCommand(scene, 'Camera', { target: locator.objectId });
    history.execute(new CompositeCommand('Create camera', [locator, camera]));
    history.execute(new DeleteObjectsCommand([locator.objectId]));
    expect(scene.object(camera.objectId)!.target).toBeNull();
    history.undo();
    expect(scene.object(camera.objectId)!.target).toBe(locator.objectId);
  });

  it('duplicate gives new ids to the object and its keys, and a Blender-style name', () => {
    const scene = fc.sample(randomScene, { numRuns: 1, seed: 5 })[0]!;
    const history = new History(scene);
    const cube = new CreateObjectCommand(scene, 'Cube', { name: 'Box' });
    history.execute(cube);
    history.execute(new ChannelCommand('Key', cube.objectId, 'TRANSLATE_X', (c, s) => edits.insertKey(c, s.allocateId(), 1, 2)));
    const dup = new DuplicateObjectsCommand(scene, [cube.objectId]);
    history.execute(dup);
    const copy = scene.object(dup.objectIds[0]!)!;
    expect(copy.name).toBe('Box.001');
    expect(scene.indexOf(dup.objectIds[0]!)).toBe(scene.indexOf(cube.objectId) + 1);
    const ids = scene.objects.flatMap((o) => [o.id, ...o.channels.flatMap((c) => c.keys.map((k) => k.id))]);
    expect(new Set(ids).size).toBe(ids.length);
  });
});

describe('joining steps', () => {
  it('makes the last steps one: one undo takes them back together, one redo repeats them; a save between them is no longer a saved state', () => {
    const scene = new Scene();
    scene.insertObject(new SceneObject(scene.allocateId(), 'Cube'));
    const history = new History(scene);
    const start = writeScene(scene);
    const first = scene.objects[0]!.id;
    history.execute(new DuplicateObjectsCommand(scene, [first]));
    const copy = scene.objects.at(-1)!.id;
    history.markSaved();
    history.execute(new SetObjectPropertiesCommand(copy, { translation: { x: 4, y: 5, z: 6 } }, 'Move'));
    const end = writeScene(scene);
    history.join(2, 'Duplicate and move');
    expect(history.undoLabel).toBe('Duplicate and move');
    expect(history.isModified).toBe(true);
    history.undo();
    expect(writeScene(scene)).toBe(start);
    expect(history.canUndo).toBe(false);
    // The state saved (the copy, not yet moved) is on no stack now.
    expect(history.isModified).toBe(true);
    history.redo();
    expect(writeScene(scene)).toBe(end);
    history.markSaved();
    history.execute(new SetObjectPropertiesCommand(copy, { name: 'Copy' }, 'Rename'));
    history.execute(new SetObjectPropertiesCommand(copy, { visible: false }, 'Hide'));
    history.join(2, 'Rename and hide');
    history.undo();
    expect(history.isModified).toBe(false);
    expect(() => history.join(3, 'Too many')).toThrow(RangeError);
  });
});
