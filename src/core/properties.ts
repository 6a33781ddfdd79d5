import { MAX_VALUE } from './limits.js';
import type { ObjectProperties } from './SceneObject.js';

/**
 * The animatable properties of objects, each stated once, as Blender's data paths and three.js's PropertyBinding
 * state them: how files and people name it, its components, where the panels group it, its default, bounds, step
 * and unit. A property's components are the channels of an object: channel names (TRANSLATE_X, COLOR_R, LENS), the
 * Evaluator's layout, the file's names, the panels' fields, the key editors' rows and the glTF targets all follow
 * from this list. Which objects have which properties is said by the kinds (kinds.ts).
 */
export interface PropertyDefinition {
  /** The property's name in code. */
  readonly name: PropertyName;
  /** As the panels show it: "Translate", "Focal Length". */
  readonly label: string;
  /** As a sentence names it: "the translation y lies beyond …". */
  readonly noun: string;
  /** The panel section and key-editor group it belongs to. */
  readonly group: PropertyGroup;
  /** The stem of its channels' names in files: TRANSLATE gives TRANSLATE_X; a one-component property's channel is the stem. */
  readonly file: string;
  /** Component names, one channel each, in channel order ('' for a one-component property). */
  readonly components: readonly string[];
  /** The value of each component of an object made without one (a kind may say otherwise, kinds.ts). */
  readonly defaults: readonly number[];
  /** The bounds of a static value; an animated value beyond them (a Bezier's overshoot) is clamped where it is used. */
  readonly min: number;
  readonly max: number;
  /** The step of its number fields (arrows, drag). */
  readonly step: number;
  /** Its unit as shown: '' for none. */
  readonly unit: string;
  readonly keyable: boolean;
  /** The static values of an object, in component order. */
  read(object: ObjectProperties): readonly number[];
  /** The properties that set the static values to `values`. */
  write(values: readonly number[]): Partial<ObjectProperties>;
}

export const PROPERTY_GROUPS = ['Transform', 'Path', 'Colour', 'Lens', 'Light'] as const;
export type PropertyGroup = (typeof PROPERTY_GROUPS)[number];

const XYZ = ['X', 'Y', 'Z'] as const;

const vector = (key: 'translation' | 'rotation' | 'scale') => ({
  read: (o: ObjectProperties) => [o[key].x, o[key].y, o[key].z],
  write: (v: readonly number[]) => ({ [key]: { x: v[0]!, y: v[1]!, z: v[2]! } }),
});

const scalar = (key: 'lens' | 'clipStart' | 'clipEnd' | 'intensity' | 'spotSize' | 'spotBlend' | 'pathDistance' | 'pathBank') => ({
  read: (o: ObjectProperties) => [o[key]],
  write: (v: readonly number[]) => ({ [key]: v[0]! }),
});

/** The registry, in the order panels and key editors show the properties and kinds lay out their channels. */
const DEFINITIONS = {
  translation: {
    label: 'Translate', noun: 'translation', group: 'Transform', file: 'TRANSLATE', components: XYZ, defaults: [0, 0, 0],
    min: -MAX_VALUE, max: MAX_VALUE, step: 0.1, unit: '', keyable: true, ...vector('translation'),
  },
  rotation: {
    label: 'Rotate', noun: 'rotation', group: 'Transform', file: 'ROTATE', components: XYZ, defaults: [0, 0, 0],
    min: -MAX_VALUE, max: MAX_VALUE, step: 1, unit: '°', keyable: true, ...vector('rotation'),
  },
  /** Blender's rotation_quaternion: W, X, Y, Z, each its own curve; normalised when the matrix is made. */
  quaternion: {
    label: 'Quaternion', noun: 'quaternion', group: 'Transform', file: 'QUATERNION', components: ['W', 'X', 'Y', 'Z'], defaults: [1, 0, 0, 0],
    min: -MAX_VALUE, max: MAX_VALUE, step: 0.01, unit: '', keyable: true,
    read: (o: ObjectProperties) => [o.quaternion.w, o.quaternion.x, o.quaternion.y, o.quaternion.z],
    write: (v: readonly number[]) => ({ quaternion: { w: v[0]!, x: v[1]!, y: v[2]!, z: v[3]! } }),
  },
  scale: {
    label: 'Scale', noun: 'scale', group: 'Transform', file: 'SCALE', components: XYZ, defaults: [1, 1, 1],
    min: -MAX_VALUE, max: MAX_VALUE, step: 0.05, unit: '', keyable: true, ...vector('scale'),
  },
  /**
   * How far along the path it follows an object is (path/FollowPath.ts), in the path's own units: the seed's
   * distance-time curve is this property's channel. An open path holds it to its ends; a closed one goes round.
   */
  pathDistance: {
    label: 'Distance', noun: 'distance along the path', group: 'Path', file: 'PATH_DISTANCE', components: [''], defaults: [0],
    min: -MAX_VALUE, max: MAX_VALUE, step: 0.1, unit: '', keyable: true, ...scalar('pathDistance'),
  },
  /** A turn about the path's tangent, in degrees, of an object that follows a path turned along it. */
  pathBank: {
    label: 'Bank', noun: 'bank', group: 'Path', file: 'PATH_BANK', components: [''], defaults: [0],
    min: -MAX_VALUE, max: MAX_VALUE, step: 1, unit: '°', keyable: true, ...scalar('pathBank'),
  },
  /** sRGB components from 0 to 1, as a colour picker shows them and the file stores them. */
  color: {
    label: 'Colour', noun: 'colour', group: 'Colour', file: 'COLOR', components: ['R', 'G', 'B'], defaults: [0.8, 0.8, 0.8],
    min: 0, max: 1, step: 0.01, unit: '', keyable: true,
    read: (o: ObjectProperties) => [o.color.r, o.color.g, o.color.b],
    write: (v: readonly number[]) => ({ color: { r: v[0]!, g: v[1]!, b: v[2]! } }),
  },
  /** Millimetres on a 36 mm sensor that spans the picture's larger side, as Blender's default camera (lens.ts). */
  lens: {
    label: 'Focal Length', noun: 'focal length', group: 'Lens', file: 'LENS', components: [''], defaults: [50],
    min: 1, max: 5000, step: 1, unit: 'mm', keyable: true, ...scalar('lens'),
  },
  clipStart: {
    label: 'Clip Start', noun: 'clip start', group: 'Lens', file: 'CLIP_START', components: [''], defaults: [0.05],
    min: 1e-6, max: MAX_VALUE, step: 0.01, unit: '', keyable: true, ...scalar('clipStart'),
  },
  clipEnd: {
    label: 'Clip End', noun: 'clip end', group: 'Lens', file: 'CLIP_END', components: [''], defaults: [2000],
    min: 1e-6, max: MAX_VALUE, step: 10, unit: '', keyable: true, ...scalar('clipEnd'),
  },
  /** Candela for point and spot lights, lux for the sun, as glTF's KHR_lights_punctual and three.js measure them. */
  intensity: {
    label: 'Intensity', noun: 'intensity', group: 'Light', file: 'INTENSITY', components: [''], defaults: [40],
    min: 0, max: MAX_VALUE, step: 1, unit: '', keyable: true, ...scalar('intensity'),
  },
  /** The spot's whole cone angle in degrees (Blender's spot_size; glTF's outer cone angle is half of it). */
  spotSize: {
    label: 'Spot Size', noun: 'spot size', group: 'Light', file: 'SPOT_SIZE', components: [''], defaults: [45],
    min: 1, max: 180, step: 1, unit: '°', keyable: true, ...scalar('spotSize'),
  },
  /** The share of the cone over which the spot fades out (Blender's spot_blend). */
  spotBlend: {
    label: 'Spot Blend', noun: 'spot blend', group: 'Light', file: 'SPOT_BLEND', components: [''], defaults: [0.15],
    min: 0, max: 1, step: 0.01, unit: '', keyable: true, ...scalar('spotBlend'),
  },
} as const satisfies Record<string, Omit<PropertyDefinition, 'name'>>;

export type PropertyName = keyof typeof DEFINITIONS;

type Definitions = typeof DEFINITIONS;
type ChannelNameOf<P extends PropertyName> = Definitions[P]['components'][number] extends ''
  ? Definitions[P]['file']
  : `${Definitions[P]['file']}_${Definitions[P]['components'][number]}`;

/** Every channel name a file or the API may use: TRANSLATE_X … SCALE_Z, QUATERNION_W, COLOR_R, LENS, … */
export type ChannelType = { [P in PropertyName]: ChannelNameOf<P> }[PropertyName];

export const PROPERTIES: Readonly<Record<PropertyName, PropertyDefinition>> = Object.fromEntries(
  Object.entries(DEFINITIONS).map(([name, d]) => [name, { name, ...d }]),
) as unknown as Record<PropertyName, PropertyDefinition>;

export const PROPERTY_NAMES = Object.keys(DEFINITIONS) as PropertyName[];

/** The name of component `component` of `property`'s channel, as files say it. */
export function channelName(property: PropertyDefinition, component: number): ChannelType {
  const c = property.components[component]!;
  return (c === '' ? property.file : `${property.file}_${c}`) as ChannelType;
}

/** Every channel name, in registry order. */
export const CHANNEL_TYPES: readonly ChannelType[] = PROPERTY_NAMES.flatMap((name) =>
  PROPERTIES[name].components.map((_, i) => channelName(PROPERTIES[name], i)),
);

/** The seed's nine channels, translate, rotate and scale × X, Y, Z, which every shape has. */
export const SEED_CHANNEL_TYPES: readonly ChannelType[] = (['translation', 'rotation', 'scale'] as const).flatMap((name) =>
  PROPERTIES[name].components.map((_, i) => channelName(PROPERTIES[name], i)),
);

/** A channel's property and component, by channel name. */
export const CHANNEL_PROPERTY: ReadonlyMap<ChannelType, { readonly property: PropertyDefinition; readonly component: number }> = new Map(
  PROPERTY_NAMES.flatMap((name) => PROPERTIES[name].components.map((_, i) => [channelName(PROPERTIES[name], i), { property: PROPERTIES[name], component: i }] as const)),
);

/** A value within a property's bounds: what a view uses of an animated value that overshoots them. */
export function clampToProperty(property: PropertyDefinition, value: number): number {
  return value < property.min ? property.min : value > property.max ? property.max : value;
}

/** A channel's label as a key editor shows it: "Translate X", "Focal Length". */
export function channelLabel(property: PropertyDefinition, component: number): string {
  const c = property.components[component]!;
  return c === '' ? property.label : `${property.label} ${c}`;
}
