import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createChannel } from '../../src/core/Channel.js';
import { ChannelCommand } from '../../src/core/commands/ChannelCommand.js';
import { CreateObjectCommand, DeleteObjectsCommand, SetObjectPropertiesCommand } from '../../src/core/commands/ObjectCommands.js';
import { Evaluator } from '../../src/core/Evaluator.js';
import { History } from '../../src/core/History.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import * as edits from '../../src/core/keyEdits.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import { solveBezierX } from '../../src/core/Segment.js';
import { findChannel, kindChannels, kindDefault } from '../../src/core/kinds.js';
import type { ChannelType } from '../../src/core/types.js';
import { randomScene } from '../support/randomScene.js';

function sceneWithCurve(keys: [number, number][], options: { interpolation?: 'BEZIER' | 'LINEAR' | 'CONSTANT'; extrapolation?: 'CONSTANT' | 'LINEAR' } = {}) {
  const scene = new Scene();
  const cube = new SceneObject(100, 'Cube', { translation: { x: 7, y: 8, z: 9 } });
  cube.channels[1] = createChannel(
    'TRANSLATE_Y',
    keys.map(([f, v], i) => createKeyframe(i + 1, f, v, { interpolation: options.interpolation ?? 'BEZIER' })),
    options.extrapolation ?? 'CONSTANT',
  );
  scene.insertObject(cube);
  return { scene, evaluator: new Evaluator(scene), id: 100 };
}

describe('Evaluator', () => {
  it("writes each object's kind's channels, unkeyed channels holding their static value", () => {
    const { evaluator } = sceneWithCurve([[0, 0], [10, 10]]);
    const out = new Float64Array(evaluator.outputLength);
    evaluator.evaluate(5, out);
    expect(out.length).toBe(kindChannels('Cube').length);
    const at = (name: ChannelType) => out[findChannel('Cube', name)!];
    expect(at('TRANSLATE_X')).toBe(7);
    expect(at('TRANSLATE_Z')).toBe(9);
    expect(at('SCALE_X')).toBe(1);
    expect(at('QUATERNION_W')).toBe(1);
    expect(at('COLOR_G')).toBe(kindDefault('Cube', 'color')[1]);
    expect(at('TRANSLATE_Y')).toBeCloseTo(5, 12);
  });

  it('lays objects of different kinds end to end, at the offsets it reports', () => {
    const scene = new Scene();
    const kinds = ['Locator', 'Cube', 'Camera', 'PointLight', 'SpotLight'] as const;
    kinds.forEach((type, i) => scene.insertObject(new SceneObject(i + 1, type, { translation: { x: i, y: 0, z: 0 }, intensity: 7 })));
    const evaluator = new Evaluator(scene);
    const out = new Float64Array(evaluator.outputLength);
    evaluator.evaluate(0, out);
    let offset = 0;
    kinds.forEach((type, i) => {
      expect(evaluator.objectOffsets[i]).toBe(offset);
      expect(evaluator.offsetOf(i + 1)).toBe(offset);
      expect(out[offset]).toBe(i);
      const intensity = findChannel(type, 'INTENSITY');
      if (intensity !== undefined) expect(out[offset + intensity]).toBe(7);
      offset += kindChannels(type).length;
    });
    expect(evaluator.outputLength).toBe(offset);
  });

  it('two AUTO_CLAMPED keys ease in and out: flat at both keys, symmetric about the middle', () => {
    const { evaluator, id } = sceneWithCurve([[0, 0], [24, 10]]);
    const at = (f: number) => evaluator.evaluateChannel(id, 'TRANSLATE_Y', f);
    expect(at(12)).toBeCloseTo(5, 12);
    expect(at(0.01) - at(0)).toBeLessThan(1e-3);
    for (const f of [2, 5, 9]) expect(at(f) + at(24 - f)).toBeCloseTo(10, 10);
  });

  it('a linear segment is linear, a constant one holds', () => {
    const lin = sceneWithCurve([[0, 0], [10, 20]], { interpolation: 'LINEAR' });
    expect(lin.evaluator.evaluateChannel(lin.id, 'TRANSLATE_Y', 2.5)).toBe(5);
    const hold = sceneWithCurve([[0, 3], [10, 20]], { interpolation: 'CONSTANT' });
    expect(hold.evaluator.evaluateChannel(hold.id, 'TRANSLATE_Y', 9.99)).toBe(3);
    expect(hold.evaluator.evaluateChannel(hold.id, 'TRANSLATE_Y', 10)).toBe(20);
  });

  it('extrapolates constant by default, linear along the chord or the end handle', () => {
    const c = sceneWithCurve([[0, 0], [10, 20]], { interpolation: 'LINEAR' });
    expect(c.evaluator.evaluateChannel(c.id, 'TRANSLATE_Y', -5)).toBe(0);
    const l = sceneWithCurve([[0, 0], [10, 20]], { interpolation: 'LINEAR', extrapolation: 'LINEAR' });
    expect(l.evaluator.evaluateChannel(l.id, 'TRANSLATE_Y', -5)).toBe(-10);
    expect(l.evaluator.evaluateChannel(l.id, 'TRANSLATE_Y', 15)).toBe(30);
    const b = sceneWithCurve([[0, 0], [10, 20]], { extrapolation: 'LINEAR' });
    const key = b.scene.objects[0]!.channel('TRANSLATE_Y').keys[0]!;
    const slope = key.inTangent.y / key.inTangent.x;
    expect(b.evaluator.evaluateChannel(b.id, 'TRANSLATE_Y', -4)).toBeCloseTo(-4 * slope, 12);
  });

  it('gives the same values for playback, scrubbing and one channel at a time', () => {
    fc.assert(
      fc.property(randomScene, fc.array(fc.double({ min: -600, max: 600, noNaN: true }), { minLength: 1, maxLength: 40 }), (scene, frames) => {
        const playback = new Evaluator(scene);
        const scrub = new Evaluator(scene);
        const n = playback.outputLength;
        const a = new Float64Array(n);
        const b = new Float64Array(n);
        // Warm the playback cursor on successive frames, then compare random frames against a fresh evaluator.
        for (let f = -20; f < 20; f++) playback.evaluate(f, a);
        for (const frame of frames) {
          playback.evaluate(frame, a);
          new Evaluator(scene).evaluate(frame, b);
          expect(Array.from(a)).toEqual(Array.from(b));
          scrub.evaluate(frame, b);
          expect(Array.from(a)).toEqual(Array.from(b));
          scene.objects.forEach((o, i) =>
            expect(playback.evaluateChannel(o.id, 'TRANSLATE_Y', frame)).toBe(a[playback.objectOffsets[i]! + 1]),
          );
        }
      }),
      { numRuns: 200 },
    );
  });

  it('follows the scene through commands: key edits, static values, new and deleted objects', () => {
    const scene = new Scene();
    const history = new History(scene);
    const evaluator = new Evaluator(scene);
    const create = new CreateObjectCommand(scene, 'Cube');
    history.execute(create);
    const id = create.objectId;
    const y = (f: number) => evaluator.evaluateChannel(id, 'TRANSLATE_Y', f);
    expect(y(5)).toBe(0);
    history.execute(new SetObjectPropertiesCommand(id, { translation: { x: 0, y: 3, z: 0 } }));
    expect(y(5)).toBe(3);
    history.execute(new ChannelCommand('Key', id, 'TRANSLATE_Y', (c, s) => edits.insertKey(c, s.allocateId(), 0, 1)));
    history.execute(new ChannelCommand('Key', id, 'TRANSLATE_Y', (c, s) => edits.insertKey(c, s.allocateId(), 10, 11)));
    expect(y(5)).toBeCloseTo(6, 12);
    const keyId = scene.object(id)!.channel('TRANSLATE_Y').keys[1]!.id;
    // Same key count: recompiled in place.
    history.execute(new ChannelCommand('Move', id, 'TRANSLATE_Y', (c) => edits.moveKeys(c, new Set([keyId]), 0, 10)));
    expect(y(10)).toBe(21);
    history.undo();
    expect(y(10)).toBe(11);
    const other = new CreateObjectCommand(scene, 'Sphere', { translation: { x: 0, y: -1, z: 0 } });
    history.execute(other);
    expect(evaluator.objectIds).toEqual([id, other.objectId]);
    expect(evaluator.evaluateChannel(other.objectId, 'TRANSLATE_Y', 0)).toBe(-1);
    history.execute(new DeleteObjectsCommand([id]));
    expect(evaluator.objectIds).toEqual([other.objectId]);
    expect(() => evaluator.evaluateChannel(id, 'TRANSLATE_Y', 0)).toThrow(/no object/);
  });

  it('takes a channel by name or by index, in commands too, and refuses one that does not exist', () => {
    const { scene, evaluator, id } = sceneWithCurve([[0, 0], [10, 10]]);
    expect(evaluator.evaluateChannel(id, 1, 4)).toBe(evaluator.evaluateChannel(id, 'TRANSLATE_Y', 4));
    const history = new History(scene);
    history.execute(new ChannelCommand('Key', id, 4, (c, s) => edits.insertKey(c, s.allocateId(), 0, 30)));
    expect(scene.object(id)!.channel('ROTATE_Y').keyCount).toBe(1);
    expect(evaluator.evaluateChannel(id, 'ROTATE_Y', 0)).toBe(30);
    // A script may pass anything: a misspelt name, an index past the kind's channels, a channel of another kind.
    const count = kindChannels('Cube').length;
    for (const bad of [count, -1, 1.5, 'TRANSLATE_W' as never, 'LENS' as const]) {
      expect(() => evaluator.evaluateChannel(id, bad, 0)).toThrow(/a Cube has no channel/);
      expect(() => history.execute(new ChannelCommand('Key', id, bad, (c) => c))).toThrow(/a Cube has no channel/);
      expect(history.undoLabel).toBe('Key');
    }
  });
});

describe('solving x(u) = t', () => {
  it('finds u to within 1e-9 frames for any monotone segment, even with handles at the limits', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 1e-3, max: 1e4, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (duration, a, b, fraction) => {
          // Control points x1 = a·L and x2 = (1 - b)·L: every corrected handle lies in this box.
          const x1 = a * duration;
          const x2 = (1 - b) * duration;
          const c1 = 3 * x1;
          const c2 = 3 * (x2 - 2 * x1);
          const c3 = duration + 3 * (x1 - x2);
          const t = fraction * duration;
          const u = solveBezierX(c1, c2, c3, t, duration);
          expect(u).toBeGreaterThanOrEqual(0);
          expect(u).toBeLessThanOrEqual(1);
          expect(Math.abs(((c3 * u + c2) * u + c1) * u - t)).toBeLessThanOrEqual(1e-9 * Math.max(1, duration / 1e3));
        },
      ),
      { numRuns: 20_000 },
    );
  });
});
