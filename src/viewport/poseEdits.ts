import { Euler, Quaternion, Vector3 } from 'three';
import type { Vec3 } from '../core/types.js';
import type { EditorSession } from '../editor/EditorSession.js';
import type { ChannelEdit } from '../editor/keying.js';
import { DEGREES, threeOrder } from '../three/rotation.js';
import type { ObjectView } from './ObjectView.js';

/** An object as a transform found it: the values it showed and where its pivot was. */
export interface StartState {
  id: number;
  translation: Vector3;
  /** Degrees. */
  rotation: Vector3;
  scale: Vector3;
  pivot: Vec3;
  /** World position of the pivot point. */
  pivotWorld: Vector3;
  quaternion: Quaternion;
}

/** The objects' shown values and pivots, before a manipulator drag or a modal transform changes them. */
export function startStates(session: EditorSession, views: Map<number, ObjectView>, ids: readonly number[]): StartState[] {
  return ids.map((id) => {
    const value = (c: number) => session.channelValue(id, c);
    const view = views.get(id)!;
    return {
      id,
      translation: new Vector3(value(0), value(1), value(2)),
      rotation: new Vector3(value(3), value(4), value(5)),
      scale: new Vector3(value(6), value(7), value(8)),
      pivot: session.scene.requireObject(id).pivot,
      pivotWorld: pivotWorld(view),
      quaternion: view.root.getWorldQuaternion(new Quaternion()),
    };
  });
}

export function pivotWorld(view: ObjectView): Vector3 {
  return view.root.getWorldPosition(new Vector3());
}

/** Every object moved by `delta` (world units). */
export function moveEdits(states: readonly StartState[], delta: Vector3): ChannelEdit[] {
  const edits: ChannelEdit[] = [];
  for (const s of states) push(edits, s.id, 0, s.translation.clone().add(delta));
  return edits;
}

/** Every object turned by `turn` (world); several turn about `centre`, so their pivots move around it. */
export function rotateEdits(session: EditorSession, states: readonly StartState[], centre: Vector3, turn: Quaternion): ChannelEdit[] {
  const edits: ChannelEdit[] = [];
  for (const s of states) {
    const object = session.scene.requireObject(s.id);
    const q = turn.clone().multiply(s.quaternion);
    const euler = new Euler().setFromQuaternion(q, threeOrder(object.rotationOrder));
    const degrees = new Vector3(euler.x, euler.y, euler.z).divideScalar(DEGREES);
    push(edits, s.id, 3, nearestAngles(degrees, s.rotation));
    const moved = s.pivotWorld.clone().sub(centre).applyQuaternion(turn).add(centre);
    if (states.length > 1) push(edits, s.id, 0, s.translation.clone().add(moved.sub(s.pivotWorld)));
  }
  return edits;
}

/** Every object scaled by `factor` (per axis); several scale about `centre`, so their pivots move away from it. */
export function scaleEdits(states: readonly StartState[], centre: Vector3, factor: Vector3): ChannelEdit[] {
  const edits: ChannelEdit[] = [];
  for (const s of states) {
    push(edits, s.id, 6, s.scale.clone().multiply(factor));
    if (states.length > 1) {
      const moved = s.pivotWorld.clone().sub(centre).multiply(factor).add(centre);
      push(edits, s.id, 0, s.translation.clone().add(moved.sub(s.pivotWorld)));
    }
  }
  return edits;
}

function push(edits: ChannelEdit[], id: number, first: number, v: Vector3): void {
  edits.push({ id, channel: first, value: v.x }, { id, channel: first + 1, value: v.y }, { id, channel: first + 2, value: v.z });
}

/** Each angle shifted by whole turns to lie nearest the angle it started from, so a rotation never jumps 360°. */
function nearestAngles(angles: Vector3, reference: Vector3): Vector3 {
  const near = (a: number, r: number) => a + 360 * Math.round((r - a) / 360);
  return new Vector3(near(angles.x, reference.x), near(angles.y, reference.y), near(angles.z, reference.z));
}
