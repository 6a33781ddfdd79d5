import {
  Box3,
  Box3Helper,
  BoxGeometry,
  BufferGeometry,
  Color,
  ConeGeometry,
  Float32BufferAttribute,
  Group,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshStandardMaterial,
  type Object3D,
  PlaneGeometry,
  SphereGeometry,
} from 'three';
import { TeapotGeometry } from 'three/examples/jsm/geometries/TeapotGeometry.js';
import type { SceneObject } from '../core/SceneObject.js';
import type { ObjectType } from '../core/types.js';
import { DEGREES, threeOrder } from './rotation.js';

const SELECTED = new Color(1, 0.55, 0.1);

/**
 * The three.js side of one scene object: `root` carries translation + pivot, rotation and scale; `body` sits at
 * -pivot inside it, so rotation and scale act about the pivot (world = T(t)·T(p)·R·S·T(-p)).
 */
export class ObjectView {
  readonly root = new Group();
  readonly body = new Group();
  /** The meshes a click can hit. */
  readonly pickables: Object3D[] = [];
  private readonly material: MeshStandardMaterial | LineBasicMaterial;
  private readonly outline: Box3Helper;

  constructor(readonly id: number, readonly type: ObjectType) {
    this.root.add(this.body);
    const { object, material } = buildShape(type);
    this.material = material;
    this.body.add(object);
    object.traverse((o) => {
      o.userData.objectId = id;
      if ((o as Mesh).isMesh || (o as LineSegments).isLineSegments) this.pickables.push(o);
    });
    this.outline = selectionOutline(object);
    this.outline.visible = false;
    this.body.add(this.outline);
  }

  /** Colour, visibility, rotation order, pivot: what changes with the object's properties, not per frame. */
  updateProperties(object: SceneObject, selected: boolean): void {
    const { r, g, b } = object.color;
    this.material.color.setRGB(r, g, b);
    if (this.material instanceof MeshStandardMaterial) this.material.emissive.copy(selected ? SELECTED : BLACK).multiplyScalar(0.25);
    this.outline.visible = selected;
    this.root.visible = object.visible;
    this.root.rotation.order = threeOrder(object.rotationOrder);
    const p = object.pivot;
    this.body.position.set(-p.x, -p.y, -p.z);
    this.root.userData.pivot = p;
    this.root.name = object.name;
  }

  /** Applies the nine evaluated channels (translate, rotate in degrees, scale) starting at `offset`. */
  applyChannels(values: Float64Array, offset: number, usesRotationAndScale: boolean): void {
    const pivot = this.root.userData.pivot as { x: number; y: number; z: number };
    this.root.position.set(values[offset]! + pivot.x, values[offset + 1]! + pivot.y, values[offset + 2]! + pivot.z);
    if (usesRotationAndScale) {
      this.root.rotation.set(values[offset + 3]! * DEGREES, values[offset + 4]! * DEGREES, values[offset + 5]! * DEGREES);
      this.root.scale.set(values[offset + 6]!, values[offset + 7]!, values[offset + 8]!);
    }
  }

  dispose(): void {
    this.root.traverse((o) => {
      const withGeometry = o as Mesh;
      withGeometry.geometry?.dispose();
    });
    this.material.dispose();
  }
}

const BLACK = new Color(0, 0, 0);

function buildShape(type: ObjectType): { object: Object3D; material: MeshStandardMaterial | LineBasicMaterial } {
  if (type === 'Locator') {
    const material = new LineBasicMaterial();
    const s = 0.5;
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new Float32BufferAttribute([-s, 0, 0, s, 0, 0, 0, -s, 0, 0, s, 0, 0, 0, -s, 0, 0, s], 3));
    return { object: new LineSegments(geometry, material), material };
  }
  const material = new MeshStandardMaterial({ roughness: 0.55, metalness: 0.05 });
  if (type === 'Camera') {
    // A body and a lens pointing down -Z, the way a three.js camera looks.
    const group = new Group();
    const body = new Mesh(new BoxGeometry(0.5, 0.4, 0.7), material);
    const lens = new Mesh(new ConeGeometry(0.22, 0.35, 16, 1, true), material);
    lens.rotation.x = -Math.PI / 2;
    lens.position.z = -0.5;
    group.add(body, lens);
    return { object: group, material };
  }
  const geometry = {
    Cube: () => new BoxGeometry(1, 1, 1),
    Sphere: () => new SphereGeometry(0.5, 48, 24),
    Teapot: () => new TeapotGeometry(0.5, 10),
    Plane: () => new PlaneGeometry(1, 1).rotateX(-Math.PI / 2),
  }[type]();
  const mesh = new Mesh(geometry, material);
  mesh.castShadow = type !== 'Plane';
  mesh.receiveShadow = true;
  return { object: mesh, material };
}

/** A box around the object's shape in the selection colour (computed once: the shape never changes). */
function selectionOutline(object: Object3D): Box3Helper {
  const box = new Box3().setFromObject(object);
  box.expandByScalar(0.03);
  return new Box3Helper(box, SELECTED);
}
