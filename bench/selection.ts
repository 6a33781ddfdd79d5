/**
 * Selection benchmark, at the scene limit of 20,000 objects: Select All, then toggling one object at a time (a
 * Shift+click) with what a frame then asks of the selection: whether each of the 20,000 objects is selected (the
 * viewport's highlight, the outliner's rows) and the list of them (the object panel, the motion paths). Beside it in
 * the same process, the floor: the same questions put to a plain Set. Medians (target: each step within a frame,
 * 16 ms).
 *
 * Run: npm run bench:selection  (or node --import tsx bench/selection.ts [objects] [toggles])
 */
import { Scene } from '../src/core/Scene.js';
import { SceneObject } from '../src/core/SceneObject.js';
import { EditorSession } from '../src/editor/EditorSession.js';
import { format, median, random } from './stats.js';

const OBJECTS = Number(process.argv[2] ?? 20_000);
const TOGGLES = Number(process.argv[3] ?? 200);

const scene = new Scene();
for (let i = 0; i < OBJECTS; i++) scene.insertObject(new SceneObject(scene.allocateId(), 'Locator', { name: `Locator ${i}` }));
const session = new EditorSession(scene, 'bench');
const ids = scene.objects.map((o) => o.id);
const rand = random(20);

/** What a frame asks: every object's state, and the list. Returns a count, so that nothing is optimised away. */
function frame(has: (id: number) => boolean, all: () => readonly number[]): number {
  let selected = 0;
  for (const id of ids) if (has(id)) selected++;
  return selected + all().length;
}

let t = performance.now();
session.select(ids);
const selectAll = performance.now() - t;

const ours: number[] = [];
const floor: number[] = [];
const plain = new Set(ids);
let seen = 0;
for (let k = 0; k < TOGGLES; k++) {
  const id = ids[Math.floor(rand() * ids.length)]!;
  t = performance.now();
  session.select([id], 'toggle');
  seen += frame((i) => session.selection.has(i), () => session.selection.all);
  ours.push(performance.now() - t);

  t = performance.now();
  if (!plain.delete(id)) plain.add(id);
  seen += frame((i) => plain.has(i), () => [...plain]);
  floor.push(performance.now() - t);
}

console.log(`selection of ${OBJECTS} objects, ${TOGGLES} toggles (checksum ${seen})`);
console.log(`  Select All                                   ${format(selectAll)} ms`);
console.log(`  a toggle and a frame's questions    median   ${format(median(ours))} ms (target ≤ 16)`);
console.log(`  the same on a plain Set             median   ${format(median(floor))} ms`);
console.log(`  ratio: ${(median(ours) / median(floor)).toFixed(2)}`);
