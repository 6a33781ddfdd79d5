import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { ChannelError, createChannel } from '../../src/core/Channel.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import { MAX_FRAME, MAX_NAME_LENGTH, MAX_VALUE, MIN_SPAN } from '../../src/core/limits.js';
import { Scene } from '../../src/core/Scene.js';
import { type ObjectProperties, SceneObject } from '../../src/core/SceneObject.js';
import { kind, kindChannels } from '../../src/core/kinds.js';
import type { FollowPath } from '../../src/core/path/FollowPath.js';
import { MAX_PATH_POINTS, type PathPoint, PathSpline } from '../../src/core/path/PathSpline.js';
import { PROPERTIES, PROPERTY_NAMES, SEED_CHANNEL_TYPES } from '../../src/core/properties.js';
import { CYCLE_MODES, EASINGS, EXTRAPOLATIONS, HANDLE_TYPES, INTERPOLATIONS, OBJECT_TYPES, ROTATION_MODES } from '../../src/core/types.js';
import {
  DEFAULT_MAX_BYTES,
  DEFAULT_MAX_KEYS,
  DEFAULT_MAX_OBJECTS,
  WORST_KEY_BYTES,
  WORST_OBJECT_BYTES,
} from '../../src/io/fileFormat.js';
import { readScene } from '../../src/io/readScene.js';
import { MAX_CHUNK_CHARACTERS, writeScene, writeSceneBytes, writeSceneChunks } from '../../src/io/writeScene.js';
import { largeScene } from '../support/largeScene.js';

const bytesOf = (scene: Scene) => writeSceneBytes(scene).length;

/** A scene of one cube whose TRANSLATE_X has these keys. */
function channelScene(keys: Parameters<typeof createChannel>[1], cycles: Parameters<typeof createChannel>[3] = null): Scene {
  const scene = new Scene();
  const cube = new SceneObject(1, 'Cube');
  // LINEAR, so that the channel is written without keys too: the difference is the keys'.
  cube.channels[0] = createChannel('TRANSLATE_X', keys, 'LINEAR', cycles);
  scene.insertObject(cube);
  return scene;
}

/** The number with the longest shortest form: 17 digits after five zeros (fixed notation reaches down to 1e-6). */
const LONGEST = -1.2345678901234567e-6;

/** A scene of one Path with these points. */
function pathScene(points: PathPoint[], closed = false): Scene {
  const scene = new Scene();
  scene.insertObject(new SceneObject(1, 'Path', { spline: new PathSpline(points, closed) }));
  return scene;
}

/** The worst point: every number at its longest, and the longest handle type that keeps them. */
const worstPoint = (): PathPoint => {
  const v = { x: LONGEST, y: LONGEST, z: LONGEST };
  return { position: v, handleIn: v, handleOut: v, handle: 'ALIGNED' };
};

describe('the writer writes what the reader reads, compactly and in small chunks (finding 4)', () => {
  it('leaves derived tangents out, which the reader derives exactly again: an auto key takes about 100 bytes', () => {
    for (const handle of ['AUTO', 'AUTO_CLAMPED', 'VECTOR'] as const) {
      // Values with all their digits, as curves drawn with the mouse have, and so their tangents.
      const keys = Array.from({ length: 10_000 }, (_, i) => createKeyframe(i + 10, i * 2, Math.sin(i) * 100, { handle }));
      const scene = channelScene(keys);
      const perKey = (bytesOf(scene) - bytesOf(channelScene([]))) / keys.length;
      expect(perKey, handle).toBeLessThan(120);
      const loaded = readScene(writeScene(scene));
      expect(loaded.objects[0]!.channels[0]!.keys).toEqual(scene.objects[0]!.channels[0]!.keys);
    }
    // So two million of them take well under the read limit.
    const keys = Array.from({ length: 10_000 }, (_, i) => createKeyframe(i + 1_000_000, i, Math.sin(i) * 100));
    expect(((bytesOf(channelScene(keys)) - bytesOf(channelScene([]))) / keys.length) * 2_000_000).toBeLessThan(DEFAULT_MAX_BYTES / 2);
  });

  it('never hands out a chunk longer than MAX_CHUNK_CHARACTERS, however many keys a channel has', () => {
    const keys = Array.from({ length: 200_000 }, (_, i) => createKeyframe(i + 10, i, Math.cos(i), { handle: HANDLE_TYPES[i % 5]! }));
    let longest = 0;
    let total = 0;
    writeSceneChunks(channelScene(keys), (chunk) => {
      longest = Math.max(longest, chunk.length);
      total += chunk.length;
    });
    expect(total).toBeGreaterThan(100 * MAX_CHUNK_CHARACTERS);
    expect(longest).toBeLessThanOrEqual(MAX_CHUNK_CHARACTERS);
    // The largest object head: the longest name, every character escaped.
    const named = new Scene();
    named.insertObject(new SceneObject(1, 'Cube', { name: '"'.repeat(MAX_NAME_LENGTH) }));
    writeSceneChunks(named, (chunk) => expect(chunk.length).toBeLessThanOrEqual(MAX_CHUNK_CHARACTERS));
    // The longest path, its numbers the longest, after the largest head: its points are emitted in runs too.
    const path = pathScene(Array.from({ length: MAX_PATH_POINTS }, worstPoint));
    path.setObjectProperties(1, { name: '"'.repeat(MAX_NAME_LENGTH) });
    let chunks = 0;
    writeSceneChunks(path, (chunk) => {
      chunks++;
      expect(chunk.length).toBeLessThanOrEqual(MAX_CHUNK_CHARACTERS);
    });
    expect(chunks).toBeGreaterThan(1000);
  });

  it('the limits are one consistent set: a scene at the limits, its numbers and names the longest, writes within the read limit', () => {
    // The worst key: the longest id and numbers, an easing mode and every easing parameter, the user's tangents.
    const worstKey = (id: number, frame: number) =>
      createKeyframe(id, frame, LONGEST, {
        handle: 'FREE',
        interpolation: 'CONSTANT',
        easing: 'EASE_IN_OUT',
        back: LONGEST,
        amplitude: LONGEST,
        period: LONGEST,
        inTangent: { x: LONGEST, y: LONGEST },
        outTangent: { x: -LONGEST, y: LONGEST },
      });
    const one = bytesOf(channelScene([worstKey(Number.MAX_SAFE_INTEGER, LONGEST)]));
    const two = bytesOf(channelScene([worstKey(Number.MAX_SAFE_INTEGER, LONGEST), worstKey(Number.MAX_SAFE_INTEGER - 1, 2 * LONGEST)]));
    // FREE is written; ALIGNED is three letters longer and takes the same numbers.
    const keyBytes = two - one + 'ALIGNED'.length - 'FREE'.length;
    expect(keyBytes).toBeLessThanOrEqual(WORST_KEY_BYTES);
    // A path's point counts as a key: the worst, every number at its longest, takes no more.
    const pointBytes = bytesOf(pathScene([worstPoint(), worstPoint(), worstPoint()], true)) - bytesOf(pathScene([worstPoint(), worstPoint()], true));
    expect(pointBytes).toBeGreaterThan(250);
    expect(pointBytes).toBeLessThanOrEqual(WORST_KEY_BYTES);

    // The worst object: of the kind that writes most, with a target where it may have one and a parent with a parent
    // inverse of the longest numbers, a path it follows where it may follow one (the longest id, offset and axis),
    // the longest name of characters that escape to six bytes, the longest numbers within each property's bounds,
    // and every channel with cycles. A Path's points are counted as keys, above; its two here count with it.
    const cycles = { before: 'REPEAT_OFFSET', after: 'REPEAT_OFFSET', beforeCount: Number.MAX_SAFE_INTEGER, afterCount: Number.MAX_SAFE_INTEGER } as const;
    const v = { x: LONGEST, y: LONGEST, z: LONGEST };
    const scene = new Scene();
    // The file around the objects: the declaration, the root, the time at its longest, the closing tags.
    scene.setTime({ frameStart: LONGEST, frameEnd: -LONGEST, framesPerSecond: -LONGEST });
    scene.setFrameCurrent(LONGEST);
    const around = bytesOf(scene);
    scene.insertObject(new SceneObject(Number.MAX_SAFE_INTEGER - 1, 'Locator'));
    scene.insertObject(new SceneObject(Number.MAX_SAFE_INTEGER - 2, 'Path'));
    const follow: FollowPath = { path: Number.MAX_SAFE_INTEGER - 2, offset: LONGEST, orient: true, forward: '-X', up: 'Y' };
    const empty = bytesOf(scene);
    let objectBytes = 0;
    for (const type of OBJECT_TYPES) {
      let longest: Partial<ObjectProperties> = {};
      for (const name of PROPERTY_NAMES) {
        const property = PROPERTIES[name];
        const value = [LONGEST, -LONGEST, property.max - 1 / 3].find((x) => x >= property.min && x <= property.max)!;
        longest = { ...longest, ...property.write(property.components.map(() => value)) };
      }
      const object = new SceneObject(
        Number.MAX_SAFE_INTEGER,
        type,
        { ...longest, name: '"'.repeat(MAX_NAME_LENGTH), color: { r: -LONGEST, g: -LONGEST, b: -LONGEST }, target: kind(type).aims ? Number.MAX_SAFE_INTEGER - 1 : null, pivot: v, rotationMode: 'QUATERNION',
          parent: Number.MAX_SAFE_INTEGER - 1, parentInverse: Array.from({ length: 16 }, (_, i) => (i % 4 === 3 ? (i === 15 ? 1 : 0) : LONGEST)),
          follow: kind(type).follows ? follow : null, spline: kind(type).isPath ? new PathSpline([worstPoint(), worstPoint()], true) : null },
        kindChannels(type).map((slot) => createChannel(slot.type, [], 'CONSTANT', cycles)),
      );
      scene.insertObject(object);
      objectBytes = Math.max(objectBytes, bytesOf(scene) - empty);
      scene.removeObject(object.id);
    }
    expect(objectBytes).toBeLessThanOrEqual(WORST_OBJECT_BYTES);
    expect(around + DEFAULT_MAX_KEYS * WORST_KEY_BYTES + DEFAULT_MAX_OBJECTS * WORST_OBJECT_BYTES).toBeLessThanOrEqual(DEFAULT_MAX_BYTES);
  });

  it('no key or object of random, extreme content takes more than the worst case', () => {
    const number = fc.oneof(fc.double({ min: -MAX_VALUE, max: MAX_VALUE, noNaN: true }), fc.constant(LONGEST));
    const key = fc.record({
      id: fc.integer({ min: 10, max: Number.MAX_SAFE_INTEGER }),
      frame: fc.double({ min: -MAX_FRAME, max: MAX_FRAME, noNaN: true }),
      value: number,
      handle: fc.constantFrom(...HANDLE_TYPES),
      interpolation: fc.constantFrom(...INTERPOLATIONS),
      easing: fc.constantFrom(...EASINGS),
      back: number,
      amplitude: fc.double({ min: 0, max: MAX_VALUE, noNaN: true }),
      period: fc.oneof(fc.constant(0), fc.double({ min: MIN_SPAN, max: MAX_VALUE, noNaN: true })),
      t: fc.tuple(number, number, number, number),
    });
    const name = fc.string({ unit: fc.constantFrom('"', '&', '<', '>', 'a', 'é', '✓', '😀', '\t', '\n'), maxLength: MAX_NAME_LENGTH / 2 });
    fc.assert(
      fc.property(
        key,
        name,
        fc.constantFrom(...OBJECT_TYPES.filter((t) => !kind(t).aims)),
        fc.constantFrom(...ROTATION_MODES),
        fc.constantFrom(...EXTRAPOLATIONS),
        fc.constantFrom(...CYCLE_MODES),
        (k, objectName, type, rotationMode, extrapolation, mode) => {
          const made = createKeyframe(k.id, k.frame, k.value, {
            ...k,
            inTangent: { x: -Math.abs(k.t[0]), y: k.t[1] },
            outTangent: { x: Math.abs(k.t[2]), y: k.t[3] },
          });
          let withKey: Scene;
          try {
            withKey = channelScene([made]);
          } catch (error) {
            // An ALIGNED pair longer than the bound once aligned: refused, so never written.
            if (error instanceof ChannelError) return;
            throw error;
          }
          expect(bytesOf(withKey) - bytesOf(channelScene([]))).toBeLessThanOrEqual(WORST_KEY_BYTES);
          const v = { x: k.value, y: k.back, z: k.t[0] };
          const object = new SceneObject(Number.MAX_SAFE_INTEGER, type, { name: objectName, rotationMode, translation: v, rotation: v, scale: v, pivot: v }, kindChannels(type).map((slot) => createChannel(slot.type, [], extrapolation, { before: mode, after: mode, beforeCount: 3, afterCount: 0 })));
          const scene = new Scene();
          const empty = bytesOf(scene);
          scene.insertObject(object);
          expect(bytesOf(scene) - empty).toBeLessThanOrEqual(WORST_OBJECT_BYTES);
        },
      ),
      { numRuns: 2000 },
    );
  });

  it('the large-file scene (every handle type in turn, values of three decimals): what a key takes as written', () => {
    const scene = largeScene(20, 100);
    const perKey = bytesOf(scene) / (20 * SEED_CHANNEL_TYPES.length * 100);
    // Every handle type in turn, so two of five keys carry their tangents.
    expect(perKey).toBeLessThan(150);
    expect(writeScene(readScene(writeScene(scene)))).toBe(writeScene(scene));
  });
});
