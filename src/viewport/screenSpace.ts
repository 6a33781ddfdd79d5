import { type Camera, Vector2, Vector3 } from 'three';

/**
 * Between the world and the viewport's canvas in client pixels (the pointer's space), through a camera: what picks,
 * drags and modal transforms in the viewport reckon in.
 */

/** Where a world point is drawn, in client pixels. */
export function toClient(world: Vector3, camera: Camera, element: HTMLElement): Vector2 {
  const p = world.clone().project(camera);
  const rect = element.getBoundingClientRect();
  return new Vector2(rect.left + ((p.x + 1) / 2) * rect.width, rect.top + ((1 - p.y) / 2) * rect.height);
}

/** The world point under a client position at a depth of the view (normalised device z, as `project` gives it). */
export function fromClient(x: number, y: number, depth: number, camera: Camera, element: HTMLElement): Vector3 {
  const rect = element.getBoundingClientRect();
  return new Vector3(((x - rect.left) / rect.width) * 2 - 1, -((y - rect.top) / rect.height) * 2 + 1, depth).unproject(camera);
}

/** How deep in the view a world point lies (normalised device z), for fromClient. */
export function depthOf(world: Vector3, camera: Camera): number {
  return world.clone().project(camera).z;
}
