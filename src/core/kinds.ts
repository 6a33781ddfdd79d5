import { PROPERTIES, type PropertyDefinition, type PropertyName, type ChannelType, channelName, channelLabel } from './properties.js';
import { srgbFromLinear } from './colour.js';
import type { Color } from './types.js';

function grey(c: number): Color {
  return { r: c, g: c, b: c };
}

/**
 * The kinds of objects, one record each: which properties it has (and so its channels, in this order), its default
 * colour and values, whether the Create menu offers it and how it is labelled, and what it can be to other objects.
 * How a kind is drawn and exported is its record in src/three (kindViews.ts). Records are keyed by kind, so a kind
 * without a record does not compile.
 */
export interface KindDefinition {
  /** As menus and the outliner say it. */
  readonly label: string;
  /** What the kind is, for the views' records and the Create menu's sections. */
  readonly role: 'shape' | 'camera' | 'locator' | 'light' | 'path';
  /** Its animatable properties, in channel order. */
  readonly properties: readonly PropertyName[];
  readonly color: Color;
  /** Values other than the properties' defaults, for objects made without them. */
  readonly defaults?: Partial<Record<PropertyName, readonly number[]>>;
  readonly creatable: boolean;
  /** Whether a camera may look at objects of this kind. */
  readonly canBeTarget: boolean;
  /** Whether objects of this kind may look at a target (a camera aims at its locator). */
  readonly aims: boolean;
  /**
   * Whether it turns and scales about its pivot, a point of its mesh (a shape). The other kinds stand at their
   * pivot: a camera's eye, a light and a locator's point are there, and turn about themselves.
   */
  readonly pivot: boolean;
  /** Whether it is a floor: made on the ground, and drawn just behind the grid lines that lie on it. */
  readonly floor?: boolean;
  /** Whether it is a path in space (it holds a spline) that other objects may follow (path/FollowPath.ts). */
  readonly isPath?: boolean;
  /** Whether it may follow a path: it has the distance and bank properties that place it on one. */
  readonly follows: boolean;
}

/** What places an object on a path it follows. */
const FOLLOW = ['pathDistance', 'pathBank'] as const;
const SHAPE = ['translation', 'rotation', 'quaternion', 'scale', ...FOLLOW, 'color'] as const;
/** Colours are sRGB (properties.ts); these are the greys of linear 0.8 and 0.5 that objects always had. */
const GREY: Color = grey(srgbFromLinear(0.8));
const DARK_GREY: Color = grey(srgbFromLinear(0.5));
const WHITE: Color = { r: 1, g: 1, b: 1 };

export const KINDS = {
  Cube: { label: 'Cube', role: 'shape', properties: SHAPE, color: GREY, creatable: true, canBeTarget: false, aims: false, pivot: true, follows: true },
  Sphere: { label: 'Sphere', role: 'shape', properties: SHAPE, color: GREY, creatable: true, canBeTarget: false, aims: false, pivot: true, follows: true },
  Teapot: { label: 'Teapot', role: 'shape', properties: SHAPE, color: GREY, creatable: true, canBeTarget: false, aims: false, pivot: true, follows: true },
  Plane: { label: 'Plane', role: 'shape', properties: SHAPE, color: DARK_GREY, creatable: true, canBeTarget: false, aims: false, pivot: true, floor: true, follows: true },
  // Light: a camera is drawn on the editor's dark background. Without a target it turns by its rotation.
  Camera: {
    label: 'Camera', role: 'camera', properties: ['translation', 'rotation', 'quaternion', ...FOLLOW, 'lens', 'clipStart', 'clipEnd'],
    color: GREY, creatable: true, canBeTarget: false, aims: true, pivot: false, follows: true,
  },
  Locator: {
    label: 'Locator', role: 'locator', properties: ['translation', ...FOLLOW], color: { r: 1, g: 1, b: 0 }, creatable: true, canBeTarget: true, aims: false,
    pivot: false, follows: true,
  },
  PointLight: {
    label: 'Point Light', role: 'light', properties: ['translation', ...FOLLOW, 'color', 'intensity'], color: WHITE,
    creatable: true, canBeTarget: false, aims: false, pivot: false, follows: true,
  },
  SpotLight: {
    label: 'Spot Light', role: 'light', properties: ['translation', 'rotation', 'quaternion', ...FOLLOW, 'color', 'intensity', 'spotSize', 'spotBlend'],
    color: WHITE, creatable: true, canBeTarget: false, aims: false, pivot: false, follows: true,
  },
  /** Shines along its −Z axis; intensity in lux. */
  SunLight: {
    label: 'Sun Light', role: 'light', properties: ['translation', 'rotation', 'quaternion', ...FOLLOW, 'color', 'intensity'], color: WHITE,
    defaults: { intensity: [2] }, creatable: true, canBeTarget: false, aims: false, pivot: false, follows: true,
  },
  /**
   * A 3D Bezier spline that objects follow (path/): drawn in the editor and left out of pictures, as Blender leaves
   * out curves without depth. Its transform and parent carry the spline, and the objects on it, along.
   */
  Path: {
    label: 'Path', role: 'path', properties: ['translation', 'rotation', 'quaternion', 'scale'], color: { r: 0.3, g: 0.85, b: 1 },
    creatable: true, canBeTarget: false, aims: false, pivot: false, isPath: true, follows: false,
  },
} as const satisfies Record<string, KindDefinition>;

export type ObjectType = keyof typeof KINDS;
export const OBJECT_TYPES = Object.keys(KINDS) as ObjectType[];

/** A kind's record. */
export function kind(type: ObjectType): KindDefinition {
  return KINDS[type];
}

/** One channel of a kind: where it sits in the object's channels, its property and component, its names. */
export interface ChannelSlot {
  readonly index: number;
  readonly type: ChannelType;
  readonly property: PropertyDefinition;
  readonly component: number;
  /** "Translate X", "Focal Length". */
  readonly label: string;
}

function layout(type: ObjectType): readonly ChannelSlot[] {
  const slots: ChannelSlot[] = [];
  for (const name of KINDS[type].properties) {
    const property = PROPERTIES[name];
    property.components.forEach((_, component) => {
      slots.push({ index: slots.length, type: channelName(property, component), property, component, label: channelLabel(property, component) });
    });
  }
  return slots;
}

const LAYOUTS = new Map<ObjectType, readonly ChannelSlot[]>(OBJECT_TYPES.map((t) => [t, layout(t)]));
const INDEX = new Map<ObjectType, ReadonlyMap<string, number>>(OBJECT_TYPES.map((t) => [t, new Map(LAYOUTS.get(t)!.map((s) => [s.type, s.index]))]));
/** Where each kind's properties start in its channels. */
const FIRST = new Map<ObjectType, ReadonlyMap<PropertyName, number>>(
  OBJECT_TYPES.map((t) => [t, new Map(LAYOUTS.get(t)!.filter((s) => s.component === 0).map((s) => [s.property.name, s.index]))]),
);

/** The channels of a kind, in the order an object holds them and the Evaluator writes them. */
export function kindChannels(type: ObjectType): readonly ChannelSlot[] {
  return LAYOUTS.get(type)!;
}

/** The index of channel `name` in a kind's channels, or undefined when the kind has no such channel. */
export function findChannel(type: ObjectType, name: string): number | undefined {
  return INDEX.get(type)!.get(name);
}

/** Where `property`'s first component sits in a kind's channels, or undefined when the kind lacks it. */
export function propertyOffset(type: ObjectType, property: PropertyName): number | undefined {
  return FIRST.get(type)!.get(property);
}

/** The indices of `property`'s channels in a kind's channels, in component order; none when the kind lacks it. */
export function propertyIndices(type: ObjectType, property: PropertyName): number[] {
  const first = propertyOffset(type, property);
  return first === undefined ? [] : PROPERTIES[property].components.map((_, component) => first + component);
}

export function hasProperty(type: ObjectType, property: PropertyName): boolean {
  return FIRST.get(type)!.has(property);
}

/** The default values of a property for a kind. */
export function kindDefault(type: ObjectType, property: PropertyName): readonly number[] {
  const own = (KINDS[type] as KindDefinition).defaults?.[property];
  if (own) return own;
  if (property === 'color') {
    const { r, g, b } = KINDS[type].color;
    return [r, g, b];
  }
  return PROPERTIES[property].defaults;
}

/** The kinds the Create menu offers, in its order. */
export const CREATABLE_TYPES: readonly ObjectType[] = OBJECT_TYPES.filter((t) => KINDS[t].creatable);
