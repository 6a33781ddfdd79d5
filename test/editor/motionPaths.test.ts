import fc from 'fast-check';
import { Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { ChannelCommand } from '../../src/core/commands/ChannelCommand.js';
import { insertKey, moveKeys } from '../../src/core/keyEdits.js';
import { createChannel } from '../../src/core/Channel.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject, placeChannels } from '../../src/core/SceneObject.js';
import { EditorSession } from '../../src/editor/EditorSession.js';
import { MAX_TOTAL_POINTS } from '../../src/editor/MotionPaths.js';
import { createPlayer } from '../../src/three/Player.js';
import { animatedScene } from '../support/animatedScene.js';

describe('motion paths', () => {
  it("follow the world position of each selected object's pivot at every frame, rotated, scaled or not", () => {
    fc.assert(
      fc.property(animatedScene(), fc.integer({ min: -10, max: 40 }), (scene, frame) => {
        const session = new EditorSession(scene);
        const ids = scene.objects.map((o) => o.id);
        session.select(ids);
        session.setFrame(frame);
        session.motionPaths.setShown(true);
        const paths = session.motionPaths.paths();
        expect(paths.map((p) => p.objectId).sort()).toEqual([...ids].sort());
        // The pivot in the object's own frame, carried to the world by the three.js nodes the viewport draws.
        const player = createPlayer(scene);
        for (const path of paths) {
          const object = scene.requireObject(path.objectId);
          expect([path.start, path.end]).toEqual([frame - 24, frame + 24]);
          for (let f = path.start; f <= path.end; f += 7) {
            player.setFrame(f);
            const { x, y, z } = object.pivot;
            const world = player.node(object.id)!.body.localToWorld(new Vector3(x, y, z));
            const i = (f - path.start) * 3;
            expect(Math.abs(path.points[i]! - world.x)).toBeLessThan(1e-9);
            expect(Math.abs(path.points[i + 1]! - world.y)).toBeLessThan(1e-9);
            expect(Math.abs(path.points[i + 2]! - world.z)).toBeLessThan(1e-9);
          }
          const keys = object.channels.slice(0, 3).flatMap((c) => c.keys.map((k) => k.frame));
          expect(path.keyFrames).toEqual([...new Set(keys.filter((k) => k >= path.start && k <= path.end))].sort((a, b) => a - b));
        }
        player.dispose();
      }),
      { numRuns: 40 },
    );
  });

  it('move with a key while it is dragged, are computed once per change, and only for what is shown', () => {
    const [scene] = fc.sample(animatedScene(), { seed: 8, numRuns: 1 });
    const session = new EditorSession(scene!);
    const object = scene!.objects[0]!;
    session.history.execute(new ChannelCommand('Key', object.id, 'TRANSLATE_Y', (c, s) => insertKey(c, s.allocateId(), 3, 1)));
    session.select([object.id]);
    session.setFrame(0);
    expect(session.motionPaths.paths()).toEqual([]);
    session.motionPaths.setShown(true);
    const before = session.motionPaths.paths()[0]!;
    expect(session.motionPaths.paths()).toBe(session.motionPaths.paths());
    const computed = session.motionPaths.computed;

    const key = object.channel('TRANSLATE_Y').keys.find((k) => k.frame === 3)!;
    const drag = session.history.beginDrag();
    drag.update(new ChannelCommand('Move key', object.id, 'TRANSLATE_Y', (c) => moveKeys(c, new Set([key.id]), 0, 2)));
    const during = session.motionPaths.paths()[0]!;
    const at = (key.frame - during.start) * 3 + 1;
    expect(during.points[at]! - before.points[at]!).toBeCloseTo(2, 9);
    expect(session.motionPaths.computed).toBe(computed + 1);
    drag.cancel();
    expect(session.motionPaths.paths()[0]!.points).toEqual(before.points);

    session.select([]);
    expect(session.motionPaths.paths()).toEqual([]);
    session.motionPaths.togglePinned([object.id]);
    expect(session.motionPaths.paths().map((p) => p.objectId)).toEqual([object.id]);
  });

  it('cover the scene range when asked, and refuse a window beyond the bound', () => {
    const [scene] = fc.sample(animatedScene(), { seed: 4, numRuns: 1 });
    const session = new EditorSession(scene!);
    session.motionPaths.setShown(true);
    session.select([scene!.objects[0]!.id]);
    session.motionPaths.setRange({ kind: 'scene' });
    const path = session.motionPaths.paths()[0]!;
    expect([path.start, path.end]).toEqual([scene!.time.frameStart, scene!.time.frameEnd]);
    expect(path.points).toHaveLength((scene!.time.frameEnd - scene!.time.frameStart + 1) * 3);
    expect(() => session.motionPaths.setRange({ kind: 'around', before: 1e9, after: 0 })).toThrow(/0 to 100000 frames/);
  });
});

describe('motion paths of many objects', () => {
  /** 2,000 cubes, each with a key or two, over a scene range of 10,000 frames. */
  const crowd = () => {
    const scene = new Scene();
    scene.setTime({ frameStart: 0, frameEnd: 9999, framesPerSecond: 24 });
    for (let i = 1; i <= 2000; i++) {
      const x = createChannel('TRANSLATE_X', [createKeyframe(10_000 + 2 * i, 0, 0), createKeyframe(10_001 + 2 * i, 9999, i)], 'CONSTANT');
      scene.insertObject(new SceneObject(i, 'Cube', { name: `c${i}` }, placeChannels('Cube', [x])));
    }
    return scene;
  };

  it('hold at most a million points together, about the current frame, and an edit of one object computes its path alone', () => {
    const session = new EditorSession(crowd());
    session.motionPaths.setShown(true);
    session.motionPaths.setRange({ kind: 'scene' });
    session.setFrame(5000);
    session.select(session.scene.objects.map((o) => o.id));
    const paths = session.motionPaths.paths();
    expect(paths).toHaveLength(2000);
    const points = paths.reduce((sum, p) => sum + p.points.length / 3, 0);
    expect(points).toBeLessThanOrEqual(MAX_TOTAL_POINTS);
    expect(points).toBeGreaterThan(MAX_TOTAL_POINTS / 2);
    // Each one the same frames, about the current one.
    expect(new Set(paths.map((p) => `${p.start}:${p.end}`)).size).toBe(1);
    expect(paths[0]!.start).toBeLessThanOrEqual(5000);
    expect(paths[0]!.end).toBeGreaterThanOrEqual(5000);
    expect(session.motionPaths.computed).toBe(2000);

    session.history.execute(new ChannelCommand('Key', 7, 'TRANSLATE_Y', (c, s) => insertKey(c, s.allocateId(), 5000, 3)));
    const after = session.motionPaths.paths();
    expect(session.motionPaths.computed).toBe(2001);
    expect(after[6]).not.toBe(paths[6]);
    expect(after[5]).toBe(paths[5]);
  });
});
