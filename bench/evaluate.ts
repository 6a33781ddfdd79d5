/**
 * Evaluation benchmark: 10,000 objects × 9 channels × 10 Bezier keys, all channels at 240 successive frames
 * (playback) and at 240 random frames (scrubbing). The reference, measured in the same process: the same key times
 * and values in three.js's AnimationMixer with InterpolateSmooth tracks. Then the same scene with every segment
 * eased (each easing type and mode in turn) and every channel cyclic (REPEAT before, REPEAT_OFFSET after), played
 * over three spans of its keys, beside the plain one: channel evaluations per second. Last, the world pose of the
 * scene arranged as 1,000 chains of 10 beside the flat scene's.
 *
 * Run: npm run bench:evaluate  (or node --import tsx bench/evaluate.ts [objects])
 */
import { AnimationClip, AnimationMixer, InterpolateSmooth, NumberKeyframeTrack, Object3D } from 'three';
import { Evaluator } from '../src/core/Evaluator.js';
import { worldMatrices } from '../src/core/worldPose.js';
import { createChannel } from '../src/core/Channel.js';
import { Scene } from '../src/core/Scene.js';
import { SceneObject } from '../src/core/SceneObject.js';
import { SEED_CHANNEL_TYPES } from '../src/core/properties.js';
import { placeChannels } from '../src/core/SceneObject.js';
import { EASINGS, EASING_INTERPOLATIONS } from '../src/core/types.js';
import { createKeyframe } from '../src/core/Keyframe.js';
import { KEYS, KEY_SPACING, buildScene, keyFrames, keyValues } from './evaluationScene.js';
import { format, median, random } from './stats.js';

const OBJECTS = Number(process.argv[2] ?? 10_000);
const FRAMES = 240;
const ROUNDS = 5;
const FPS = 24;
/** The channels with keys: the nine of the seed on every object. */
const CHANNELS = OBJECTS * SEED_CHANNEL_TYPES.length;

/** values[o][c][k] */
const values = keyValues(OBJECTS);
const rand = random(2007);

function buildMixer(): AnimationMixer {
  const root = new Object3D();
  const properties = ['position', 'rotation', 'scale'];
  const tracks: NumberKeyframeTrack[] = [];
  for (let o = 0; o < OBJECTS; o++) {
    const child = new Object3D();
    child.name = `o${o}`;
    root.add(child);
    SEED_CHANNEL_TYPES.forEach((_, c) => {
      const name = `o${o}.${properties[Math.floor(c / 3)]}[${'xyz'[c % 3]}]`;
      const times = keyFrames.map((f) => f / FPS);
      tracks.push(new NumberKeyframeTrack(name, times, values[o]![c]!, InterpolateSmooth));
    });
  }
  const mixer = new AnimationMixer(root);
  mixer.clipAction(new AnimationClip('bench', -1, tracks)).play();
  return mixer;
}

const successive = Array.from({ length: FRAMES }, (_, i) => i * 0.9);
const scattered = Array.from({ length: FRAMES }, () => rand() * (KEYS - 1) * KEY_SPACING);

/** Median milliseconds per frame of `evaluate` over ROUNDS passes through `frames`. */
function measure(frames: readonly number[], evaluate: (frame: number) => void): number {
  for (const f of frames) evaluate(f); // warm-up
  const times: number[] = [];
  for (let r = 0; r < ROUNDS; r++) {
    for (const f of frames) {
      const t0 = performance.now();
      evaluate(f);
      times.push(performance.now() - t0);
    }
  }
  return median(times);
}

const scene = buildScene(values);
const evaluator = new Evaluator(scene);
const out = new Float64Array(evaluator.outputLength);
const mixer = buildMixer();

let checksum = 0;
const ours = (f: number) => {
  evaluator.evaluate(f, out);
  checksum += out[OBJECTS]!;
};
const three = (f: number) => {
  mixer.setTime(f / FPS);
};

console.log(`Evaluation: ${OBJECTS} objects × 9 channels × ${KEYS} Bezier keys, ${FRAMES} frames × ${ROUNDS} rounds`);
console.log('mode       ours ms/frame  three.js ms/frame  ours evals/s   three evals/s  ratio');
for (const [mode, frames] of [['playback', successive], ['scrubbing', scattered]] as const) {
  const a = measure(frames, ours);
  const b = measure(frames, three);
  const rate = (ms: number) => ((CHANNELS / ms) * 1000).toExponential(2);
  console.log(
    `${mode.padEnd(10)} ${format(a).padStart(13)}  ${format(b).padStart(17)}  ${rate(a).padStart(12)}  ${rate(b).padStart(14)}  ${(b / a).toFixed(1)}×`,
  );
}

/** The scene with every key eased and every channel cyclic. */
function easedCyclicScene(): Scene {
  const scene = new Scene();
  let n = 0;
  for (const object of buildScene(values).objects) {
    const channels = object.channels.map((channel) =>
      createChannel(
        channel.type,
        channel.keys.map((key) => ({
          ...key,
          interpolation: EASING_INTERPOLATIONS[n % EASING_INTERPOLATIONS.length]!,
          easing: EASINGS[Math.floor(n++ / EASING_INTERPOLATIONS.length) % EASINGS.length]!,
        })),
        channel.extrapolation,
        { before: 'REPEAT', after: 'REPEAT_OFFSET', beforeCount: 0, afterCount: 0 },
      ),
    );
    scene.insertObject(new SceneObject(object.id, object.type, object.properties(), channels));
  }
  return scene;
}

const span = (KEYS - 1) * KEY_SPACING;
const overCycles = Array.from({ length: FRAMES }, (_, i) => -span + (i * 3 * span) / FRAMES);
const eased = new Evaluator(easedCyclicScene());
const easedOut = new Float64Array(eased.outputLength);
const easedMs = measure(overCycles, (f) => {
  eased.evaluate(f, easedOut);
  checksum += easedOut[OBJECTS]!;
});
const plainMs = measure(overCycles, ours);
const perSecond = (ms: number) => ((CHANNELS / ms) * 1000).toExponential(2);
console.log(
  `\nOver three spans of the keys: plain Bezier ${format(plainMs)} ms/frame (${perSecond(plainMs)} evals/s), ` +
    `all eased and cyclic ${format(easedMs)} ms/frame (${perSecond(easedMs)} evals/s), ${(easedMs / plainMs).toFixed(2)}× the time`,
);
/**
 * The scene with colour animated on every shape beside its nine, and a camera with an animated position and focal
 * length for every ten shapes: the properties beyond the seed's cost what their keys cost.
 */
function colourAndLensScene(): { scene: Scene; channels: number } {
  const scene = buildScene(values);
  let channels = CHANNELS;
  const keyed = (type: 'COLOR_R' | 'COLOR_G' | 'COLOR_B' | 'LENS' | 'TRANSLATE_X', o: number, base: number, size: number) =>
    createChannel(type, keyFrames.map((f, k) => createKeyframe(scene.allocateId(), f, base + size * Math.abs(values[o]![k % 9]![k]!) / 10)), 'CONSTANT');
  scene.objects.forEach((object, o) => {
    for (const type of ['COLOR_R', 'COLOR_G', 'COLOR_B'] as const) scene.setChannel(object.id, keyed(type, o, 0, 1));
    channels += 3;
  });
  for (let o = 0; o < OBJECTS / 10; o++) {
    const camera = new SceneObject(scene.allocateId(), 'Camera', {}, placeChannels('Camera', [keyed('TRANSLATE_X', o, -5, 10), keyed('LENS', o, 18, 80)]));
    scene.insertObject(camera);
    channels += 2;
  }
  return { scene, channels };
}

const coloured = colourAndLensScene();
const colouredEvaluator = new Evaluator(coloured.scene);
const colouredOut = new Float64Array(colouredEvaluator.outputLength);
const colouredMs = measure(successive, (f) => {
  colouredEvaluator.evaluate(f, colouredOut);
  checksum += colouredOut[OBJECTS]!;
});
const plainPlayback = measure(successive, ours);
const rateOf = (channels: number, ms: number) => ((channels / ms) * 1000).toExponential(2);
console.log(
  `
Colour on every shape and ${OBJECTS / 10} cameras with animated lenses (${coloured.channels} animated channels of ${colouredEvaluator.outputLength}): ` +
    `${format(colouredMs)} ms/frame, ${rateOf(coloured.channels, colouredMs)} evals/s; ` +
    `the plain scene beside it ${format(plainPlayback)} ms/frame, ${rateOf(CHANNELS, plainPlayback)} evals/s`,
);

/**
 * The scene as 1,000 chains of 10 (each object the child of the one before it, with a parent inverse, every tenth at
 * the top): evaluation and the world pose of every object per frame, beside the flat scene's evaluation and world
 * pose, in the same run.
 */
function chainedScene(): Scene {
  const chained = buildScene(values);
  const inverse = [0.9, 0.1, 0, 0, -0.1, 0.9, 0, 0, 0, 0, 1.1, 0, 0.5, -0.25, 0.125, 1];
  chained.objects.forEach((object, i) => {
    if (i % 10 !== 0) chained.setObjectProperties(object.id, { parent: chained.objects[i - 1]!.id, parentInverse: inverse });
  });
  return chained;
}
const posing = (target: Scene) => {
  const evaluation = new Evaluator(target);
  const output = new Float64Array(evaluation.outputLength);
  const matrices = new Float64Array(target.objects.length * 16);
  return (f: number) => {
    evaluation.evaluate(f, output);
    worldMatrices(target.objects, output, evaluation.objectOffsets, matrices);
    checksum += matrices[16 * (OBJECTS - 1) + 12]!;
  };
};
const flatPose = posing(scene);
const chainedPose = posing(chainedScene());
// Interleaved, so that neither gets a quieter machine than the other.
const flatTimes: number[] = [];
const chainedTimes: number[] = [];
for (let r = 0; r < ROUNDS; r++) {
  flatTimes.push(measure(successive, flatPose));
  chainedTimes.push(measure(successive, chainedPose));
}
const flatMs = median(flatTimes);
const chainedMs = median(chainedTimes);
console.log(
  `\nWorld pose, evaluation included: flat ${format(flatMs)} ms/frame; as 1,000 chains of 10 with parent inverses ` +
    `${format(chainedMs)} ms/frame, ${(chainedMs / flatMs).toFixed(2)}× the flat scene's (at most 1.5×)`,
);
if (!Number.isFinite(checksum)) throw new Error('evaluation produced a non-finite value');
