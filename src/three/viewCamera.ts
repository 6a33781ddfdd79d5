import { type Camera, PerspectiveCamera, Spherical, Vector3 } from 'three';

/**
 * Where the editor's own view looks from as it opens: at a point a unit above the origin, from in front, above and
 * to the right. A render of a scene without cameras looks from here too.
 */
export const OPENING_VIEW = { target: { x: 0, y: 1, z: 0 }, radius: 16, phi: 1.15, theta: 0.5 } as const;

/** The perspective camera of the editor's own view, before it is placed. */
export function createViewCamera(): PerspectiveCamera {
  return new PerspectiveCamera(40, 1, 0.05, 2000);
}

/** Puts a view's camera where `offset` (spherical) from `target` is, upright, looking at `target`. */
export function aimView(camera: Camera, target: Vector3, offset: Spherical): void {
  camera.position.setFromSpherical(offset).add(target);
  camera.up.set(0, 1, 0);
  camera.lookAt(target);
  camera.updateMatrixWorld();
}

/** The editor's own view as it opens. */
export function openingView(): PerspectiveCamera {
  const camera = createViewCamera();
  const { target, radius, phi, theta } = OPENING_VIEW;
  aimView(camera, new Vector3(target.x, target.y, target.z), new Spherical(radius, phi, theta));
  return camera;
}
