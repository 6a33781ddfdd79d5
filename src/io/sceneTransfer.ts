import { Channel } from '../core/Channel.js';
import type { RenderSettings } from '../core/RenderSettings.js';
import { Scene, type SceneTime } from '../core/Scene.js';
import { type ObjectProperties, SceneObject } from '../core/SceneObject.js';
import type { ChannelType, Cycles, Extrapolation, ObjectType } from '../core/types.js';

/**
 * A scene as plain data for another thread (postMessage's structured clone): objects as their properties, channels
 * as their packed keys, whose buffers are moved rather than copied. A worker reads a large file into a Scene and
 * sends it to the editor this way in milliseconds; the editor sends its scene to a worker to be written.
 */
export interface TransferredScene {
  readonly time: SceneTime;
  readonly render: RenderSettings;
  readonly frameCurrent: number;
  readonly objects: readonly TransferredObject[];
}

interface TransferredObject {
  readonly id: number;
  readonly type: ObjectType;
  readonly properties: ObjectProperties;
  readonly channels: readonly {
    readonly type: ChannelType;
    readonly extrapolation: Extrapolation;
    readonly cycles: Cycles | null;
    readonly keys: Float64Array;
  }[];
}

/**
 * The scene as data, and the buffers to list as transferable when the sender gives the scene away (moving them
 * leaves the sender's channels empty: only a scene that is not used afterwards may be moved).
 */
export function transferableScene(scene: Scene): { scene: TransferredScene; buffers: ArrayBuffer[] } {
  const buffers = new Set<ArrayBuffer>();
  const objects = scene.objects.map((o) => ({
    id: o.id,
    type: o.type,
    properties: o.properties(),
    channels: o.channels.map((c) => {
      // Channels without keys share one empty array, which may be listed once at most.
      if (c.data.byteLength > 0) buffers.add(c.data.buffer as ArrayBuffer);
      return { type: c.type, extrapolation: c.extrapolation, cycles: c.cycles, keys: c.data };
    }),
  }));
  return { scene: { time: scene.time, render: scene.render, frameCurrent: scene.frameCurrent, objects }, buffers: [...buffers] };
}

/**
 * The Scene of transferred data. The data must come from transferableScene of a Scene, whose rules it kept: keys
 * are taken as they are, not checked or recomputed again.
 */
export function receiveScene(data: TransferredScene): Scene {
  const scene = new Scene();
  scene.setTime(data.time);
  scene.setRender(data.render);
  scene.setFrameCurrent(data.frameCurrent);
  for (const o of data.objects) {
    const channels = o.channels.map((c) => new Channel(c.type, c.extrapolation, c.keys, c.cycles));
    // Targets once every object is there: a camera may come before its locator.
    scene.insertObject(new SceneObject(o.id, o.type, { ...o.properties, target: null }, channels));
  }
  for (const o of data.objects) if (o.properties.target !== null) scene.setObjectProperties(o.id, { target: o.properties.target });
  return scene;
}
