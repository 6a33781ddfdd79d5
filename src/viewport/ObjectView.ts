import { Box3, Box3Helper, Color, LineSegments, Mesh, MeshStandardMaterial, type Object3D } from 'three';
import type { SceneObject } from '../core/SceneObject.js';
import type { ObjectType } from '../core/types.js';
import { ObjectNode } from '../three/ObjectNode.js';

const SELECTED = new Color(1, 0.55, 0.1);
const BLACK = new Color(0, 0, 0);

/** An object as the editor shows it: the node every picture of the scene uses, plus picking and a selection outline. */
export class ObjectView extends ObjectNode {
  /** The meshes a click can hit. */
  readonly pickables: Object3D[] = [];
  private readonly outline: Box3Helper;

  constructor(id: number, type: ObjectType) {
    super(id, type);
    this.shape.object.traverse((o) => {
      o.userData.objectId = id;
      if ((o as Mesh).isMesh || (o as LineSegments).isLineSegments) this.pickables.push(o);
    });
    this.outline = selectionOutline(this.shape.object);
    this.outline.visible = false;
    this.body.add(this.outline);
  }

  updateProperties(object: SceneObject, selected: boolean): void {
    this.setProperties(object);
    const material = this.shape.material;
    if (material instanceof MeshStandardMaterial) material.emissive.copy(selected ? SELECTED : BLACK).multiplyScalar(0.25);
    this.outline.visible = selected;
  }
}

/** A box around the object's shape in the selection colour (computed once: the shape never changes). */
function selectionOutline(object: Object3D): Box3Helper {
  const box = new Box3().setFromObject(object);
  box.expandByScalar(0.03);
  return new Box3Helper(box, SELECTED);
}
