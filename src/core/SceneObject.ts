import { type Channel, DEFAULT_EXTRAPOLATION, createChannel } from './Channel.js';
import { type ChannelSlot, type ObjectType, findChannel, kind, kindChannels, kindDefault } from './kinds.js';
import { nameProblem, valueProblem } from './limits.js';
import { PROPERTIES, PROPERTY_NAMES } from './properties.js';
import { type FollowPath, followProblem } from './path/FollowPath.js';
import { PathSpline, type PathPoint } from './path/PathSpline.js';
import type { ChannelRef, ChannelType, Color, Matrix4, Quaternion, RotationMode, Vec3 } from './types.js';

/** The properties of an object that are set as a whole, without keys (the Scene replaces them through commands). */
export interface ObjectProperties {
  name: string;
  color: Color;
  visible: boolean;
  /** An Euler order for the rotation channels, or QUATERNION for the quaternion channels. */
  rotationMode: RotationMode;
  pivot: Vec3;
  translation: Vec3;
  /** Degrees, applied in `rotationMode` when it is an Euler order. */
  rotation: Vec3;
  quaternion: Quaternion;
  scale: Vec3;
  /** A camera's focal length in millimetres, and its clipping distances. */
  lens: number;
  clipStart: number;
  clipEnd: number;
  /** A light's intensity (candela, or lux for the sun) and a spot's cone (degrees) and blend. */
  intensity: number;
  spotSize: number;
  spotBlend: number;
  /** How far along the path it follows the object is, and its bank about the path (FollowPath). */
  pathDistance: number;
  pathBank: number;
  /** A Path's spline, in its own frame; null for the other kinds. */
  spline: PathSpline | null;
  /** The path the object follows and how, or null when it follows none. */
  follow: FollowPath | null;
  /** A Camera looks at this Locator; null for other types or a camera without target. */
  target: number | null;
  /** The object whose world the object's transform is in (worldPose.ts), or null at the top of the scene. */
  parent: number | null;
  /**
   * Blender's matrix_parent_inverse: what stands between the parent's world and the object's own transform, 16
   * numbers column-major; null for the identity. Parenting that keeps the object where it is sets it.
   */
  parentInverse: Matrix4 | null;
}

/**
 * An object of the scene. Its static values are each channel's value without keys. Change it only through the
 * Scene's methods (which commands call), so that every change is seen by the Evaluator and the history.
 */
export class SceneObject implements ObjectProperties {
  name: string;
  color: Color;
  visible: boolean;
  rotationMode: RotationMode;
  pivot: Vec3;
  translation: Vec3;
  rotation: Vec3;
  quaternion: Quaternion;
  scale: Vec3;
  lens: number;
  clipStart: number;
  clipEnd: number;
  intensity: number;
  spotSize: number;
  spotBlend: number;
  pathDistance: number;
  pathBank: number;
  spline: PathSpline | null;
  follow: FollowPath | null;
  target: number | null;
  parent: number | null;
  parentInverse: Matrix4 | null;
  /** The channels of the object's kind, in its layout (kindChannels). */
  readonly channels: Channel[];

  constructor(
    readonly id: number,
    readonly type: ObjectType,
    properties: Partial<ObjectProperties> = {},
    /** In the kind's channel order; a channel not given (or null) has no keys. */
    channels: readonly (Channel | null)[] = [],
  ) {
    const defaults = defaultProperties(type);
    this.name = properties.name ?? `${type} ${id}`;
    this.color = properties.color ?? defaults.color;
    this.visible = properties.visible ?? true;
    this.rotationMode = properties.rotationMode ?? 'XYZ';
    this.pivot = properties.pivot ?? ZERO;
    this.translation = properties.translation ?? defaults.translation;
    this.rotation = properties.rotation ?? defaults.rotation;
    this.quaternion = properties.quaternion ?? defaults.quaternion;
    this.scale = properties.scale ?? defaults.scale;
    this.lens = properties.lens ?? defaults.lens;
    this.clipStart = properties.clipStart ?? defaults.clipStart;
    this.clipEnd = properties.clipEnd ?? defaults.clipEnd;
    this.intensity = properties.intensity ?? defaults.intensity;
    this.spotSize = properties.spotSize ?? defaults.spotSize;
    this.spotBlend = properties.spotBlend ?? defaults.spotBlend;
    this.pathDistance = properties.pathDistance ?? defaults.pathDistance;
    this.pathBank = properties.pathBank ?? defaults.pathBank;
    this.spline = properties.spline ?? (kind(type).isPath ? DEFAULT_SPLINE : null);
    this.follow = properties.follow ?? null;
    this.target = properties.target ?? null;
    this.parent = properties.parent ?? null;
    this.parentInverse = properties.parentInverse ?? null;
    this.channels = kindChannels(type).map((slot, i) => channels[i] ?? createChannel(slot.type, [], DEFAULT_EXTRAPOLATION));
  }

  /** The slots of this object's channels: property, component and name of each. */
  get slots(): readonly ChannelSlot[] {
    return kindChannels(this.type);
  }

  /** The point of its own frame that it turns and scales about: a shape's pivot; the other kinds' origin (kinds.ts). */
  get localPivot(): Vec3 {
    return kind(this.type).pivot ? this.pivot : ZERO;
  }

  channel(type: ChannelRef): Channel {
    return this.channels[channelIndex(this.type, type)]!;
  }

  /** The value of a channel when it has no keys: its component of the property's static value. */
  staticValue(index: number): number {
    const slot = kindChannels(this.type)[index]!;
    return slot.property.read(this)[slot.component]!;
  }

  properties(): ObjectProperties {
    const { name, color, visible, rotationMode, pivot, translation, rotation, quaternion, scale } = this;
    const { lens, clipStart, clipEnd, intensity, spotSize, spotBlend, pathDistance, pathBank, spline, follow, target, parent, parentInverse } = this;
    return {
      name, color, visible, rotationMode, pivot, translation, rotation, quaternion, scale,
      lens, clipStart, clipEnd, intensity, spotSize, spotBlend, pathDistance, pathBank, spline, follow, target, parent, parentInverse,
    };
  }
}

const ZERO: Vec3 = Object.freeze({ x: 0, y: 0, z: 0 });

/**
 * The spline of a new Path: Blender's Bezier curve at twice its size (our shapes are half the size of Blender's),
 * two points with their handles along the ground in our Y-up frame: an S from (−2, 0, 0) to (2, 0, 0).
 */
const v = (x: number, y: number, z: number): Vec3 => ({ x, y, z });
const DEFAULT_POINTS: readonly PathPoint[] = [
  { position: v(-2, 0, 0), handleIn: v(-3, 0, 1), handleOut: v(-1, 0, -1), handle: 'ALIGNED' },
  { position: v(2, 0, 0), handleIn: v(0, 0, 0), handleOut: v(4, 0, 0), handle: 'ALIGNED' },
];
export const DEFAULT_SPLINE = new PathSpline(DEFAULT_POINTS);

/** The static values of a new object of a kind, from the kind's and the properties' defaults. */
type SetAsAWhole = 'name' | 'visible' | 'rotationMode' | 'pivot' | 'spline' | 'follow' | 'target' | 'parent' | 'parentInverse';
function defaultProperties(type: ObjectType): Omit<ObjectProperties, SetAsAWhole> {
  let values: Partial<ObjectProperties> = {};
  for (const name of PROPERTY_NAMES) values = { ...values, ...PROPERTIES[name].write(kindDefault(type, name)) };
  return values as Omit<ObjectProperties, SetAsAWhole>;
}

/**
 * The index of a channel of an object of `type`, given by name or by index; a RangeError for a channel the kind
 * does not have.
 */
export function channelIndex(type: ObjectType, channel: ChannelRef): number {
  const count = kindChannels(type).length;
  const index = typeof channel === 'number' ? channel : findChannel(type, channel);
  if (index === undefined || !Number.isInteger(index) || index < 0 || index >= count) {
    const names = kindChannels(type).map((s) => s.type);
    throw new RangeError(`a ${type} has no channel ${String(channel)} (it has ${names.join(', ')}, or 0 to ${count - 1})`);
  }
  return index;
}

/**
 * Channels given in any order (each names its channel), placed where an object of `type` holds them, for
 * SceneObject's constructor; a RangeError for a channel the kind does not have.
 */
export function placeChannels(type: ObjectType, channels: readonly Channel[]): (Channel | null)[] {
  const placed: (Channel | null)[] = kindChannels(type).map(() => null);
  for (const channel of channels) placed[channelIndex(type, channel.type)] = channel;
  return placed;
}

/** The slot of channel `index` of an object of `type`. */
export function channelSlot(type: ObjectType, index: number): ChannelSlot {
  return kindChannels(type)[channelIndex(type, index)]!;
}

/** Why an object of `type` cannot have keys on a channel named `channel`, or null when it can. */
export function keyingProblem(type: ObjectType, channel: ChannelType): string | null {
  const index = findChannel(type, channel);
  if (index === undefined) return `a ${type} has no ${channel} channel to key`;
  return kindChannels(type)[index]!.property.keyable ? null : `${channel} cannot be keyed`;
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
  if (!kind(object.type).aims) return `only a Camera has a target, not ${object.type} ${object.id}`;
  if (target === undefined || !kind(target.type).canBeTarget) return `camera ${object.id} targets ${targetId}, which is no Locator`;
  return null;
}

/**
 * Why an object of `type` cannot hold `spline` and `follow` (undefined when not set), or null when it can: only a
 * Path holds a spline, and it always holds one; only a kind that follows may follow, and not itself. Whether the
 * followed object is a Path in the scene is the scene's to check (followTargetProblem).
 */
export function pathPropertiesProblem(object: { readonly id: number; readonly type: ObjectType }, p: Partial<ObjectProperties>): string | null {
  const isPath = kind(object.type).isPath === true;
  if (p.spline !== undefined) {
    if (p.spline !== null && !(p.spline instanceof PathSpline)) return 'a spline must be a PathSpline';
    if (isPath && p.spline === null) return `path ${object.id} cannot be without its spline`;
    if (!isPath && p.spline !== null) return `only a Path has a spline, not ${object.type} ${object.id}`;
  }
  if (p.follow !== undefined && p.follow !== null) {
    if (!kind(object.type).follows) return `a ${object.type} cannot follow a path`;
    const problem = followProblem(p.follow);
    if (problem !== null) return problem;
    if (p.follow.path === object.id) return `${object.type} ${object.id} cannot follow itself`;
  }
  return null;
}

/** Why `object` cannot follow the object `path` (undefined when there is none with that id), or null when it can. */
export function followTargetProblem(object: { readonly id: number }, pathId: number, path: { readonly type: ObjectType } | undefined): string | null {
  if (path === undefined) return `object ${object.id} follows ${pathId}, which is not in the scene`;
  if (!kind(path.type).isPath) return `object ${object.id} follows ${pathId}, which is a ${path.type}, not a Path`;
  return null;
}

/**
 * Why properties cannot be an object's, or null when they can: a name a file cannot hold, a static value beyond its
 * property's bounds (properties.ts) or the bounds of limits.ts.
 */
export function propertiesProblem(p: Partial<ObjectProperties>): string | null {
  const problem = p.name === undefined ? null : nameProblem(p.name);
  if (problem !== null) return problem;
  if (p.parentInverse != null) {
    const m = p.parentInverse;
    if (m.length !== 16) return `a parent inverse holds 16 numbers, not ${m.length}`;
    for (let i = 0; i < 16; i++) {
      const problem = valueProblem(`the parent inverse's number ${i + 1}`, m[i]!);
      if (problem !== null) return problem;
    }
    if (m[3] !== 0 || m[7] !== 0 || m[11] !== 0 || m[15] !== 1) return 'a parent inverse ends its columns in 0, 0, 0 and 1 (an affine matrix)';
  }
  if (p.pivot !== undefined) {
    const v = p.pivot;
    const pivotProblem = valueProblem('the pivot x', v.x) ?? valueProblem('the pivot y', v.y) ?? valueProblem('the pivot z', v.z);
    if (pivotProblem !== null) return pivotProblem;
  }
  // Each property is the field of its name in ObjectProperties.
  for (const name of PROPERTY_NAMES) {
    if (p[name] === undefined) continue;
    const property = PROPERTIES[name];
    const values = property.read(p as ObjectProperties);
    for (let i = 0; i < values.length; i++) {
      const what = `the ${property.noun}${property.components[i] === '' ? '' : ` ${property.components[i]!.toLowerCase()}`}`;
      const v = values[i]!;
      const valueIssue = valueProblem(what, v);
      if (valueIssue !== null) return valueIssue;
      if (v < property.min || v > property.max) return `${what} lies between ${property.min} and ${property.max}, not ${v}`;
    }
  }
  return null;
}

/** Why a colour cannot be an object's, or null when it can. */
export function colorProblem(color: Color): string | null {
  for (const c of [color.r, color.g, color.b]) {
    if (!(c >= 0 && c <= 1)) return `colour components lie between 0 and 1, not ${c}`;
  }
  return null;
}
