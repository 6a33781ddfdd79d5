/**
 * Follow Path benchmark: the world pose of 1,000 objects that follow one path of 1,000 points (a smooth random walk
 * with aligned handles, as bench/arcLength.ts builds it), each with 10 Bezier keys on PATH_DISTANCE (a distance-time
 * curve over half the path's length) and an offset of its own, beside the reference, in the same run: 1,000 objects with
 * 10 Bezier keys on each of TRANSLATE_X/Y/Z. Per frame: Evaluator.evaluate into the values, then worldMatrices of
 * every object. Played over successive frames (playback) and at random frames (scrubbing), the two scenes in
 * alternate rounds, so that neither gets a quieter machine. Medians per frame; the requirement: following at most
 * 2× the reference.
 *
 * Run: npm run bench:follow  (or node --import tsx bench/follow.ts [objects] [points] [rounds])
 */
import { createChannel } from '../src/core/Channel.js';
import { Evaluator } from '../src/core/Evaluator.js';
import { createKeyframe } from '../src/core/Keyframe.js';
import type { PathSpline } from '../src/core/path/PathSpline.js';
import { arcLengthOf } from '../src/core/path/FollowPath.js';
import { Scene } from '../src/core/Scene.js';
import { SceneObject, placeChannels } from '../src/core/SceneObject.js';
import { worldMatrices } from '../src/core/worldPose.js';
import { KEYS, KEY_SPACING, keyFrames } from './evaluationScene.js';
import { randomPath } from './randomPath.js';
import { format, median, random } from './stats.js';

const OBJECTS = Number(process.argv[2] ?? 1000);
const POINTS = Number(process.argv[3] ?? 1000);
const ROUNDS = Number(process.argv[4] ?? 9);
const FRAMES = 240;
/** The bound of the requirement: following costs at most this many times the translation keys. */
const BOUND = 2;

const rand = random(2006);


const keyed = (scene: Scene, type: 'TRANSLATE_X' | 'TRANSLATE_Y' | 'TRANSLATE_Z' | 'PATH_DISTANCE', values: readonly number[]) =>
  createChannel(type, keyFrames.map((f, k) => createKeyframe(scene.allocateId(), f, values[k]!)), 'CONSTANT');

/** (a) The reference: cubes with 10 Bezier keys on each of their translation channels. */
function translatedScene(): Scene {
  const scene = new Scene();
  for (let i = 0; i < OBJECTS; i++) {
    const id = scene.allocateId();
    const channels = (['TRANSLATE_X', 'TRANSLATE_Y', 'TRANSLATE_Z'] as const).map((type) => keyed(scene, type, keyFrames.map(() => rand() * 20 - 10)));
    scene.insertObject(new SceneObject(id, 'Cube', {}, placeChannels('Cube', channels)));
  }
  return scene;
}

/**
 * (b) Cubes on one path (itself moved, turned and scaled), each with a distance-time curve of 10 Bezier keys that
 * goes forward over half the path with random steps, and offsets spread over the other half: every one is on the
 * path at every frame, none held at its end (where no distance needs finding).
 */
function followingScene(spline: PathSpline): Scene {
  const scene = new Scene();
  const path = scene.allocateId();
  scene.insertObject(new SceneObject(path, 'Path', { spline, translation: { x: -100, y: 2, z: 0 }, rotation: { x: 0, y: 30, z: 0 }, scale: { x: 0.5, y: 0.5, z: 0.5 } }));
  const length = arcLengthOf(spline).length;
  for (let i = 0; i < OBJECTS; i++) {
    const id = scene.allocateId();
    const steps = keyFrames.map(() => rand());
    let sum = 0;
    const total = steps.reduce((a, b) => a + b, 0);
    const distances = steps.map((s) => ((sum += s) - steps[0]!) * (length / 2 / (total - steps[0]!)));
    const follow = { path, offset: (i * length) / 2 / OBJECTS, orient: true, forward: '-Z', up: 'Y' } as const;
    scene.insertObject(new SceneObject(id, 'Cube', { follow }, placeChannels('Cube', [keyed(scene, 'PATH_DISTANCE', distances)])));
  }
  return scene;
}

let checksum = 0;
/** One frame of the scene: its values, then every object's world matrix. */
function posing(scene: Scene): (frame: number) => void {
  const evaluator = new Evaluator(scene);
  const values = new Float64Array(evaluator.outputLength);
  const matrices = new Float64Array(scene.objects.length * 16);
  const last = 16 * (scene.objects.length - 1);
  return (frame) => {
    evaluator.evaluate(frame, values);
    worldMatrices(scene.objects, values, evaluator.objectOffsets, matrices);
    checksum += matrices[last + 12]! + matrices[last + 2]!;
  };
}

/** Median milliseconds per frame of one pass through `frames`. */
function measure(frames: readonly number[], pose: (frame: number) => void): number {
  const times: number[] = [];
  for (const f of frames) {
    const t0 = performance.now();
    pose(f);
    times.push(performance.now() - t0);
  }
  return median(times);
}

const build0 = performance.now();
const spline = randomPath(POINTS, rand);
const arc = arcLengthOf(spline);
const measured = performance.now() - build0;
const translated = posing(translatedScene());
const following = posing(followingScene(spline));

const span = (KEYS - 1) * KEY_SPACING;
const successive = Array.from({ length: FRAMES }, (_, i) => (i * span) / FRAMES);
const scattered = Array.from({ length: FRAMES }, () => rand() * span);

// Warm-up: both scenes through both sets of frames.
for (let r = 0; r < 3; r++) {
  for (const frames of [successive, scattered]) {
    measure(frames, translated);
    measure(frames, following);
  }
}

console.log(
  `Follow Path: ${OBJECTS} objects on one path of ${POINTS} points (length ${arc.length.toFixed(1)}, ${arc.intervalCount} quadrature intervals, ` +
    `measured in ${format(measured)} ms), ${KEYS} Bezier keys on PATH_DISTANCE each; reference: ${OBJECTS} objects × ${KEYS} keys on TRANSLATE_X/Y/Z. ` +
    `Evaluation and world pose per frame, ${FRAMES} frames × ${ROUNDS} rounds`,
);
console.log('mode       translation ms/frame  following ms/frame  ratio');
let worst = 0;
for (const [mode, frames] of [['playback', successive], ['scrubbing', scattered]] as const) {
  const a: number[] = [];
  const b: number[] = [];
  for (let r = 0; r < ROUNDS; r++) {
    a.push(measure(frames, translated));
    b.push(measure(frames, following));
  }
  const ratio = median(b) / median(a);
  worst = Math.max(worst, ratio);
  console.log(`${mode.padEnd(10)} ${format(median(a)).padStart(20)}  ${format(median(b)).padStart(18)}  ${ratio.toFixed(2)}×`);
}
console.log(`following costs ${worst.toFixed(2)}× the translation keys at worst (at most ${BOUND}×): ${worst <= BOUND ? 'met' : 'NOT met'}`);
if (!Number.isFinite(checksum)) throw new Error('the pose produced a non-finite value');
