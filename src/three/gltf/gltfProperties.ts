import { linearFromSrgb } from '../../core/colour.js';
import { verticalFov } from '../../core/lens.js';
import type { PropertyName } from '../../core/properties.js';
import { DEGREES } from '../rotation.js';

/** An object's value of a property's component in one evaluation (clamped to the property's bounds). */
export type PropertyValue = (property: PropertyName, component?: number) => number;

/**
 * A number or vector of a glTF material, camera or light that follows an object's properties: written at the first
 * frame into the document, and when the properties are animated sampled through KHR_animation_pointer.
 */
export interface GltfProperty {
  /** Its JSON pointer within the material, camera or light: "/pbrMetallicRoughness/baseColorFactor". */
  readonly path: string;
  /** Numbers in its value. */
  readonly width: number;
  /** The object's properties it follows. */
  readonly properties: readonly PropertyName[];
  compute(value: PropertyValue, out: Float64Array): void;
}


function scalar(path: string, properties: readonly PropertyName[], of: (value: PropertyValue) => number): GltfProperty {
  return {
    path, width: 1, properties,
    compute: (value, out) => {
      out[0] = of(value);
    },
  };
}

const linearColour = (value: PropertyValue, out: Float64Array) => {
  for (let c = 0; c < 3; c++) out[c] = linearFromSrgb(value('color', c));
};

/** A mesh's material's base colour, opaque. */
export const BASE_COLOR: GltfProperty = {
  path: '/pbrMetallicRoughness/baseColorFactor', width: 4, properties: ['color'],
  compute: (value, out) => {
    linearColour(value, out);
    out[3] = 1;
  },
};

export const MATERIAL_PROPERTIES: readonly GltfProperty[] = [BASE_COLOR];

/** A camera's lens: the vertical field of view of a picture `aspectRatio` wide per unit of height, and its clipping. */
export function cameraProperties(aspectRatio: number): readonly GltfProperty[] {
  return [
    scalar('/perspective/yfov', ['lens'], (value) => verticalFov(value('lens'), aspectRatio) * DEGREES),
    scalar('/perspective/znear', ['clipStart'], (value) => value('clipStart')),
    scalar('/perspective/zfar', ['clipEnd'], (value) => value('clipEnd')),
  ];
}

/** glTF asks for an inner cone narrower than the outer one: a spot without blend keeps this share of a fade. */
const LEAST_BLEND = 1e-4;

/** Half the spot's cone in radians: glTF's outer cone angle. */
const outerCone = (value: PropertyValue) => (value('spotSize') / 2) * DEGREES;

/** A light's colour and intensity, and a spot's cones: Blender's spot blend fades over that share of the cone. */
export function lightProperties(type: 'point' | 'spot' | 'directional'): readonly GltfProperty[] {
  const common: GltfProperty[] = [
    { path: '/color', width: 3, properties: ['color'], compute: linearColour },
    scalar('/intensity', ['intensity'], (value) => value('intensity')),
  ];
  if (type !== 'spot') return common;
  return [
    ...common,
    scalar('/spot/outerConeAngle', ['spotSize'], outerCone),
    scalar('/spot/innerConeAngle', ['spotSize', 'spotBlend'], (value) => outerCone(value) * (1 - Math.max(value('spotBlend'), LEAST_BLEND))),
  ];
}

/** Sets `value` (a number, or an array for more than one) at `path` in a JSON object, making the objects on the way. */
export function writeAt(json: Record<string, unknown>, path: string, value: number | number[]): void {
  const keys = path.split('/').slice(1);
  let at = json;
  for (const key of keys.slice(0, -1)) at = (at[key] ??= {}) as Record<string, unknown>;
  at[keys[keys.length - 1]!] = value;
}
