import { Channel } from '../core/Channel.js';
import { PATH_HANDLE_TYPES, type PathPoint, PathSpline } from '../core/path/PathSpline.js';
import type { RenderSettings } from '../core/RenderSettings.js';
import { Scene, type SceneTime } from '../core/Scene.js';
import { type ObjectProperties, SceneObject } from '../core/SceneObject.js';
import type { ChannelType, Cycles, Extrapolation, ObjectType, Vec3 } from '../core/types.js';

/**
 * A scene as plain data for another thread (postMessage's structured clone): objects as their properties, channels
 * as their packed keys, whose buffers are moved rather than copied, and a path's spline as its packed points. A
 * worker reads a large file into a Scene and sends it to the editor this way in milliseconds; the editor sends its
 * scene to a worker to be written.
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
  /** A spline is a class instance with private fields, which a structured clone does not keep: sent as its points. */
  readonly properties: Omit<ObjectProperties, 'spline'>;
  readonly spline: TransferredSpline | null;
  readonly channels: readonly {
    readonly type: ChannelType;
    readonly extrapolation: Extrapolation;
    readonly cycles: Cycles | null;
    readonly keys: Float64Array;
  }[];
}

/**
 * A spline's points, POINT_STRIDE numbers each: position, in handle and out handle, x, y, z each, then the handle
 * type as its index in PATH_HANDLE_TYPES.
 */
interface TransferredSpline {
  readonly points: Float64Array;
  readonly closed: boolean;
}

const POINT_STRIDE = 10;

function packSpline(spline: PathSpline): TransferredSpline {
  const points = new Float64Array(spline.pointCount * POINT_STRIDE);
  let at = 0;
  for (const { position, handleIn, handleOut, handle } of spline.points()) {
    for (const v of [position, handleIn, handleOut]) {
      points[at++] = v.x;
      points[at++] = v.y;
      points[at++] = v.z;
    }
    points[at++] = PATH_HANDLE_TYPES.indexOf(handle);
  }
  return { points, closed: spline.closed };
}

function unpackSpline({ points, closed }: TransferredSpline): PathSpline {
  const vec = (at: number): Vec3 => ({ x: points[at]!, y: points[at + 1]!, z: points[at + 2]! });
  const list: PathPoint[] = [];
  for (let at = 0; at < points.length; at += POINT_STRIDE) {
    list.push({ position: vec(at), handleIn: vec(at + 3), handleOut: vec(at + 6), handle: PATH_HANDLE_TYPES[points[at + 9]!]! });
  }
  return new PathSpline(list, closed);
}

/**
 * The scene as data, and the buffers to list as transferable when the sender gives the scene away (moving them
 * leaves the sender's channels empty: only a scene that is not used afterwards may be moved).
 */
export function transferableScene(scene: Scene): { scene: TransferredScene; buffers: ArrayBuffer[] } {
  const buffers = new Set<ArrayBuffer>();
  const objects = scene.objects.map((o) => {
    const { spline, ...properties } = o.properties();
    const packed = spline === null ? null : packSpline(spline);
    // The points are a copy of the sender's spline, which moving them leaves as it was.
    if (packed !== null) buffers.add(packed.points.buffer as ArrayBuffer);
    const channels = o.channels.map((c) => {
      // Channels without keys share one empty array, which may be listed once at most.
      if (c.data.byteLength > 0) buffers.add(c.data.buffer as ArrayBuffer);
      return { type: c.type, extrapolation: c.extrapolation, cycles: c.cycles, keys: c.data };
    });
    return { id: o.id, type: o.type, properties, spline: packed, channels };
  });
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
    const spline = o.spline === null ? null : unpackSpline(o.spline);
    // Targets and paths once every object is there: a camera may come before its locator, a follower before its path.
    scene.insertObject(new SceneObject(o.id, o.type, { ...o.properties, spline, target: null, follow: null }, channels));
  }
  for (const o of data.objects) if (o.properties.target !== null) scene.setObjectProperties(o.id, { target: o.properties.target });
  for (const o of data.objects) if (o.properties.follow !== null) scene.setObjectProperties(o.id, { follow: o.properties.follow });
  return scene;
}

/**
 * The scene as an outline (everything but its keys, each channel's keys empty) and its channels' keys apart, in
 * the order the outline lists its channels: for a sender that copies the keys a part at a time, so that no task of
 * its thread copies them all (see SceneAssembly for the receiver). The key arrays are the channels' own: read only.
 */
export function outlinedScene(scene: Scene): { outline: TransferredScene; keys: readonly Float64Array[] } {
  const { scene: data } = transferableScene(scene);
  const keys: Float64Array[] = [];
  const objects = data.objects.map((o) => ({
    ...o,
    channels: o.channels.map((c) => {
      keys.push(c.keys);
      return { ...c, keys: NO_KEYS };
    }),
  }));
  return { outline: { ...data, objects }, keys };
}

const NO_KEYS = new Float64Array(0);

/** A scene put together from its outline and its keys as they arrive in parts (see outlinedScene). */
export class SceneAssembly {
  private readonly keys: Float64Array[];

  /** `lengths`: the numbers in each channel's keys, in the outline's order of channels. */
  constructor(
    private readonly outline: TransferredScene,
    lengths: readonly number[],
  ) {
    this.keys = lengths.map((n) => new Float64Array(n));
  }

  /** Puts `part` into channel `channel`'s keys from number `offset` on. */
  add(channel: number, offset: number, part: Float64Array): void {
    const keys = this.keys[channel];
    if (!keys || offset < 0 || offset + part.length > keys.length) throw new Error(`keys for channel ${channel} from ${offset} do not fit its ${keys?.length ?? 0} numbers`);
    keys.set(part, offset);
  }

  /** The scene, once every part has arrived. */
  scene(): Scene {
    let next = 0;
    const objects = this.outline.objects.map((o) => ({ ...o, channels: o.channels.map((c) => ({ ...c, keys: this.keys[next++]! })) }));
    return receiveScene({ ...this.outline, objects });
  }
}
