import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { ChannelCommand } from '../../src/core/commands/ChannelCommand.js';
import type { Command } from '../../src/core/commands/Command.js';
import { CreateObjectCommand, DeleteObjectsCommand, DuplicateObjectsCommand, SetObjectPropertiesCommand } from '../../src/core/commands/ObjectCommands.js';
import { ALL_OBJECTS, ScaleKeysInTimeCommand } from '../../src/core/commands/RetimeCommand.js';
import { SetTimeCommand } from '../../src/core/commands/SetTimeCommand.js';
import { History } from '../../src/core/History.js';
import * as edits from '../../src/core/keyEdits.js';
import { MAX_FRAME, MAX_VALUE, MIN_SPAN } from '../../src/core/limits.js';
import { Scene } from '../../src/core/Scene.js';
import { CYCLE_MODES, EASINGS, HANDLE_TYPES, INTERPOLATIONS, OBJECT_TYPES } from '../../src/core/types.js';
import { readScene, readSceneBytes } from '../../src/io/readScene.js';
import { writeScene, writeSceneBytes } from '../../src/io/writeScene.js';

/** Numbers at and beyond every bound: the commands take those within and refuse the others. */
const extreme = fc.oneof(
  fc.double(),
  fc.double({ min: -MAX_VALUE, max: MAX_VALUE }),
  fc.constantFrom(0, -0, 5e-324, -5e-324, MIN_SPAN, 1e-300, 1e300, MAX_VALUE, -MAX_VALUE, MAX_VALUE * 1.0000001, MAX_FRAME, -MAX_FRAME, MAX_FRAME + 1),
);
const frame = fc.oneof(fc.double({ min: -MAX_FRAME, max: MAX_FRAME, noNaN: true }), fc.integer({ min: -100, max: 100 }), extreme);
/** Any UTF-16 units, those a file cannot hold included. */
const name = fc.string({ unit: fc.oneof(fc.integer({ min: 0, max: 0xffff }).map((c) => String.fromCharCode(c)), fc.constantFrom('😀', '&', '"', '<')), maxLength: 8 });
const vec = fc.record({ x: extreme, y: extreme, z: extreme });
const pick = fc.nat(1000);

const step = fc.oneof(
  fc.record({ kind: fc.constant('create' as const), type: fc.constantFrom(...OBJECT_TYPES.filter((t) => t !== 'Camera')), name, translation: vec }),
  fc.record({ kind: fc.constant('rename' as const), object: pick, name }),
  fc.record({ kind: fc.constant('move' as const), object: pick, field: fc.constantFrom('translation', 'rotation', 'scale', 'pivot' as const), value: vec }),
  fc.record({ kind: fc.constant('duplicate' as const), object: pick }),
  fc.record({ kind: fc.constant('delete' as const), object: pick }),
  fc.record({ kind: fc.constant('insertKey' as const), object: pick, channel: fc.nat(30), frame, value: extreme }),
  fc.record({ kind: fc.constant('setTangent' as const), object: pick, channel: fc.nat(30), key: pick, side: fc.constantFrom('in' as const, 'out' as const), x: extreme, y: extreme }),
  fc.record({ kind: fc.constant('setHandle' as const), object: pick, channel: fc.nat(30), key: pick, handle: fc.constantFrom(...HANDLE_TYPES) }),
  fc.record({ kind: fc.constant('setInterpolation' as const), object: pick, channel: fc.nat(30), key: pick, interpolation: fc.constantFrom(...INTERPOLATIONS) }),
  fc.record({ kind: fc.constant('setEasing' as const), object: pick, channel: fc.nat(30), key: pick, easing: fc.constantFrom(...EASINGS), back: extreme, amplitude: extreme, period: extreme }),
  fc.record({ kind: fc.constant('moveKey' as const), object: pick, channel: fc.nat(30), key: pick, frames: extreme, value: extreme }),
  fc.record({ kind: fc.constant('setKeyFields' as const), object: pick, channel: fc.nat(30), key: pick, frame, value: extreme }),
  fc.record({ kind: fc.constant('setExtrapolation' as const), object: pick, channel: fc.nat(30), linear: fc.boolean() }),
  fc.record({ kind: fc.constant('setCycles' as const), object: pick, channel: fc.nat(30), mode: fc.constantFrom(...CYCLE_MODES), count: fc.nat(3) }),
  fc.record({ kind: fc.constant('setTime' as const), start: frame, end: frame, fps: extreme }),
  fc.record({ kind: fc.constant('scaleTime' as const), factor: extreme, about: frame }),
  fc.record({ kind: fc.constant('setFrame' as const), frame }),
);
type Step = typeof step extends fc.Arbitrary<infer T> ? T : never;

/** The command a step stands for in this scene, or null where it has nothing to act on. */
function command(scene: Scene, s: Step): Command | null {
  if (s.kind === 'create') return new CreateObjectCommand(scene, s.type, { name: s.name, translation: s.translation });
  if (s.kind === 'setTime') return new SetTimeCommand({ frameStart: s.start, frameEnd: s.end, framesPerSecond: s.fps });
  if (s.kind === 'scaleTime') return new ScaleKeysInTimeCommand(ALL_OBJECTS, s.factor, s.about);
  if (s.kind === 'setFrame') return null;
  const objects = scene.objects;
  if (objects.length === 0) return null;
  const object = objects[s.object % objects.length]!;
  if (s.kind === 'rename') return new SetObjectPropertiesCommand(object.id, { name: s.name });
  if (s.kind === 'move') return new SetObjectPropertiesCommand(object.id, { [s.field]: s.value });
  if (s.kind === 'duplicate') return new DuplicateObjectsCommand(scene, [object.id]);
  if (s.kind === 'delete') return new DeleteObjectsCommand([object.id]);
  const channel = s.channel % object.slots.length;
  const edit = (f: ConstructorParameters<typeof ChannelCommand>[3]) => new ChannelCommand('Edit', object.id, channel, f);
  if (s.kind === 'insertKey') return edit((c, sc) => edits.insertKey(c, sc.allocateId(), s.frame, s.value));
  if (s.kind === 'setExtrapolation') return edit((c) => edits.setExtrapolation(c, s.linear ? 'LINEAR' : 'CONSTANT'));
  if (s.kind === 'setCycles') return edit((c) => edits.setCycles(c, { before: s.mode, after: s.mode, beforeCount: s.count, afterCount: 0 }));
  const keys = object.channels[channel]!.keys;
  if (keys.length === 0) return null;
  const key = keys[s.key % keys.length]!.id;
  const one = new Set([key]);
  switch (s.kind) {
    case 'setTangent':
      return edit((c) => edits.setTangent(c, key, s.side, { x: s.x, y: s.y }));
    case 'setHandle':
      return edit((c) => edits.setHandleType(c, one, s.handle));
    case 'setInterpolation':
      return edit((c) => edits.setInterpolation(c, one, s.interpolation));
    case 'setEasing':
      return edit((c) => edits.setEasing(c, one, { easing: s.easing, back: s.back, amplitude: s.amplitude, period: s.period }));
    case 'moveKey':
      return edit((c) => edits.moveKeys(c, one, s.frames, s.value));
    case 'setKeyFields':
      return edit((c) => edits.setKeyFields(c, one, { frame: s.frame, value: s.value }));
  }
}

/** Everything a scene holds, as plain data: what a file must carry exactly. */
function contents(scene: Scene) {
  return {
    time: scene.time,
    frameCurrent: scene.frameCurrent,
    objects: scene.objects.map((o) => ({
      id: o.id,
      type: o.type,
      properties: o.properties(),
      channels: o.channels.map((c) => ({ type: c.type, extrapolation: c.extrapolation, cycles: c.cycles, keys: c.keys })),
    })),
  };
}

describe('any scene the commands can build is written to a file that reads back to the same scene', () => {
  it('with names of any Unicode and numbers at and beyond the bounds; what a command refuses changes nothing', () => {
    let refused = 0;
    let done = 0;
    fc.assert(
      fc.property(fc.array(step, { maxLength: 40, size: 'max' }), (steps) => {
        const scene = new Scene();
        const history = new History(scene);
        for (const s of steps) {
          const before = writeScene(scene);
          try {
            if (s.kind === 'setFrame') scene.setFrameCurrent(s.frame);
            else {
              const c = command(scene, s);
              if (c) history.execute(c);
            }
            done++;
          } catch (error) {
            expect(error).toBeInstanceOf(Error);
            expect(writeScene(scene)).toBe(before);
            refused++;
          }
        }
        const text = writeScene(scene);
        const loaded = readScene(text);
        expect(contents(loaded)).toEqual(contents(scene));
        expect(writeScene(loaded)).toBe(text);
        expect(contents(readSceneBytes(writeSceneBytes(scene)))).toEqual(contents(scene));
      }),
      { numRuns: 600 },
    );
    // Both outcomes happen often, so neither check is vacuous.
    expect(refused).toBeGreaterThan(500);
    expect(done).toBeGreaterThan(2000);
  });
});
