import { describe, expect, it } from 'vitest';
import { Evaluator } from '../../src/core/Evaluator.js';
import { readScene } from '../../src/io/readScene.js';
import { writeScene } from '../../src/io/writeScene.js';
import { worstMatrixDifference } from '../support/blender.js';
import { hierarchyReference, hierarchyScene } from '../support/hierarchyReference.js';

/**
 * The one world pose of a hierarchy against Blender's matrix_world: the random hierarchies of
 * scripts/blender-hierarchy-reference.py (up to 6 deep, parent inverses of every sort, pivots, every rotation mode,
 * non-uniform and mirrored scales on rotated parents, animated transforms), run by Blender here when it is
 * installed, otherwise the values that script wrote into test/reference. The scene goes through the file first, so
 * that what is compared is what a file holds.
 */
describe('hierarchies match Blender 3.4', () => {
  const { source, data } = hierarchyReference();
  const scene = readScene(writeScene(hierarchyScene(data)));

  it(`covers chains 6 deep, parent inverses with shear, pivots and every rotation mode, at whole and half frames (${source})`, () => {
    expect(data.depth).toBe(6);
    const inverses = data.objects.flatMap((o) => (o.parentInverse === null ? [] : [o.parentInverse]));
    const identity = (m: number[]) => m.every((v, i) => v === (i % 5 === 0 ? 1 : 0));
    expect(inverses.some(identity)).toBe(true);
    // A linear part whose columns are not at right angles: shear.
    expect(inverses.some((m) => Math.abs(m[0]! * m[4]! + m[1]! * m[5]! + m[2]! * m[6]!) > 1e-3)).toBe(true);
    expect(data.objects.some((o) => o.pivot.some((c) => c !== 0) && data.objects.some((child) => child.parent === data.objects.indexOf(o)))).toBe(true);
    expect(new Set(data.objects.map((o) => o.mode)).size).toBe(7);
    expect(data.frames.some((f) => !Number.isInteger(f))).toBe(true);
    expect(scene.objects.filter((o) => o.parent !== null).length).toBe(data.objects.filter((o) => o.parent !== null).length);
  });

  it('gives matrix_world within 1e-5 relative, from the file', () => {
    const worst = worstMatrixDifference(scene, new Evaluator(scene), data.frames, data.objects.map((o) => o.matrices), (i) => `object o${i}`);
    expect(worst).toBeLessThan(1e-5);
  });
});
