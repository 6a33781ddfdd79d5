/**
 * Motion path benchmark: a path of 1,000 frames following a key drag. The scene is the evaluation benchmark's
 * (10,000 cubes × 9 channels × 10 Bezier keys) with the first cube's keys spread over 1,000 frames; the cube is
 * selected and its path shown over the scene's range. Each round moves one of its TRANSLATE_Y keys a little, as a
 * drag update does, and asks for the paths the viewport draws. Reported: the median time of the drag update and of
 * the path update, beside the floor: the same 3,000 channel evaluations in a bare loop, in the same rounds. One frame
 * at 60 Hz is 16.7 ms.
 *
 * Run: npm run bench:motionpath  (or node --import tsx bench/motionPath.ts [objects])
 */
import { ChannelCommand } from '../src/core/commands/ChannelCommand.js';
import { createChannel } from '../src/core/Channel.js';
import { createKeyframe } from '../src/core/Keyframe.js';
import { moveKeys } from '../src/core/keyEdits.js';
import { CHANNEL_TYPES } from '../src/core/types.js';
import { EditorSession } from '../src/editor/EditorSession.js';
import { buildScene, keyValues } from './evaluationScene.js';
import { format, median } from './stats.js';

const OBJECTS = Number(process.argv[2] ?? 10_000);
const FRAMES = 1000;
const ROUNDS = 101;

const scene = buildScene(keyValues(OBJECTS));
scene.setTime({ frameStart: 0, frameEnd: FRAMES - 1, framesPerSecond: 24 });
const cube = scene.objects[0]!;
// The cube's three translations keyed across the whole range, ten keys each.
for (let c = 0; c < 3; c++) {
  const keys = Array.from({ length: 10 }, (_, k) => createKeyframe(scene.allocateId(), k * 111, Math.sin(k + c) * 5));
  scene.setChannel(cube.id, createChannel(CHANNEL_TYPES[c]!, keys, 'CONSTANT'));
}
const session = new EditorSession(scene);
session.select([cube.id]);
session.motionPaths.setShown(true);
session.motionPaths.setRange({ kind: 'scene' });
session.motionPaths.paths();

const key = cube.channel('TRANSLATE_Y').keys[4]!;
const drag = session.history.beginDrag();
const times = { drag: [] as number[], path: [] as number[], floor: [] as number[] };
const floor = new Float64Array(FRAMES * 3);
for (let round = 0; round < ROUNDS; round++) {
  let t0 = performance.now();
  drag.update(new ChannelCommand('Move key', cube.id, 'TRANSLATE_Y', (c) => moveKeys(c, new Set([key.id]), 0, (round % 10) * 0.1)));
  times.drag.push(performance.now() - t0);

  t0 = performance.now();
  const [path] = session.motionPaths.paths();
  times.path.push(performance.now() - t0);
  if (path!.points.length !== FRAMES * 3) throw new Error('the path does not cover the range');

  t0 = performance.now();
  for (let f = 0; f < FRAMES; f++) for (let c = 0; c < 3; c++) floor[f * 3 + c] = session.evaluator.evaluateChannel(cube.id, c, f);
  times.floor.push(performance.now() - t0);
}
drag.cancel();

console.log(`motion path of ${FRAMES} frames in a scene of ${OBJECTS} objects, ${ROUNDS} drag updates`);
console.log(`  drag update (recompiles the channel)   median ${format(median(times.drag))} ms`);
console.log(`  path update after it                   median ${format(median(times.path))} ms`);
console.log(`  floor: 3,000 evaluations, bare loop    median ${format(median(times.floor))} ms`);
console.log(`  path / floor ${(median(times.path) / median(times.floor)).toFixed(2)}; drag + path ${format(median(times.drag) + median(times.path))} ms of a 16.7 ms frame`);
