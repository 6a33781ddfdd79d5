import { Euler, Matrix3, Matrix4, Quaternion, Vector3 } from 'three';
import { topmost } from '../core/hierarchy.js';
import { hasProperty, kind, propertyOffset } from '../core/kinds.js';
import type { PropertyName } from '../core/properties.js';
import type { SceneObject } from '../core/SceneObject.js';
import { type Vec3, isEuler } from '../core/types.js';
import type { EditorSession } from '../editor/EditorSession.js';
import type { ChannelEdit, PropertyEdit } from '../editor/keying.js';
import type { TransformKind } from '../editor/TransformInput.js';
import { DEGREES, eulerQuaternion, threeOrder } from '../three/rotation.js';
import type { ObjectView } from './ObjectView.js';

/**
 * An object as a transform found it: the values it showed and where the world pose put it. Edits are made in the
 * world (a move along a world axis, a turn about one) and written back as the object's own values, which are in
 * the frame its parent gives it (its parent's world times its parent inverse; the world at the top of the scene).
 */
export interface StartState {
  readonly object: SceneObject;
  readonly translation: Vector3;
  /** Its Euler angles in degrees as shown, which a turn keeps nearest to. */
  readonly angles: Vector3;
  /** Its own rotation: of its Euler angles, or of its quaternion channels normalised. */
  readonly rotation: Quaternion;
  readonly scale: Vector3;
  readonly pivot: Vec3;
  /** World position of the pivot point. */
  readonly pivotWorld: Vector3;
  /** The linear part of its world matrix (rotation and scale), which takes offsets in its frame to the world. */
  readonly linear: Matrix4;
  /** The linear part of its parent's frame inverted: takes a world offset to an offset of its translation. */
  readonly toFrame: Matrix3;
  /** How its parent's frame is turned in the world (its rotation, shear and scale apart). */
  readonly frameRotation: Quaternion;
}

/**
 * Whether an object can be transformed so: everything moves; a kind turns when it has rotation channels and no
 * target to aim at (which would replace its rotation), and scales when it has scale channels.
 */
export function canTransform(object: SceneObject, how: TransformKind | 'pivot'): boolean {
  if (how === 'move') return true;
  // A camera, light or locator stands at its pivot: moving the pivot would move it.
  if (how === 'pivot') return kind(object.type).pivot;
  if (how === 'scale') return hasProperty(object.type, 'scale');
  return hasProperty(object.type, 'rotation') && !(kind(object.type).aims && object.target !== null);
}

/**
 * The objects' shown values and world poses, before a manipulator drag or a modal transform changes them. Of
 * objects whose parent (or a parent above) is among them, none: they follow it, as in Blender.
 */
export function startStates(session: EditorSession, views: Map<number, ObjectView>, ids: readonly number[]): StartState[] {
  const pose = session.pose();
  return topmost((id) => session.scene.object(id), ids).map((id) => {
    const object = session.scene.requireObject(id);
    const view = views.get(id)!;
    const vector = (property: PropertyName, fallback: number) => {
      const at = propertyOffset(object.type, property);
      if (at === undefined) return new Vector3(fallback, fallback, fallback);
      return new Vector3(session.channelValue(id, at), session.channelValue(id, at + 1), session.channelValue(id, at + 2));
    };
    const angles = vector('rotation', 0);
    const frame = new Matrix4().fromArray(pose.frame(object));
    const frameRotation = new Quaternion();
    frame.decompose(new Vector3(), frameRotation, new Vector3());
    return {
      object,
      translation: vector('translation', 0),
      angles,
      rotation: ownRotation(session, object, angles),
      scale: vector('scale', 1),
      pivot: object.pivot,
      pivotWorld: view.pivotWorld(),
      linear: new Matrix4().copy(view.root.matrixWorld).setPosition(0, 0, 0),
      toFrame: new Matrix3().setFromMatrix4(frame).invert(),
      frameRotation,
    };
  });
}

/** A world offset as an offset of the object's translation. */
function inFrame(s: StartState, worldOffset: Vector3): Vector3 {
  return worldOffset.clone().applyMatrix3(s.toFrame);
}

/** The rotation an object's channels give it, as the world pose reads them (worldPose.ts). */
function ownRotation(session: EditorSession, object: SceneObject, angles: Vector3): Quaternion {
  const mode = object.rotationMode;
  if (isEuler(mode)) return eulerQuaternion(angles.x, angles.y, angles.z, mode, new Quaternion());
  const at = propertyOffset(object.type, 'quaternion');
  if (at === undefined) return new Quaternion();
  const [w, x, y, z] = [0, 1, 2, 3].map((k) => session.channelValue(object.id, at + k)) as [number, number, number, number];
  const q = new Quaternion(x, y, z, w);
  return q.lengthSq() > 0 ? q.normalize() : q.identity();
}

/**
 * Every object moved by `delta` (world units). The translation is the outermost step of an object's own transform,
 * T(t), so a world offset is an offset of the translation taken through its parent's frame.
 */
export function moveEdits(states: readonly StartState[], delta: Vector3): ChannelEdit[] {
  const edits: ChannelEdit[] = [];
  for (const s of states) push(edits, s, 'translation', s.translation.clone().add(inFrame(s, delta)));
  return edits;
}

/**
 * Every object turned by `turn` (world), written to its Euler angles or, in QUATERNION mode, its quaternion
 * channels; several turn about `centre`, so their pivots move around it.
 */
export function rotateEdits(states: readonly StartState[], centre: Vector3, turn: Quaternion): ChannelEdit[] {
  const edits: ChannelEdit[] = [];
  for (const s of states) {
    // The rotation acts first in the object's own transform, after nothing but the translation: a world turn is
    // applied to it as its parent's frame sees the turn.
    const inParent = s.frameRotation.clone().invert().multiply(turn).multiply(s.frameRotation);
    const q = inParent.multiply(s.rotation);
    const mode = s.object.rotationMode;
    if (isEuler(mode)) {
      const euler = new Euler().setFromQuaternion(q, threeOrder(mode));
      push(edits, s, 'rotation', nearestAngles(new Vector3(euler.x, euler.y, euler.z).divideScalar(DEGREES), s.angles));
    } else {
      // q and −q are one rotation: the one nearer the start keeps keys between them from turning the long way.
      if (q.dot(s.rotation) < 0) q.set(-q.x, -q.y, -q.z, -q.w);
      pushQuaternion(edits, s, q);
    }
    if (states.length > 1) {
      const moved = s.pivotWorld.clone().sub(centre).applyQuaternion(turn).add(centre);
      push(edits, s, 'translation', s.translation.clone().add(inFrame(s, moved.sub(s.pivotWorld))));
    }
  }
  return edits;
}

/** Every object scaled by `factor` (per axis); several scale about `centre`, so their pivots move away from it. */
export function scaleEdits(states: readonly StartState[], centre: Vector3, factor: Vector3): ChannelEdit[] {
  const edits: ChannelEdit[] = [];
  for (const s of states) {
    push(edits, s, 'scale', s.scale.clone().multiply(factor));
    if (states.length > 1) {
      const moved = s.pivotWorld.clone().sub(centre).multiply(factor).add(centre);
      push(edits, s, 'translation', s.translation.clone().add(inFrame(s, moved.sub(s.pivotWorld))));
    }
  }
  return edits;
}

/**
 * The pivot moved by `delta` (world units), the object staying where it is: the pivot lives in the object's frame,
 * so the offset is taken back through its rotation and scale, and the translation makes up for the move.
 */
export function pivotEdits(s: StartState, delta: Vector3): { edits: ChannelEdit[]; properties: PropertyEdit[] } {
  const local = delta.clone().applyMatrix4(s.linear.clone().invert());
  const pivot = { x: s.pivot.x + local.x, y: s.pivot.y + local.y, z: s.pivot.z + local.z };
  const edits: ChannelEdit[] = [];
  push(edits, s, 'translation', s.translation.clone().sub(local).add(inFrame(s, delta)));
  return { edits, properties: [{ id: s.object.id, properties: { pivot } }] };
}

function push(edits: ChannelEdit[], s: StartState, property: PropertyName, v: Vector3): void {
  const at = propertyOffset(s.object.type, property);
  if (at === undefined) return;
  const id = s.object.id;
  edits.push({ id, channel: at, value: v.x }, { id, channel: at + 1, value: v.y }, { id, channel: at + 2, value: v.z });
}

function pushQuaternion(edits: ChannelEdit[], s: StartState, q: Quaternion): void {
  const at = propertyOffset(s.object.type, 'quaternion');
  if (at === undefined) return;
  const id = s.object.id;
  // Blender's order: W first.
  edits.push({ id, channel: at, value: q.w }, { id, channel: at + 1, value: q.x }, { id, channel: at + 2, value: q.y }, { id, channel: at + 3, value: q.z });
}

/** Each angle shifted by whole turns to lie nearest the angle it started from, so a rotation never jumps 360°. */
function nearestAngles(angles: Vector3, reference: Vector3): Vector3 {
  const near = (a: number, r: number) => a + 360 * Math.round((r - a) / 360);
  return new Vector3(near(angles.x, reference.x), near(angles.y, reference.y), near(angles.z, reference.z));
}
