import { createChannel } from '../../src/core/Channel.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject, placeChannels } from '../../src/core/SceneObject.js';
import type { ChannelType, Extrapolation, RotationMode } from '../../src/core/types.js';
import { type ReferenceKey, blenderReference, referenceKeyframe } from './blender.js';

/** One object of scripts/blender-hierarchy-reference.py, as it wrote it. */
export interface HierarchyObject {
  type: 'Cube' | 'Locator';
  mode: RotationMode;
  static: { location: number[]; rotation_euler: number[]; rotation_quaternion: number[]; scale: number[] };
  pivot: number[];
  channels: { channel: ChannelType; keys: ReferenceKey[]; extrapolation: Extrapolation }[];
  /** The index of its parent among the objects, or null. */
  parent: number | null;
  /** 16 numbers column-major, or null before it has a parent. */
  parentInverse: number[] | null;
  /** Blender's matrix_world per frame, 16 numbers column-major. */
  matrices: number[][];
}

export interface HierarchyReference {
  frames: number[];
  /** The deepest chain's length, in objects. */
  depth: number;
  objects: HierarchyObject[];
}

/** Blender's random hierarchies: computed by Blender here when it is installed, else the checked-in values. */
export function hierarchyReference(): { source: string; data: HierarchyReference } {
  return blenderReference<HierarchyReference>('scripts/blender-hierarchy-reference.py', 'test/reference/blender-hierarchy.json');
}

/** The scene of the reference: object i has id i + 1, in the reference's order. */
export function hierarchyScene(data: HierarchyReference): Scene {
  const scene = new Scene();
  let keyId = data.objects.length + 1;
  const vec = (v: number[]) => ({ x: v[0]!, y: v[1]!, z: v[2]! });
  data.objects.forEach((o, i) => {
    const channels = o.channels.map((c) => createChannel(c.channel, c.keys.map((k) => referenceKeyframe(keyId++, k)), c.extrapolation));
    const q = o.static.rotation_quaternion;
    const properties = {
      name: `o${i}`,
      rotationMode: o.mode,
      translation: vec(o.static.location),
      pivot: vec(o.pivot),
      ...(o.type === 'Cube' ? { rotation: vec(o.static.rotation_euler), quaternion: { w: q[0]!, x: q[1]!, y: q[2]!, z: q[3]! }, scale: vec(o.static.scale) } : {}),
    };
    scene.insertObject(new SceneObject(i + 1, o.type, properties, placeChannels(o.type, channels)));
  });
  data.objects.forEach((o, i) => {
    if (o.parent !== null) scene.setObjectProperties(i + 1, { parent: o.parent + 1, parentInverse: o.parentInverse });
  });
  return scene;
}
