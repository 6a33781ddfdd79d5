import fc from 'fast-check';
import { createChannel } from '../../src/core/Channel.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import { DEFAULT_AMPLITUDE, DEFAULT_BACK, DEFAULT_PERIOD } from '../../src/core/easing.js';
import { MAX_VALUE, MIN_SPAN } from '../../src/core/limits.js';
import { kind, kindChannels } from '../../src/core/kinds.js';
import {
  CYCLE_MODES,
  EASINGS,
  EXTRAPOLATIONS,
  HANDLE_TYPES,
  INTERPOLATIONS,
  ROTATION_MODES,
  OBJECT_TYPES,
  type ObjectType,
} from '../../src/core/types.js';

/** Any value the model allows, including the awkward ones (-0, subnormals, ±1e15), to prove numbers survive exactly. */
const anyValue = fc.double({ min: -MAX_VALUE, max: MAX_VALUE, noNaN: true });
const vec3 = fc.record({ x: anyValue, y: anyValue, z: anyValue });
const unit = fc.double({ min: 0, max: 1, noNaN: true });

/** Key values span animation's range and beyond, from tiny to a billion; static properties take any value. */
const keyValue = fc.oneof(fc.double({ min: -1e9, max: 1e9, noNaN: true }), fc.double({ min: -1e-6, max: 1e-6, noNaN: true }));

const keySpec = fc.record({
  frame: fc.oneof(fc.integer({ min: -500, max: 500 }), fc.double({ min: -1e6, max: 1e6, noNaN: true })),
  value: keyValue,
  handle: fc.constantFrom(...HANDLE_TYPES),
  interpolation: fc.constantFrom(...INTERPOLATIONS),
  easing: fc.constantFrom(...EASINGS),
  // Mostly the defaults, which the file leaves out; now and then any value, 0 included.
  back: fc.oneof(fc.constant(DEFAULT_BACK), fc.double({ min: -10, max: 10, noNaN: true })),
  amplitude: fc.oneof(fc.constant(DEFAULT_AMPLITUDE), fc.double({ min: 0, max: 10, noNaN: true })),
  // A period shorter than MIN_SPAN is refused (its sine could overflow); those drawn become 0, the default.
  period: fc.oneof(fc.constant(DEFAULT_PERIOD), fc.double({ min: 0, max: 10, noNaN: true }).map((p) => (p < MIN_SPAN ? 0 : p))),
  inX: fc.double({ min: -100, max: 0, noNaN: true }),
  inY: fc.double({ min: -100, max: 100, noNaN: true }),
  outX: fc.double({ min: 0, max: 100, noNaN: true }),
  outY: fc.double({ min: -100, max: 100, noNaN: true }),
});

const objectSpec = fc.record({
  // Cameras are added apart, to aim at the locators.
  type: fc.constantFrom<ObjectType>(...OBJECT_TYPES.filter((t) => !kind(t).aims)),
  // Control characters other than tab and newlines cannot be written in XML, and the model refuses them in names.
  // eslint-disable-next-line no-control-regex
  name: fc.string({ unit: 'grapheme', maxLength: 12 }).map((s) => s.replace(/[\u0000-\u0008\u000b\u000c\u000e-\u001f\ufffe\uffff]/g, '')),
  color: fc.record({ r: unit, g: unit, b: unit }),
  visible: fc.boolean(),
  rotationMode: fc.constantFrom(...ROTATION_MODES),
  intensity: fc.double({ min: 0, max: 1000, noNaN: true }),
  pivot: vec3,
  translation: vec3,
  rotation: vec3,
  scale: vec3,
  channels: fc.array(
    fc.record({
      // An index into the kind's channels, modulo their count.
      channel: fc.nat({ max: 1000 }),
      extrapolation: fc.constantFrom(...EXTRAPOLATIONS),
      cycles: fc.option(
        fc.record({
          before: fc.constantFrom(...CYCLE_MODES),
          after: fc.constantFrom(...CYCLE_MODES),
          beforeCount: fc.integer({ min: 0, max: 3 }),
          afterCount: fc.integer({ min: 0, max: 3 }),
        }),
      ),
      keys: fc.uniqueArray(keySpec, { maxLength: 6, selector: (k) => k.frame, comparator: 'SameValueZero' }),
    }),
    { maxLength: 4 },
  ),
});

/** Random scenes: objects of every type (cameras aim at locators), keys with every handle and interpolation. */
export const randomScene = fc
  .record({
    frameStart: fc.integer({ min: -100, max: 100 }),
    length: fc.integer({ min: 0, max: 500 }),
    fps: fc.constantFrom(24, 25, 30, 60, 23.976),
    objects: fc.array(objectSpec, { maxLength: 5 }),
    cameras: fc.integer({ min: 0, max: 2 }),
  })
  .map((spec) => {
    const scene = new Scene();
    scene.setTime({ frameStart: spec.frameStart, frameEnd: spec.frameStart + spec.length, framesPerSecond: spec.fps });
    const locators: number[] = [];
    for (const o of spec.objects) {
      const id = scene.allocateId();
      const object = new SceneObject(id, o.type, o);
      for (const c of o.channels) {
        const slots = kindChannels(o.type);
        const slot = slots[c.channel % slots.length]!;
        const type = slot.type;
        const keys = c.keys.map((k) =>
          createKeyframe(scene.allocateId(), k.frame, k.value, {
            handle: k.handle,
            interpolation: k.interpolation,
            easing: k.easing,
            back: k.back,
            amplitude: k.amplitude,
            period: k.period,
            inTangent: { x: k.inX, y: k.inY },
            outTangent: { x: k.outX, y: k.outY },
          }),
        );
        // Keys closer together than MIN_SPAN cannot repeat: such a channel gets no cycles.
        const frames = keys.map((k) => k.frame);
        const cycles = keys.length > 1 && Math.max(...frames) - Math.min(...frames) < MIN_SPAN ? null : c.cycles;
        object.channels[slot.index] = createChannel(type, keys, c.extrapolation, cycles);
      }
      scene.insertObject(object);
      if (kind(o.type).canBeTarget) locators.push(id);
    }
    for (let i = 0; i < spec.cameras; i++) {
      const target = locators[i % Math.max(1, locators.length)] ?? null;
      scene.insertObject(new SceneObject(scene.allocateId(), 'Camera', { target, lens: 18 + 20 * i }));
    }
    return scene;
  });
