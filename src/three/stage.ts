import { AmbientLight, Color, DirectionalLight, HemisphereLight, type Object3D } from 'three';

/** The editor's background, behind the viewport and its renders. */
export const BACKGROUND = new Color(0x2a2d33);

/**
 * The lights the editor shows a scene in: a sky and ground fill, a little ambient light and one key light from
 * above and to the front. A page that plays a scene adds these to see it as the editor renders it.
 */
export function createLights(): Object3D[] {
  const sun = new DirectionalLight(0xffffff, 1.3);
  sun.position.set(6, 12, 8);
  return [new HemisphereLight(0xdde6ff, 0x30302a, 0.9), new AmbientLight(0xffffff, 0.15), sun];
}
