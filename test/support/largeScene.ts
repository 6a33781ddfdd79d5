import { createChannel } from '../../src/core/Channel.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import { Scene } from '../../src/core/Scene.js';
import { SEED_CHANNEL_TYPES } from '../../src/core/properties.js';
import { SceneObject, placeChannels } from '../../src/core/SceneObject.js';
import { HANDLE_TYPES } from '../../src/core/types.js';
import { mulberry32 } from './mutate.js';

const round = (x: number) => Math.round(x * 1000) / 1000;

/**
 * A large scene as an animator's keys are: whole frames, values from a numeric field (three decimals), every handle
 * type. The tangents of AUTO, AUTO_CLAMPED and VECTOR keys are derived (and so not written); those of FREE and
 * ALIGNED keys are the animator's. 1,000 objects of 100 keys a channel give the 900,000-key file of the benchmarks
 * and the large-file tests (126 MB).
 */
export function largeScene(objects: number, keysPerChannel: number): Scene {
  const rand = mulberry32(28);
  const scene = new Scene();
  for (let o = 0; o < objects; o++) {
    const id = scene.allocateId();
    const channels = SEED_CHANNEL_TYPES.map((type) =>
      createChannel(
        type,
        Array.from({ length: keysPerChannel }, (_, k) =>
          createKeyframe(scene.allocateId(), k * 3, round(rand() * 200 - 100), {
            handle: HANDLE_TYPES[k % HANDLE_TYPES.length]!,
            inTangent: { x: round(-rand()), y: round(rand() - 0.5) },
            outTangent: { x: round(rand()), y: round(rand() - 0.5) },
          }),
        ),
        'CONSTANT',
      ),
    );
    scene.insertObject(new SceneObject(id, 'Sphere', { name: `Ball ${o}` }, placeChannels('Sphere', channels)));
  }
  return scene;
}
