import {
  AmbientLight,
  Color,
  DirectionalLight,
  HemisphereLight,
  Matrix4,
  Mesh,
  type Object3D,
  PCFShadowMap,
  type PointLight,
  SRGBColorSpace,
  Sphere,
  type SpotLight,
  Vector3,
  type WebGLRenderer,
} from 'three';
import { kind } from '../core/kinds.js';
import { DEFAULT_BACKGROUND, type RenderSettings } from '../core/RenderSettings.js';
import type { Scene } from '../core/Scene.js';

/** The editor's background, behind the viewport and, unless the render settings say otherwise, its renders. */
export const BACKGROUND = backgroundColor(DEFAULT_BACKGROUND);

/** The render settings' background (sRGB) as a three.js colour. */
export function backgroundColor({ r, g, b }: RenderSettings['background'], into = new Color()): Color {
  return into.setRGB(r, g, b, SRGBColorSpace);
}

/** Where the key light comes from: above, to the front and the right. */
const SUN_DIRECTION = new Vector3(6, 12, 8).normalize();

/** The sky and ground fill's strength: alone when the stage lights the scene, faint beside the scene's own lights. */
const SKY = 0.9;
const FAINT_SKY = 0.2;

/**
 * The lights the editor shows a scene in: a sky and ground fill, a little ambient light and one key light from
 * above and to the front, which casts the soft shadows. A page that plays a scene adds these to see it as the
 * editor renders it (and calls fitShadows before each render, with shadows on in its renderer, and lightStage when
 * the scene has lights of its own).
 */
export function createLights(): Object3D[] {
  const sun = new DirectionalLight(0xffffff, 1.3);
  sun.position.copy(SUN_DIRECTION).multiplyScalar(15);
  castSoftShadows(sun, 2048);
  return [new HemisphereLight(0xdde6ff, 0x30302a, SKY), new AmbientLight(0xffffff, 0.15), sun];
}

/**
 * Whether a scene has light objects: then they light it, and the stage only fills in (lightStage), as Blender
 * renders with the scene's lights and a world colour.
 */
export function hasSceneLights(scene: Scene): boolean {
  return scene.objects.some((o) => kind(o.type).role === 'light');
}

/**
 * Sets the stage's lights (from createLights) for a scene with or without lights of its own: without, all of them,
 * so that a scene lit by none looks as it always has; with, only a faint sky fill, so that sides the scene's lights
 * miss are dark but not black.
 */
export function lightStage(lights: readonly Object3D[], sceneLights: boolean): void {
  for (const light of lights) {
    if (light instanceof HemisphereLight) light.intensity = sceneLights ? FAINT_SKY : SKY;
    else light.visible = !sceneLights;
  }
}

/** Soft shadows from a light, as the key light casts them. */
export function castSoftShadows(light: DirectionalLight | SpotLight | PointLight, mapSize: number): void {
  light.castShadow = true;
  light.shadow.mapSize.set(mapSize, mapSize);
  // Soft edges: the PCF filter's radius in shadow-map texels; the bias keeps curved surfaces free of acne.
  light.shadow.radius = 3;
  light.shadow.bias = -0.0005;
  light.shadow.normalBias = 0.02;
}

/** Shadows on or off in a renderer, filtered as the editor filters them. */
export function enableShadows(renderer: WebGLRenderer, on: boolean): void {
  renderer.shadowMap.enabled = on;
  renderer.shadowMap.type = PCFShadowMap;
}

const bounds = new Sphere();
const part = new Sphere();
const eye = new Vector3();
const at = new Vector3();
const offset = new Vector3();
const basis = new Matrix4();

/**
 * Fits each shadow-casting directional light's shadow camera around the visible shapes of `world` (those that cast
 * or receive), so that the shadow map's texels are spent on the scene, however large or small it is. The stage's
 * `lights` are moved to face the scene from their direction; the scene's sun lights stay where the scene puts them,
 * and their shadow cameras are framed from there. The world's matrices must be current (this updates them).
 */
export function fitShadows(lights: readonly Object3D[], world: Object3D): void {
  world.updateMatrixWorld();
  bounds.makeEmpty();
  const suns: DirectionalLight[] = [];
  world.traverseVisible((o) => {
    if (o instanceof DirectionalLight && o.castShadow && !lights.includes(o)) suns.push(o);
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
    frameShadow(light, -radius, radius, -radius, radius, radius, 3 * radius);
  }
  for (const sun of suns) {
    // The shadow camera looks from the light at its target, as DirectionalLightShadow places it, up its +Y.
    sun.getWorldPosition(eye);
    sun.target.getWorldPosition(at);
    basis.lookAt(eye, at, sun.shadow.camera.up);
    offset.copy(bounds.center).sub(eye);
    const x = offset.dot(at.setFromMatrixColumn(basis, 0));
    const y = offset.dot(at.setFromMatrixColumn(basis, 1));
    const depth = -offset.dot(at.setFromMatrixColumn(basis, 2));
    frameShadow(sun, x - radius, x + radius, y - radius, y + radius, depth - radius, depth + radius);
  }
}

function frameShadow(light: DirectionalLight, left: number, right: number, bottom: number, top: number, near: number, far: number): void {
  const camera = light.shadow.camera;
  camera.left = left;
  camera.right = right;
  camera.bottom = bottom;
  camera.top = top;
  camera.near = near;
  camera.far = far;
  camera.updateProjectionMatrix();
}
