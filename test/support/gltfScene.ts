import { createChannel } from '../../src/core/Channel.js';
import { Color, Matrix4, SRGBColorSpace } from 'three';
import { Evaluator } from '../../src/core/Evaluator.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import { type ObjectType, kindChannels, propertyOffset } from '../../src/core/kinds.js';
import { type ChannelType, PROPERTIES, type PropertyName, clampToProperty } from '../../src/core/properties.js';
import { Scene } from '../../src/core/Scene.js';
import { type ObjectProperties, SceneObject } from '../../src/core/SceneObject.js';
import type { Interpolation } from '../../src/core/types.js';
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
  const index = new Map(objects.map((o, i) => [o.id, i]));
  return {
    at(frame: number) {
      evaluator.evaluate(frame, values);
      worldMatrices(objects, values, evaluator.objectOffsets, matrices);
      return {
        world: (o: SceneObject) => new Matrix4().fromArray(matrices, index.get(o.id)! * 16),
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
