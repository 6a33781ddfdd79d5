import { type Channel, createChannel } from '../Channel.js';
import { Evaluator } from '../Evaluator.js';
import { BAKE_SUBSTEPS, linearKeys, sampleBounds } from '../keyReduction.js';
import { kind, propertyIndices } from '../kinds.js';
import { DEFAULT_FOLLOW, arcLengthOf } from '../path/FollowPath.js';
import { type PathPoint, PathSpline } from '../path/PathSpline.js';
import { type Scene, SceneError } from '../Scene.js';
import { type ObjectProperties, SceneObject } from '../SceneObject.js';
import type { Vec3 } from '../types.js';
import { uniqueName } from '../uniqueNames.js';
import type { Command } from './Command.js';

/**
 * Path from Motion: an object's translation keys become a path in space and a distance curve along it, the
 * implicit approach turned into the seed's explicit one, so that its timing can change while where it goes stays.
 * The path gets a point at every translation key, where the object was, with handles along its velocity there (a
 * third of the segment's frames long each, so that a motion whose channels are cubic in time on a segment is that
 * segment exactly); a segment that strays from the motion by more than half the tolerance is split at its middle
 * frame, again and again. The object then follows the path, not turning along it (its rotation stays its own), at
 * a distance keyed, as few LINEAR keys as hold it to the motion at every whole frame to rounding and between frames
 * within the other half of the tolerance. Its translation keys go; undo brings them back and takes the path away.
 *
 * An object follows a path in its world (worldPose.ts), so only an object at the top of the scene can be turned
 * into one; outside its keys the object holds the path's ends, as constant extrapolation held it.
 */
export class PathFromMotionCommand implements Command {
  readonly label = 'Path from motion';
  /** The id of the path made. */
  readonly pathId: number;
  private made: { path: SceneObject; before: Channel[]; after: Channel[]; translation: Vec3 } | null = null;

  constructor(
    scene: Scene,
    private readonly objectId: number,
    private readonly tolerance: number,
  ) {
    if (!(tolerance > 0 && Number.isFinite(tolerance))) throw new SceneError(`a path from motion's tolerance is a positive number, not ${tolerance}`);
    this.pathId = scene.allocateId();
  }

  apply(scene: Scene): void {
    this.made ??= this.make(scene);
    const { path, after } = this.made;
    scene.insertObject(path, scene.indexOf(this.objectId));
    for (const channel of after) scene.setChannel(this.objectId, channel);
    scene.setObjectProperties(this.objectId, { translation: ZERO, follow: { ...DEFAULT_FOLLOW, orient: false, path: this.pathId } });
  }

  revert(scene: Scene): void {
    const { before, translation } = this.made!;
    scene.setObjectProperties(this.objectId, { follow: null, translation });
    for (const channel of before) scene.setChannel(this.objectId, channel);
    scene.removeObject(this.pathId);
  }

  private make(scene: Scene): { path: SceneObject; before: Channel[]; after: Channel[]; translation: Vec3 } {
    const object = scene.requireObject(this.objectId);
    if (!kind(object.type).follows) throw new SceneError(`a ${object.type} cannot follow a path`);
    if (object.follow !== null) throw new SceneError(`${object.name} follows a path already`);
    if (object.parent !== null) throw new SceneError(`${object.name} has a parent: a path from its motion needs it at the top of the scene`);
    const translation = propertyIndices(object.type, 'translation');
    const keyFrames = [...new Set(translation.flatMap((c) => object.channels[c]!.keys.map((k) => k.frame)))].sort((a, b) => a - b);
    if (keyFrames.length < 2) throw new SceneError(`${object.name} has no translation keys on two frames or more to make a path of`);
    const evaluator = new Evaluator(scene);
    try {
      const motion = new Motion(evaluator, object, translation);
      const times = sampleTimes(keyFrames);
      const { spline, parameterOf } = fitPath(motion, keyFrames, times, this.tolerance / 2);
      const arc = arcLengthOf(spline);
      const distances = Float64Array.from(times, (t, j) => {
        const { segment, u } = parameterOf[j]!;
        return arc.distanceAt(segment, u);
      });
      // Exact at whole frames and at the keys (where the path's points are), within the tolerance between.
      const bound = sampleBounds(times, distances, this.tolerance / 2, (t) => keyFrames.includes(t));
      const distanceChannel = object.channel('PATH_DISTANCE');
      const keys = linearKeys(times, distances, bound, () => scene.allocateId());
      const before = [...translation.map((c) => object.channels[c]!), distanceChannel];
      const after = [...translation.map((c) => createChannel(object.channels[c]!.type, [], object.channels[c]!.extrapolation)), createChannel('PATH_DISTANCE', keys, 'CONSTANT')];
      const name = uniqueName(`${object.name} path`, new Set(scene.objects.map((o) => o.name)));
      const path = new SceneObject(this.pathId, 'Path', { name, spline } satisfies Partial<ObjectProperties>);
      return { path, before, after, translation: object.translation };
    } finally {
      evaluator.dispose();
    }
  }
}

const ZERO: Vec3 = { x: 0, y: 0, z: 0 };
/** How many times a segment may be halved to come within the tolerance: 2^-12 of a segment is finer than any frame. */
const MAX_SPLITS = 12;

/** An object's translation over time, from the Evaluator: its place and its velocity (per frame) at a frame. */
class Motion {
  private readonly channels: Int32Array;
  private readonly values: Float64Array;
  private readonly slopes: Float64Array;

  constructor(
    private readonly evaluator: Evaluator,
    object: SceneObject,
    translation: readonly number[],
  ) {
    const offset = evaluator.objectOffsets[evaluator.objectIds.indexOf(object.id)]!;
    this.channels = Int32Array.from(translation, (c) => offset + c);
    this.values = new Float64Array(evaluator.outputLength);
    this.slopes = new Float64Array(evaluator.outputLength);
  }

  at(frame: number, out: Float64Array, velocity?: Float64Array): Float64Array {
    this.evaluator.evaluateChannels(this.channels, 3, frame, this.values, velocity ? this.slopes : null);
    for (let k = 0; k < 3; k++) {
      out[k] = this.values[this.channels[k]!]!;
      if (velocity) velocity[k] = this.slopes[this.channels[k]!]!;
    }
    return out;
  }
}

/** Every 1/BAKE_SUBSTEPS of a frame (whole frames among them) from the first key to the last, and each key's own frame. */
function sampleTimes(keyFrames: readonly number[]): Float64Array {
  const first = keyFrames[0]!;
  const last = keyFrames[keyFrames.length - 1]!;
  const times = new Set<number>(keyFrames);
  for (let j = Math.ceil(first * BAKE_SUBSTEPS); j / BAKE_SUBSTEPS < last; j++) times.add(j / BAKE_SUBSTEPS);
  return Float64Array.from([...times].sort((a, b) => a - b));
}

/**
 * The path through the motion's places at the key frames, each segment split until it lies within `tolerance` of
 * every sample of its frames, and for each sample the segment and curve parameter of its nearest point.
 */
function fitPath(motion: Motion, keyFrames: readonly number[], times: Float64Array, tolerance: number) {
  const place = new Float64Array(3);
  const onPath = new Float64Array(3);
  // Each span of frames is one segment: from its start's place along the velocity there, to its end's.
  const knots = [...keyFrames];
  for (let pass = 0; ; pass++) {
    const segments = buildSegments(motion, knots);
    const spline = new PathSpline(segments.points);
    const parameterOf: { segment: number; u: number }[] = [];
    const split = new Set<number>();
    let segment = 0;
    let u = 0;
    for (let j = 0; j < times.length; j++) {
      const t = times[j]!;
      while (segment < knots.length - 2 && t >= knots[segment + 1]!) {
        segment++;
        u = 0;
      }
      motion.at(t, place);
      u = nearest(spline, segment, place, u === 0 ? (t - knots[segment]!) / (knots[segment + 1]! - knots[segment]!) : u);
      parameterOf.push({ segment, u });
      const on = spline.positionAt(segment, u, onPath);
      if (Math.hypot(on[0]! - place[0]!, on[1]! - place[1]!, on[2]! - place[2]!) > tolerance) split.add(segment);
    }
    if (split.size === 0 || pass === MAX_SPLITS) return { spline, parameterOf };
    const more = [...split].map((s) => (knots[s]! + knots[s + 1]!) / 2);
    knots.push(...more);
    knots.sort((a, b) => a - b);
  }
}

/** The path's points at `knots` (frames): where the motion is, with handles a third of each segment's frames along its velocity. */
function buildSegments(motion: Motion, knots: readonly number[]): { points: PathPoint[] } {
  const place = new Float64Array(3);
  const points: PathPoint[] = [];
  for (let i = 0; i < knots.length; i++) {
    const t = knots[i]!;
    const position = vec(motion.at(t, place));
    // A third of the frames to each neighbour, along the velocity on that side.
    const before = i > 0 ? (t - knots[i - 1]!) / 3 : 0;
    const after = i < knots.length - 1 ? (knots[i + 1]! - t) / 3 : 0;
    const handleIn = before === 0 ? position : along(position, velocityNear(motion, t, -before), -before);
    const handleOut = after === 0 ? position : along(position, velocityNear(motion, t, after), after);
    points.push({ position, handleIn, handleOut });
  }
  return { points };
}

/** The velocity a hair from `t` towards `side` (a signed span of frames): at a key the slope may break. */
function velocityNear(motion: Motion, t: number, side: number): Float64Array {
  const velocity = new Float64Array(3);
  motion.at(t + side * 1e-9, new Float64Array(3), velocity);
  return velocity;
}

function vec(a: Float64Array): Vec3 {
  return { x: a[0]!, y: a[1]!, z: a[2]! };
}

function along(p: Vec3, v: Float64Array, by: number): Vec3 {
  return { x: p.x + v[0]! * by, y: p.y + v[1]! * by, z: p.z + v[2]! * by };
}

/**
 * The parameter of the point of `segment` nearest `place`: the nearest of a coarse scan and `guess` (the previous
 * sample's), then Gauss–Newton on the squared distance, kept in [0, 1]. The places lie on or within the tolerance of
 * the segment, where Gauss–Newton converges as Newton does; unlike Newton's, its steps always go downhill.
 */
function nearest(spline: PathSpline, segment: number, place: Float64Array, guess: number): number {
  const p = new Float64Array(3);
  const d1 = new Float64Array(3);
  const far = (u: number) => {
    spline.positionAt(segment, u, p);
    return Math.hypot(p[0]! - place[0]!, p[1]! - place[1]!, p[2]! - place[2]!);
  };
  let u = Math.min(1, Math.max(0, guess));
  let best = far(u);
  for (let k = 0; k <= SCAN; k++) {
    const d = far(k / SCAN);
    if (d < best) [u, best] = [k / SCAN, d];
  }
  for (let step = 0; step < 64; step++) {
    spline.positionAt(segment, u, p);
    spline.derivativeAt(segment, u, d1);
    let g = 0, h = 0;
    for (let k = 0; k < 3; k++) {
      g += (p[k]! - place[k]!) * d1[k]!;
      h += d1[k]! * d1[k]!;
    }
    if (h === 0 || g === 0) break;
    const next = Math.min(1, Math.max(0, u - g / h));
    const distance = far(next);
    // Rounding, or a step past the bottom: the nearest found.
    if (!(distance < best)) break;
    [u, best] = [next, distance];
  }
  return u;
}

/** Points a segment is scanned at for a first guess of the nearest point. */
const SCAN = 32;
