import { Box3, Box3Helper, Color, type Line, type Mesh, type Object3D, type Points } from 'three';
import type { SceneObject } from '../core/SceneObject.js';
import type { ObjectType } from '../core/kinds.js';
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
    // A light is picked by its helper (bulb, cone, arrow), as a camera by its body, a locator by its cross and a
    // path by its curve and points.
    this.body.traverse((o) => {
      o.userData.objectId = id;
      if ((o as Mesh).isMesh || (o as Line).isLine || (o as Points).isPoints) this.pickables.push(o);
    });
    this.outline = selectionOutline(this.body);
    this.outline.visible = false;
    this.body.add(this.outline);
  }

  updateProperties(object: SceneObject, selected: boolean): void {
    this.setProperties(object);
    this.parts.surface?.emissive.copy(selected ? SELECTED : BLACK).multiplyScalar(0.25);
    if (this.parts.showSelected) this.parts.showSelected(selected);
    else this.outline.visible = selected;
  }
}

/**
 * A box around the object's surfaces in the selection colour (computed once: the shape never changes); a camera's
 * frustum lines and a light's rays are left out, the body or the bulb is what the box marks.
 */
function selectionOutline(object: Object3D): Box3Helper {
  const box = new Box3();
  object.updateMatrixWorld(true);
  object.traverse((o) => {
    if ((o as Mesh).isMesh) box.expandByObject(o);
  });
  if (box.isEmpty()) box.setFromObject(object);
  box.expandByScalar(0.03);
  return new Box3Helper(box, SELECTED);
}
