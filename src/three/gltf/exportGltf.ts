import { Quaternion, Vector3 } from 'three';
import { Evaluator } from '../../core/Evaluator.js';
import type { Scene } from '../../core/Scene.js';
import { CAMERA_LENS, isMeshType } from '../shapes.js';
import { DEGREES, aimQuaternion, eulerQuaternion } from '../rotation.js';
import { type KeyTrack, exactTrack } from './exactTrack.js';
import { GltfBuilder } from './GltfBuilder.js';
import { MeshLibrary } from './MeshLibrary.js';
import { type Path, type SampleRequest, gltfTime, sampleTracks } from './sampledTracks.js';
import { encodeGlb, encodeGltfJson } from './container.js';
import { uniqueNames } from '../../core/uniqueNames.js';

export interface GltfExportOptions {
  /** The first and last frame of the animation (default: the scene's range). glTF time 0 is `start`. */
  start?: number;
  end?: number;
  /** Export hidden objects too (marked `extras.visible: false`); by default they are left out. */
  includeHidden?: boolean;
  /** Sampled tracks take this many more samples between two frames (default 0: one per frame). */
  subframes?: number;
  /** The animation's name, usually the scene file's (default "Animation"). */
  name?: string;
  /** Width over height of the cameras' pictures (default 16/9). */
  aspectRatio?: number;
  /** 'glb' (binary, default) or 'gltf' (JSON with the buffer embedded). */
  format?: 'glb' | 'gltf';
}

/** What an export wrote, besides its bytes: how many tracks took which sampler. */
export interface GltfExport {
  bytes: Uint8Array;
  tracks: { STEP: number; LINEAR: number; CUBICSPLINE: number; sampled: number };
}

/** An export that cannot be made (an empty range, options out of bounds); nothing is written. */
export class GltfExportError extends Error {}

/** At most this many samples between two frames: more only multiplies the file. */
export const MAX_SUBFRAMES = 15;

/**
 * Writes a scene as glTF 2.0: one node per object (named after it, made unique as Blender does), meshes with the
 * viewport's geometry and a metallic-roughness material of the object's colour, cameras as perspective cameras,
 * locators as empty nodes, and one animation.
 *
 * An object's node carries T(t + p)·R·S; a mesh with a pivot sits in a child node at T(−p), so the world matrix is
 * the editor's T(t)·T(p)·R·S·T(−p). Translation and scale are written from the keys where a sampler does that
 * exactly (STEP for held values, LINEAR for straight lines, CUBICSPLINE for Beziers whose time runs evenly);
 * otherwise they are sampled at every frame (and subframe) as CUBICSPLINE with the curve's own slopes, and so are
 * rotations, as quaternions (glTF has no Euler angles; see sampledTracks).
 */
export function exportGltf(scene: Scene, options: GltfExportOptions = {}): GltfExport {
  const { frameStart, frameEnd, framesPerSecond: fps } = scene.time;
  const start = options.start ?? frameStart;
  const end = options.end ?? frameEnd;
  const subframes = options.subframes ?? 0;
  const aspectRatio = options.aspectRatio ?? 16 / 9;
  if (!Number.isFinite(start) || !Number.isFinite(end) || end < start) {
    throw new GltfExportError(`the frame range ${start}:${end} is empty: END must be at least START`);
  }
  if (!Number.isInteger(subframes) || subframes < 0 || subframes > MAX_SUBFRAMES) {
    throw new GltfExportError(`subframes must be a whole number from 0 to ${MAX_SUBFRAMES}, not ${subframes}`);
  }
  if (!(aspectRatio > 0) || !Number.isFinite(aspectRatio)) throw new GltfExportError(`the aspect ratio must be above 0, not ${aspectRatio}`);

  const objects = scene.objects.filter((o) => options.includeHidden || o.visible);
  const evaluator = new Evaluator(scene);
  try {
    const builder = new GltfBuilder();
    const names = uniqueNames(objects.map((o) => o.name));
    const nodes: GltfNode[] = [];
    const sceneNodes: number[] = [];
    const samplers: { input: number; output: number; interpolation: string }[] = [];
    const channels: { sampler: number; target: { node: number; path: Path } }[] = [];
    const tracks = { STEP: 0, LINEAR: 0, CUBICSPLINE: 0, sampled: 0 };
    const toSample: SampleRequest[] = [];
    const meshes = new MeshLibrary(builder);
    const cameras: object[] = [];
    // Tracks on the same times share one accessor of them: keyed tracks by their frames, sampled ones by their array.
    const keyedInputs = new Map<string, number>();
    const sampledInputs = new Map<Float32Array, number>();

    const addChannel = (node: number, path: Path, input: number, output: number, interpolation: string) => {
      samplers.push({ input, output, interpolation });
      channels.push({ sampler: samplers.length - 1, target: { node, path } });
    };
    /** Adds a track written from the keys; false when its times are too close for 32-bit floats (then it is sampled). */
    const addKeyTrack = (node: number, path: Path, track: KeyTrack): boolean => {
      const key = track.frames.join(',');
      let input = keyedInputs.get(key);
      if (input === undefined) {
        const times = Float32Array.from(track.frames, (f) => gltfTime(f, start, fps));
        for (let i = 1; i < times.length; i++) if (!(times[i]! > times[i - 1]!)) return false;
        input = builder.addAnimationData(times, 'SCALAR', true);
        keyedInputs.set(key, input);
      }
      addChannel(node, path, input, builder.addAnimationData(track.values, 'VEC3'), track.interpolation);
      tracks[track.interpolation]++;
      return true;
    };

    objects.forEach((object, i) => {
      const node: GltfNode = { name: names[i]! };
      const index = nodes.push(node) - 1;
      sceneNodes.push(index);
      if (!object.visible) node.extras = { visible: false };
      const p = object.pivot;
      const pivot = [p.x, p.y, p.z];
      const value = (base: number, offsets: readonly number[]) => (c: number, frame: number) =>
        evaluator.evaluateChannel(object.id, base + c, frame) + offsets[c]!;

      const translate = value(0, pivot);
      node.translation = [0, 1, 2].map((c) => translate(c, start));
      const translation = exactTrack(object.channels.slice(0, 3), translate, start, end, fps);
      if (translation === null || (translation !== 'static' && !addKeyTrack(index, 'translation', translation))) {
        toSample.push({ node: index, path: 'translation', object });
      }

      if (object.usesRotationAndScale) {
        const grow = value(6, [0, 0, 0]);
        node.scale = [0, 1, 2].map((c) => grow(c, start));
        const scale = exactTrack(object.channels.slice(6, 9), grow, start, end, fps);
        if (scale === null || (scale !== 'static' && !addKeyTrack(index, 'scale', scale))) {
          toSample.push({ node: index, path: 'scale', object });
        }
        const turn = value(3, [0, 0, 0]);
        const q = eulerQuaternion(turn(0, start), turn(1, start), turn(2, start), object.rotationOrder, new Quaternion());
        node.rotation = q.toArray() as number[];
        if (object.channels.slice(3, 6).some((c) => c.keyCount > 0)) {
          toSample.push({ node: index, path: 'rotation', object });
        }
      } else if (object.type === 'Camera') {
        const target = object.target === null ? undefined : scene.object(object.target);
        if (target) {
          const tp = target.pivot;
          const at = [tp.x, tp.y, tp.z].map((offset, c) => evaluator.evaluateChannel(target.id, c, start) + offset);
          const eye = new Vector3(...node.translation);
          const aim = new Vector3(...at);
          node.rotation = aimQuaternion(eye, aim, new Quaternion()).toArray() as number[];
          if ([object, target].some((o) => o.channels.slice(0, 3).some((c) => c.keyCount > 0))) {
            toSample.push({ node: index, path: 'rotation', object });
          }
        }
        cameras.push({
          name: names[i],
          type: 'perspective',
          perspective: { yfov: CAMERA_LENS.fov * DEGREES, aspectRatio, znear: CAMERA_LENS.near, zfar: CAMERA_LENS.far },
        });
        node.camera = cameras.length - 1;
      }

      if (isMeshType(object.type)) {
        const mesh = meshes.mesh(object.type, object);
        if (p.x === 0 && p.y === 0 && p.z === 0) {
          node.mesh = mesh;
        } else {
          node.children = [nodes.push({ name: `${names[i]}.mesh`, translation: [-p.x, -p.y, -p.z], mesh }) - 1];
        }
      }
      dropIdentity(node);
    });

    if (toSample.length > 0) {
      const sampled = sampleTracks(scene, evaluator, toSample, { start, end, subframes, framesPerSecond: fps });
      for (const track of sampled) {
        let input = sampledInputs.get(track.times);
        if (input === undefined) {
          input = builder.addAnimationData(track.times, 'SCALAR', true);
          sampledInputs.set(track.times, input);
        }
        addChannel(track.node, track.path, input, builder.addAnimationData(track.values, track.path === 'rotation' ? 'VEC4' : 'VEC3'), track.interpolation);
      }
      tracks.sampled = sampled.length;
    }

    const json: GltfJson = {
      asset: { version: '2.0', generator: 'Animation Playground' },
      scene: 0,
      scenes: [sceneNodes.length > 0 ? { name: options.name ?? 'Scene', nodes: sceneNodes } : { name: options.name ?? 'Scene' }],
    };
    if (nodes.length > 0) json.nodes = nodes;
    if (meshes.meshes.length > 0) Object.assign(json, { meshes: meshes.meshes, materials: meshes.materials });
    if (cameras.length > 0) json.cameras = cameras;
    if (channels.length > 0) json.animations = [{ name: options.name ?? 'Animation', samplers, channels }];
    if (builder.accessors.length > 0) {
      Object.assign(json, { accessors: builder.accessors, bufferViews: builder.bufferViews, buffers: [{ byteLength: builder.bufferByteLength }] });
    }
    const buffer = builder.bytes();
    const bytes = options.format === 'gltf' ? encodeGltfJson(json, buffer) : encodeGlb(json, buffer);
    return { bytes, tracks };
  } finally {
    evaluator.dispose();
  }
}

interface GltfNode {
  name: string;
  translation?: number[];
  rotation?: number[];
  scale?: number[];
  mesh?: number;
  camera?: number;
  children?: number[];
  extras?: object;
}

interface GltfJson {
  asset: object;
  scene: number;
  scenes: object[];
  nodes?: GltfNode[];
  cameras?: object[];
  animations?: object[];
  buffers?: { byteLength: number; uri?: string }[];
}

/** glTF leaves out a transform that changes nothing; so do we, so that files stay small and readable. */
function dropIdentity(node: GltfNode): void {
  const is = (v: number[] | undefined, identity: number[]) => v !== undefined && v.every((x, i) => x === identity[i]);
  if (is(node.translation, [0, 0, 0])) delete node.translation;
  if (is(node.rotation, [0, 0, 0, 1])) delete node.rotation;
  if (is(node.scale, [1, 1, 1])) delete node.scale;
}
