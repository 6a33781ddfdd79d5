/**
 * glTF export benchmark, on the evaluation benchmark's scene (10,000 cubes, every channel × 10 Bezier keys, frames 0
 * to 216): our exportGltf writing the .glb from the scene (classifying every curve, sampling to the tolerance what
 * no sampler writes exactly: every whole frame and break, each interval checked at two points between them, the
 * meshes and the JSON), beside three.js's own GLTFExporter writing a .glb of the same objects and the same animation
 * given to it as an AnimationClip of sampled tracks (position, quaternion and scale per object at every frame, from
 * the world pose). Its clip is timed apart: sampled once a frame with no check between frames, it is the floor of
 * the work (the plainest way to put the editor's animation into a file). All in this process, interleaved; medians
 * (target: ours at most GLTFExporter's).
 *
 * Run: npm run bench:gltf  (or node --import tsx bench/gltf.ts [objects] [rounds])
 */
import {
  AnimationClip,
  BoxGeometry,
  Matrix4,
  Mesh,
  MeshStandardMaterial,
  Quaternion,
  QuaternionKeyframeTrack,
  Scene as ThreeScene,
  Vector3,
  VectorKeyframeTrack,
} from 'three';
import { GLTFExporter } from 'three/examples/jsm/exporters/GLTFExporter.js';
import { Evaluator } from '../src/core/Evaluator.js';
import type { Scene } from '../src/core/Scene.js';
import { worldMatrices } from '../src/core/worldPose.js';
import { exportGltf } from '../src/three/gltf/exportGltf.js';
import { buildScene, keyFrames, keyValues } from './evaluationScene.js';
import { format, median } from './stats.js';

const OBJECTS = Number(process.argv[2] ?? 10_000);
const ROUNDS = Number(process.argv[3] ?? 5);

// GLTFExporter reads its result back through FileReader, which Node does not have: the smallest stand-in.
class NodeFileReader {
  result: ArrayBuffer | string | null = null;
  onloadend: (() => void) | null = null;
  readAsArrayBuffer(blob: Blob) {
    void blob.arrayBuffer().then((buffer) => {
      this.result = buffer;
      this.onloadend?.();
    });
  }
  readAsDataURL(blob: Blob) {
    void blob.arrayBuffer().then((buffer) => {
      this.result = `data:${blob.type};base64,${Buffer.from(buffer).toString('base64')}`;
      this.onloadend?.();
    });
  }
}
(globalThis as unknown as { FileReader: unknown }).FileReader = NodeFileReader;

/** The same scene as three.js objects with its animation sampled at every frame, as GLTFExporter takes it. */
function referenceScene(scene: Scene): { root: ThreeScene; clip: AnimationClip } {
  const { frameStart, frameEnd, framesPerSecond } = scene.time;
  const frames = Array.from({ length: frameEnd - frameStart + 1 }, (_, i) => frameStart + i);
  const times = frames.map((f) => (f - frameStart) / framesPerSecond);
  const evaluator = new Evaluator(scene);
  const values = new Float64Array(evaluator.outputLength);
  const objects = evaluator.objectIds.map((id) => scene.requireObject(id));
  const matrices = new Float64Array(objects.length * 16);
  const n = objects.length;
  const position = objects.map(() => new Float32Array(frames.length * 3));
  const rotation = objects.map(() => new Float32Array(frames.length * 4));
  const scale = objects.map(() => new Float32Array(frames.length * 3));
  const matrix = new Matrix4();
  const [t, q, s] = [new Vector3(), new Quaternion(), new Vector3()];
  frames.forEach((frame, j) => {
    evaluator.evaluate(frame, values);
    worldMatrices(objects, values, evaluator.objectOffsets, matrices);
    for (let i = 0; i < n; i++) {
      matrix.fromArray(matrices, i * 16).decompose(t, q, s);
      position[i]!.set([t.x, t.y, t.z], j * 3);
      rotation[i]!.set([q.x, q.y, q.z, q.w], j * 4);
      scale[i]!.set([s.x, s.y, s.z], j * 3);
    }
  });
  const root = new ThreeScene();
  const geometry = new BoxGeometry(1, 1, 1);
  const material = new MeshStandardMaterial({ color: 0xcccccc });
  const tracks = objects.flatMap((_, i) => {
    const mesh = new Mesh(geometry, material);
    mesh.name = `Cube${i}`;
    root.add(mesh);
    return [
      new VectorKeyframeTrack(`${mesh.name}.position`, times, position[i]!),
      new QuaternionKeyframeTrack(`${mesh.name}.quaternion`, times, rotation[i]!),
      new VectorKeyframeTrack(`${mesh.name}.scale`, times, scale[i]!),
    ];
  });
  return { root, clip: new AnimationClip('Animation', -1, tracks) };
}

const scene = buildScene(keyValues(OBJECTS));
// The whole animation: from the first key to the last.
scene.setTime({ frameStart: keyFrames[0]!, frameEnd: keyFrames[keyFrames.length - 1]!, framesPerSecond: 24 });
const exporter = new GLTFExporter();

const ours: number[] = [];
const clips: number[] = [];
const theirs: number[] = [];
let ourBytes = 0;
let theirBytes = 0;
for (let round = 0; round < ROUNDS; round++) {
  let t0 = performance.now();
  const { bytes, tracks, sampling } = exportGltf(scene, { name: 'bench' });
  ours.push(performance.now() - t0);
  ourBytes = bytes.length;
  if (round === 0) console.log(`ours: tracks ${JSON.stringify(tracks)}, sampling ${JSON.stringify(sampling)}`);

  t0 = performance.now();
  const reference = referenceScene(scene);
  clips.push(performance.now() - t0);
  t0 = performance.now();
  const glb = (await exporter.parseAsync(reference.root, { binary: true, animations: [reference.clip] })) as ArrayBuffer;
  theirs.push(performance.now() - t0);
  theirBytes = glb.byteLength;
}

const a = median(ours);
const b = median(theirs);
const c = median(clips);
console.log(`glTF export of ${OBJECTS} objects, ${scene.time.frameEnd - scene.time.frameStart + 1} frames, ${ROUNDS} rounds`);
console.log(`  exportGltf (from the scene, to the tolerance)     median ${format(a)} ms   ${(ourBytes / 1e6).toFixed(1)} MB`);
console.log(`  three.js GLTFExporter (of a sampled clip)         median ${format(b)} ms   ${(theirBytes / 1e6).toFixed(1)} MB`);
console.log(`  the clip: sampled once a frame, no check between  median ${format(c)} ms`);
console.log(`  ratio ours / GLTFExporter: ${(a / b).toFixed(2)} (target ≤ 1); ours / (clip + GLTFExporter): ${(a / (b + c)).toFixed(2)}`);
