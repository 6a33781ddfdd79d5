import { Group, type Vector3 } from 'three';
import type { SceneObject } from '../core/SceneObject.js';
import type { ObjectType, Vec3 } from '../core/types.js';
import { type Shape, buildShape } from './shapes.js';
import { DEGREES, aimQuaternion, threeOrder } from './rotation.js';

/**
 * The three.js side of one scene object, as the editor and the player both build it. `root` carries translation
 * plus pivot, rotation and scale; `body` sits at −pivot inside it and holds the shape, so rotation and scale act
 * about the pivot: world = T(t)·T(p)·R·S·T(−p).
 */
export class ObjectNode {
  readonly root = new Group();
  readonly body = new Group();
  readonly shape: Shape;
  private pivot: Vec3 = { x: 0, y: 0, z: 0 };

  constructor(
    readonly id: number,
    readonly type: ObjectType,
  ) {
    this.root.add(this.body);
    this.shape = buildShape(type);
    this.body.add(this.shape.object);
  }

  /** Colour, visibility, rotation order, pivot, name: what changes with the object's properties, not per frame. */
  setProperties(object: SceneObject): void {
    const { r, g, b } = object.color;
    this.shape.material.color.setRGB(r, g, b);
    this.root.visible = object.visible;
    this.root.rotation.order = threeOrder(object.rotationOrder);
    this.pivot = object.pivot;
    this.body.position.set(-object.pivot.x, -object.pivot.y, -object.pivot.z);
    this.root.name = object.name;
  }

  /** Shows or hides the shape of a camera or a locator, which pictures of the scene leave out. */
  showHelper(shown: boolean): void {
    if (this.shape.helper) this.shape.object.visible = shown;
  }

  /** Applies the nine evaluated channels (translate, rotate in degrees, scale) starting at `offset`. */
  pose(values: Float64Array, offset: number, usesRotationAndScale: boolean): void {
    const p = this.pivot;
    this.root.position.set(values[offset]! + p.x, values[offset + 1]! + p.y, values[offset + 2]! + p.z);
    if (usesRotationAndScale) {
      this.root.rotation.set(values[offset + 3]! * DEGREES, values[offset + 4]! * DEGREES, values[offset + 5]! * DEGREES);
      this.root.scale.set(values[offset + 6]!, values[offset + 7]!, values[offset + 8]!);
    }
  }

  /** Turns a camera so that its −Z axis points at `at` (a target's pivot), Y up, as three.js cameras look. */
  aimAt(at: Vector3): void {
    aimQuaternion(this.root.position, at, this.root.quaternion);
  }

  dispose(): void {
    this.root.traverse((o) => (o as { geometry?: { dispose(): void } }).geometry?.dispose());
    this.shape.material.dispose();
  }
}

/**
 * Poses every object's node at the values the Evaluator wrote for one frame (nine per object, in the scene's
 * object order), then aims each camera at its target. `node` finds an object's node by id.
 */
export function poseNodes(objects: readonly SceneObject[], node: (id: number) => ObjectNode | undefined, values: Float64Array): void {
  for (let i = 0; i < objects.length; i++) {
    const object = objects[i]!;
    node(object.id)?.pose(values, i * 9, object.usesRotationAndScale);
  }
  for (const object of objects) {
    if (object.type !== 'Camera') continue;
    const camera = node(object.id);
    const target = object.target === null ? undefined : node(object.target);
    // A camera without a target looks down −Z: it has no rotation channels of its own.
    if (target) camera?.aimAt(target.root.position);
    else camera?.root.quaternion.identity();
  }
}
