import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createChannel } from '../../src/core/Channel.js';
import { ChannelCommand } from '../../src/core/commands/ChannelCommand.js';
import {
  CreateObjectCommand,
  DeleteObjectsCommand,
  DuplicateObjectsCommand,
  SetObjectPropertiesCommand,
} from '../../src/core/commands/ObjectCommands.js';
import { Evaluator } from '../../src/core/Evaluator.js';
import { History } from '../../src/core/History.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import * as edits from '../../src/core/keyEdits.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject, placeChannels } from '../../src/core/SceneObject.js';
import { kind, kindChannels } from '../../src/core/kinds.js';
import { SEED_CHANNEL_TYPES } from '../../src/core/properties.js';
import { OBJECT_TYPES } from '../../src/core/types.js';

/** A scene of `objects` cubes, each channel keyed at frames 0, 10, 20, … */
function keyedScene(objects: number, keys: number): Scene {
  const scene = new Scene();
  for (let o = 0; o < objects; o++) {
    const id = scene.allocateId();
    const channels = SEED_CHANNEL_TYPES.map((type, c) =>
      createChannel(type, Array.from({ length: keys }, (_, k) => createKeyframe(scene.allocateId(), k * 10, Math.sin(o + c + k) * 5)), 'CONSTANT'),
    );
    scene.insertObject(new SceneObject(id, 'Cube', { name: `Cube ${o}` }, placeChannels('Cube', channels)));
  }
  return scene;
}

const FRAMES = [-5, 0, 3.5, 10, 17.25, 40, 95];

/** Every value of a fresh Evaluator of the scene, at a few frames. */
function freshValues(scene: Scene): number[] {
  const evaluator = new Evaluator(scene);
  const out = new Float64Array(evaluator.outputLength);
  return FRAMES.flatMap((f) => (evaluator.evaluate(f, out), [...out]));
}

function values(evaluator: Evaluator): number[] {
  const out = new Float64Array(evaluator.outputLength);
  return FRAMES.flatMap((f) => (evaluator.evaluate(f, out), [...out]));
}

/** An edit of the scene through a command, chosen by fast-check's numbers. */
const edit = fc.record({
  kind: fc.constantFrom('insert', 'delete', 'move', 'static', 'create', 'remove', 'duplicate', 'undo', 'redo', 'ease', 'cycle'),
  object: fc.nat(),
  // An index into the object's channels (modulo their count), and for a new object into the kinds.
  channel: fc.nat({ max: 100 }),
  frame: fc.double({ min: -20, max: 120, noNaN: true }),
  value: fc.double({ min: -50, max: 50, noNaN: true }),
});

function apply(history: History, scene: Scene, e: EditSpec): void {
  const objects = scene.objects;
  if (e.kind === 'create') {
    const kinds = OBJECT_TYPES.filter((t) => !kind(t).aims);
    return history.execute(new CreateObjectCommand(scene, kinds[e.channel % kinds.length]!, { translation: { x: e.value, y: 0, z: 0 } }));
  }
  if (e.kind === 'undo') return void (history.canUndo && history.undo());
  if (e.kind === 'redo') return void (history.canRedo && history.redo());
  if (objects.length === 0) return;
  const object = objects[e.object % objects.length]!;
  const slot = object.slots[e.channel % object.slots.length]!;
  const type = slot.type;
  const keys = object.channels[slot.index]!.keys;
  switch (e.kind) {
    case 'insert':
      return history.execute(new ChannelCommand('Insert', object.id, type, (c, s) => edits.insertKey(c, s.allocateId(), e.frame, e.value)));
    case 'delete':
      if (keys.length === 0) return;
      return history.execute(new ChannelCommand('Delete', object.id, type, (c) => edits.deleteKeys(c, new Set([keys[e.object % keys.length]!.id]))));
    case 'move': {
      if (keys.length === 0) return;
      const id = keys[e.object % keys.length]!.id;
      try {
        history.execute(new ChannelCommand('Move', object.id, type, (c) => edits.moveKeys(c, new Set([id]), e.frame / 10, e.value)));
      } catch {
        // Two keys on one frame: refused, nothing changed.
      }
      return;
    }
    case 'ease':
      if (keys.length === 0) return;
      return history.execute(
        new ChannelCommand('Ease', object.id, type, (c) => edits.setInterpolation(c, new Set([keys[e.object % keys.length]!.id]), 'ELASTIC')),
      );
    case 'cycle':
      return history.execute(
        new ChannelCommand('Cycle', object.id, type, (c) =>
          edits.setCycles(c, c.cycles ? null : { before: 'MIRROR', after: 'REPEAT_OFFSET', beforeCount: 0, afterCount: e.object % 3 }),
        ),
      );
    case 'static':
      return history.execute(new SetObjectPropertiesCommand(object.id, { translation: { x: e.value, y: 2, z: 3 } }));
    case 'remove':
      if (!kind(object.type).canBeTarget) history.execute(new DeleteObjectsCommand([object.id]));
      return;
    case 'duplicate':
      return history.execute(new DuplicateObjectsCommand(scene, [object.id]));
  }
}
type EditSpec = { kind: string; object: number; channel: number; frame: number; value: number };

describe('incremental evaluation', () => {
  it('after any sequence of edits, gives exactly what a fresh Evaluator of the scene gives', () => {
    fc.assert(
      fc.property(fc.array(fc.array(edit, { minLength: 1, maxLength: 4 }), { minLength: 1, maxLength: 12 }), (batches) => {
        const scene = keyedScene(4, 3);
        const history = new History(scene);
        const evaluator = new Evaluator(scene);
        values(evaluator);
        // Several edits may land between two evaluations, as in one task of the editor.
        for (const batch of batches) {
          for (const e of batch) apply(history, scene, e);
          expect(values(evaluator)).toEqual(freshValues(scene));
        }
      }),
      { numRuns: 150 },
    );
  });

  it("an edit compiles what it changed: one channel for a key, an object's channels for an object, none for a removal", () => {
    const cube = kindChannels('Cube').length;
    const scene = keyedScene(1000, 10);
    const history = new History(scene);
    const evaluator = new Evaluator(scene);
    const out = new Float64Array(evaluator.outputLength);
    evaluator.evaluate(5, out);
    const compiled = () => {
      const before = evaluator.channelsCompiled;
      evaluator.evaluate(5, new Float64Array(evaluator.outputLength));
      return evaluator.channelsCompiled - before;
    };
    expect(evaluator.channelsCompiled).toBe(1000 * cube);
    const target = scene.objects[500]!;
    history.execute(new ChannelCommand('Insert', target.id, 'ROTATE_Y', (c, s) => edits.insertKey(c, s.allocateId(), 15, 1)));
    expect(compiled()).toBe(1);
    const keyId = target.channel('ROTATE_Y').keys[2]!.id;
    history.execute(new ChannelCommand('Delete', target.id, 'ROTATE_Y', (c) => edits.deleteKeys(c, new Set([keyId]))));
    expect(compiled()).toBe(1);
    history.execute(new CreateObjectCommand(scene, 'Cube'));
    expect(compiled()).toBe(cube);
    history.execute(new DeleteObjectsCommand([scene.objects[10]!.id]));
    expect(compiled()).toBe(0);
    // Undoing the delete puts the same object back: it is compiled again, not the scene.
    history.undo();
    expect(compiled()).toBe(cube);
    expect(values(evaluator)).toEqual(freshValues(scene));
  });
});
