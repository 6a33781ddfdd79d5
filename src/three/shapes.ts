import {
  BoxGeometry,
  BufferGeometry,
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
import type { ObjectType } from '../core/types.js';

/** The object types drawn as a surface; a Camera and a Locator are drawn as helpers only. */
export type MeshType = Extract<ObjectType, 'Cube' | 'Sphere' | 'Teapot' | 'Plane'>;

export function isMeshType(type: ObjectType): type is MeshType {
  return type !== 'Camera' && type !== 'Locator';
}

/** The surface of every mesh object: a slightly rough plastic. glTF export writes the same factors. */
export const SURFACE = { roughness: 0.55, metalness: 0.05 } as const;

/** The lens of a scene camera: a vertical field of view in degrees and the clipping planes. */
export const CAMERA_LENS = { fov: 40, near: 0.05, far: 2000 } as const;

/** The geometry of a mesh object, one unit across, centred on its origin; a plane lies flat, facing up (+Y). */
export function shapeGeometry(type: MeshType): BufferGeometry {
  switch (type) {
    case 'Cube':
      return new BoxGeometry(1, 1, 1);
    case 'Sphere':
      return new SphereGeometry(0.5, 48, 24);
    case 'Teapot':
      return new TeapotGeometry(0.5, 10);
    case 'Plane':
      return new PlaneGeometry(1, 1).rotateX(-Math.PI / 2);
  }
}

/** What an object looks like: a mesh, or for a camera and a locator a helper shape that renders leave out. */
export interface Shape {
  object: Object3D;
  material: MeshStandardMaterial | LineBasicMaterial;
  /** Drawn in the editor to show where the object is, not part of the picture. */
  helper: boolean;
}

export function buildShape(type: ObjectType): Shape {
  if (type === 'Locator') {
    const material = new LineBasicMaterial();
    const s = 0.5;
    const geometry = new BufferGeometry();
    geometry.setAttribute('position', new Float32BufferAttribute([-s, 0, 0, s, 0, 0, 0, -s, 0, 0, s, 0, 0, 0, -s, 0, 0, s], 3));
    return { object: new LineSegments(geometry, material), material, helper: true };
  }
  const material = new MeshStandardMaterial(SURFACE);
  if (type === 'Camera') {
    // A body and a lens pointing down -Z, the way a three.js camera looks.
    const group = new Group();
    const body = new Mesh(new BoxGeometry(0.5, 0.4, 0.7), material);
    const lens = new Mesh(new ConeGeometry(0.22, 0.35, 16, 1, true), material);
    lens.rotation.x = -Math.PI / 2;
    lens.position.z = -0.5;
    group.add(body, lens);
    return { object: group, material, helper: true };
  }
  const mesh = new Mesh(shapeGeometry(type), material);
  mesh.castShadow = type !== 'Plane';
  mesh.receiveShadow = true;
  return { object: mesh, material, helper: false };
}
