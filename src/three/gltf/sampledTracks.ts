import { type Channel, KEY_STRIDE, KeyField, easingAt, interpolationAt } from '../../core/Channel.js';
import { easeCorners, easeVerticals } from '../../core/easing.js';
import type { Evaluator } from '../../core/Evaluator.js';
import type { Scene } from '../../core/Scene.js';
import type { SceneObject } from '../../core/SceneObject.js';
import { type Easing, type EasingInterpolation, isEased } from '../../core/types.js';
import { withDependencies, worldMatrices } from '../../core/worldPose.js';

export type NodePath = 'translation' | 'rotation' | 'scale';

/** Where a track's values go: a property of a node, or a JSON pointer into the document (KHR_animation_pointer). */
export type TrackTarget = { readonly node: number; readonly path: NodePath } | { readonly pointer: string };

/** Where a pass keeps an object's values (Evaluator order) and its node's matrix. */
export interface PassLayout {
  valueOffset(object: SceneObject): number;
  matrixOffset(object: SceneObject): number;
}

/**
 * A track's value in one evaluation: from the channels' values and the matrices of the nodes (each object's in its
 * parent's frame), `width` numbers into `out`.
 */
export type TrackReader = (values: Float64Array, matrices: Float64Array, out: Float64Array) => void;

/** A track that no sampler writes exactly from the keys. */
export interface SampleRequest {
  readonly target: TrackTarget;
  /** Numbers per value: 4 for a quaternion or a base colour, 3 for a vector or a light's colour, 1 for a number. */
  readonly width: number;
  /** The objects whose values it reads (an aimed camera's rotation reads its target's too). */
  readonly objects: readonly SceneObject[];
  /** Their channels whose keys shape it: where they jump, turn sharply or stand vertical, it takes samples. */
  readonly channels: readonly Channel[];
  /** How it reads its value in a pass laid out as `layout`. */
  reader(layout: PassLayout): TrackReader;
}

/** The samples of one track: glTF times (seconds from the first frame) and values. */
export interface SampledTrack {
  readonly request: SampleRequest;
  /** Tracks without a jump share one array of times: one accessor in the file. */
  times: Float32Array;
  /** Per sample an in-tangent, the value and an out-tangent (per second), `width` numbers each. */
  interpolation: 'CUBICSPLINE';
  values: Float32Array;
}

export interface SampleRange {
  start: number;
  end: number;
  subframes: number;
  framesPerSecond: number;
}

/** glTF's time of a frame: seconds from the first frame, rounded down to 32 bits so a key's time is never late. */
export function gltfTime(frame: number, start: number, framesPerSecond: number): number {
  const seconds = (frame - start) / framesPerSecond;
  const rounded = Math.fround(seconds);
  return rounded > seconds ? previousFloat32(rounded) : rounded;
}

/** The frames of the regular samples: start, then 1 / (subframes + 1) apart, and end. */
export function sampleFrames({ start, end, subframes }: SampleRange): number[] {
  const perFrame = subframes + 1;
  const steps = Math.floor((end - start) * perFrame + 1e-9);
  const frames = Array.from({ length: steps + 1 }, (_, j) => start + j / perFrame);
  if (frames[frames.length - 1]! < end) frames.push(end);
  return frames;
}

/**
 * Samples every requested track at every frame (and subframe) as cubic Hermite samples whose tangents are the
 * curve's own slopes on either side (from evaluations a ten-thousandth of a frame before and after), so that between
 * two frames the glTF follows the curve instead of cutting its corners. Each evaluation goes through the world pose
 * (worldMatrices), so a node's samples are the editor's matrices. Rotations are quaternions (three.js and Blender
 * normalise what they interpolate), each in the hemisphere of the one before so that playback turns the short way.
 * Where a channel may jump at a key (the end of a CONSTANT segment, or of an eased one, whose equations stop just
 * short of their end value), the track gets one more sample JUMP_LEAD before the key, holding the value from
 * before it; where it turns sharply (BOUNCE's landings) or stands vertical (CIRC) it gets a sample there.
 */
export function sampleTracks(scene: Scene, evaluator: Evaluator, requests: readonly SampleRequest[], range: SampleRange): SampledTrack[] {
  const baseFrames = sampleFrames(range);
  const base = grid(baseFrames, { jumps: [], corners: [], verticals: [] }, range);
  const sources = requests.map((request) => {
    const { channels } = request;
    const jumps = jumpFrames(channels, range);
    const corners = easedFrames(channels, easeCorners, range);
    const verticals = easedFrames(channels, easeVerticals, range);
    // Toward a vertical slope the curve goes like a square root, which no cubic over a frame follows: samples
    // closing in on it, each four times nearer, keep every interval's error below 1e-4 of the segment's change.
    corners.push(...easedFrames(channels, approachesToVertical, range));
    const own = jumps.length > 0 || corners.length > 0 || verticals.length > 0;
    return { request, grid: own ? grid(baseFrames, { jumps, corners, verticals }, range) : base };
  });

  const tracks: SampledTrack[] = [];
  const plain = sources.filter((s) => s.grid === base).map((s) => s.request);
  // Tracks on the regular grid: the whole scene is evaluated once per sample and each track takes its part.
  if (plain.length > 0) {
    tracks.push(...samplePass(scene, evaluator, plain, base, (frame, out) => evaluator.evaluate(frame, out), range.framesPerSecond));
  }
  // Tracks with jumps have grids of their own: only their objects' channels are evaluated, at their times.
  for (const source of sources) {
    if (source.grid === base) continue;
    const objects = passObjects(scene, [source.request]);
    const fill = (frame: number, out: Float64Array) => {
      for (const object of objects) {
        const offset = evaluator.offsetOf(object.id);
        for (let c = 0; c < object.channels.length; c++) out[offset + c] = evaluator.evaluateChannel(object.id, c, frame);
      }
    };
    tracks.push(...samplePass(scene, evaluator, [source.request], source.grid, fill, range.framesPerSecond));
  }
  return tracks;
}

/** The objects a pass poses: those its tracks read, and what they are posed from (their parents and targets). */
function passObjects(scene: Scene, requests: readonly SampleRequest[]): SceneObject[] {
  const objects = new Map<number, SceneObject>();
  for (const request of requests) for (const object of request.objects) objects.set(object.id, object);
  return withDependencies([...objects.values()], (id) => scene.object(id));
}

/** The sample times of a track: the frames it is sampled at, their glTF times, and what happens at each. */
interface Grid {
  frames: number[];
  times: Float32Array;
  /** Per sample, JUMP, BEFORE_JUMP and VERTICAL as bits. */
  marks: Uint8Array;
}

/** A sample that starts a new value: its in-tangent is meaningless. */
const JUMP = 1;
/**
 * Frames between a jump and the sample before it that holds the value from before: Blender's importer takes keys
 * closer than about 1e-4 frames for one (a sample a 32-bit step before the jump made frame 24 show the old value).
 */
export const JUMP_LEAD = 1e-3;
/** The sample JUMP_LEAD before a jump: its out-tangent is meaningless. */
const BEFORE_JUMP = 2;
/** A sample where the curve stands vertical: its tangents are bounded by the neighbouring chords. */
const VERTICAL = 4;

/** Frames beyond the regular samples that a track takes. */
interface Features {
  jumps: readonly number[];
  corners: readonly number[];
  verticals: readonly number[];
}

function grid(baseFrames: readonly number[], { jumps, corners, verticals }: Features, range: SampleRange): Grid {
  const { start, framesPerSecond: fps } = range;
  const merged = [...new Set([...baseFrames, ...jumps, ...corners, ...verticals])].sort((a, b) => a - b);
  const jumpSet = new Set(jumps);
  const verticalSet = new Set(verticals);
  const frames: number[] = [];
  const times: number[] = [];
  const marks: number[] = [];
  for (const frame of merged) {
    const time = gltfTime(frame, start, fps);
    const vertical = verticalSet.has(frame) ? VERTICAL : 0;
    if (jumpSet.has(frame)) {
      const before = gltfTime(frame - JUMP_LEAD, start, fps);
      if (times.length === 0 || before > times[times.length - 1]!) {
        frames.push(start + before * fps);
        times.push(before);
        marks.push(BEFORE_JUMP | vertical);
      }
    }
    // Frames closer than 32-bit times tell apart (far into a long range) keep the first one's sample.
    if (times.length > 0 && !(time > times[times.length - 1]!)) continue;
    frames.push(frame);
    times.push(time);
    marks.push((jumpSet.has(frame) ? JUMP : 0) | vertical);
  }
  return { frames, times: Float32Array.from(times), marks: Uint8Array.from(marks) };
}

/** A ten-thousandth of a frame: near enough for a slope good to 1e-4 of itself, far enough for no rounding trouble. */
const SLOPE_STEP = 1e-4;

function samplePass(
  scene: Scene,
  evaluator: Evaluator,
  requests: readonly SampleRequest[],
  { frames, times, marks }: Grid,
  fill: (frame: number, out: Float64Array) => void,
  framesPerSecond: number,
): SampledTrack[] {
  const n = frames.length;
  const objects = passObjects(scene, requests);
  const offsets = Int32Array.from(objects, (o) => evaluator.offsetOf(o.id));
  const matrixIndex = new Map(objects.map((o, i) => [o.id, i * 16]));
  const layout: PassLayout = { valueOffset: (o) => evaluator.offsetOf(o.id), matrixOffset: (o) => matrixIndex.get(o.id)! };
  const tracks = requests.map((request) => ({
    track: { request, times, interpolation: 'CUBICSPLINE', values: new Float32Array(n * 3 * request.width) } satisfies SampledTrack,
    read: request.reader(layout),
    width: request.width,
    rotation: 'path' in request.target && request.target.path === 'rotation',
  }));
  const length = evaluator.outputLength;
  const [now, before, after] = [0, 1, 2].map(() => new Float64Array(length));
  // The readers take each node's matrix in its parent's frame: the local matrices of the world pose.
  const world = new Float64Array(objects.length * 16);
  const [localNow, localBefore, localAfter] = [0, 1, 2].map(() => new Float64Array(objects.length * 16));
  const [v0, vb, va] = [0, 1, 2].map(() => new Float64Array(4));
  const pose = (frame: number, values: Float64Array, local: Float64Array) => {
    fill(frame, values);
    worldMatrices(objects, values, offsets, world, local);
  };
  const perSecond = framesPerSecond / SLOPE_STEP;
  for (let j = 0; j < n; j++) {
    const frame = frames[j]!;
    pose(frame, now!, localNow!);
    pose(frame - SLOPE_STEP, before!, localBefore!);
    pose(frame + SLOPE_STEP, after!, localAfter!);
    // At a jump the value is the next piece's already, so the slope coming in is meaningless there (and kept 0).
    const into = j > 0 && (marks[j]! & JUMP) === 0 ? perSecond : 0;
    const onward = j < n - 1 && (marks[j]! & BEFORE_JUMP) === 0 ? perSecond : 0;
    for (const { track, read, width, rotation } of tracks) {
      const out = track.values;
      const k = j * 3 * width;
      read(now!, localNow!, v0!);
      read(before!, localBefore!, vb!);
      read(after!, localAfter!, va!);
      if (rotation) {
        // Each quaternion in the hemisphere of the sample before, so that playback turns the short way; the points a
        // slope is taken from in the hemisphere of their sample.
        if (j > 0) alignQuaternion(v0!, out, k - 2 * width);
        alignQuaternion(vb!, v0!, 0);
        alignQuaternion(va!, v0!, 0);
      }
      for (let c = 0; c < width; c++) {
        out[k + c] = (v0![c]! - vb![c]!) * into;
        out[k + width + c] = v0![c]!;
        out[k + 2 * width + c] = (va![c]! - v0![c]!) * onward;
      }
    }
  }
  const result = tracks.map((t) => t.track);
  for (const track of result) limitTangents(track, marks);
  return result;
}

/**
 * At a sample where the curve stands vertical, caps each tangent that runs the way its interval rises at three
 * times the interval's mean slope (Fritsch and Carlson's bound): the curve's own slope there is far steeper than any
 * cubic over a whole interval can follow without overshooting, and within the bound a stretch that only rises
 * between two samples also only rises in between.
 */
function limitTangents({ times, values, request }: SampledTrack, marks: Uint8Array): void {
  const w = request.width;
  const cap = (index: number, slope: number) => {
    if (values[index]! * slope > 0 && Math.abs(values[index]!) > 3 * Math.abs(slope)) values[index] = 3 * slope;
  };
  for (let i = 0; i + 1 < times.length; i++) {
    if (((marks[i]! | marks[i + 1]!) & VERTICAL) === 0) continue;
    const dt = times[i + 1]! - times[i]!;
    for (let c = 0; c < w; c++) {
      const slope = (values[(i + 1) * 3 * w + w + c]! - values[i * 3 * w + w + c]!) / dt;
      if ((marks[i]! & VERTICAL) !== 0) cap(i * 3 * w + 2 * w + c, slope);
      if ((marks[i + 1]! & VERTICAL) !== 0) cap((i + 1) * 3 * w + c, slope);
    }
  }
}

/** Negates quaternion `q` when it lies in the other hemisphere from the one at `reference[offset]`. */
function alignQuaternion(q: Float64Array, reference: ArrayLike<number>, offset: number): void {
  const dot = q[0]! * reference[offset]! + q[1]! * reference[offset + 1]! + q[2]! * reference[offset + 2]! + q[3]! * reference[offset + 3]!;
  if (dot < 0) for (let c = 0; c < 4; c++) q[c] = -q[c]!;
}

/** The frames inside (start, end] where a channel may jump: keys that end a CONSTANT segment or an eased one. */
function jumpFrames(channels: readonly Channel[], { start, end }: SampleRange): number[] {
  const frames: number[] = [];
  for (const channel of channels) {
    const data = channel.data;
    for (let k = 1; k < channel.keyCount; k++) {
      const frame = channel.frame(k);
      if (frame <= start || frame > end) continue;
      const interpolation = interpolationAt(data, k - 1);
      const held = interpolation === 'CONSTANT' && data[k * KEY_STRIDE + KeyField.value] !== data[(k - 1) * KEY_STRIDE + KeyField.value];
      if (held || isEased(interpolation)) frames.push(frame);
    }
  }
  return frames;
}

const APPROACH_STEPS = Array.from({ length: 10 }, (_, k) => 0.5 / 4 ** (k + 1));

/** Fractions of a segment closing in on each vertical slope from inside the segment. */
function approachesToVertical(interpolation: EasingInterpolation, easing: Easing): number[] {
  return easeVerticals(interpolation, easing).flatMap((v) => APPROACH_STEPS.flatMap((d) => [v - d, v + d].filter((f) => f > 0 && f < 1)));
}

/** The frames inside (start, end) of the points `at` finds in eased segments (easeCorners, easeVerticals). */
function easedFrames(channels: readonly Channel[], at: (i: EasingInterpolation, e: Easing) => readonly number[], { start, end }: SampleRange): number[] {
  const frames: number[] = [];
  for (const channel of channels) {
    const data = channel.data;
    for (let k = 0; k < channel.keyCount - 1; k++) {
      const interpolation = interpolationAt(data, k);
      if (!isEased(interpolation)) continue;
      const from = channel.frame(k);
      const duration = channel.frame(k + 1) - from;
      for (const fraction of at(interpolation, easingAt(data, k))) {
        const frame = from + fraction * duration;
        if (frame > start && frame < end) frames.push(frame);
      }
    }
  }
  return frames;
}

const FLOAT = new Float32Array(1);
const BITS = new Int32Array(FLOAT.buffer);

/** The largest 32-bit float below a positive one (or 0 stays 0: glTF times do not go below the first frame). */
function previousFloat32(x: number): number {
  if (x <= 0) return 0;
  FLOAT[0] = x;
  BITS[0]! -= 1;
  return FLOAT[0]!;
}
