import { type Channel, interpolationAt } from '../../core/Channel.js';
import { curveBreaks, curveVerticals } from '../../core/curveBreaks.js';
import type { Evaluator } from '../../core/Evaluator.js';
import type { Scene } from '../../core/Scene.js';
import type { SceneObject } from '../../core/SceneObject.js';
import { isEased } from '../../core/types.js';
import { withDependencies, worldMatrices } from '../../core/worldPose.js';

export type NodePath = 'translation' | 'rotation' | 'scale';

/** Where a track's values go: a property of a node, or a JSON pointer into the document (KHR_animation_pointer). */
export type TrackTarget = { readonly node: number; readonly path: NodePath } | { readonly pointer: string };

/** One channel of one object, as a sampler evaluates it. */
export interface ChannelSource {
  readonly object: SceneObject;
  /** Its index in the object's channels. */
  readonly index: number;
}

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
  /** Its channels, whose keys shape it: where they break or jump, it takes samples. */
  readonly channels: readonly ChannelSource[];
  /** Whether its reader reads the world pose's matrices (an aimed camera); else the values alone. */
  readonly posed: boolean;
  /**
   * When its components are channels of one object plus constants (a node's translation or scale), those: value
   * and slope are then the channels' own.
   */
  readonly copies?: { readonly object: SceneObject; readonly indices: readonly number[]; readonly add: readonly number[] };
  /** How it reads its value in a pass laid out as `layout`. */
  reader?(layout: PassLayout): TrackReader;
}

/** The samples of one track: glTF times (seconds from the first frame) and values. */
export interface SampledTrack {
  readonly request: SampleRequest;
  /** Tracks sampled at the whole frames alone share one array of times: one accessor in the file. */
  times: Float32Array;
  /** Per sample an in-tangent, the value and an out-tangent (per second), `width` numbers each. */
  interpolation: 'CUBICSPLINE';
  values: Float32Array;
}

export interface SampleRange {
  start: number;
  end: number;
  framesPerSecond: number;
  /**
   * How far the file's own interpolation may stray from the editor's curves: in a track's units (scene units,
   * quaternion components, a factor of scale), relative for values beyond 1.
   */
  tolerance: number;
}

/** What sampling did: samples written, and intervals where no sample spacing allowed met the bound. */
export interface SamplingReport {
  samples: number;
  /** Intervals split below the whole frames to meet the bound. */
  refined: number;
  /**
   * Intervals of MIN_INTERVAL that still miss the bound: where a curve stands vertical (CIRC's ends), which no
   * spline follows, or turns faster than floats resolve.
   */
  unmet: number;
}

/** glTF's time of a frame: seconds from the first frame, rounded down to 32 bits so a key's time is never late. */
export function gltfTime(frame: number, start: number, framesPerSecond: number): number {
  const seconds = (frame - start) / framesPerSecond;
  const rounded = Math.fround(seconds);
  return rounded > seconds ? previousFloat32(rounded) : rounded;
}

/** The whole frames from start to end, with start and end themselves when they are not whole. */
export function wholeFrames(start: number, end: number): number[] {
  const frames = [start];
  for (let f = Math.floor(start) + 1; f < end; f++) frames.push(f);
  if (end > start) frames.push(end);
  return frames;
}

/**
 * Frames between a jump and the sample beside it that holds the value from its other side: Blender's importer takes
 * keys closer than about 1e-4 frames for one (a sample a 32-bit step before a jump made frame 24 show the old
 * value).
 */
export const JUMP_LEAD = 1e-3;

/**
 * The narrowest interval sampling makes: samples never come closer than this (2.5 times the span Blender's importer
 * takes for one key) to another, so a whole frame's sample is never read as its neighbour's.
 */
export const MIN_INTERVAL = 2.5e-4;

/**
 * At most this much turn between two samples of a rotation, in quaternion units (|dq/dt| × their distance; 0.5 is
 * about 57°): beyond, the short way between the two quaternions may not be the way the object turned, and engines
 * that slerp between samples turn it backwards.
 */
const MAX_TURN = 0.5;

/** What happens at a sample, as bits. */
const JUMP = 1;
/** The sample before a jump: the interval from it to the next one is the jump, which no sample follows. */
const BEFORE_JUMP = 2;
/** The curve stands vertical here: the tangents are bounded by the neighbouring chords (limitTangent). */
const VERTICAL = 4;
/** The curve breaks here (a key, a corner, a cycle's boundary): each side's slope is its own. */
const BREAK = 8;

/** Which of a track's scratch values a read goes to: at the frame, or a step along the slopes ahead or behind. */
const NOW = 0;
const AHEAD = 1;
const BEHIND = 2;

/** Frames beside a break where each side's slope is taken: well inside its piece, far below any sample spacing. */
const SIDE_STEP = 1e-9;
/** The step of the directional differences that give a reader's slope from the channels' slopes. */
const SLOPE_STEP = 1e-6;

/**
 * Samples every requested track so that glTF's own CUBICSPLINE interpolation of the file stays within
 * `range.tolerance` of the editor's curves over the whole range, not only at the samples:
 * - Every track has a sample at every whole frame (importers that drop CUBICSPLINE tangents, Blender's, then show
 *   each frame as the editor does) and at every frame where its channels break (curveBreaks: keys, corners, cycle
 *   boundaries), with the curve's own slopes on either side as its tangents: analytic from the Evaluator for a
 *   channel, by a directional difference along them for a quaternion or a colour.
 * - Where a channel jumps (the end of a CONSTANT segment, a REPEAT cycle's boundary, the end of counted cycles) the
 *   jump is cut as a jump: a sample JUMP_LEAD before or after it holds the value from the other side, and the
 *   tangents point into neither.
 * - Then each interval is checked at its middle against the editor's value and slope there; one that strays by
 *   more than half the bound (or a rotation that turns more than MAX_TURN across it) is split there, down to
 *   MIN_INTERVAL.
 * Rotations are quaternions (glTF has no Euler angles), each in the hemisphere of the one before. Where the curve
 * stands vertical (CIRC) the tangents are bounded by the neighbouring chords (Fritsch and Carlson's bound).
 */
export function sampleTracks(
  scene: Scene,
  evaluator: Evaluator,
  requests: readonly SampleRequest[],
  range: SampleRange,
  onProgress?: (fraction: number) => void,
): { tracks: SampledTrack[]; report: SamplingReport } {
  const whole = wholeFrames(range.start, range.end);
  const report: SamplingReport = { samples: 0, refined: 0, unmet: 0 };
  const scratch = new Scratch(evaluator);
  const plans = requests.map((request) => planTrack(evaluator, request, whole, range, scratch));
  const plain = plans.filter((p) => p.own === null);
  // Progress: samples made of those planned.
  const planned = plain.length * whole.length + plans.reduce((sum, p) => sum + (p.own?.frames.length ?? 0), 0);
  let made = 0;
  const progress = onProgress && ((samples: number) => onProgress((made += samples) / Math.max(1, planned)));
  const done = new Map<SampleRequest, SampledTrack>();
  let shared: Float32Array | null = null;
  /** Splits what missed the bound, and writes the track as the file holds it. */
  const finish = (plan: TrackPlan, samples: TrackSamples, pass: () => Pass) => {
    if (samples.failed.length > 0) {
      const counts = refine(pass(), samples, range.tolerance);
      report.refined += counts.refined;
      report.unmet += counts.unmet;
    }
    const track = assemble(plan.request, samples, range);
    // Tracks left on the whole frames share their times, and so one accessor of them.
    if (plan.own === null && samples.failed.length === 0) {
      shared ??= track.times;
      track.times = shared;
    }
    report.samples += track.times.length;
    done.set(plan.request, track);
  };

  // Tracks without jumps or breaks between the whole frames, PASS_TRACKS at a time: their objects are evaluated once
  // a frame and once an interval, and each track takes its part; so few at a time that what a frame writes stays
  // in the processor's cache.
  const pool: Float64Array[] = [];
  for (let first = 0; first < plain.length; first += PASS_TRACKS) {
    const chunk = plain.slice(first, first + PASS_TRACKS);
    const breaks = new Set(chunk.flatMap((p) => p.breaks));
    const marks = Uint8Array.from(whole, (f) => (breaks.has(f) ? BREAK : 0));
    const pass = new Pass(scene, evaluator, chunk.map((p) => p.request), scratch);
    const sampled = pass.sample(whole, marks, range.tolerance, progress && (() => progress(chunk.length)), pool);
    chunk.forEach((plan, t) => finish(plan, sampled[t]!, () => new Pass(scene, evaluator, [plan.request], scratch)));
  }
  // The others on their own frames: only their objects are evaluated.
  for (const plan of plans) {
    if (plan.own === null) continue;
    const pass = new Pass(scene, evaluator, [plan.request], scratch);
    finish(plan, pass.sample(plan.own.frames, plan.own.marks, range.tolerance)[0]!, () => pass);
    progress?.(plan.own.frames.length);
  }
  const tracks = plans.map((p) => done.get(p.request)!);
  return { tracks, report };
}

/** Tracks sampled in one pass over the whole frames (see sampleTracks). */
const PASS_TRACKS = 768;

/** Where a track breaks and jumps, and its own frames when those are not the whole frames alone. */
interface TrackPlan {
  request: SampleRequest;
  breaks: number[];
  own: { frames: number[]; marks: Uint8Array } | null;
}

function planTrack(evaluator: Evaluator, request: SampleRequest, whole: readonly number[], range: SampleRange, scratch: Scratch): TrackPlan {
  const { start, end } = range;
  const breaks = new Set<number>();
  const verticals = new Set<number>();
  const jumpsBefore = new Set<number>();
  const jumpsAfter = new Set<number>();
  for (const source of request.channels) {
    const channel = source.object.channels[source.index]!;
    if (channel.keyCount === 0) continue;
    const frames = curveBreaks(channel, start, end, MAX_BREAKS);
    const upright = curveVerticals(channel, start, end, MAX_BREAKS);
    if (frames === null || upright === null) throw new SamplingError(`${source.object.name}'s ${channel.type} repeats more than ${MAX_BREAKS} times in frames ${start}:${end}`);
    for (const frame of upright) verticals.add(frame);
    const jumps = mayJump(channel);
    for (const frame of frames) {
      breaks.add(frame);
      if (!jumps) continue;
      const jump = jumpAt(evaluator, source, frame, scratch);
      if (jump.before && frame > start) jumpsBefore.add(frame);
      if (jump.after && frame < end) jumpsAfter.add(frame);
    }
  }
  const wholeSet = new Set(whole);
  // An aimed track is posed through the world pose: in the whole scene's pass it would pose every object.
  const plain = !request.posed && jumpsBefore.size === 0 && jumpsAfter.size === 0 && verticals.size === 0 && [...breaks].every((f) => wholeSet.has(f));
  if (plain) return { request, breaks: [...breaks], own: null };

  const marks = new Map<number, number>();
  const mark = (frame: number, bits: number) => {
    if (frame < start || frame > end) return;
    marks.set(frame, (marks.get(frame) ?? 0) | bits);
  };
  for (const frame of whole) mark(frame, 0);
  for (const frame of breaks) mark(frame, BREAK);
  for (const frame of verticals) mark(frame, VERTICAL | BREAK);
  for (const frame of jumpsBefore) {
    mark(frame, JUMP);
    mark(frame - JUMP_LEAD, BEFORE_JUMP);
  }
  for (const frame of jumpsAfter) {
    mark(frame, BEFORE_JUMP);
    mark(frame + JUMP_LEAD, JUMP);
  }
  const frames = [...marks.keys()].sort((a, b) => a - b);
  return { request, breaks: [...breaks], own: { frames, marks: Uint8Array.from(frames, (f) => marks.get(f)!) } };
}

/** More breaks than this a track (a short cycle over a long range) is refused: as many samples as a file holds. */
const MAX_BREAKS = 1_000_000;

/** A track that cannot be sampled (too many breaks); exportGltf says it as its own error. */
export class SamplingError extends Error {}

/**
 * Whether a channel can jump anywhere: only cycles (at their boundaries, and where counted cycles end), held steps
 * and eased segments (whose equations may stop short of their end value) do.
 */
function mayJump(channel: Channel): boolean {
  if (channel.cycles !== null) return true;
  for (let k = 0; k + 1 < channel.keyCount; k++) {
    const interpolation = interpolationAt(channel.data, k);
    if (interpolation === 'CONSTANT' || isEased(interpolation)) return true;
  }
  return false;
}

/**
 * Whether a channel jumps at `frame`, coming in or going on: its value there against the value each side leads to,
 * from a value and slope a little way off (evaluated into the scratch's side buffers, which no pass reads then).
 */
function jumpAt(evaluator: Evaluator, { object, index }: ChannelSource, frame: number, { before: values, after: slopes }: Scratch): { before: boolean; after: boolean } {
  const step = 1e-7 * Math.max(1, Math.abs(frame));
  const c = evaluator.offsetOf(object.id) + index;
  const at = [c];
  evaluator.evaluateChannels(at, 1, frame, values, slopes);
  const value = values[c]!;
  evaluator.evaluateChannels(at, 1, frame - step, values, slopes);
  const before = values[c]! + step * slopes[c]!;
  evaluator.evaluateChannels(at, 1, frame + step, values, slopes);
  const after = values[c]! - step * slopes[c]!;
  const apart = (a: number, b: number) => Math.abs(a - b) > 1e-9 * (1 + Math.abs(value));
  return { before: apart(value, before), after: apart(value, after) };
}

/**
 * A track's samples while they are made: frames, and per sample the in-tangent, value and out-tangent (per frame)
 * as glTF lays them out, and marks; and the intervals that missed the bound.
 */
interface TrackSamples {
  frames: number[];
  rows: Float64Array;
  marks: Uint8Array;
  width: number;
  rotation: boolean;
  /** Intervals that missed the bound, with the sample of their middles. */
  failed: { interval: number; middle: Float64Array }[];
}

/**
 * What every pass of one sampling evaluates into, one array each over all the scene's channels: a pass writes only
 * its own objects' channels, and the others keep their static values, written once at the start.
 */
class Scratch {
  readonly values: Float64Array;
  readonly slopes: Float64Array;
  readonly before: Float64Array;
  readonly after: Float64Array;
  readonly shifted: Float64Array;

  constructor(evaluator: Evaluator) {
    const length = evaluator.outputLength;
    [this.values, this.slopes, this.before, this.after, this.shifted] = [0, 1, 2, 3, 4].map(() => new Float64Array(length)) as [Float64Array, Float64Array, Float64Array, Float64Array, Float64Array];
    evaluator.evaluate(0, this.values);
    this.shifted.set(this.values);
  }
}

/** The tracks of one pass and how they are evaluated: their objects' animated channels, and the poses they need. */
class Pass {
  private readonly channels: Int32Array;
  private readonly objects: SceneObject[];
  private readonly offsets: Int32Array;
  private readonly values: Float64Array;
  private readonly slopes: Float64Array;
  private readonly before: Float64Array;
  private readonly after: Float64Array;
  private readonly shifted: Float64Array;
  private readonly local: Float64Array;
  private readonly world: Float64Array;
  private readonly posed: boolean;
  /** Whether any track has a reader (else all copy channels). */
  private readonly readers: boolean;
  private readonly tracks: {
    width: number;
    rotation: boolean;
    read: TrackReader | null;
    copies: Int32Array | null;
    add: readonly number[];
    now: Float64Array;
    ahead: Float64Array;
    behind: Float64Array;
    /** Where `at` writes (in-tangent, value and out-tangent per frame), as the caller points it. */
    out: Float64Array;
    outOffset: number;
  }[];

  constructor(scene: Scene, private readonly evaluator: Evaluator, requests: readonly SampleRequest[], scratch: Scratch) {
    const objects = new Map<number, SceneObject>();
    for (const request of requests) for (const object of request.objects) objects.set(object.id, object);
    this.objects = withDependencies([...objects.values()], (id) => scene.object(id));
    this.offsets = Int32Array.from(this.objects, (o) => evaluator.offsetOf(o.id));
    this.channels = Int32Array.from(this.objects.flatMap((o, i) => o.channels.flatMap((c, k) => (c.keyCount > 0 ? [this.offsets[i]! + k] : []))));
    ({ values: this.values, slopes: this.slopes, before: this.before, after: this.after, shifted: this.shifted } = scratch);
    this.local = new Float64Array(this.objects.length * 16);
    this.world = new Float64Array(this.objects.length * 16);
    this.posed = requests.some((r) => r.posed);
    this.readers = requests.some((r) => r.copies === undefined);
    const matrixIndex = new Map(this.objects.map((o, i) => [o.id, i * 16]));
    const layout: PassLayout = { valueOffset: (o) => evaluator.offsetOf(o.id), matrixOffset: (o) => matrixIndex.get(o.id)! };
    this.tracks = requests.map((request) => {
      const { copies, width } = request;
      return {
        width,
        rotation: 'path' in request.target && request.target.path === 'rotation',
        read: copies ? null : request.reader!(layout),
        copies: copies ? Int32Array.from(copies.indices, (i) => evaluator.offsetOf(copies.object.id) + i) : null,
        add: copies?.add ?? [],
        now: new Float64Array(width),
        ahead: new Float64Array(width),
        behind: new Float64Array(width),
        out: new Float64Array(0),
        outOffset: 0,
      };
    });
  }

  /**
   * Evaluates every track at `frame` into where its `out` points: each side's slope at a break, else the one slope
   * twice.
   */
  at(frame: number, sides: boolean): void {
    const { evaluator, channels, values, slopes } = this;
    const count = channels.length;
    evaluator.evaluateChannels(channels, count, frame, values, slopes);
    let left = slopes;
    let right = slopes;
    if (sides) {
      // Each side's slope from just inside its piece; the values there are not needed.
      evaluator.evaluateChannels(channels, count, frame - SIDE_STEP * Math.max(1, Math.abs(frame)), this.shifted, this.before);
      evaluator.evaluateChannels(channels, count, frame + SIDE_STEP * Math.max(1, Math.abs(frame)), this.shifted, this.after);
      left = this.before;
      right = this.after;
    }
    const readers = this.readers;
    if (readers) {
      this.readAll(values, NOW);
      this.shift(right, SLOPE_STEP);
      this.readAll(this.shifted, AHEAD);
      this.shift(left, -SLOPE_STEP);
      this.readAll(this.shifted, BEHIND);
    }
    for (let t = 0; t < this.tracks.length; t++) {
      const track = this.tracks[t]!;
      const out = track.out;
      const o = track.outOffset;
      const w = track.width;
      if (track.copies !== null) {
        for (let k = 0; k < w; k++) {
          const c = track.copies[k]!;
          out[o + w + k] = values[c]! + track.add[k]!;
          out[o + k] = left[c]!;
          out[o + 2 * w + k] = right[c]!;
        }
        continue;
      }
      const { now, ahead, behind } = track;
      if (track.rotation) {
        alignQuaternion(ahead, now, 0);
        alignQuaternion(behind, now, 0);
      }
      for (let k = 0; k < w; k++) {
        out[o + w + k] = now[k]!;
        if (sides) {
          out[o + k] = (now[k]! - behind[k]!) / SLOPE_STEP;
          out[o + 2 * w + k] = (ahead[k]! - now[k]!) / SLOPE_STEP;
        } else {
          out[o + k] = out[o + 2 * w + k] = (ahead[k]! - behind[k]!) / (2 * SLOPE_STEP);
        }
      }
    }
  }

  /** The values moved along `slopes` by `step` frames, into `shifted`. */
  private shift(slopes: Float64Array, step: number): void {
    const { channels, values, shifted } = this;
    for (let a = 0; a < channels.length; a++) {
      const c = channels[a]!;
      shifted[c] = values[c]! + step * slopes[c]!;
    }
  }

  private readAll(values: Float64Array, into: number): void {
    if (this.posed) worldMatrices(this.objects, values, this.offsets, this.world, this.local);
    const tracks = this.tracks;
    for (let t = 0; t < tracks.length; t++) {
      const track = tracks[t]!;
      if (track.read !== null) track.read(values, this.local, into === NOW ? track.now : into === AHEAD ? track.ahead : track.behind);
    }
  }

  /**
   * Samples every track at `frames` and checks each interval (meets); `onFrame` after each frame. The rows go into
   * the arrays of `pool` where it has them (one per track, reused pass after pass: fresh ones for every pass of a
   * large scene kept the garbage collector busy for a tenth of the time), else into new ones, which it keeps.
   */
  sample(frames: readonly number[], marks: Uint8Array, tolerance: number, onFrame?: () => void, pool: Float64Array[] = []): TrackSamples[] {
    const n = frames.length;
    const tracks = this.tracks;
    const results: TrackSamples[] = tracks.map((t, i) => ({
      frames: frames as number[],
      rows: pool[i]?.length === n * 3 * t.width ? pool[i]! : (pool[i] = new Float64Array(n * 3 * t.width)),
      marks,
      width: t.width,
      rotation: t.rotation,
      failed: [],
    }));
    const middles = tracks.map((t) => new Float64Array(3 * t.width));
    for (let j = 0; j < n; j++) {
      onFrame?.();
      for (let t = 0; t < tracks.length; t++) {
        tracks[t]!.out = results[t]!.rows;
        tracks[t]!.outOffset = j * 3 * tracks[t]!.width;
      }
      this.at(frames[j]!, (marks[j]! & BREAK) !== 0);
      if (j === 0 || isJump(marks, j - 1)) continue;
      for (let t = 0; t < tracks.length; t++) {
        tracks[t]!.out = middles[t]!;
        tracks[t]!.outOffset = 0;
      }
      this.at((frames[j - 1]! + frames[j]!) / 2, false);
      for (let t = 0; t < tracks.length; t++) {
        if (!meets(results[t]!, j - 1, middles[t]!, tolerance)) results[t]!.failed.push({ interval: j - 1, middle: middles[t]!.slice() });
      }
    }
    return results;
  }

  /** One track's sample at `frame` (a pass of one track). */
  sampleOne(frame: number, out: Float64Array): void {
    this.tracks[0]!.out = out;
    this.tracks[0]!.outOffset = 0;
    this.at(frame, false);
  }
}

function isJump(marks: Uint8Array, interval: number): boolean {
  return (marks[interval]! & BEFORE_JUMP) !== 0 && (marks[interval + 1]! & JUMP) !== 0;
}

/**
 * Whether glTF's interpolation of interval i of a track meets the bound, from the curve's sample in its middle
 * (`middle`: in-tangent, value, out-tangent): the Hermite cubic's value there within half the bound of the curve's,
 * and its slope there too, counted as the distance it makes over an eighth of the interval (what the lopsided part
 * of the cubic's error reaches at its worst); and a rotation turns at most MAX_TURN across it.
 */
function meets(samples: TrackSamples, i: number, middle: Float64Array, tolerance: number): boolean {
  const { frames, rows, width: w, rotation } = samples;
  const dt = frames[i + 1]! - frames[i]!;
  const a = i * 3 * w;
  const b = (i + 1) * 3 * w;
  // The next sample in this one's hemisphere, as playback takes it (assemble aligns them so).
  const sign = rotation && dot4(rows, a + w, rows, b + w) < 0 ? -1 : 1;
  tangents(samples, i);
  const m0 = TANGENT_OUT;
  const m1 = TANGENT_IN;
  if (rotation) {
    // Squared, as Math.hypot is slow on this path.
    const turn = Math.max(dot4(m0, 0, m0, 0), dot4(m1, 0, m1, 0)) * dt * dt;
    if (turn > MAX_TURN * MAX_TURN) return false;
  }
  for (let k = 0; k < w; k++) HERMITE[k] = (rows[a + w + k]! + sign * rows[b + w + k]!) / 2 + (dt * (m0[k]! - sign * m1[k]!)) / 8;
  // Engines normalise the quaternion they interpolate; the curve's is taken in the cubic's hemisphere.
  const length = rotation ? Math.sqrt(dot4(HERMITE, 0, HERMITE, 0)) : 1;
  const flip = rotation && dot4(HERMITE, 0, middle, w) < 0 ? -1 : 1;
  for (let k = 0; k < w; k++) {
    const value = flip * middle[w + k]!;
    const bound = (tolerance / 2) * Math.max(1, Math.abs(value));
    if (!(Math.abs(HERMITE[k]! / length - value) <= bound)) return false;
    const slope = (1.5 * (sign * rows[b + w + k]! - rows[a + w + k]!)) / dt - (m0[k]! + sign * m1[k]!) / 4;
    if (!((Math.abs(slope - flip * middle[k]!) * dt) / 8 <= bound)) return false;
  }
  return true;
}

const HERMITE = new Float64Array(4);
const TANGENT_OUT = new Float64Array(4);
const TANGENT_IN = new Float64Array(4);

/**
 * The out-tangent of sample i and the in-tangent of sample i + 1 (per frame) as the file has them, into TANGENT_OUT
 * and TANGENT_IN (no array made: this runs for every interval of every track): none into or out
 * of a jump, and at a vertical sample at most three times the interval's chord (Fritsch and Carlson's bound), so
 * that a stretch that only rises between two samples also only rises in between.
 */
function tangents({ frames, rows, marks, width: w }: TrackSamples, i: number): void {
  const dt = frames[i + 1]! - frames[i]!;
  const a = i * 3 * w;
  const b = (i + 1) * 3 * w;
  for (let k = 0; k < w; k++) {
    TANGENT_OUT[k] = (marks[i]! & BEFORE_JUMP) !== 0 ? 0 : rows[a + 2 * w + k]!;
    TANGENT_IN[k] = (marks[i + 1]! & JUMP) !== 0 ? 0 : rows[b + k]!;
    if (((marks[i]! | marks[i + 1]!) & VERTICAL) === 0) continue;
    const chord = (rows[b + w + k]! - rows[a + w + k]!) / dt;
    if ((marks[i]! & VERTICAL) !== 0) TANGENT_OUT[k] = bounded(TANGENT_OUT[k]!, chord);
    if ((marks[i + 1]! & VERTICAL) !== 0) TANGENT_IN[k] = bounded(TANGENT_IN[k]!, chord);
  }
}

function bounded(tangent: number, chord: number): number {
  return tangent * chord > 0 && Math.abs(tangent) > 3 * Math.abs(chord) ? 3 * chord : tangent;
}

/**
 * Splits each interval of a track that missed the bound in the middle, whose sample becomes the track's, and checks
 * the halves the same way, down to MIN_INTERVAL. Returns how many intervals were split and how many stayed unmet.
 */
function refine(pass: Pass, samples: TrackSamples, tolerance: number): { refined: number; unmet: number } {
  const w = samples.width;
  const w3 = 3 * w;
  const frames: number[] = [];
  const rows: number[] = [];
  const marks: number[] = [];
  let refined = 0;
  let unmet = 0;
  const push = (frame: number, row: ArrayLike<number>, mark: number) => {
    frames.push(frame);
    for (let k = 0; k < w3; k++) rows.push(row[k]!);
    marks.push(mark);
  };
  // Two samples as a track of their own, for meets().
  const piece: TrackSamples = { frames: [0, 0], rows: new Float64Array(2 * w3), marks: new Uint8Array(2), width: w, rotation: samples.rotation, failed: [] };
  const meetsBetween = (f0: number, r0: Float64Array, m0: number, f1: number, r1: Float64Array, m1: number, middle: Float64Array) => {
    piece.frames = [f0, f1];
    piece.rows.set(r0, 0);
    piece.rows.set(r1, w3);
    piece.marks[0] = m0;
    piece.marks[1] = m1;
    return meets(piece, 0, middle, tolerance);
  };
  /** Splits the interval (f0, f1) whose middle's sample is `middle`, and its halves while they miss the bound. */
  const split = (f0: number, r0: Float64Array, m0: number, f1: number, r1: Float64Array, m1: number, middle: Float64Array) => {
    if (f1 - f0 < 2 * MIN_INTERVAL) {
      unmet++;
      return;
    }
    refined++;
    const mid = (f0 + f1) / 2;
    const left = new Float64Array(w3);
    const right = new Float64Array(w3);
    pass.sampleOne((f0 + mid) / 2, left);
    pass.sampleOne((mid + f1) / 2, right);
    if (!meetsBetween(f0, r0, m0, mid, middle, 0, left)) split(f0, r0, m0, mid, middle, 0, left);
    push(mid, middle, 0);
    if (!meetsBetween(mid, middle, 0, f1, r1, m1, right)) split(mid, middle, 0, f1, r1, m1, right);
  };
  const failed = new Map(samples.failed.map((f) => [f.interval, f.middle]));
  for (let j = 0; j < samples.frames.length; j++) {
    const row = samples.rows.subarray(j * w3, (j + 1) * w3);
    push(samples.frames[j]!, row, samples.marks[j]!);
    const middle = failed.get(j);
    if (middle !== undefined) {
      split(samples.frames[j]!, row.slice(), samples.marks[j]!, samples.frames[j + 1]!, samples.rows.slice((j + 1) * w3, (j + 2) * w3), samples.marks[j + 1]!, middle);
    }
  }
  samples.frames = frames;
  samples.rows = Float64Array.from(rows);
  samples.marks = Uint8Array.from(marks);
  return { refined, unmet };
}

/**
 * A track as the file holds it: 32-bit times, tangents per second as `tangents` gives them, each quaternion in the
 * hemisphere of the one before. Samples closer than 32-bit times tell apart (far into a long range) keep the first.
 */
function assemble(request: SampleRequest, samples: TrackSamples, { start, framesPerSecond: fps }: SampleRange): SampledTrack {
  const { frames, rows, width: w, rotation } = samples;
  const n = frames.length;
  const w3 = 3 * w;
  if (rotation) {
    for (let j = 1; j < n; j++) {
      if (dot4(rows, j * w3 + w, rows, (j - 1) * w3 + w) >= 0) continue;
      for (let k = 0; k < w3; k++) rows[j * w3 + k] = -rows[j * w3 + k]!;
    }
  }
  const times = new Float32Array(n);
  const values = new Float32Array(n * w3);
  let kept = 0;
  for (let j = 0; j < n; j++) {
    const time = gltfTime(frames[j]!, start, fps);
    if (kept > 0 && !(time > times[kept - 1]!)) continue;
    times[kept] = time;
    const o = kept * w3;
    if (j > 0) tangents(samples, j - 1);
    for (let k = 0; k < w; k++) values[o + k] = j > 0 ? TANGENT_IN[k]! * fps : 0;
    for (let k = 0; k < w; k++) values[o + w + k] = rows[j * w3 + w + k]!;
    if (j < n - 1) tangents(samples, j);
    for (let k = 0; k < w; k++) values[o + 2 * w + k] = j < n - 1 ? TANGENT_OUT[k]! * fps : 0;
    kept++;
  }
  return {
    request,
    times: kept === n ? times : times.slice(0, kept),
    interpolation: 'CUBICSPLINE',
    values: kept === n ? values : values.slice(0, kept * w3),
  };
}

function dot4(a: ArrayLike<number>, i: number, b: ArrayLike<number>, j: number): number {
  return a[i]! * b[j]! + a[i + 1]! * b[j + 1]! + a[i + 2]! * b[j + 2]! + a[i + 3]! * b[j + 3]!;
}

/** Negates quaternion `q` when it lies in the other hemisphere from the one at `reference[offset]`. */
function alignQuaternion(q: Float64Array, reference: ArrayLike<number>, offset: number): void {
  if (dot4(q, 0, reference, offset) < 0) for (let c = 0; c < 4; c++) q[c] = -q[c]!;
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
