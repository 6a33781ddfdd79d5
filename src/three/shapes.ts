import {
  BoxGeometry,
  BufferGeometry,
  ConeGeometry,
  Float32BufferAttribute,
  PlaneGeometry,
  SphereGeometry,
} from 'three';
import { TeapotGeometry } from 'three/examples/jsm/geometries/TeapotGeometry.js';
import type { KINDS } from '../core/kinds.js';
import type { PathSpline } from '../core/path/PathSpline.js';
import type { ObjectType } from '../core/types.js';

/** The kinds drawn as a surface (role 'shape'); cameras, locators and lights are drawn as helpers only. */
export type MeshType = { [T in ObjectType]: (typeof KINDS)[T]['role'] extends 'shape' ? T : never }[ObjectType];

/** The surface of every mesh object: a slightly rough plastic. glTF export writes the same factors. */
export const SURFACE = { roughness: 0.55, metalness: 0.05 } as const;

/**
 * The view a page looks through when its scene has no camera: 40° tall, as the editor's own viewport camera, and
 * the clipping planes of a scene camera's default lens.
 */
export const CAMERA_LENS = { fov: 40, near: 0.05, far: 2000 } as const;

/** How far in front of a camera its drawn frustum ends, and the width over height it shows. */
export const FRUSTUM = { depth: 1.4, aspect: 16 / 9 } as const;

/** Line segments as a geometry, from pairs of points. */
function segments(points: readonly number[]): BufferGeometry {
  return new BufferGeometry().setAttribute('position', new Float32BufferAttribute(points, 3));
}

/**
 * The outline of a camera's view, as Blender draws it: a pyramid from the eye (the origin, looking down −Z) to the
 * picture's rectangle at z = −1, and a triangle on the rectangle's top edge that says which way is up. The rectangle
 * is 2 wide and 2 / FRUSTUM.aspect tall: scaled by the lens (x and y) and FRUSTUM.depth (z), it shows the view.
 */
export function frustumGeometry(): BufferGeometry {
  const z = -1;
  const w = 1;
  const h = 1 / FRUSTUM.aspect;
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
  return segments(points);
}

/** A camera's body behind the eye, and its lens pointing down −Z, the way a three.js camera looks. */
export function cameraBodyGeometry(): { body: BufferGeometry; lens: BufferGeometry } {
  return {
    body: new BoxGeometry(0.45, 0.35, 0.6).translate(0, 0, 0.35),
    lens: new ConeGeometry(0.16, 0.2, 16, 1, true).rotateX(Math.PI / 2).translate(0, 0, -0.05),
  };
}

/** A locator's three crossed lines, one unit long. */
export function locatorGeometry(): BufferGeometry {
  const s = 0.5;
  return segments([-s, 0, 0, s, 0, 0, 0, -s, 0, 0, s, 0, 0, 0, -s, 0, 0, s]);
}

/** The bulb every light is drawn with, where the light is. */
export function bulbGeometry(): BufferGeometry {
  return new SphereGeometry(0.12, 16, 8);
}

/** A point light's rays: short lines out from the bulb along the six axes. */
export function raysGeometry(): BufferGeometry {
  const points: number[] = [];
  for (const [x, y, z] of [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]] as const) {
    points.push(0.2 * x, 0.2 * y, 0.2 * z, 0.4 * x, 0.4 * y, 0.4 * z);
  }
  return segments(points);
}

/**
 * A spot light's cone down −Z: four lines from the bulb to a circle of radius 1 at z = −1. Scaled by the tangent
 * of the half angle in x and y, it shows the spot's size.
 */
export function coneGeometry(): BufferGeometry {
  const points: number[] = [];
  for (let k = 0; k < 4; k++) {
    const a = (k * Math.PI) / 2;
    points.push(0, 0, 0, Math.cos(a), Math.sin(a), -1);
  }
  const n = 32;
  for (let k = 0; k < n; k++) {
    const a = (k / n) * 2 * Math.PI;
    const b = ((k + 1) / n) * 2 * Math.PI;
    points.push(Math.cos(a), Math.sin(a), -1, Math.cos(b), Math.sin(b), -1);
  }
  return segments(points);
}

/** A sun's arrow: the direction it shines in, down −Z from the bulb. */
export function arrowGeometry(): BufferGeometry {
  const tip = -1.2;
  const head = 0.12;
  return segments([0, 0, -0.2, 0, 0, tip, 0, 0, tip, head, 0, tip + 2 * head, 0, 0, tip, -head, 0, tip + 2 * head, 0, 0, tip, 0, head, tip + 2 * head, 0, 0, tip, 0, -head, tip + 2 * head]);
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

/**
 * A path's curve as a line strip, each segment drawn in steps of its curve parameter: enough that a bend is smooth
 * on screen, fewer for a path of many segments, so that drawing one stays within a few hundred thousand points.
 */
export function pathCurveGeometry(spline: PathSpline): BufferGeometry {
  const steps = Math.max(4, Math.min(32, Math.floor(MAX_PATH_DRAWN_POINTS / spline.segmentCount)));
  const positions = new Float32Array((spline.segmentCount * steps + 1) * 3);
  const point = new Float64Array(3);
  let at = 0;
  for (let segment = 0; segment < spline.segmentCount; segment++) {
    for (let step = 0; step < steps; step++) {
      spline.positionAt(segment, step / steps, point);
      positions.set(point, at);
      at += 3;
    }
  }
  positions.set(spline.positionAt(spline.segmentCount - 1, 1, point), at);
  return new BufferGeometry().setAttribute('position', new Float32BufferAttribute(positions, 3));
}

/** The most points a path's drawn curve has. */
const MAX_PATH_DRAWN_POINTS = 400_000;

/** A path's control points, as dots. */
export function pathPointsGeometry(spline: PathSpline): BufferGeometry {
  const points = spline.points();
  const positions = new Float32Array(points.length * 3);
  points.forEach((p, i) => positions.set([p.position.x, p.position.y, p.position.z], i * 3));
  return new BufferGeometry().setAttribute('position', new Float32BufferAttribute(positions, 3));
}
