import { Matrix4, Quaternion, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { kindChannels } from '../../src/core/kinds.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import { EditorSession } from '../../src/editor/EditorSession.js';
import type { TransformKind } from '../../src/editor/TransformInput.js';
import { poseNodes } from '../../src/three/ObjectNode.js';
import { ObjectView } from '../../src/viewport/ObjectView.js';
import { canTransform, moveEdits, pivotEdits, rotateEdits, startStates } from '../../src/viewport/poseEdits.js';

/** An editor around `objects`, with the viewport's views of them posed at the current frame. */
function editor(objects: (scene: Scene) => SceneObject[]) {
  const scene = new Scene();
  for (const o of objects(scene)) scene.insertObject(o);
  const session = new EditorSession(scene);
  const views = new Map(scene.objects.map((o) => [o.id, new ObjectView(o.id, o.type)]));
  const pose = () => {
    const evaluator = session.evaluator;
    const values = new Float64Array(evaluator.outputLength);
    evaluator.evaluate(session.frame, values);
    for (const o of scene.objects) views.get(o.id)!.setProperties(o);
    poseNodes(scene.objects, values, evaluator.objectOffsets, new Float64Array(scene.objects.length * 16), (id) => views.get(id));
  };
  pose();
  return { scene, session, views, pose };
}

function expectMatrix(actual: Matrix4, expected: Matrix4): void {
  actual.elements.forEach((e, k) => expect(e).toBeCloseTo(expected.elements[k]!, 9));
}

describe('edits of the pose', () => {
  it('turn an object in QUATERNION mode by its quaternion channels, about its pivot in the world', () => {
    const start = new Quaternion().setFromAxisAngle(new Vector3(1, 0, 0), 0.6);
    const { scene, session, views, pose } = editor((scene) => [
      new SceneObject(scene.allocateId(), 'Cube', {
        rotationMode: 'QUATERNION',
        quaternion: { w: start.w, x: start.x, y: start.y, z: start.z },
        pivot: { x: 0.5, y: 0.2, z: 0 },
        translation: { x: 1, y: 2, z: 3 },
        scale: { x: 2, y: 1, z: 1 },
      }),
    ]);
    const cube = scene.objects[0]!;
    const before = views.get(cube.id)!.root.matrixWorld.clone();
    const [state] = startStates(session, views, [cube.id]);
    const turn = new Quaternion().setFromAxisAngle(new Vector3(0, 1, 0), Math.PI / 3);
    const edits = rotateEdits([state!], state!.pivotWorld, turn);
    expect(edits.map((e) => kindChannels('Cube')[e.channel]!.type)).toEqual(['QUATERNION_W', 'QUATERNION_X', 'QUATERNION_Y', 'QUATERNION_Z']);
    session.edit(edits);
    pose();
    // Turned in the world about the pivot: T(w)·Q·T(−w)·before, w the pivot's world position.
    const w = state!.pivotWorld;
    const expected = new Matrix4().makeTranslation(w.x, w.y, w.z).multiply(new Matrix4().makeRotationFromQuaternion(turn))
      .multiply(new Matrix4().makeTranslation(-w.x, -w.y, -w.z)).multiply(before);
    expectMatrix(views.get(cube.id)!.root.matrixWorld, expected);
  });

  it('turn an object by its Euler angles in its order, nearest the angles it had', () => {
    const { scene, session, views, pose } = editor((scene) => [
      new SceneObject(scene.allocateId(), 'SpotLight', { rotationMode: 'ZXY', rotation: { x: 30, y: 370, z: -20 } }),
    ]);
    const spot = scene.objects[0]!;
    const before = views.get(spot.id)!.root.matrixWorld.clone();
    const [state] = startStates(session, views, [spot.id]);
    const turn = new Quaternion().setFromAxisAngle(new Vector3(0, 0, 1), 0.1);
    session.edit(rotateEdits([state!], state!.pivotWorld, turn));
    pose();
    expectMatrix(views.get(spot.id)!.root.matrixWorld, new Matrix4().makeRotationFromQuaternion(turn).multiply(before));
    expect(Math.abs(spot.rotation.y - 370)).toBeLessThan(180);
  });

  it('move any kind by a world offset, and move a pivot without moving the object', () => {
    const { scene, session, views, pose } = editor((scene) => [
      new SceneObject(scene.allocateId(), 'PointLight', { translation: { x: 1, y: 1, z: 1 } }),
      new SceneObject(scene.allocateId(), 'Teapot', { rotation: { x: 20, y: 45, z: 0 }, scale: { x: 1, y: 3, z: 0.5 }, pivot: { x: 0.1, y: 0, z: 0 } }),
    ]);
    const [light, teapot] = scene.objects as [SceneObject, SceneObject];
    const delta = new Vector3(0.5, -1, 2);
    session.edit(moveEdits(startStates(session, views, [light.id]), delta));
    pose();
    expect(views.get(light.id)!.parts.light!.getWorldPosition(new Vector3()).distanceTo(new Vector3(1.5, 0, 3))).toBeLessThan(1e-12);

    const before = views.get(teapot.id)!.root.matrixWorld.clone();
    const [state] = startStates(session, views, [teapot.id]);
    const { edits, properties } = pivotEdits(state!, delta);
    const drag = session.beginEdit('Move pivot');
    drag.update(edits, properties);
    drag.commit();
    pose();
    expectMatrix(views.get(teapot.id)!.root.matrixWorld, before);
    expect(views.get(teapot.id)!.pivotWorld().distanceTo(state!.pivotWorld.clone().add(delta))).toBeLessThan(1e-9);
  });

  it('turn only what has rotation channels and no target to aim at, and scale only what has scale channels', () => {
    const { scene } = editor((scene) => {
      const locator = new SceneObject(scene.allocateId(), 'Locator');
      return [locator, new SceneObject(scene.allocateId(), 'Camera', { target: locator.id }), new SceneObject(scene.allocateId(), 'Camera')];
    });
    const [locator, aimed, free] = scene.objects as [SceneObject, SceneObject, SceneObject];
    const hows: TransformKind[] = ['move', 'rotate', 'scale'];
    expect(hows.map((how) => canTransform(locator, how))).toEqual([true, false, false]);
    expect(hows.map((how) => canTransform(aimed, how))).toEqual([true, false, false]);
    expect(hows.map((how) => canTransform(free, how))).toEqual([true, true, false]);
  });
});
