/**
 * Edit benchmark: what one edit costs the next evaluation, on the evaluation benchmark's scene (10,000 objects ×
 * 9 channels × 10 keys, 900,000 keys). Each round evaluates a frame, inserts one key into one channel and evaluates
 * again, deletes that key and evaluates again, adds an object and evaluates again, removes an object and evaluates
 * again. Each edit's evaluate-after time is reported beside a plain evaluate of the unchanged scene in the same
 * rounds (target: within 2×).
 *
 * Run: npm run bench:edits  (or node --import tsx bench/edits.ts [objects])
 */
import { ChannelCommand } from '../src/core/commands/ChannelCommand.js';
import { DeleteObjectsCommand } from '../src/core/commands/ObjectCommands.js';
import { Evaluator } from '../src/core/Evaluator.js';
import { History } from '../src/core/History.js';
import { insertKey, deleteKeys } from '../src/core/keyEdits.js';
import { CHANNEL_TYPES } from '../src/core/types.js';
import { KEY_SPACING, animatedCube, buildScene, keyValues } from './evaluationScene.js';
import { format, median, random } from './stats.js';

const OBJECTS = Number(process.argv[2] ?? 10_000);
const ROUNDS = 41;

const values = keyValues(OBJECTS);
const scene = buildScene(values);
const history = new History(scene);
const evaluator = new Evaluator(scene);
const rand = random(14);
let out = new Float64Array(evaluator.outputLength);

/** Milliseconds of one evaluation at `frame`, including whatever the last edit left to recompile. */
function evaluate(frame: number): number {
  const t0 = performance.now();
  if (out.length < evaluator.outputLength) out = new Float64Array(evaluator.outputLength + 9 * 64);
  evaluator.evaluate(frame, out);
  return performance.now() - t0;
}

const times = { plain: [] as number[], insert: [] as number[], delete: [] as number[], add: [] as number[], remove: [] as number[] };
const compiled = { insert: 0, delete: 0, add: 0, remove: 0 };
for (let i = 0; i < 3; i++) evaluate(i); // warm-up
for (let round = 0; round < ROUNDS; round++) {
  const frame = rand() * 9 * KEY_SPACING;
  times.plain.push(evaluate(frame));

  const object = scene.objects[Math.floor(rand() * scene.objects.length)]!;
  const type = CHANNEL_TYPES[Math.floor(rand() * 9)]!;
  const keyFrame = Math.floor(rand() * 8) * KEY_SPACING + 11;
  let count = evaluator.channelsCompiled;
  history.execute(new ChannelCommand('Insert key', object.id, type, (c, s) => insertKey(c, s.allocateId(), keyFrame, rand())));
  times.insert.push(evaluate(frame));
  compiled.insert += evaluator.channelsCompiled - count;

  const inserted = object.channel(type).keys.find((k) => k.frame === keyFrame)!.id;
  count = evaluator.channelsCompiled;
  history.execute(new ChannelCommand('Delete key', object.id, type, (c) => deleteKeys(c, new Set([inserted]))));
  times.delete.push(evaluate(frame));
  compiled.delete += evaluator.channelsCompiled - count;

  count = evaluator.channelsCompiled;
  scene.insertObject(animatedCube(scene, values[round % OBJECTS]!));
  times.add.push(evaluate(frame));
  compiled.add += evaluator.channelsCompiled - count;

  count = evaluator.channelsCompiled;
  history.execute(new DeleteObjectsCommand([scene.objects[Math.floor(rand() * scene.objects.length)]!.id]));
  times.remove.push(evaluate(frame));
  compiled.remove += evaluator.channelsCompiled - count;
}

const plain = median(times.plain);
console.log(`Edits: ${OBJECTS} objects × 9 channels × 10 keys, ${ROUNDS} rounds; evaluate-after medians`);
console.log('edit                      ms      × plain  channels compiled per edit');
console.log(`plain evaluate      ${format(plain).padStart(8)}        1.00`);
for (const edit of ['insert', 'delete', 'add', 'remove'] as const) {
  const ms = median(times[edit]);
  const label = { insert: 'insert one key', delete: 'delete that key', add: 'add an object', remove: 'remove an object' }[edit];
  console.log(`${label.padEnd(18)} ${format(ms).padStart(8)}  ${(ms / plain).toFixed(2).padStart(10)}  ${(compiled[edit] / ROUNDS).toFixed(0).padStart(10)}`);
}
