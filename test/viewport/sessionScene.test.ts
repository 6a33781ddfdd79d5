import { readFileSync } from 'node:fs';
import { type Camera, type Object3D, type Scene as ThreeScene, Vector3, type Vector2 } from 'three';
import { describe, expect, it } from 'vitest';
import { channelIndex } from '../../src/core/SceneObject.js';
import { EditorSession } from '../../src/editor/EditorSession.js';
import { readScene } from '../../src/io/readScene.js';
import type { Renderer } from '../../src/three/SceneRenderer.js';
import { SessionScene } from '../../src/viewport/SessionScene.js';

const BALL_ID = 2;
const CAMERA_ID = 40;

function session(): EditorSession {
  return new EditorSession(readScene(readFileSync('examples/bouncing-ball.apg.xml', 'utf8')));
}

/** A renderer that keeps what each draw shows (every object reached, all of whose parents are shown), or fails. */
function recordingRenderer(fails = false): { renderer: Renderer; draws: Set<Object3D>[] } {
  const draws: Set<Object3D>[] = [];
  const renderer = {
    shadowMap: { enabled: false },
    getSize: (into: Vector2) => into.set(160, 90),
    render(scene: ThreeScene, _camera: Camera) {
      if (fails) throw new Error('the context was lost');
      const shown = new Set<Object3D>();
      scene.traverseVisible((o) => shown.add(o));
      draws.push(shown);
    },
  };
  return { renderer: renderer as unknown as Renderer, draws };
}

function ballX(scene: SessionScene): number {
  return scene.nodes.get(BALL_ID)!.root.getWorldPosition(new Vector3()).x;
}

describe('SessionScene', () => {
  it('draws a still in the pose the editor shows: a change not keyed yet at the current frame, the curves at others', () => {
    const editor = session();
    const x = channelIndex(editor.scene.requireObject(BALL_ID).type, 'TRANSLATE_X');
    editor.edit([{ id: BALL_ID, channel: x, value: 3 }]);
    expect(editor.channelValue(BALL_ID, x)).toBe(3);
    expect(editor.evaluator.evaluateChannel(BALL_ID, x, editor.frame)).not.toBe(3);

    const still = new SessionScene(editor, false);
    const { renderer } = recordingRenderer();
    still.renderStill(renderer, editor.frame, CAMERA_ID);
    expect(ballX(still)).toBeCloseTo(3, 12);
    still.renderStill(renderer, editor.frame + 1, CAMERA_ID);
    expect(ballX(still)).toBeCloseTo(editor.evaluator.evaluateChannel(BALL_ID, x, editor.frame + 1), 12);
  });

  it('marks the selection among the helpers only', () => {
    const editor = session();
    editor.select([BALL_ID]);
    const glow = (helpers: boolean) => {
      const still = new SessionScene(editor, helpers);
      still.renderStill(recordingRenderer().renderer, 0, CAMERA_ID);
      return still.nodes.get(BALL_ID)!.parts.surface!.emissive.getHex();
    };
    expect(glow(true)).not.toBe(0);
    expect(glow(false)).toBe(0);
  });

  it("leaves the editor's own picture as it was, helpers and pose, when a still of its scene fails to draw", () => {
    const editor = session();
    editor.select([BALL_ID]);
    // The viewport's picture: helpers shown, at the current frame.
    const live = new SessionScene(editor, true);
    live.sync();
    live.pose(editor.frame);
    const { renderer, draws } = recordingRenderer();
    const look = () => {
      live.renderStill(renderer, editor.frame, CAMERA_ID);
      return draws.at(-1)!;
    };
    const before = look();
    const x = ballX(live);

    const still = new SessionScene(editor, false);
    expect(() => still.renderStill(recordingRenderer(true).renderer, 24, CAMERA_ID)).toThrow('the context was lost');
    expect(ballX(live)).toBe(x);
    const after = look();
    expect(after.size).toBe(before.size);
    expect([...after].every((o) => before.has(o))).toBe(true);
  });
});
