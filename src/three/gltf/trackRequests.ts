import type { Channel } from '../../core/Channel.js';
import { kind, propertyIndices, propertyOffset } from '../../core/kinds.js';
import { PROPERTIES, type PropertyName, clampToProperty } from '../../core/properties.js';
import type { Scene } from '../../core/Scene.js';
import type { SceneObject } from '../../core/SceneObject.js';
import { type RotationOrder, isEuler } from '../../core/types.js';
import { withDependencies } from '../../core/worldPose.js';
import type { GltfProperty } from './gltfProperties.js';
import { eulerQuaternion, nodeRotation, nodeScale, nodeTranslation, normalisedQuaternion } from './nodePose.js';
import type { ChannelSource, NodePath, SampleRequest } from './sampledTracks.js';

/** The object an object looks at, when its kind aims and the target is in the scene (worldPose.ts aims at it then). */
export function aimTarget(scene: Scene, object: SceneObject): SceneObject | undefined {
  return kind(object.type).aims && object.target !== null ? scene.object(object.target) : undefined;
}

/** The path an object follows, when it follows one in the scene (worldPose.ts places it on the path then). */
export function followedPath(scene: Scene, object: SceneObject): SceneObject | undefined {
  return object.follow === null ? undefined : scene.object(object.follow.path);
}

/** What a constraint poses an object from besides its own transform: the target it aims at, the path it follows. */
function constraintTargets(scene: Scene, object: SceneObject): SceneObject[] {
  return [aimTarget(scene, object), followedPath(scene, object)].filter((o): o is SceneObject => o !== undefined);
}

/** The channels of a property of an object, or none when its kind lacks it. */
export function propertyChannels(object: SceneObject, property: PropertyName): Channel[] {
  return propertyIndices(object.type, property).map((c) => object.channels[c]!);
}

/** The channels of a property of an object with the object they belong to, as samplers evaluate them. */
export function propertySources(object: SceneObject, property: PropertyName): ChannelSource[] {
  return propertyIndices(object.type, property).map((index) => ({ object, index }));
}

/**
 * The channels an object's rotation follows: for an object a constraint poses (one that aims or follows a path),
 * the transforms of it, its target, its path and every parent above them (where they are decides the aim and the
 * place on the path), and its distance and bank; else the channels of its rotation mode (Euler angles or the
 * quaternion).
 */
export function rotationSources(scene: Scene, object: SceneObject): ChannelSource[] {
  const targets = constraintTargets(scene, object);
  if (targets.length === 0) return propertySources(object, isEuler(object.rotationMode) ? 'rotation' : 'quaternion');
  return posedSources(scene, object, targets);
}

/** The channels of everything a constrained object is posed from (rotationSources). */
function posedSources(scene: Scene, object: SceneObject, targets: readonly SceneObject[]): ChannelSource[] {
  const posedFrom = withDependencies([object, ...targets], (id) => scene.object(id));
  return posedFrom.flatMap((o) => POSED_FROM.flatMap((p) => propertySources(o, p)));
}

/** The properties that place an object in the world: its own transform, and its distance and bank on a path. */
const POSED_FROM: readonly PropertyName[] = ['translation', 'rotation', 'quaternion', 'scale', 'pathDistance', 'pathBank'];

export function isAnimated(channels: readonly (Channel | ChannelSource)[]): boolean {
  return channels.some((c) => ('keyCount' in c ? c : c.object.channels[c.index]!).keyCount > 0);
}

/**
 * The signs of an object's scale in one evaluation, for splitting its world matrix (nodePose.ts): its own scale's,
 * or all positive for a kind without scale.
 */
export function scaleSigns(object: SceneObject): (values: Float64Array, offset: number, out: Float64Array) => Float64Array {
  const at = propertyOffset(object.type, 'scale');
  if (at === undefined) return (_values, _offset, out) => out.fill(1);
  return (values, offset, out) => {
    for (let c = 0; c < 3; c++) out[c] = values[offset + at + c]! < 0 ? -1 : 1;
    return out;
  };
}

/**
 * A node's translation, rotation or scale, sampled. A node carries its object's own matrix in its parent's frame
 * (nodePose.ts), so it reads the object's values alone: its translation plus its pivot, its scale, the quaternion of
 * its rotation; only a constrained object's rotation and place come from the world pose, which turns it to its
 * target or places it on its path.
 */
export function nodeTrack(scene: Scene, object: SceneObject, node: number, path: NodePath): SampleRequest {
  const targets = constraintTargets(scene, object);
  const channels = path === 'rotation' || (path === 'translation' && targets.length > 0) ? rotationSources(scene, object) : propertySources(object, path);
  const request = { target: { node, path }, width: path === 'rotation' ? 4 : 3, channels };
  if (targets.length > 0) {
    return {
      ...request,
      objects: [object, ...targets],
      posed: true,
      reader: (layout) => {
        const m = layout.matrixOffset(object);
        const offset = layout.valueOffset(object);
        const signsOf = scaleSigns(object);
        const signs = new Float64Array(3);
        if (path === 'translation') return (_values, matrices, out) => nodeTranslation(matrices, m, object.localPivot, out, 0);
        const split = path === 'rotation' ? nodeRotation : nodeScale;
        return (values, matrices, out) => split(matrices, m, signsOf(values, offset, signs), out, 0);
      },
    };
  }
  if (path !== 'rotation') {
    const p = object.pivot;
    return { ...request, objects: [object], posed: false, copies: { object, indices: propertyIndices(object.type, path), add: path === 'translation' ? [p.x, p.y, p.z] : [0, 0, 0] } };
  }
  const euler = isEuler(object.rotationMode);
  const at = propertyOffset(object.type, euler ? 'rotation' : 'quaternion');
  const order = object.rotationMode as RotationOrder;
  return {
    ...request,
    objects: [object],
    posed: false,
    reader: (layout) => {
      const offset = layout.valueOffset(object);
      if (at === undefined) return (_values, _matrices, out) => out.set([0, 0, 0, 1]);
      return euler
        ? (values, _matrices, out) => eulerQuaternion(values, offset + at, order, out, 0)
        : (values, _matrices, out) => normalisedQuaternion(values, offset + at, out, 0);
    },
  };
}

/**
 * A property of a glTF material, camera or light that follows an object's channels, sampled and written through
 * KHR_animation_pointer at `pointer`.
 */
export function pointerTrack(object: SceneObject, pointer: string, property: GltfProperty): SampleRequest {
  return {
    target: { pointer },
    width: property.width,
    objects: [object],
    channels: property.properties.flatMap((p) => propertySources(object, p)),
    posed: false,
    reader: (layout) => {
      const value = propertyValues(object, layout.valueOffset(object));
      return (values, _matrices, out) => property.compute(value(values), out);
    },
  };
}

/**
 * How a property's value is read from one evaluation, clamped to its bounds as the views clamp a Bezier's overshoot.
 * `offset` is where the object's channels start in the evaluation.
 */
export function propertyValues(object: SceneObject, offset: number): (values: Float64Array) => (property: PropertyName, component?: number) => number {
  let current: Float64Array = new Float64Array(0);
  const value = (property: PropertyName, component = 0) => {
    const at = propertyOffset(object.type, property);
    if (at === undefined) throw new RangeError(`a ${object.type} has no ${property}`);
    return clampToProperty(PROPERTIES[property], current[offset + at + component]!);
  };
  return (values) => {
    current = values;
    return value;
  };
}
