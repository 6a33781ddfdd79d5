import { type Channel, createChannel } from './Channel.js';
import {
  CHANNEL_TYPES,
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
    channels?: Channel[],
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
    this.channels = channels ?? CHANNEL_TYPES.map((type) => createChannel(type, [], 'CONSTANT'));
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

  /** Camera and Locator have a position only (seed 5.3). */
  get usesRotationAndScale(): boolean {
    return this.type !== 'Camera' && this.type !== 'Locator';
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
  Camera: { r: 0.2, g: 0.2, b: 0.2 },
  Locator: { r: 1, g: 1, b: 0 },
};

const CHANNEL_INDEX = new Map<ChannelType, number>(CHANNEL_TYPES.map((type, i) => [type, i]));

export function channelIndex(type: ChannelType): number {
  return CHANNEL_INDEX.get(type)!;
}

/** ROTATE_* and SCALE_* channels, which Camera and Locator do not have. */
export function isRotationOrScale(type: ChannelType): boolean {
  return channelIndex(type) >= 3;
}
