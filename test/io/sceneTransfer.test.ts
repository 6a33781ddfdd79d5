import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { receiveScene, transferableScene } from '../../src/io/sceneTransfer.js';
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
});
