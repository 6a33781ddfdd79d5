import { type Channel, DEFAULT_EXTRAPOLATION, createChannel } from './Channel.js';
import { nameProblem, valueProblem } from './limits.js';
import {
  CHANNEL_COUNT,
  CHANNEL_TYPES,
  type ChannelRef,
  type ChannelType,
  type Color,
  type ObjectType,
  type RotationOrder,
  type Vec3,
} from './types.js';

/** The properties of an object that are set as a whole, without keys (the Scene replaces them through commands). */
export interface ObjectProperties {
  name: string;
  color: Color;
  visible: boolean;
  rotationOrder: RotationOrder;
  pivot: Vec3;
  translation: Vec3;
  /** Degrees, applied in `rotationOrder`. */
  rotation: Vec3;
  scale: Vec3;
  /** A Camera looks at this Locator; null for other types or a camera without target. */
  target: number | null;
}

/**
 * An object of the scene. Its static transform is the value of each channel without keys. Change it only through
 * the Scene's methods (which commands call), so that every change is seen by the Evaluator and the history.
 */
export class SceneObject implements ObjectProperties {
  name: string;
  color: Color;
  visible: boolean;
  rotationOrder: RotationOrder;
  pivot: Vec3;
  translation: Vec3;
  rotation: Vec3;
  scale: Vec3;
  target: number | null;
  /** The nine channels in CHANNEL_TYPES order. */
  readonly channels: Channel[];

  constructor(
    readonly id: number,
    readonly type: ObjectType,
    properties: Partial<ObjectProperties> = {},
    /** In CHANNEL_TYPES order; a channel not given (or null) has no keys. */
    channels: readonly (Channel | null)[] = [],
  ) {
    this.name = properties.name ?? `${type} ${id}`;
    this.color = properties.color ?? DEFAULT_COLORS[type];
    this.visible = properties.visible ?? true;
    this.rotationOrder = properties.rotationOrder ?? 'XYZ';
    this.pivot = properties.pivot ?? ZERO;
    this.translation = properties.translation ?? ZERO;
    this.rotation = properties.rotation ?? ZERO;
    this.scale = properties.scale ?? ONE;
    this.target = properties.target ?? null;
    this.channels = CHANNEL_TYPES.map((type, i) => channels[i] ?? createChannel(type, [], DEFAULT_EXTRAPOLATION));
  }

  channel(type: ChannelType): Channel {
    return this.channels[channelIndex(type)]!;
  }

  /** The value of a channel when it has no keys: the matching component of translation, rotation or scale. */
  staticValue(index: number): number {
    const vector = index < 3 ? this.translation : index < 6 ? this.rotation : this.scale;
    const axis = index % 3;
    return axis === 0 ? vector.x : axis === 1 ? vector.y : vector.z;
  }

  get usesRotationAndScale(): boolean {
    return usesRotationAndScale(this.type);
  }

  properties(): ObjectProperties {
    const { name, color, visible, rotationOrder, pivot, translation, rotation, scale, target } = this;
    return { name, color, visible, rotationOrder, pivot, translation, rotation, scale, target };
  }
}

const ZERO: Vec3 = Object.freeze({ x: 0, y: 0, z: 0 });
const ONE: Vec3 = Object.freeze({ x: 1, y: 1, z: 1 });

const DEFAULT_COLORS: Record<ObjectType, Color> = {
  Cube: { r: 0.8, g: 0.8, b: 0.8 },
  Sphere: { r: 0.8, g: 0.8, b: 0.8 },
  Teapot: { r: 0.8, g: 0.8, b: 0.8 },
  Plane: { r: 0.5, g: 0.5, b: 0.5 },
  // Light: a camera is drawn on the editor's dark background.
  Camera: { r: 0.8, g: 0.8, b: 0.8 },
  Locator: { r: 1, g: 1, b: 0 },
};

const CHANNEL_INDEX = new Map<ChannelType, number>(CHANNEL_TYPES.map((type, i) => [type, i]));

/** The index of a channel given by name or by index; a RangeError for a channel that does not exist. */
export function channelIndex(channel: ChannelRef): number {
  const index = typeof channel === 'number' ? channel : CHANNEL_INDEX.get(channel);
  if (index === undefined || !Number.isInteger(index) || index < 0 || index >= CHANNEL_COUNT) {
    throw new RangeError(`no channel ${String(channel)} (expected ${CHANNEL_TYPES.join(', ')} or 0 to ${CHANNEL_COUNT - 1})`);
  }
  return index;
}

/** ROTATE_X, ROTATE_Y and ROTATE_Z, by index. */
export function isRotation(channel: number): boolean {
  return channel >= 3 && channel < 6;
}

/** Camera and Locator have a position only (seed 5.3): their rotation and scale channels are there, without keys. */
export function usesRotationAndScale(type: ObjectType): boolean {
  return type !== 'Camera' && type !== 'Locator';
}

/** Why an object of `type` cannot have keys on channel `index` (TRANSLATE_* are 0 to 2), or null when it can. */
export function keyingProblem(type: ObjectType, index: number): string | null {
  return index < 3 || usesRotationAndScale(type) ? null : `a ${type} has no ${CHANNEL_TYPES[index]} channel to key`;
}

/**
 * Why `object` cannot look at `target` (the object with id `targetId`, undefined when there is none), or null
 * when it can: only a Camera has a target, and its target is a Locator.
 */
export function targetProblem(
  object: { readonly id: number; readonly type: ObjectType },
  targetId: number,
  target: { readonly type: ObjectType } | undefined,
): string | null {
  if (object.type !== 'Camera') return `only a Camera has a target, not ${object.type} ${object.id}`;
  if (target?.type !== 'Locator') return `camera ${object.id} targets ${targetId}, which is no Locator`;
  return null;
}

/**
 * Why properties cannot be an object's, or null when they can: a name a file cannot hold, a static value beyond
 * the bounds of limits.ts, a colour component outside 0..1.
 */
export function propertiesProblem(p: Partial<ObjectProperties>): string | null {
  const problem = p.name === undefined ? null : nameProblem(p.name);
  if (problem !== null) return problem;
  const vectors = [
    ['translation', p.translation],
    ['rotation', p.rotation],
    ['scale', p.scale],
    ['pivot', p.pivot],
  ] as const;
  for (const [what, v] of vectors) {
    if (v === undefined) continue;
    const vectorProblem = valueProblem(`the ${what} x`, v.x) ?? valueProblem(`the ${what} y`, v.y) ?? valueProblem(`the ${what} z`, v.z);
    if (vectorProblem !== null) return vectorProblem;
  }
  return p.color ? colorProblem(p.color) : null;
}

/** Why a colour cannot be an object's, or null when it can. */
export function colorProblem(color: Color): string | null {
  for (const c of [color.r, color.g, color.b]) {
    if (!(c >= 0 && c <= 1)) return `colour components lie between 0 and 1, not ${c}`;
  }
  return null;
}
