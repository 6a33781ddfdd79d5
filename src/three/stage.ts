import {
  AmbientLight,
  Color,
  DirectionalLight,
  HemisphereLight,
  Mesh,
  type Object3D,
  PCFShadowMap,
  SRGBColorSpace,
  Sphere,
  Vector3,
  type WebGLRenderer,
} from 'three';
import { DEFAULT_BACKGROUND, type RenderSettings } from '../core/RenderSettings.js';

/** The editor's background, behind the viewport and, unless the render settings say otherwise, its renders. */
export const BACKGROUND = backgroundColor(DEFAULT_BACKGROUND);

/** The render settings' background (sRGB) as a three.js colour. */
export function backgroundColor({ r, g, b }: RenderSettings['background'], into = new Color()): Color {
  return into.setRGB(r, g, b, SRGBColorSpace);
}

/** Where the key light comes from: above, to the front and the right. */
const SUN_DIRECTION = new Vector3(6, 12, 8).normalize();

/**
 * The lights the editor shows a scene in: a sky and ground fill, a little ambient light and one key light from
 * above and to the front, which casts the soft shadows. A page that plays a scene adds these to see it as the
 * editor renders it (and calls fitShadows before each render, with shadows on in its renderer).
 */
export function createLights(): Object3D[] {
  const sun = new DirectionalLight(0xffffff, 1.3);
  sun.position.copy(SUN_DIRECTION).multiplyScalar(15);
  sun.castShadow = true;
  sun.shadow.mapSize.set(2048, 2048);
  // Soft edges: the PCF filter's radius in shadow-map texels; the bias keeps curved surfaces free of acne.
  sun.shadow.radius = 3;
  sun.shadow.bias = -0.0005;
  sun.shadow.normalBias = 0.02;
  return [new HemisphereLight(0xdde6ff, 0x30302a, 0.9), new AmbientLight(0xffffff, 0.15), sun];
}

/** Shadows on or off in a renderer, filtered as the editor filters them. */
export function enableShadows(renderer: WebGLRenderer, on: boolean): void {
  renderer.shadowMap.enabled = on;
  renderer.shadowMap.type = PCFShadowMap;
}

const bounds = new Sphere();
const part = new Sphere();

/**
 * Fits each shadow-casting directional light's shadow camera around the visible shapes of `world` (those that cast
 * or receive), so that the shadow map's texels are spent on the scene, however large or small it is. Keeps each
 * light's direction; the world's matrices must be current (this updates them).
 */
export function fitShadows(lights: readonly Object3D[], world: Object3D): void {
  world.updateMatrixWorld();
  bounds.makeEmpty();
  world.traverseVisible((o) => {
    if (!(o instanceof Mesh) || !(o.castShadow || o.receiveShadow)) return;
    const geometry = o.geometry;
    if (geometry.boundingSphere === null) geometry.computeBoundingSphere();
    bounds.union(part.copy(geometry.boundingSphere!).applyMatrix4(o.matrixWorld));
  });
  if (bounds.isEmpty()) return;
  const radius = Math.max(bounds.radius, 1e-3);
  for (const light of lights) {
    if (!(light instanceof DirectionalLight) || !light.castShadow) continue;
    const direction = part.center.copy(light.position).sub(light.target.position).normalize();
    light.target.position.copy(bounds.center);
    light.position.copy(bounds.center).addScaledVector(direction, 2 * radius);
    light.target.updateMatrixWorld();
    light.updateMatrixWorld();
    const camera = light.shadow.camera;
    camera.left = camera.bottom = -radius;
    camera.right = camera.top = radius;
    camera.near = radius;
    camera.far = 3 * radius;
    camera.updateProjectionMatrix();
  }
}
