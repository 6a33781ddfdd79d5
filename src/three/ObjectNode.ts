import { Group, Light, type Material, type Mesh, type Object3D, Quaternion, Vector3 } from 'three';
import type { SceneObject } from '../core/SceneObject.js';
import type { ObjectType, Vec3 } from '../core/types.js';
import { worldMatrices } from '../core/worldPose.js';
import { type KindParts, KIND_VIEWS } from './kindViews.js';

/**
 * The three.js side of one scene object, as the editor and the player both build it. `root` carries the object's
 * world matrix from the world pose (src/core/worldPose.ts), T(t)·T(p)·R·S·T(−p), which places what its kind builds
 * (`body`, kindViews.ts): a mesh, a camera, a light, a helper, as glTF export places them.
 */
export class ObjectNode {
  readonly root = new Group();
  readonly body: Object3D;
  readonly parts: KindParts;
  private pivot: Vec3 = { x: 0, y: 0, z: 0 };

  constructor(
    readonly id: number,
    readonly type: ObjectType,
  ) {
    // The world pose is the one place transforms are composed: three.js only copies its matrix.
    this.root.matrixAutoUpdate = false;
    this.parts = KIND_VIEWS[type].build();
    this.body = this.parts.object;
    this.root.add(this.body);
  }

  /** Visibility, pivot, name, a path's spline: what changes with the object's properties, not per frame. */
  setProperties(object: SceneObject): void {
    this.root.visible = object.visible;
    this.pivot = object.localPivot;
    this.root.name = object.name;
    if (this.parts.camera) this.parts.camera.name = `${object.name} camera`;
    this.parts.update?.(object);
  }

  /** Shows or hides what only the editor draws of the object (a camera's body, a locator, a light's bulb). */
  showHelper(shown: boolean): void {
    if (this.parts.helper) this.parts.helper.visible = shown;
  }

  /**
   * Places the node at its world matrix (16 numbers at `m` of `matrices`) and shows the frame's other values (the
   * object's channels start at `offset` of `values`). The node's world matrices are current afterwards.
   */
  pose(matrices: Float64Array, m: number, values: Float64Array, offset: number): void {
    this.root.matrix.fromArray(matrices, m);
    this.parts.apply(values, offset);
    this.root.updateMatrixWorld(true);
  }

  /** Where the pivot is in the world: where the object turns and scales about, and motion paths follow. */
  pivotWorld(out = new Vector3()): Vector3 {
    const { x, y, z } = this.pivot;
    return this.root.localToWorld(out.set(x, y, z));
  }

  /** How the object is turned in the world: its matrix's rotation. */
  worldQuaternion(out = new Quaternion()): Quaternion {
    this.root.matrixWorld.decompose(POSITION, out, SCALE);
    return out;
  }

  dispose(): void {
    this.root.traverse((o) => {
      (o as Mesh).geometry?.dispose();
      for (const material of [(o as Mesh).material ?? []].flat() as Material[]) material.dispose();
      if (o instanceof Light) o.dispose();
    });
  }
}

/** Scratch for decomposing. */
const POSITION = new Vector3();
const SCALE = new Vector3();

/**
 * Poses every object's node at the values the Evaluator wrote for one frame (object i's channels at `offsets[i]`, in
 * the scene's object order): the world pose into `matrices` (16 numbers per object), then each node from it. `node`
 * finds an object's node by id.
 */
export function poseNodes(
  objects: readonly SceneObject[],
  values: Float64Array,
  offsets: Int32Array,
  matrices: Float64Array,
  node: (id: number) => ObjectNode | undefined,
): void {
  worldMatrices(objects, values, offsets, matrices);
  for (let i = 0; i < objects.length; i++) node(objects[i]!.id)?.pose(matrices, i * 16, values, offsets[i]!);
}
