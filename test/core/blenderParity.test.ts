import { describe, expect, it } from 'vitest';
import { createChannel } from '../../src/core/Channel.js';
import { Evaluator } from '../../src/core/Evaluator.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import type { Extrapolation, HandleType, Interpolation } from '../../src/core/types.js';
import { blenderReference, float32Tolerance, illConditionedInFloat32 } from '../support/blender.js';

/**
 * Our curves against Blender's own F-curve evaluation. The curves and Blender's answers come from
 * scripts/blender-fcurve-reference.py: run by Blender right here when it is installed, otherwise the values that
 * script wrote into test/reference and that are checked in.
 */
interface ReferenceCurve {
  extrapolation: Extrapolation;
  keys: {
    frame: number;
    value: number;
    handle: HandleType;
    interpolation: Interpolation;
    inTangent: [number, number];
    outTangent: [number, number];
  }[];
  blenderHandles: [number, number, number, number][];
  frames: number[];
  values: number[];
}

describe('evaluation matches Blender 3.4 F-curves', () => {
  const { source, data } = blenderReference<{ curves: ReferenceCurve[] }>('scripts/blender-fcurve-reference.py', 'test/reference/blender-fcurves.json');
  const curves = data.curves;

  it(`has at least 500 curves of 100+ frames each (${source})`, () => {
    expect(curves.length).toBeGreaterThanOrEqual(500);
    for (const c of curves) expect(c.frames.length).toBeGreaterThanOrEqual(100);
    const handles = new Set(curves.flatMap((c) => c.keys.map((k) => k.handle)));
    const interpolations = new Set(curves.flatMap((c) => c.keys.map((k) => k.interpolation)));
    expect(handles.size).toBe(5);
    expect(interpolations.size).toBe(3);
  });

  const scene = new Scene();
  let id = 1;
  const objects = curves.map((curve) => {
    const keys = curve.keys.map((k) =>
      createKeyframe(id++, k.frame, k.value, {
        handle: k.handle,
        interpolation: k.interpolation,
        inTangent: { x: k.inTangent[0], y: k.inTangent[1] },
        outTangent: { x: k.outTangent[0], y: k.outTangent[1] },
      }),
    );
    const object = new SceneObject(id++, 'Cube');
    object.channels[0] = createChannel('TRANSLATE_X', keys, curve.extrapolation);
    scene.insertObject(object);
    return object;
  });

  it('computes the handles Blender computes', () => {
    let compared = 0;
    curves.forEach((curve, i) => {
      const tol = float32Tolerance(curve.keys);
      // Blender leaves a lone key's handles as they were given; we apply the handle rules to it as to any key.
      if (curve.keys.length === 1) return;
      objects[i]!.channels[0]!.keys.forEach((key, k) => {
        if (key.handle === 'ALIGNED' && illConditionedInFloat32(curve.keys[k]!)) return;
        const [lx, ly, rx, ry] = curve.blenderHandles[k]!;
        const ours = [key.frame + key.inTangent.x, key.value + key.inTangent.y, key.frame + key.outTangent.x, key.value + key.outTangent.y];
        [lx, ly, rx, ry].forEach((theirs, j) => {
          if (Math.abs(ours[j]! - theirs) > tol) {
            throw new Error(`curve ${i} key ${k} (${key.handle}) handle ${j}: ours ${ours[j]}, Blender ${theirs}`);
          }
          compared++;
        });
      });
    });
    expect(compared).toBeGreaterThan(2000);
  });

  it('evaluates every sampled frame as Blender does, within 1e-5 relative', () => {
    const evaluator = new Evaluator(scene);
    let compared = 0;
    let worst = 0;
    curves.forEach((curve, i) => {
      const curveTol = float32Tolerance(curve.keys);
      curve.frames.forEach((frame, f) => {
        const ours = evaluator.evaluateChannel(objects[i]!.id, 'TRANSLATE_X', frame);
        const theirs = curve.values[f]!;
        const error = Math.abs(ours - theirs);
        const tol = Math.max(curveTol, 1e-5 * Math.abs(theirs));
        worst = Math.max(worst, error / tol);
        if (error > tol) throw new Error(`curve ${i} at frame ${frame}: ours ${ours}, Blender ${theirs}`);
        compared++;
      });
    });
    expect(compared).toBeGreaterThan(50_000);
    expect(worst).toBeLessThanOrEqual(1);
  });
});
