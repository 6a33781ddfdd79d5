import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { SceneAssembly, outlinedScene, receiveScene, transferableScene } from '../../src/io/sceneTransfer.js';
import { Scene } from '../../src/core/Scene.js';
import { writeScene } from '../../src/io/writeScene.js';
import { randomScene } from '../support/randomScene.js';

describe('scenes sent to another thread', () => {
  it('arrive as the same scene, through a structured clone that moves the key buffers', () => {
    fc.assert(
      fc.property(randomScene, (scene) => {
        const text = writeScene(scene);
        const used = new Set(scene.objects.flatMap((o) => [o.id, ...o.channels.flatMap((c) => c.keys.map((k) => k.id))]));
        const { scene: data, buffers } = transferableScene(scene);
        const received = receiveScene(structuredClone(data, { transfer: buffers }));
        expect(writeScene(received)).toBe(text);
        // The buffers moved: the sender's keyed channels are empty now.
        expect(buffers.every((b) => b.byteLength === 0)).toBe(true);
        // A new id in the received scene collides with none of the old ones.
        expect(used.has(received.allocateId())).toBe(false);
      }),
      { numRuns: 100 },
    );
  });

  it("arrive as the same scene from an outline and key parts cut anywhere, the sender's keys untouched", () => {
    fc.assert(
      fc.property(randomScene, fc.integer({ min: 1, max: 40 }), (scene, partLength) => {
        const text = writeScene(scene);
        const { outline, keys } = outlinedScene(scene);
        const assembly = new SceneAssembly(structuredClone(outline), keys.map((k) => k.length));
        // Parts of every length up to partLength, latest first: where a part goes is said, not implied by order.
        const parts: [number, number, Float64Array][] = [];
        keys.forEach((k, channel) => {
          for (let at = 0; at < k.length; at += partLength) parts.push([channel, at, k.slice(at, at + partLength)]);
        });
        for (const [channel, at, part] of parts.reverse()) assembly.add(channel, at, part);
        expect(writeScene(assembly.scene())).toBe(text);
        expect(writeScene(scene)).toBe(text);
      }),
      { numRuns: 100 },
    );
  });

  it('refuse a part of keys that does not fit its channel', () => {
    const assembly = new SceneAssembly(outlinedScene(new Scene()).outline, [22]);
    expect(() => assembly.add(0, 11, new Float64Array(12))).toThrow('keys for channel 0 from 11 do not fit its 22 numbers');
    expect(() => assembly.add(1, 0, new Float64Array(1))).toThrow('do not fit');
  });
});
