import { createChannel } from '../../src/core/Channel.js';
import { Color, Matrix4, SRGBColorSpace } from 'three';
import { Evaluator } from '../../src/core/Evaluator.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import { type ObjectType, kindChannels, propertyOffset } from '../../src/core/kinds.js';
import { type ChannelType, PROPERTIES, type PropertyName, clampToProperty } from '../../src/core/properties.js';
import { Scene } from '../../src/core/Scene.js';
import { type ObjectProperties, SceneObject } from '../../src/core/SceneObject.js';
import type { Interpolation } from '../../src/core/types.js';
import { nodeRotation, nodeScale, nodeTranslation } from '../../src/three/gltf/nodePose.js';
import { worldMatrices } from '../../src/core/worldPose.js';

type Keys = readonly (readonly [frame: number, value: number, interpolation?: Interpolation])[];

/** Adds an object of `type` with keys on the channels named, each key's segment BEZIER unless it says otherwise. */
export function addObject(scene: Scene, type: ObjectType, properties: Partial<ObjectProperties>, keyed: Partial<Record<ChannelType, Keys>> = {}): SceneObject {
  const channels = kindChannels(type).map((slot) => {
    const keys = keyed[slot.type];
    if (!keys) return null;
    return createChannel(slot.type, keys.map(([frame, value, interpolation]) => createKeyframe(scene.allocateId(), frame, value, { interpolation: interpolation ?? 'BEZIER' })), 'CONSTANT');
  });
  const object = new SceneObject(scene.allocateId(), type, properties, channels);
  scene.insertObject(object);
  return object;
}

/**
 * A scene of every kind glTF writes besides plain transforms: a cube turning by its quaternion (mirrored on the way,
 * with a pivot) whose colour changes and jumps, an eased sphere colour, point, spot and sun lights with animated
 * colours, intensities and cones, a camera zooming while it follows a locator, and a still camera turned by a
 * quaternion about a pivot.
 */
export function lightsAndLensScene(): Scene {
  const scene = new Scene();
  scene.setTime({ frameStart: 1, frameEnd: 48, framesPerSecond: 24 });
  addObject(scene, 'Cube', { name: 'Box', rotationMode: 'QUATERNION', pivot: { x: 0.5, y: 0, z: -0.25 } }, {
    TRANSLATE_X: [[1, -1], [48, 2]],
    QUATERNION_W: [[1, 1], [24, 0.6], [48, 0.2]],
    QUATERNION_X: [[1, 0], [48, 0.8]],
    QUATERNION_Z: [[12, 0.1], [36, -0.5]],
    SCALE_X: [[1, 1], [24, -0.5], [48, 1.5]],
    COLOR_R: [[1, 0.2], [48, 1]],
    COLOR_G: [[1, 0.9, 'CONSTANT'], [24, 0.05], [48, 0.5]],
  });
  addObject(scene, 'Sphere', { name: 'Ball', rotationMode: 'ZXY', translation: { x: 0, y: 1, z: 0 } }, {
    ROTATE_X: [[1, 0], [48, 120]],
    ROTATE_Z: [[1, 30], [30, -60]],
    COLOR_B: [[1, 0.1, 'BOUNCE'], [40, 0.9]],
  });
  addObject(scene, 'PointLight', { name: 'Bulb', translation: { x: 2, y: 3, z: 1 } }, {
    INTENSITY: [[1, 100], [48, 400]],
    COLOR_R: [[1, 1], [48, 0.3]],
    COLOR_G: [[10, 0.5], [30, 1]],
  });
  addObject(scene, 'SpotLight', { name: 'Spot', rotationMode: 'QUATERNION', translation: { x: -2, y: 4, z: 0 }, pivot: { x: 0, y: 0.2, z: 0 }, quaternion: { w: 0.8, x: -0.6, y: 0, z: 0 } }, {
    QUATERNION_Y: [[1, 0], [48, 0.5]],
    SPOT_SIZE: [[1, 30], [48, 90]],
    SPOT_BLEND: [[1, 0], [48, 0.5]],
  });
  addObject(scene, 'SunLight', { name: 'Sun', rotation: { x: -45, y: 30, z: 0 }, color: { r: 1, g: 0.9, b: 0.7 } }, {
    INTENSITY: [[1, 2, 'CONSTANT'], [20, 5]],
  });
  const target = addObject(scene, 'Locator', { name: 'Target' }, { TRANSLATE_X: [[1, -2], [48, 2]] });
  addObject(scene, 'Camera', { name: 'Shot', target: target.id, translation: { x: 6, y: 3, z: 10 }, clipStart: 0.1, clipEnd: 500 }, {
    TRANSLATE_Y: [[1, 3], [48, 1]],
    LENS: [[1, 35], [48, 85]],
  });
  addObject(scene, 'Camera', { name: 'Side', rotationMode: 'QUATERNION', quaternion: { w: 0.92, x: 0, y: 0.38, z: 0 }, pivot: { x: 0.1, y: 0, z: 0 }, lens: 24, translation: { x: 8, y: 1, z: 0 } });
  return scene;
}

/** The editor's values of a frame: every channel (clamped as the views clamp them) and every world matrix. */
export function editorFrames(scene: Scene) {
  const evaluator = new Evaluator(scene);
  const objects = evaluator.objectIds.map((id) => scene.requireObject(id));
  const values = new Float64Array(evaluator.outputLength);
  const matrices = new Float64Array(objects.length * 16);
  const locals = new Float64Array(objects.length * 16);
  const index = new Map(objects.map((o, i) => [o.id, i]));
  return {
    at(frame: number) {
      evaluator.evaluate(frame, values);
      worldMatrices(objects, values, evaluator.objectOffsets, matrices, locals);
      return {
        world: (o: SceneObject) => new Matrix4().fromArray(matrices, index.get(o.id)! * 16),
        /** The object's node's translation, rotation (x, y, z, w) and scale: its own matrix split (nodePose.ts). */
        node: (o: SceneObject) => {
          const m = index.get(o.id)! * 16;
          const at = propertyOffset(o.type, 'scale');
          const signs = [0, 1, 2].map((k) => (at !== undefined && values[evaluator.offsetOf(o.id) + at + k]! < 0 ? -1 : 1));
          const [translation, rotation, scale] = [[0, 0, 0], [0, 0, 0, 0], [0, 0, 0]];
          nodeTranslation(locals, m, o.localPivot, translation, 0);
          nodeRotation(locals, m, signs, rotation, 0);
          nodeScale(locals, m, signs, scale, 0);
          return [translation, rotation, scale] as const;
        },
        value: (o: SceneObject, property: PropertyName, component = 0) =>
          clampToProperty(PROPERTIES[property], values[evaluator.offsetOf(o.id) + propertyOffset(o.type, property)! + component]!),
      };
    },
    dispose: () => evaluator.dispose(),
  };
}


/** An object's colour at a frame in linear RGB, as three.js converts an sRGB colour. */
export function linearColour(frame: ReturnType<ReturnType<typeof editorFrames>['at']>, object: SceneObject): number[] {
  const c = new Color().setRGB(frame.value(object, 'color', 0), frame.value(object, 'color', 1), frame.value(object, 'color', 2), SRGBColorSpace);
  return [c.r, c.g, c.b];
}

/**
 * The largest difference of a node's translation, rotation and scale as an engine played them from the editor's
 * (`now.node`), relative beyond 1 as the export's tolerance is; a quaternion and its negation are one rotation.
 */
export function trsError(played: readonly (readonly number[])[], editor: readonly (readonly number[])[]): number {
  const sign = played[1]!.reduce((sum, q, k) => sum + q * editor[1]![k]!, 0) < 0 ? -1 : 1;
  let worst = 0;
  played.forEach((values, part) =>
    values.forEach((v, k) => {
      const truth = editor[part]![k]! * (part === 1 ? sign : 1);
      worst = Math.max(worst, Math.abs(v - truth) / Math.max(1, Math.abs(truth)));
    }),
  );
  return worst;
}

/**
 * What takes a glTF sampler to its limits, one of each: a wheel spinning 281° a frame (linear extrapolation), a
 * REPEAT cycle jumping back at every boundary beside REPEAT_OFFSET cycles that end after two, held steps beside a
 * BOUNCE, an ELASTIC segment, and a Bezier handle standing nearly vertical on a whole frame.
 */
export function samplerExtremes(): Scene {
  const scene = new Scene();
  scene.setTime({ frameStart: 0, frameEnd: 30, framesPerSecond: 24 });
  const key = (frame: number, value: number, interpolation: Interpolation = 'BEZIER', outTangent?: { x: number; y: number }) =>
    createKeyframe(scene.allocateId(), frame, value, { interpolation, ...(outTangent ? { handle: 'FREE' as const, outTangent } : {}) });
  const add = (name: string, type: ObjectType, channels: Partial<Record<ChannelType, ReturnType<typeof createChannel>>>) => {
    const object = new SceneObject(scene.allocateId(), type, { name }, kindChannels(type).map((slot) => channels[slot.type] ?? null));
    scene.insertObject(object);
    return object;
  };
  add('Wheel', 'Cube', { ROTATE_Z: createChannel('ROTATE_Z', [key(0, 0, 'LINEAR'), key(1, 281, 'LINEAR')], 'LINEAR') });
  add('Cycler', 'Cube', {
    TRANSLATE_X: createChannel('TRANSLATE_X', [key(0, 0), key(6, 2)], 'CONSTANT', { before: 'REPEAT', after: 'REPEAT', beforeCount: 0, afterCount: 0 }),
    TRANSLATE_Y: createChannel('TRANSLATE_Y', [key(0, 0), key(5, 1)], 'LINEAR', { before: 'NONE', after: 'REPEAT_OFFSET', beforeCount: 0, afterCount: 2 }),
  });
  add('Stepper', 'Sphere', {
    TRANSLATE_X: createChannel('TRANSLATE_X', [key(0, 0, 'CONSTANT'), key(7, 2, 'CONSTANT'), key(13, -1, 'CONSTANT')], 'CONSTANT'),
    TRANSLATE_Y: createChannel('TRANSLATE_Y', [key(2, 0, 'BOUNCE'), key(20, 3)], 'CONSTANT'),
  });
  add('Spring', 'Sphere', { TRANSLATE_Z: createChannel('TRANSLATE_Z', [key(3, 0, 'ELASTIC'), key(15, 2)], 'CONSTANT') });
  add('Steep', 'Cube', { SCALE_Y: createChannel('SCALE_Y', [key(4, 1, 'BEZIER', { x: 0.02, y: 2 }), key(12, 1.5)], 'CONSTANT') });
  return scene;
}
