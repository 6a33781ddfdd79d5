/**
 * Arc-length benchmark: a path of 1,000 points (a smooth random walk with aligned handles of random lengths), asked
 * for its points at 1,000 distances, evenly spaced in order (playback) and the same distances shuffled (scrubbing).
 * The floor, in the same rounds: the same number of Bezier evaluations at fixed curve parameters, no arc length.
 * Beside it three.js's CurvePath of CubicBezierCurve3 (getPoint: the curves' lengths, then each curve's getPointAt, a table
 * of 200 chords interpolated; CurvePath.getPointAt would map the whole path through one more table of 200 chords),
 * timed the same way, with how far its points lie from the exact ones. Also the time to measure the path (build the
 * ArcLength). Medians of the rounds.
 *
 * Run: node --import tsx bench/arcLength.ts [points] [rounds]
 */
import { CubicBezierCurve3, CurvePath, Vector3 } from 'three';
import { ArcLength } from '../src/core/path/ArcLength.js';
import { randomPath } from './randomPath.js';
import { format, median, random } from './stats.js';

const POINTS = Number(process.argv[2] ?? 1000);
const ROUNDS = Number(process.argv[3] ?? 201);
const QUERIES = 1000;

const rand = random(2006);
const spline = randomPath(POINTS, rand);
const points = spline.points();
let arc = new ArcLength(spline);
const length = arc.length;

const curves = new CurvePath<Vector3>();
for (let i = 0; i + 1 < POINTS; i++) {
  const a = points[i]!, b = points[i + 1]!;
  const v = (p: { x: number; y: number; z: number }) => new Vector3(p.x, p.y, p.z);
  curves.add(new CubicBezierCurve3(v(a.position), v(a.handleOut), v(b.handleIn), v(b.position)));
}

const inOrder = Float64Array.from({ length: QUERIES }, (_, i) => (length * i) / (QUERIES - 1));
const shuffled = inOrder.slice();
for (let i = shuffled.length - 1; i > 0; i--) {
  const j = Math.floor(rand() * (i + 1));
  [shuffled[i], shuffled[j]] = [shuffled[j]!, shuffled[i]!];
}
// The floor's curve parameters: the same count, spread over the segments.
const segments = Int32Array.from({ length: QUERIES }, (_, i) => Math.min(spline.segmentCount - 1, Math.floor((i * spline.segmentCount) / QUERIES)));
const params = Float64Array.from({ length: QUERIES }, (_, i) => ((i * spline.segmentCount) / QUERIES) % 1);

const out = new Float64Array(3);
const sink = new Float64Array(QUERIES * 3);
const vector = new Vector3();
const times = { build: [] as number[], ordered: [] as number[], shuffled: [] as number[], floor: [] as number[], three: [] as number[], threeShuffled: [] as number[] };

function time(run: () => void): number {
  const t0 = performance.now();
  run();
  return performance.now() - t0;
}

for (let round = 0; round < ROUNDS; round++) {
  if (round % 10 === 0) times.build.push(time(() => (arc = new ArcLength(spline))));
  times.ordered.push(time(() => {
    for (let i = 0; i < QUERIES; i++) arc.pointAt(inOrder[i]!, sink, i * 3);
  }));
  times.shuffled.push(time(() => {
    for (let i = 0; i < QUERIES; i++) arc.pointAt(shuffled[i]!, sink, i * 3);
  }));
  times.floor.push(time(() => {
    for (let i = 0; i < QUERIES; i++) spline.positionAt(segments[i]!, params[i]!, sink, i * 3);
  }));
  times.three.push(time(() => {
    for (let i = 0; i < QUERIES; i++) curves.getPoint(inOrder[i]! / length, vector);
  }));
  times.threeShuffled.push(time(() => {
    for (let i = 0; i < QUERIES; i++) curves.getPoint(shuffled[i]! / length, vector);
  }));
}

// How far three.js's chord table puts its points from the exact ones, as a share of the length.
let threeError = 0;
for (let i = 0; i < QUERIES; i++) {
  arc.pointAt(inOrder[i]!, out);
  curves.getPoint(inOrder[i]! / length, vector);
  threeError = Math.max(threeError, Math.hypot(vector.x - out[0]!, vector.y - out[1]!, vector.z - out[2]!));
}

const us = (ms: number) => `${format(ms * 1000)} µs`;
const floor = median(times.floor);
console.log(`arc length of a path of ${POINTS} points (length ${length.toFixed(1)}, ${arc.intervalCount} quadrature intervals), ${QUERIES} distances, ${ROUNDS} rounds`);
console.log(`  measuring the path (new ArcLength)              median ${format(median(times.build))} ms`);
console.log(`  pointAt, distances in order                     median ${us(median(times.ordered))}  (${(median(times.ordered) / floor).toFixed(1)} × floor)`);
console.log(`  pointAt, distances shuffled                     median ${us(median(times.shuffled))}  (${(median(times.shuffled) / floor).toFixed(1)} × floor)`);
console.log(`  floor: positionAt at fixed parameters           median ${us(floor)}`);
console.log(`  three.js CurvePath.getPoint, in order            median ${us(median(times.three))}  (${(median(times.three) / floor).toFixed(1)} × floor)`);
console.log(`  three.js CurvePath.getPoint, shuffled            median ${us(median(times.threeShuffled))}  (${(median(times.threeShuffled) / floor).toFixed(1)} × floor)`);
console.log(`  three.js's points lie up to ${threeError.toExponential(1)} from the exact ones: ${(threeError / length).toExponential(1)} of the path's length, ${((threeError * spline.segmentCount) / length).toExponential(1)} of a segment's mean length`);
