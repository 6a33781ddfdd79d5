import { readFileSync } from 'node:fs';
import { AxesHelper, type Camera, Color, GridHelper, Line, type Object3D, type PerspectiveCamera, type Scene as ThreeScene, Vector3, type Vector2 } from 'three';
import { describe, expect, it } from 'vitest';
import { History } from '../../src/core/History.js';
import { SetRenderCommand } from '../../src/core/commands/SetRenderCommand.js';
import { readScene } from '../../src/io/readScene.js';
import { createPlayer } from '../../src/three/Player.js';
import { type Renderer, SceneRenderer } from '../../src/three/SceneRenderer.js';
import { backgroundColor } from '../../src/three/stage.js';
import { openingView } from '../../src/three/viewCamera.js';

const BALL = readFileSync('examples/bouncing-ball.apg.xml', 'utf8');
const BALL_ID = 2;
const TARGET_ID = 37;
const CAMERA_ID = 40;

interface Draw {
  /** What the draw shows: every object it reaches, all of whose parents are shown too. */
  shown: Set<Object3D>;
  background: Color;
  camera: PerspectiveCamera;
}

/** A renderer of `width` × `height` that keeps what each draw would show instead of drawing it. */
function recordingRenderer(width: number, height: number): { renderer: Renderer; draws: Draw[] } {
  const draws: Draw[] = [];
  const renderer = {
    shadowMap: { enabled: false },
    getSize: (into: Vector2) => into.set(width, height),
    render(scene: ThreeScene, camera: Camera) {
      const shown = new Set<Object3D>();
      scene.traverseVisible((o) => shown.add(o));
      draws.push({ shown, background: (scene.background as Color).clone(), camera: camera as PerspectiveCamera });
    },
  };
  return { renderer: renderer as unknown as Renderer, draws };
}

function ball(background = { r: 0.5, g: 0.25, b: 0.125 }) {
  const scene = readScene(BALL);
  new History(scene).execute(new SetRenderCommand({ background }));
  return scene;
}

function expectClose(actual: Vector3, expected: Vector3): void {
  for (const axis of ['x', 'y', 'z'] as const) expect(actual[axis]).toBeCloseTo(expected[axis], 9);
}

describe('SceneRenderer', () => {
  it('draws a still of a frame through a scene camera from a scene alone: posed as the player poses it, on the settings background, without helpers', () => {
    const scene = ball();
    const renderer = new SceneRenderer(scene, false);
    const { renderer: canvas, draws } = recordingRenderer(320, 180);
    renderer.renderStill(canvas, 12, CAMERA_ID);

    expect(draws).toHaveLength(1);
    const [{ shown, background, camera }] = draws as [Draw];
    const player = createPlayer(scene);
    player.setFrame(12);
    for (const object of scene.objects) expect(renderer.nodes.get(object.id)!.root.matrixWorld.elements).toEqual(player.node(object.id)!.root.matrixWorld.elements);
    // The ball has moved since frame 0: the still is of frame 12, not of the scene's current frame.
    expect(renderer.nodes.get(BALL_ID)!.root.matrixWorld.elements).not.toEqual(createPlayer(scene).node(BALL_ID)!.root.matrixWorld.elements);
    expectClose(camera.getWorldPosition(new Vector3()), player.camera(CAMERA_ID)!.getWorldPosition(new Vector3()));
    expect(camera.aspect).toBe(320 / 180);
    expect(background.equals(backgroundColor(scene.render.background))).toBe(true);

    expect(shown.has(renderer.nodes.get(BALL_ID)!.body)).toBe(true);
    expect([...shown].some((o) => o instanceof GridHelper || o instanceof AxesHelper || o instanceof Line)).toBe(false);
    expect(shown.has(renderer.nodes.get(CAMERA_ID)!.parts.helper!)).toBe(false);
    expect(shown.has(renderer.nodes.get(TARGET_ID)!.body)).toBe(false);
  });

  it("draws the editor's helpers when its flag says so: the grid, the axes, the camera's body, the locator and the line between them", () => {
    const renderer = new SceneRenderer(ball(), true);
    const { renderer: canvas, draws } = recordingRenderer(160, 90);
    renderer.renderStill(canvas, 0, CAMERA_ID);
    const [{ shown }] = draws as [Draw];
    expect([...shown].filter((o) => o instanceof GridHelper || o instanceof AxesHelper)).toHaveLength(2);
    expect(shown.has(renderer.nodes.get(CAMERA_ID)!.parts.helper!)).toBe(true);
    expect(shown.has(renderer.nodes.get(TARGET_ID)!.body)).toBe(true);
    const [line] = [...shown].filter((o): o is Line => o.constructor === Line);
    const position = line!.geometry.attributes.position!;
    expectClose(new Vector3().fromBufferAttribute(position, 0), renderer.nodes.get(CAMERA_ID)!.pivotWorld());
    expectClose(new Vector3().fromBufferAttribute(position, 1), renderer.nodes.get(TARGET_ID)!.pivotWorld());
  });

  it("looks through the editor's opening view when no scene camera is asked for", () => {
    const renderer = new SceneRenderer(ball(), false);
    const { renderer: canvas, draws } = recordingRenderer(200, 100);
    renderer.renderStill(canvas, 0, null);
    const [{ camera }] = draws as [Draw];
    const view = openingView();
    expect(camera.position.toArray()).toEqual(view.position.toArray());
    expect(camera.quaternion.toArray()).toEqual(view.quaternion.toArray());
    expect([camera.fov, camera.aspect]).toEqual([view.fov, 2]);
    // The view itself keeps its own aspect: a still looks through a copy.
    expect(renderer.viewCamera.aspect).toBe(1);
  });

  it('follows the scene between stills: an object removed is no longer drawn', () => {
    const scene = ball();
    const renderer = new SceneRenderer(scene, false);
    const { renderer: canvas, draws } = recordingRenderer(160, 90);
    renderer.renderStill(canvas, 0, CAMERA_ID);
    const ballNode = renderer.nodes.get(BALL_ID)!;
    scene.removeObject(BALL_ID);
    renderer.renderStill(canvas, 0, CAMERA_ID);
    expect(draws[0]!.shown.has(ballNode.body)).toBe(true);
    expect(draws[1]!.shown.has(ballNode.body)).toBe(false);
    expect(renderer.nodes.has(BALL_ID)).toBe(false);
  });
});
