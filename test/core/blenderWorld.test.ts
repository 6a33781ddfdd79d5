import { describe, expect, it } from 'vitest';
import { createChannel } from '../../src/core/Channel.js';
import { Evaluator } from '../../src/core/Evaluator.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import { lensAngle } from '../../src/core/lens.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject, placeChannels } from '../../src/core/SceneObject.js';
import type { ChannelType, Extrapolation, RotationMode } from '../../src/core/types.js';
import { type ReferenceKey, blenderReference, referenceKeyframe, worstMatrixDifference } from '../support/blender.js';

/**
 * The one world pose against Blender's matrix_world, and a camera's view angle against Blender's `angle`, for the
 * random objects of scripts/blender-world-reference.py (every rotation mode, QUATERNION included, animated and
 * static location, rotation and scale): run by Blender here when it is installed, otherwise the values that
 * script wrote into test/reference, checked in.
 */
interface ReferenceObject {
  mode: RotationMode;
  static: { location: number[]; rotation_euler: number[]; rotation_quaternion: number[]; scale: number[] };
  channels: { channel: ChannelType; keys: ReferenceKey[]; extrapolation: Extrapolation }[];
  /** Per frame, 16 numbers column-major. */
  matrices: number[][];
}

interface Reference {
  frames: number[];
  objects: ReferenceObject[];
  lens: { keys: ReferenceKey[]; values: [lens: number, angle: number][] };
}

describe('the world pose matches Blender 3.4', () => {
  const { source, data } = blenderReference<Reference>('scripts/blender-world-reference.py', 'test/reference/blender-world.json');
  const scene = new Scene();
  let id = 1;
  const vec = (v: number[]) => ({ x: v[0]!, y: v[1]!, z: v[2]! });
  for (const o of data.objects) {
    const channels = o.channels.map((c) => createChannel(c.channel, c.keys.map((k) => referenceKeyframe(id++, k)), c.extrapolation));
    // Colour is animated too: the matrices must not notice it.
    channels.push(createChannel('COLOR_G', [createKeyframe(id++, 3, 0.2), createKeyframe(id++, 30, 0.9)], 'LINEAR'));
    const q = o.static.rotation_quaternion;
    scene.insertObject(
      new SceneObject(
        id++,
        'Cube',
        {
          rotationMode: o.mode,
          translation: vec(o.static.location),
          rotation: vec(o.static.rotation_euler),
          quaternion: { w: q[0]!, x: q[1]!, y: q[2]!, z: q[3]! },
          scale: vec(o.static.scale),
        },
        placeChannels('Cube', channels),
      ),
    );
  }
  const camera = new SceneObject(id++, 'Camera', {}, placeChannels('Camera', [createChannel('LENS', data.lens.keys.map((k) => referenceKeyframe(id++, k)), 'CONSTANT')]));
  scene.insertObject(camera);
  const evaluator = new Evaluator(scene);

  it(`covers every rotation mode with animated rotations, at whole and half frames (${source})`, () => {
    expect(new Set(data.objects.map((o) => o.mode)).size).toBe(7);
    expect(data.objects.some((o) => o.mode === 'QUATERNION' && o.channels.some((c) => c.channel.startsWith('QUATERNION')))).toBe(true);
    expect(data.frames.some((f) => !Number.isInteger(f))).toBe(true);
  });

  it('gives matrix_world within 1e-5 relative', () => {
    const worst = worstMatrixDifference(scene, evaluator, data.frames, data.objects.map((o) => o.matrices), (i) => `object ${i} (${data.objects[i]!.mode})`);
    expect(worst).toBeLessThan(1e-5);
  });

  it("gives the camera's view angle for its animated focal length", () => {
    data.frames.forEach((frame, f) => {
      const [lens, angle] = data.lens.values[f]!;
      const ours = evaluator.evaluateChannel(camera.id, 'LENS', frame);
      expect(Math.abs(ours - lens)).toBeLessThan(1e-5 * lens);
      expect(Math.abs((lensAngle(ours) * Math.PI) / 180 - angle)).toBeLessThan(1e-5 * angle);
    });
  });
});
