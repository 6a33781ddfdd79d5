import {
  BoxGeometry,
  BufferGeometry,
  ConeGeometry,
  EdgesGeometry,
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

/** The lines of a camera's body and frustum: light, to be seen on the editor's dark background. */
const CAMERA_LINES = new LineBasicMaterial({ color: 0xd8dce2 });

/** How far in front of a camera its drawn frustum ends, and the width over height it shows. */
const FRUSTUM = { depth: 1.4, aspect: 16 / 9 } as const;

/**
 * The outline of a camera's view, as Blender draws it: a pyramid from the eye (the origin, looking down -Z) to the
 * picture's rectangle at FRUSTUM.depth, and a triangle on the rectangle's top edge that says which way is up.
 */
function frustumGeometry(): BufferGeometry {
  const z = -FRUSTUM.depth;
  const h = FRUSTUM.depth * Math.tan(((CAMERA_LENS.fov / 2) * Math.PI) / 180);
  const w = h * FRUSTUM.aspect;
  const corners = [
    [-w, -h],
    [w, -h],
    [w, h],
    [-w, h],
  ] as const;
  const points: number[] = [];
  const line = (a: readonly number[], b: readonly number[]) => points.push(...a, ...b);
  corners.forEach(([x, y], i) => {
    line([0, 0, 0], [x, y, z]);
    const [nx, ny] = corners[(i + 1) % 4]!;
    line([x, y, z], [nx, ny, z]);
  });
  const up = [
    [-w * 0.5, h * 1.1, z],
    [w * 0.5, h * 1.1, z],
    [0, h * 1.1 + w * 0.4, z],
  ] as const;
  up.forEach((p, i) => line(p, up[(i + 1) % 3]!));
  return new BufferGeometry().setAttribute('position', new Float32BufferAttribute(points, 3));
}

/** The geometry of a mesh object, one unit across, centred on its origin; a plane lies flat, facing up (+Y). */
export function shapeGeometry(type: MeshType): BufferGeometry {
  switch (type) {
    case 'Cube':
      return new BoxGeometry(1, 1, 1);
    case 'Sphere':
      return new SphereGeometry(0.5, 48, 24);
    case 'Teapot':
      // three.js's teapot reaches further on the spout's side than on the handle's: centred, it turns about its
      // middle and sits where it is put, as the cube and the sphere do.
      return new TeapotGeometry(0.5, 10).center();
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
    // A body behind the eye and a lens pointing down -Z, the way a three.js camera looks, with the outline of what
    // it sees, as Blender and Maya draw a camera.
    const group = new Group();
    const body = new Mesh(new BoxGeometry(0.45, 0.35, 0.6).translate(0, 0, 0.35), material);
    const lens = new Mesh(new ConeGeometry(0.16, 0.2, 16, 1, true).rotateX(Math.PI / 2).translate(0, 0, -0.05), material);
    group.add(body, lens, new LineSegments(new EdgesGeometry(body.geometry), CAMERA_LINES), new LineSegments(frustumGeometry(), CAMERA_LINES));
    return { object: group, material, helper: true };
  }
  const mesh = new Mesh(shapeGeometry(type), material);
  mesh.castShadow = type !== 'Plane';
  mesh.receiveShadow = true;
  return { object: mesh, material, helper: false };
}
