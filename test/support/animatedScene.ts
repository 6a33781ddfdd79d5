import fc from 'fast-check';
import { createChannel } from '../../src/core/Channel.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import { kindChannels } from '../../src/core/kinds.js';
import { SEED_CHANNEL_TYPES } from '../../src/core/properties.js';
import { CYCLE_MODES, HANDLE_TYPES, INTERPOLATIONS, type Interpolation, ROTATION_ORDERS, type ObjectType } from '../../src/core/types.js';

/**
 * Random scenes as animators make them, for checks that compare motion (exports, players): every object type,
 * rotation order, handle type and interpolation, pivots, cameras aimed at locators and negative frames, with keys
 * at least four frames apart and values of a size that moves across a screen. Some Bezier handles sit at exactly
 * a third of their segments, which is what glTF's CUBICSPLINE writes exactly.
 */
const keySpec = (interpolations: readonly Interpolation[]) => fc.record({
  gap: fc.integer({ min: 4, max: 16 }),
  value: fc.double({ min: -4, max: 4, noNaN: true }),
  handle: fc.constantFrom(...HANDLE_TYPES, 'THIRDS' as const),
  interpolation: fc.oneof(fc.constantFrom('BEZIER', 'BEZIER', 'LINEAR', 'CONSTANT' as const), fc.constantFrom(...interpolations)),
  inY: fc.double({ min: -2, max: 2, noNaN: true }),
  outY: fc.double({ min: -2, max: 2, noNaN: true }),
  reach: fc.double({ min: 0.2, max: 0.6, noNaN: true }),
});

const channelSpec = (interpolations: readonly Interpolation[]) => fc.record({
  channel: fc.integer({ min: 0, max: 8 }),
  extrapolation: fc.constantFrom('CONSTANT', 'LINEAR' as const),
  firstFrame: fc.integer({ min: -20, max: 10 }),
  // Now and then every key of a channel alike: the curves glTF writes from the keys (STEP, LINEAR, CUBICSPLINE).
  style: fc.constantFrom('mixed', 'mixed', 'mixed', 'thirds', 'CONSTANT', 'LINEAR' as const),
  keys: fc.array(keySpec(interpolations), { minLength: 1, maxLength: 5 }),
});

const small = (min: number, max: number) => fc.double({ min, max, noNaN: true });
const objectSpec = (interpolations: readonly Interpolation[]) => fc.record({
  type: fc.constantFrom<ObjectType>('Cube', 'Sphere', 'Teapot', 'Plane', 'Locator'),
  rotationMode: fc.constantFrom(...ROTATION_ORDERS),
  pivot: fc.oneof(fc.constant({ x: 0, y: 0, z: 0 }), fc.record({ x: small(-1, 1), y: small(-1, 1), z: small(-1, 1) })),
  translation: fc.record({ x: small(-3, 3), y: small(-3, 3), z: small(-3, 3) }),
  rotation: fc.record({ x: small(-180, 180), y: small(-180, 180), z: small(-180, 180) }),
  scale: fc.record({ x: small(0.3, 2), y: small(0.3, 2), z: small(0.3, 2) }),
  visible: fc.boolean(),
  channels: fc.array(channelSpec(interpolations), { maxLength: 5 }),
});

/** Scenes whose segments take the given interpolations (besides BEZIER, LINEAR and CONSTANT); all by default. */
export const animatedScene = (interpolations: readonly Interpolation[] = INTERPOLATIONS) => fc
  .record({
    frameStart: fc.integer({ min: -12, max: 4 }),
    length: fc.integer({ min: 8, max: 48 }),
    fps: fc.constantFrom(24, 25, 30),
    objects: fc.array(objectSpec(interpolations), { minLength: 1, maxLength: 5 }),
    cameras: fc.integer({ min: 0, max: 2 }),
  })
  .map((spec) => {
    const scene = new Scene();
    scene.setTime({ frameStart: spec.frameStart, frameEnd: spec.frameStart + spec.length, framesPerSecond: spec.fps });
    const locators: number[] = [];
    spec.objects.forEach((o, n) => {
      const object = new SceneObject(scene.allocateId(), o.type, { ...o, name: n % 2 ? o.type : `${o.type}.001` });
      for (const c of o.channels) {
        // Rotations of ±90° at most per key and scales that stay positive: a picture, not a blur.
        const slots = kindChannels(o.type);
        const seeds = slots.filter((s) => SEED_CHANNEL_TYPES.includes(s.type));
        const { index, type, property: { name: property } } = seeds[c.channel % seeds.length]!;
        const size = property === 'translation' ? 1 : property === 'rotation' ? 20 : 0.15;
        const base = property === 'scale' ? 1 : 0;
        const frames: number[] = [];
        c.keys.reduce((f, k) => (frames.push(f), f + k.gap), c.firstFrame);
        const keys = c.keys.map((k, i) => {
          const before = i > 0 ? frames[i]! - frames[i - 1]! : k.gap;
          const after = i < frames.length - 1 ? frames[i + 1]! - frames[i]! : k.gap;
          const thirds = c.style === 'thirds' || (c.style === 'mixed' && k.handle === 'THIRDS');
          return createKeyframe(scene.allocateId(), frames[i]!, base + k.value * size, {
            handle: thirds || k.handle === 'THIRDS' ? 'FREE' : k.handle,
            interpolation: c.style === 'mixed' ? k.interpolation : c.style === 'thirds' ? 'BEZIER' : c.style,
            inTangent: { x: thirds ? -before / 3 : -before * k.reach, y: k.inY * size },
            outTangent: { x: thirds ? after / 3 : after * k.reach, y: k.outY * size },
          });
        });
        object.channels[index] = createChannel(type, keys, c.extrapolation);
      }
      scene.insertObject(object);
      if (o.type === 'Locator') locators.push(object.id);
    });
    for (let i = 0; i < spec.cameras; i++) {
      const target = locators[i % Math.max(1, locators.length)] ?? null;
      // The first camera dollies along X, so that its aim changes even when its target stands still.
      const dolly = i === 0 ? [createChannel('TRANSLATE_X', [0, 20].map((f, k) => createKeyframe(scene.allocateId(), f, 10 - 4 * k)), 'CONSTANT')] : [];
      scene.insertObject(new SceneObject(scene.allocateId(), 'Camera', { target, translation: { x: 10 + i, y: 3, z: 12 } }, dolly));
    }
    return scene;
  });

/** Cycles of every mode on either side, without end or counted up to two. */
export const anyCycles = fc.record({
  before: fc.constantFrom(...CYCLE_MODES),
  after: fc.constantFrom(...CYCLE_MODES),
  beforeCount: fc.integer({ min: 0, max: 2 }),
  afterCount: fc.integer({ min: 0, max: 2 }),
});

/**
 * What takes a sampler to its limits, added to a scene's curves: cycles of every mode (REPEAT's jumps at the
 * boundaries, REPEAT_OFFSET's steps where counted cycles end), a Bezier handle standing nearly vertical, and an
 * object spinning faster than half a turn a frame (a wheel's linear extrapolation).
 */
const extremeSpec = fc.record({
  object: fc.nat(),
  kind: fc.constantFrom('cycles', 'cycles', 'steep', 'spin' as const),
  cycles: anyCycles,
  // Degrees a frame of the spin, about the object's first rotation axis.
  speed: fc.double({ min: 190, max: 400, noNaN: true }).chain((s) => fc.constantFrom(s, -s)),
  steepness: fc.double({ min: 20, max: 200, noNaN: true }),
});

/** animatedScene with extremes (extremeSpec) added to its curves. */
export const extremeScene = (interpolations: readonly Interpolation[] = INTERPOLATIONS) => fc
  .tuple(animatedScene(interpolations), fc.array(extremeSpec, { minLength: 1, maxLength: 4 }))
  .map(([scene, extremes]) => {
    const objects = scene.objects.filter((o) => o.type !== 'Camera');
    for (const extreme of extremes) {
      const object = scene.requireObject(objects[extreme.object % objects.length]!.id);
      const keyed = object.channels.map((c, i) => [c, i] as const).filter(([c]) => c.keyCount > 1);
      if (extreme.kind === 'spin') {
        const slots = kindChannels(object.type);
        const index = slots.findIndex((s) => s.property.name === 'rotation');
        if (index < 0) continue;
        const keys = [0, 1].map((f) => createKeyframe(scene.allocateId(), f, f * extreme.speed, { interpolation: 'LINEAR' }));
        scene.setChannel(object.id, createChannel(slots[index]!.type, keys, 'LINEAR'));
        continue;
      }
      if (keyed.length === 0) continue;
      const [channel] = keyed[extreme.object % keyed.length]!;
      const keys = channel.keys.map((k, i) =>
        extreme.kind === 'steep' && i === 0
          ? { ...k, handle: 'FREE' as const, interpolation: 'BEZIER' as const, outTangent: { x: 0.02, y: 0.02 * extreme.steepness } }
          : k,
      );
      const cycles = extreme.kind === 'cycles' ? extreme.cycles : channel.cycles;
      scene.setChannel(object.id, createChannel(channel.type, keys, channel.extrapolation, cycles));
    }
    return scene;
  });
