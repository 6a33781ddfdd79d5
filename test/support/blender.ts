import { type Keyframe, createKeyframe } from '../../src/core/Keyframe.js';
import type { Evaluator } from '../../src/core/Evaluator.js';
import type { Scene } from '../../src/core/Scene.js';
import type { Easing, HandleType, Interpolation } from '../../src/core/types.js';
import { worldMatrices } from '../../src/core/worldPose.js';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

function blenderPath(): string | null {
  try {
    return execFileSync('sh', ['-c', 'command -v blender'], { encoding: 'utf8' }).trim() || null;
  } catch {
    return null;
  }
}

/**
 * Blender's answers for a reference script in scripts/ (given `args` after its output file): computed by Blender
 * right here when it is installed, otherwise read from the file that script wrote into test/reference, which is
 * checked in.
 */
export function blenderReference<T>(script: string, checkedIn: string, args: readonly string[] = []): { source: string; data: T } {
  const blender = blenderPath();
  if (blender) {
    const out = join(mkdtempSync(join(tmpdir(), 'blender-ref-')), 'reference.json');
    execFileSync(blender, ['-b', '--factory-startup', '--python', script, '--', out, ...args], { stdio: 'pipe', timeout: 120_000 });
    return { source: `Blender at ${blender}`, data: JSON.parse(readFileSync(out, 'utf8')) as T };
  }
  console.warn(`Blender is not installed: comparing with the checked-in reference values of ${checkedIn} instead`);
  return { source: checkedIn, data: JSON.parse(readFileSync(checkedIn, 'utf8')) as T };
}

/** Blender computes in float32: a tolerance relative to the magnitude of a curve's frames and values. */
export function float32Tolerance(keys: readonly { frame: number; value: number }[]): number {
  let scale = 1;
  for (const k of keys) scale = Math.max(scale, Math.abs(k.value), Math.abs(k.frame));
  return 1e-5 * scale;
}

/**
 * Aligning a handle scales the other one by the ratio of their lengths. When one handle is tiny next to the key's
 * coordinates, Blender's float32 arithmetic loses most digits of that handle (x - key.x cancels) and the aligned
 * result is noise; we compute in double. Such keys are left out of the handle comparison (not the evaluation).
 */
export function illConditionedInFloat32(key: {
  frame: number;
  value: number;
  inTangent: readonly [number, number];
  outTangent: readonly [number, number];
}): boolean {
  const magnitude = Math.max(1, Math.abs(key.frame), Math.abs(key.value));
  // Lengths after the clamp of tangents that point backwards in time.
  const inLength = Math.hypot(Math.min(key.inTangent[0], 0), key.inTangent[1]);
  const outLength = Math.hypot(Math.max(key.outTangent[0], 0), key.outTangent[1]);
  const shortest = Math.min(inLength, outLength);
  return shortest < 1e-2 * magnitude;
}

/** A key as the reference scripts write it (scripts/blender_fcurve.py builds the F-curve from it). */
export interface ReferenceKey {
  frame: number;
  value: number;
  handle: HandleType;
  interpolation: Interpolation;
  easing: Easing;
  back: number;
  amplitude: number;
  period: number;
  inTangent: [number, number];
  outTangent: [number, number];
}

/** The keyframe of a reference key, as the core builds it. */
export function referenceKeyframe(id: number, k: ReferenceKey): Keyframe {
  return createKeyframe(id, k.frame, k.value, {
    handle: k.handle,
    interpolation: k.interpolation,
    easing: k.easing,
    back: k.back,
    amplitude: k.amplitude,
    period: k.period,
    inTangent: { x: k.inTangent[0], y: k.inTangent[1] },
    outTangent: { x: k.outTangent[0], y: k.outTangent[1] },
  });
}

/**
 * The largest difference of the world pose from Blender's matrix_world over the reference's frames, relative to the
 * larger of 1 and each matrix's largest entry: object i of the scene against `expected[i][f]` at frame `frames[f]`.
 * Throws, naming the object, frame and element, at the first difference above 1e-5.
 */
export function worstMatrixDifference(
  scene: Scene,
  evaluator: Evaluator,
  frames: readonly number[],
  expected: readonly (readonly number[][])[],
  name: (i: number) => string,
): number {
  const values = new Float64Array(evaluator.outputLength);
  const matrices = new Float64Array(scene.objects.length * 16);
  let worst = 0;
  frames.forEach((frame, f) => {
    evaluator.evaluate(frame, values);
    worldMatrices(scene.objects, values, evaluator.objectOffsets, matrices);
    expected.forEach((perFrame, i) => {
      const theirs = perFrame[f]!;
      const scale = Math.max(1, ...theirs.map(Math.abs));
      for (let k = 0; k < 16; k++) {
        const error = Math.abs(matrices[i * 16 + k]! - theirs[k]!) / scale;
        worst = Math.max(worst, error);
        if (error > 1e-5) throw new Error(`${name(i)} at frame ${frame}, element ${k}: ${matrices[i * 16 + k]} against Blender's ${theirs[k]}`);
      }
    });
  });
  return worst;
}
