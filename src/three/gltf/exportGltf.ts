import { Evaluator } from '../../core/Evaluator.js';
import { hasProperty, propertyOffset } from '../../core/kinds.js';
import type { Scene } from '../../core/Scene.js';
import type { SceneObject } from '../../core/SceneObject.js';
import { multiplyAffine } from '../../core/matrix.js';
import { BLENDER_NAME_BYTES, uniqueName, uniqueNames } from '../../core/uniqueNames.js';
import { worldMatrices } from '../../core/worldPose.js';
import { encodeGlb, encodeGltfJson } from './container.js';
import { type KeyTrack, exactTrack } from './exactTrack.js';
import { GltfBuilder } from './GltfBuilder.js';
import { KIND_VIEWS } from '../kindViews.js';
import { BASE_COLOR, type GltfProperty, MATERIAL_PROPERTIES, cameraProperties, lightProperties, writeAt } from './gltfProperties.js';
import { MeshLibrary } from './MeshLibrary.js';
import { type NodeTransform, affineNodes, nodeRotation, nodeScale, nodeTranslation } from './nodePose.js';
import { type NodePath, type SampleRequest, type SamplingReport, SamplingError, type TrackTarget, gltfTime, sampleTracks } from './sampledTracks.js';
import { followedPath, isAnimated, nodeTrack, pointerTrack, propertyChannels, propertyValues, rotationSources, scaleSigns } from './trackRequests.js';

export interface GltfExportOptions {
  /** The first and last frame of the animation (default: the scene's range). glTF time 0 is `start`. */
  start?: number;
  end?: number;
  /**
   * Export hidden objects too, hidden through KHR_node_visibility (and marked `extras.visible: false`); by default
   * they are left out.
   */
  includeHidden?: boolean;
  /**
   * Write Beziers whose time runs evenly as CUBICSPLINE keys, exact in engines that honour the tangents, and the
   * smallest file (default false: such tracks are sampled at every frame, as Blender's importer, which drops
   * CUBICSPLINE tangents, then shows every frame as the editor does). Held values and straight lines are written
   * from their keys either way: every importer plays STEP and LINEAR exactly.
   */
  exactKeys?: boolean;
  /**
   * How far glTF's own interpolation of a sampled track may stray from the editor's curves anywhere in the range
   * (default DEFAULT_TOLERANCE): in the track's units, relative for values beyond 1. Sampling splits the frames
   * where it must to stay within it.
   */
  tolerance?: number;
  /** The animation's name, usually the scene file's (default "Animation"). */
  name?: string;
  /** Width over height of the cameras' pictures (default: the scene's render settings', as its renders have). */
  aspectRatio?: number;
  /** 'glb' (binary, default) or 'gltf' (JSON with the buffer embedded). */
  format?: 'glb' | 'gltf';
  /** Told how far sampling has come, from 0 to 1, as it goes (the rest of the export takes a fraction of its time). */
  onProgress?: (fraction: number) => void;
}

/** What an export wrote, besides its bytes: how many tracks took which sampler. */
export interface GltfExport {
  bytes: Uint8Array;
  tracks: { STEP: number; LINEAR: number; CUBICSPLINE: number; sampled: number };
  /** How the sampled tracks were sampled: samples, intervals split below a frame, and any where the bound was unmet. */
  sampling: SamplingReport;
}

/** An export that cannot be made (an empty range, options out of bounds); nothing is written. */
export class GltfExportError extends Error {}

/** The default bound of sampled tracks: a tenth of a millimetre in a scene of metres, 0.01° of turn. */
export const DEFAULT_TOLERANCE = 1e-4;

/** The bounds of the tolerance: below 1e-6 32-bit floats no longer hold it; above 1 a track would be a sketch. */
export const TOLERANCE_RANGE = { min: 1e-6, max: 1 } as const;

/** At most this many samples a track (11.5 hours at 24 frames a second): beyond, buffers outgrow what is written. */
export const MAX_SAMPLES = 1_000_000;

/**
 * Writes a scene as glTF 2.0: one node per object (named after it, made unique as Blender does), meshes with the
 * viewport's geometry and a metallic-roughness material of the object's colour, cameras as perspective cameras,
 * lights as KHR_lights_punctual lights, locators as empty nodes, and one animation.
 *
 * Nodes are posed by the world pose (worldPose.ts): an object's node carries its own matrix L·T(p) in its parent's
 * frame, and its mesh, camera or light sits in it, or in a child node at T(−p) when it has a pivot p, so that what
 * it shows is placed by its world matrix W. A node's rotation and scale are L's, split (nodePose.ts). A child's node
 * hangs from its parent's, through nodes for the parent's T(−p) and the child's parent inverse (two nodes where that
 * shears, one where not), so that the product of the nodes is W exactly; hidden parents of what is exported are
 * exported as nodes without content. Translation and scale are written from the keys where
 * a sampler does that exactly (STEP for held values, LINEAR for straight lines, CUBICSPLINE for Beziers whose time
 * runs evenly): the node's translation is the object's plus its pivot whatever its rotation, and its scale the
 * object's. Otherwise they are sampled as CUBICSPLINE to the tolerance (sampledTracks: every whole frame, every
 * break and jump of the curves, and between frames where the file would stray), and so are rotations, as quaternions (glTF has no Euler angles, and it interpolates quaternions as a whole where
 * Blender's quaternion mode has a curve per component; see sampledTracks). Animated colours, light intensities, spot cones and focal lengths are
 * sampled the same way into KHR_animation_pointer channels.
 */
export function exportGltf(scene: Scene, options: GltfExportOptions = {}): GltfExport {
  const { frameStart, frameEnd, framesPerSecond: fps } = scene.time;
  const start = options.start ?? frameStart;
  const end = options.end ?? frameEnd;
  const tolerance = options.tolerance ?? DEFAULT_TOLERANCE;
  const aspectRatio = options.aspectRatio ?? scene.render.width / scene.render.height;
  if (!Number.isFinite(start) || !Number.isFinite(end) || end <= start) {
    // One frame makes samplers of one sample, which glTF's cubic splines cannot be.
    throw new GltfExportError(`the frame range ${start}:${end} ${end === start ? 'holds one frame' : 'is empty'}: END must be after START`);
  }
  if (!(tolerance >= TOLERANCE_RANGE.min && tolerance <= TOLERANCE_RANGE.max)) {
    throw new GltfExportError(`the tolerance must be from ${TOLERANCE_RANGE.min} to ${TOLERANCE_RANGE.max}, not ${tolerance}`);
  }
  const samples = Math.floor(end - start) + 2;
  if (samples > MAX_SAMPLES) {
    throw new GltfExportError(`frames ${start}:${end} take ${samples} samples a track, more than the ${MAX_SAMPLES} a file holds here`);
  }
  // Times are 32-bit floats: the last two frames must be told apart there.
  const last = (end - start) / fps;
  if (!(Math.fround(last) > Math.fround(last - 1 / fps))) {
    throw new GltfExportError(`at ${fps} frames a second, the frames of ${start}:${end} are closer in time than a glTF file's 32-bit times tell apart`);
  }
  if (!(aspectRatio > 0) || !Number.isFinite(aspectRatio)) throw new GltfExportError(`the aspect ratio must be above 0, not ${aspectRatio}`);

  // What is shown, and the parents above it, which carry it even when hidden themselves.
  const shown = scene.objects.filter((o) => options.includeHidden || o.visible);
  const exported = new Set<number>();
  for (const o of shown) for (let at: SceneObject | undefined = o; at !== undefined; at = at.parent === null ? undefined : scene.object(at.parent)) exported.add(at.id);
  const objects = scene.objects.filter((o) => exported.has(o.id));
  const showsContent = new Set(shown.map((o) => o.id));
  const evaluator = new Evaluator(scene);
  try {
    // The pose at the first frame: the nodes' and the document's values where nothing animates them. A node holds
    // its object's own matrix in its parent's frame (the local matrices of the world pose).
    const posed = evaluator.objectIds.map((id) => scene.requireObject(id));
    const offsets = evaluator.objectOffsets;
    const first = new Float64Array(evaluator.outputLength);
    evaluator.evaluate(start, first);
    const local = new Float64Array(posed.length * 16);
    worldMatrices(posed, first, offsets, new Float64Array(posed.length * 16), local);
    const posedIndex = new Map(posed.map((o, i) => [o.id, i]));

    const builder = new GltfBuilder();
    // Unique within the 63 bytes of a name Blender keeps: longer names that differ only past them stay apart there.
    const names = uniqueNames(
      objects.map((o) => o.name),
      BLENDER_NAME_BYTES,
    );
    // The nodes an object brings besides its own ("Ball.mesh", "Wheel.inverse") are named apart from every object's.
    const taken = new Set(names);
    const extraName = (name: string) => {
      const unique = uniqueName(name, taken, BLENDER_NAME_BYTES);
      taken.add(unique);
      return unique;
    };
    const nodeOf = new Map<number, number>();
    const nodes: GltfNode[] = [];
    const sceneNodes: number[] = [];
    const samplers: { input: number; output: number; interpolation: string }[] = [];
    const channels: { sampler: number; target: GltfTarget }[] = [];
    const tracks = { STEP: 0, LINEAR: 0, CUBICSPLINE: 0, sampled: 0 };
    const toSample: SampleRequest[] = [];
    const meshes = new MeshLibrary(builder);
    const cameras: Record<string, unknown>[] = [];
    const lights: Record<string, unknown>[] = [];
    // Tracks on the same times share one accessor of them: keyed tracks by their frames, sampled ones by their array.
    const keyedInputs = new Map<string, number>();
    const sampledInputs = new Map<Float32Array, number>();

    const addChannel = (target: TrackTarget, input: number, output: number, interpolation: string) => {
      samplers.push({ input, output, interpolation });
      const gltfTarget: GltfTarget = 'node' in target
        ? { node: target.node, path: target.path }
        : { path: 'pointer', extensions: { KHR_animation_pointer: { pointer: target.pointer } } };
      channels.push({ sampler: samplers.length - 1, target: gltfTarget });
    };
    /** Adds a track written from the keys; false when its times are too close for 32-bit floats (then it is sampled). */
    const addKeyTrack = (node: number, path: NodePath, track: KeyTrack): boolean => {
      const key = track.frames.join(',');
      let input = keyedInputs.get(key);
      if (input === undefined) {
        const times = Float32Array.from(track.frames, (f) => gltfTime(f, start, fps));
        for (let i = 1; i < times.length; i++) if (!(times[i]! > times[i - 1]!)) return false;
        input = builder.addAnimationData(times, 'SCALAR', true);
        keyedInputs.set(key, input);
      }
      addChannel({ node, path }, input, builder.addAnimationData(track.values, 'VEC3'), track.interpolation);
      tracks[track.interpolation]++;
      return true;
    };
    /**
     * Translation or scale from the keys where a sampler writes them exactly, else sampled; nothing when static. A
     * follower's place is the path's, never its keys' alone: always sampled.
     */
    const addVectorTrack = (object: SceneObject, node: number, path: 'translation' | 'scale') => {
      if (path === 'translation' && followedPath(scene, object) !== undefined) {
        if (isAnimated(rotationSources(scene, object))) toSample.push(nodeTrack(scene, object, node, path));
        return;
      }
      const base = propertyOffset(object.type, path)!;
      const add = path === 'translation' ? [object.pivot.x, object.pivot.y, object.pivot.z] : [0, 0, 0];
      const value = (c: number, frame: number) => evaluator.evaluateChannel(object.id, base + c, frame) + add[c]!;
      const exact = exactTrack(propertyChannels(object, path), value, start, end, fps);
      const track = exact !== 'static' && exact?.interpolation === 'CUBICSPLINE' && !options.exactKeys ? null : exact;
      if (track === null || (track !== 'static' && !addKeyTrack(node, path, track))) toSample.push(nodeTrack(scene, object, node, path));
    };
    /** Writes a material's, camera's or light's properties at the first frame, and samples those that are animated. */
    const addProperties = (object: SceneObject, json: Record<string, unknown>, pointer: string, properties: readonly GltfProperty[]) => {
      const value = propertyValues(object, offsets[posedIndex.get(object.id)!]!)(first);
      const out = new Float64Array(4);
      for (const property of properties) {
        property.compute(value, out);
        writeAt(json, property.path, property.width === 1 ? out[0]! : Array.from(out.subarray(0, property.width)));
        if (isAnimated(property.properties.flatMap((p) => propertyChannels(object, p)))) {
          toSample.push(pointerTrack(object, `${pointer}${property.path}`, property));
        }
      }
    };

    const hasChildren = new Set(objects.flatMap((o) => (o.parent === null ? [] : [o.parent])));
    let hiddenContent = false;
    objects.forEach((object, i) => {
      const node: GltfNode = { name: names[i]! };
      const index = nodes.push(node) - 1;
      nodeOf.set(object.id, index);
      if (!object.visible) node.extras = { visible: false };
      const at = posedIndex.get(object.id)!;
      const signs = scaleSigns(object)(first, offsets[at]!, new Float64Array(3));
      node.translation = pose(nodeTranslation, local, at, object.localPivot, 3);
      addVectorTrack(object, index, 'translation');
      if (hasProperty(object.type, 'scale')) {
        node.scale = pose(nodeScale, local, at, signs, 3);
        addVectorTrack(object, index, 'scale');
      }
      node.rotation = pose(nodeRotation, local, at, signs, 4);
      if (isAnimated(rotationSources(scene, object))) toSample.push(nodeTrack(scene, object, index, 'rotation'));
      if (!showsContent.has(object.id)) {
        dropIdentity(node);
        return;
      }

      // What the object shows (its kind's record says), and what its node's child is named after when it has a
      // pivot ("Ball.mesh").
      const content: Omit<GltfNode, 'name'> = {};
      const gltf = KIND_VIEWS[object.type].gltf;
      const shows = gltf.content === 'none' ? '' : gltf.content;
      if (gltf.content === 'mesh') {
        const ownColour = isAnimated(propertyChannels(object, 'color'));
        const factor = new Float64Array(4);
        BASE_COLOR.compute(propertyValues(object, offsets[at]!)(first), factor);
        const { mesh, material } = meshes.mesh(gltf.shape, Array.from(factor), ownColour ? names[i] : undefined);
        if (ownColour) addProperties(object, meshes.materials[material] as Record<string, unknown>, `/materials/${material}`, MATERIAL_PROPERTIES);
        content.mesh = mesh;
      } else if (gltf.content === 'camera') {
        const camera: Record<string, unknown> = { name: names[i], type: 'perspective', perspective: { aspectRatio } };
        cameras.push(camera);
        addProperties(object, camera, `/cameras/${cameras.length - 1}`, cameraProperties(aspectRatio));
        content.camera = cameras.length - 1;
      } else if (gltf.content === 'light') {
        const light: Record<string, unknown> = { name: names[i], type: gltf.light };
        lights.push(light);
        addProperties(object, light, `/extensions/KHR_lights_punctual/lights/${lights.length - 1}`, lightProperties(gltf.light));
        content.extensions = { KHR_lights_punctual: { light: lights.length - 1 } };
      }

      // A hidden object's content is hidden through KHR_node_visibility, which hides a node's descendants too: a
      // hidden object with children shows them, so its content then goes on a node of its own, as a pivot's does.
      const p = object.localPivot;
      const hidden = !object.visible;
      if (shows !== '') {
        const apart = p.x !== 0 || p.y !== 0 || p.z !== 0 || (hidden && hasChildren.has(object.id));
        const holder: Omit<GltfNode, 'name'> = apart ? { translation: [-p.x, -p.y, -p.z], ...content } : content;
        if (hidden) {
          holder.extensions = { ...holder.extensions, KHR_node_visibility: { visible: false } };
          hiddenContent = true;
        }
        if (apart) addChild(node, nodes.push({ name: extraName(`${names[i]}.${shows}`), ...holder }) - 1);
        else Object.assign(node, holder);
      }
      dropIdentity(node);
    });

    // The hierarchy: a child's node hangs from its parent's, through nodes for what stands between them, the
    // parent's pivot undone and the child's parent inverse (affineNodes: shear takes two).
    objects.forEach((object, i) => {
      const index = nodeOf.get(object.id)!;
      if (object.parent === null) {
        sceneNodes.push(index);
        return;
      }
      const p = scene.requireObject(object.parent).localPivot;
      const between = new Float64Array(16);
      between.set([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -p.x, -p.y, -p.z, 1]);
      if (object.parentInverse !== null) multiplyAffine(between, 0, object.parentInverse, 0, between, 0);
      let hangsFrom = nodeOf.get(object.parent)!;
      if (!between.every((v, k) => v === (k % 5 === 0 ? 1 : 0))) {
        for (const transform of affineNodes(between)) {
          const bridge: GltfNode = { name: extraName(`${names[i]}.inverse`), ...roundTransform(transform) };
          dropIdentity(bridge);
          const b = nodes.push(bridge) - 1;
          addChild(nodes[hangsFrom]!, b);
          hangsFrom = b;
        }
      }
      addChild(nodes[hangsFrom]!, index);
    });

    let sampling: SamplingReport = { samples: 0, refined: 0, unmet: 0 };
    if (toSample.length > 0) {
      let sampled;
      try {
        ({ tracks: sampled, report: sampling } = sampleTracks(scene, evaluator, toSample, { start, end, framesPerSecond: fps, tolerance }, options.onProgress));
      } catch (error) {
        throw error instanceof SamplingError ? new GltfExportError(error.message) : error;
      }
      for (const track of sampled) {
        let input = sampledInputs.get(track.times);
        if (input === undefined) {
          input = builder.addAnimationData(track.times, 'SCALAR', true);
          sampledInputs.set(track.times, input);
        }
        addChannel(track.request.target, input, builder.addAnimationData(track.values, ACCESSOR_TYPES[track.request.width]!), track.interpolation);
      }
      tracks.sampled = sampled.length;
    }

    const json: GltfJson = {
      asset: { version: '2.0', generator: 'Animation Playground' },
      scene: 0,
      scenes: [sceneNodes.length > 0 ? { name: options.name ?? 'Scene', nodes: sceneNodes } : { name: options.name ?? 'Scene' }],
    };
    const extensionsUsed: string[] = [];
    if (lights.length > 0) {
      extensionsUsed.push('KHR_lights_punctual');
      json.extensions = { KHR_lights_punctual: { lights } };
    }
    if (channels.some((c) => c.target.path === 'pointer')) extensionsUsed.push('KHR_animation_pointer');
    if (hiddenContent) extensionsUsed.push('KHR_node_visibility');
    if (extensionsUsed.length > 0) json.extensionsUsed = extensionsUsed;
    if (nodes.length > 0) json.nodes = nodes;
    if (meshes.meshes.length > 0) Object.assign(json, { meshes: meshes.meshes, materials: meshes.materials });
    if (cameras.length > 0) json.cameras = cameras;
    if (channels.length > 0) json.animations = [{ name: options.name ?? 'Animation', samplers, channels }];
    if (builder.accessors.length > 0) {
      Object.assign(json, { accessors: builder.accessors, bufferViews: builder.bufferViews, buffers: [{ byteLength: builder.bufferByteLength }] });
    }
    const buffer = builder.bytes();
    const bytes = options.format === 'gltf' ? encodeGltfJson(json, buffer) : encodeGlb(json, buffer);
    return { bytes, tracks, sampling };
  } finally {
    evaluator.dispose();
  }
}

/** The accessor type of a track's values by their width. */
const ACCESSOR_TYPES: Record<number, 'SCALAR' | 'VEC3' | 'VEC4'> = { 1: 'SCALAR', 3: 'VEC3', 4: 'VEC4' };

/**
 * One part of a node's transform at the first frame, from the world matrices, to 15 digits: the split leaves noise
 * in the last bit (a scale of 1 comes out as 0.9999999999999999), which the file need not carry.
 */
function pose<S>(
  split: (matrices: Float64Array, m: number, by: S, out: number[], o: number) => void,
  world: Float64Array,
  index: number,
  by: S,
  width: number,
): number[] {
  const out = new Array<number>(width).fill(0);
  split(world, index * 16, by, out, 0);
  return out.map((x) => Number(x.toPrecision(15)));
}

type GltfTarget = { node: number; path: NodePath } | { path: 'pointer'; extensions: { KHR_animation_pointer: { pointer: string } } };

interface GltfNode {
  name: string;
  translation?: number[];
  rotation?: number[];
  scale?: number[];
  mesh?: number;
  camera?: number;
  children?: number[];
  extensions?: object;
  extras?: object;
}

interface GltfJson {
  asset: object;
  scene: number;
  scenes: object[];
  nodes?: GltfNode[];
  cameras?: object[];
  animations?: object[];
  extensionsUsed?: string[];
  extensions?: object;
  buffers?: { byteLength: number; uri?: string }[];
}

function addChild(node: GltfNode, child: number): void {
  (node.children ??= []).push(child);
}

/** A transform to 15 digits, as the nodes' are written (see `pose`). */
function roundTransform(t: NodeTransform): Pick<GltfNode, 'translation' | 'rotation' | 'scale'> {
  const round = (v: number[]) => v.map((x) => Number(x.toPrecision(15)));
  return { translation: round(t.translation), rotation: round(t.rotation), scale: round(t.scale) };
}

/** glTF leaves out a transform that changes nothing; so do we, so that files stay small and readable. */
function dropIdentity(node: GltfNode): void {
  const is = (v: number[] | undefined, identity: number[]) => v !== undefined && v.every((x, i) => x === identity[i]);
  if (is(node.translation, [0, 0, 0])) delete node.translation;
  if (is(node.rotation, [0, 0, 0, 1])) delete node.rotation;
  if (is(node.scale, [1, 1, 1])) delete node.scale;
}
