import fc from 'fast-check';
import { Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { ChannelCommand } from '../../src/core/commands/ChannelCommand.js';
import { insertKey, moveKeys } from '../../src/core/keyEdits.js';
import { EditorSession } from '../../src/editor/EditorSession.js';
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
