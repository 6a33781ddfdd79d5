import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { SceneFileError } from '../../src/io/SceneFileError.js';
import { readScene } from '../../src/io/readScene.js';
import { writeScene } from '../../src/io/writeScene.js';

/**
 * Parents in the scene file: a `Parent="ID"` attribute on <Object> and, when it is not the identity,
 * `<ParentInverse m="…"/>` with 16 numbers column-major (older files: migrations.test.ts). A parent that is not
 * there, a loop of parents or a matrix that is none is refused with its line.
 */
const LAMP = readFileSync('examples/desk-lamp.apg.xml', 'utf8');

function object(id: number, name: string, extra = '', inside = ''): string {
  return (
    `<Object Type="Cube" Id="${id}" Name="${name}" Visible="1" RotationMode="XYZ"${extra}><Color r="1" g="1" b="1"/>` +
    '<CurrentTransformation><Vector3D x="0" y="0" z="0"/></CurrentTransformation><CurrentRotation><Vector3D x="0" y="0" z="0"/></CurrentRotation>' +
    `<CurrentScale><Vector3D x="1" y="1" z="1"/></CurrentScale><Pivot><Vector3D x="0" y="0" z="0"/></Pivot>${inside}<KeyframeIndex/></Object>\n`
  );
}
const file = (version: number, objects: string) =>
  `<?xml version="1.0" encoding="UTF-8"?>\n<AnimationPlaygroundFile Version="${version}"><Scene><Time FrameStart="0" FrameEnd="48" FrameCurrent="0" FramesPerSecond="24"/><ObjectIndex>\n${objects}</ObjectIndex></Scene></AnimationPlaygroundFile>`;

function refusal(text: string): SceneFileError {
  try {
    readScene(text);
  } catch (error) {
    expect(error).toBeInstanceOf(SceneFileError);
    return error as SceneFileError;
  }
  throw new Error('the file was accepted');
}

describe('parents in the file', () => {
  it('the desk lamp reads back as it was written: its chain of parents and their inverses', () => {
    const scene = readScene(LAMP);
    expect(writeScene(scene)).toBe(LAMP);
    const names = (id: number | null) => (id === null ? null : scene.requireObject(id).name);
    expect(scene.objects.map((o) => [o.name, names(o.parent)]).filter(([, p]) => p !== null)).toEqual([
      ['Lower arm', 'Base'],
      ['Upper arm', 'Lower arm'],
      ['Shade', 'Upper arm'],
      ['Bulb', 'Shade'],
    ]);
    expect(scene.objects.find((o) => o.name === 'Upper arm')!.parentInverse).toHaveLength(16);
  });

  it('a child may come before its parent in the file', () => {
    const scene = readScene(file(6, object(2, 'Child', ' Parent="1"') + object(1, 'Parent')));
    expect(scene.requireObject(2).parent).toBe(1);
  });

  it('refuses a parent that is not there, a loop, and a parent inverse that is no affine matrix, at their lines', () => {
    const missing = refusal(file(6, object(1, 'A', ' Parent="7"')));
    expect(missing.message).toMatch(/line 3.*A cannot be parented to 7: there is no object with that id/);
    const loop = refusal(file(6, object(1, 'A', ' Parent="2"') + object(2, 'B', ' Parent="1"')));
    expect(loop.message).toMatch(/line 4.*parenting B to A makes a loop: B → A → B/);
    const short = refusal(file(6, object(1, 'A', ' Parent="2"', '<ParentInverse m="1 0 0 0 0 1 0 0 0 0 1 0 0 0 0"/>') + object(2, 'B')));
    expect(short.message).toMatch(/line 3.*m holds 15 numbers, not the 16 of a matrix/);
    const projective = refusal(file(6, object(1, 'A', ' Parent="2"', '<ParentInverse m="1 0 0 0.5 0 1 0 0 0 0 1 0 0 0 0 1"/>') + object(2, 'B')));
    expect(projective.message).toMatch(/affine matrix/);
    const nan = refusal(file(6, object(1, 'A', ' Parent="2"', '<ParentInverse m="1 0 0 0 0 x 0 0 0 0 1 0 0 0 0 1"/>') + object(2, 'B')));
    expect(nan.message).toMatch(/number 6 of m, "x", is not a finite number/);
  });
});
