/**
 * A small reader of the .glb files the exporter writes, for tests that check what a file says without a loader's
 * interpretation: its JSON, its accessors, and its animation channels' values at a time as glTF defines them.
 */

/* eslint-disable @typescript-eslint/no-explicit-any -- a glTF document is JSON, read here as the spec lays it out */
export interface GltfFile {
  json: any;
  bin: Uint8Array;
}

export function parseGlb(bytes: Uint8Array): GltfFile {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const jsonLength = view.getUint32(12, true);
  const json = JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + jsonLength)));
  const at = 20 + jsonLength;
  const bin = at < bytes.length ? bytes.subarray(at + 8, at + 8 + view.getUint32(at, true)) : new Uint8Array(0);
  return { json, bin };
}

const COMPONENTS: Record<string, number> = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4 };

/** A float accessor's numbers. */
export function accessorData({ json, bin }: GltfFile, index: number): Float32Array {
  const accessor = json.accessors[index];
  const view = json.bufferViews[accessor.bufferView];
  const offset = bin.byteOffset + (view.byteOffset ?? 0) + (accessor.byteOffset ?? 0);
  const copy = bin.buffer.slice(offset, offset + accessor.count * COMPONENTS[accessor.type]! * 4);
  return new Float32Array(copy);
}

/** The value of an animation sampler at glTF time `t`: held before the first and after the last time. */
export function samplerValue(file: GltfFile, sampler: { input: number; output: number; interpolation: string }, t: number): number[] {
  const times = accessorData(file, sampler.input);
  const values = accessorData(file, sampler.output);
  const cubic = sampler.interpolation === 'CUBICSPLINE';
  const width = values.length / times.length / (cubic ? 3 : 1);
  const value = (k: number, part = 1) => Array.from(values.subarray((k * (cubic ? 3 : 1) + (cubic ? part : 0)) * width, (k * (cubic ? 3 : 1) + (cubic ? part : 0) + 1) * width));
  const n = times.length;
  if (t <= times[0]!) return value(0);
  if (t >= times[n - 1]!) return value(n - 1);
  let k = 0;
  while (times[k + 1]! <= t) k++;
  if (sampler.interpolation === 'STEP') return value(k);
  const dt = times[k + 1]! - times[k]!;
  const s = (t - times[k]!) / dt;
  if (!cubic) {
    const a = value(k), b = value(k + 1);
    return a.map((x, c) => x + (b[c]! - x) * s);
  }
  const [v0, out0, in1, v1] = [value(k), value(k, 2), value(k + 1, 0), value(k + 1)];
  const s2 = s * s, s3 = s2 * s;
  return v0.map((_, c) =>
    (2 * s3 - 3 * s2 + 1) * v0[c]! + dt * (s3 - 2 * s2 + s) * out0[c]! + (-2 * s3 + 3 * s2) * v1[c]! + dt * (s3 - s2) * in1[c]!,
  );
}
