import { Color, DirectionalLight, MeshStandardMaterial, PointLight, SRGBColorSpace, SpotLight } from 'three';
import { describe, expect, it } from 'vitest';
import { createChannel } from '../../src/core/Channel.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import { OBJECT_TYPES, kind } from '../../src/core/kinds.js';
import { verticalFov } from '../../src/core/lens.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import type { ChannelType, ObjectType } from '../../src/core/types.js';
import { KIND_VIEWS } from '../../src/three/kindViews.js';
import { createPlayer } from '../../src/three/Player.js';

/** A scene of one object whose channels go linearly through `keys` (frame → value), each channel continuing its slope. */
function animated(type: ObjectType, keys: Partial<Record<ChannelType, Record<number, number>>>) {
  const scene = new Scene();
  const object = new SceneObject(scene.allocateId(), type);
  scene.insertObject(object);
  for (const [channel, values] of Object.entries(keys) as [ChannelType, Record<number, number>][]) {
    const frames = Object.entries(values).map(([f, v]) => createKeyframe(scene.allocateId(), Number(f), v, { interpolation: 'LINEAR' }));
    scene.setChannel(object.id, createChannel(channel, frames, 'LINEAR'));
  }
  return { scene, object, player: createPlayer(scene) };
}

/** A three.js colour as sRGB components, as the file states colours. */
function srgb(color: Color): number[] {
  const { r, g, b } = color.clone().getRGB({ r: 0, g: 0, b: 0 }, SRGBColorSpace);
  return [r, g, b];
}

describe('the views of the kinds', () => {
  it('build every kind: a shape, or a helper that pictures leave out, and a light or a camera where the kind has one', () => {
    for (const type of OBJECT_TYPES) {
      const parts = KIND_VIEWS[type].build();
      const role = kind(type).role;
      expect(parts.helper === null).toBe(role === 'shape');
      expect(parts.light !== null).toBe(role === 'light');
      expect(parts.camera !== null).toBe(role === 'camera');
    }
  });

  it('colour a shape from its animated sRGB colour channels, within their bounds', () => {
    const { player, object } = animated('Cube', { COLOR_R: { 0: 0.2, 10: 1 }, COLOR_G: { 0: 0.5, 10: 0.5 }, COLOR_B: { 0: 0.9, 10: 0.1 } });
    const material = player.node(object.id)!.parts.surface as MeshStandardMaterial;
    player.setFrame(0);
    srgb(material.color).forEach((c, k) => expect(c).toBeCloseTo([0.2, 0.5, 0.9][k]!, 4));
    // sRGB 0.5 is a linear 0.214: three.js lights in linear values.
    expect(material.color.g).toBeCloseTo(0.214, 3);
    player.setFrame(5);
    srgb(material.color).forEach((c, k) => expect(c).toBeCloseTo([0.6, 0.5, 0.5][k]!, 4));
    // Past the last key the red channel goes on rising beyond 1, and the blue below 0: the view clamps them.
    player.setFrame(20);
    srgb(material.color).forEach((c, k) => expect(c).toBeCloseTo([1, 0.5, 0][k]!, 4));
    player.dispose();
  });

  it("give a point light its animated colour and intensity in candela, never below nought", () => {
    const { player, object } = animated('PointLight', { INTENSITY: { 0: 100, 10: 20 }, COLOR_G: { 0: 1, 10: 0 } });
    const light = player.node(object.id)!.parts.light as PointLight;
    player.setFrame(0);
    expect(light.intensity).toBe(100);
    expect(light.decay).toBe(2);
    srgb(light.color).forEach((c, k) => expect(c).toBeCloseTo([1, 1, 1][k]!, 4));
    player.setFrame(5);
    expect(light.intensity).toBeCloseTo(60, 9);
    srgb(light.color).forEach((c, k) => expect(c).toBeCloseTo([1, 0.5, 1][k]!, 4));
    player.setFrame(20);
    expect(light.intensity).toBe(0);
    player.dispose();
  });

  it("open a spot's cone to half its spot size, blend its edge, and light a sun in lux", () => {
    const spot = animated('SpotLight', { SPOT_SIZE: { 0: 30, 10: 90 }, SPOT_BLEND: { 0: 0, 10: 0.5 } });
    const light = spot.player.node(spot.object.id)!.parts.light as SpotLight;
    spot.player.setFrame(10);
    expect(light.angle).toBeCloseTo(Math.PI / 4, 12);
    expect(light.penumbra).toBeCloseTo(0.5, 12);
    expect(light.intensity).toBe(40);
    spot.player.setFrame(5);
    expect(light.angle).toBeCloseTo((30 * Math.PI) / 180, 12);
    // Beyond the keys the size passes 180°: a spot's cone opens to a half space at most.
    spot.player.setFrame(30);
    expect(light.angle).toBeCloseTo(Math.PI / 2, 12);
    spot.player.dispose();

    const sun = animated('SunLight', { INTENSITY: { 0: 2, 10: 4 } });
    const sunLight = sun.player.node(sun.object.id)!.parts.light;
    expect(sunLight).toBeInstanceOf(DirectionalLight);
    sun.player.setFrame(5);
    expect(sunLight!.intensity).toBeCloseTo(3, 12);
    sun.player.dispose();
  });

  it("set a camera's field of view from its animated lens at the picture's aspect, and its clipping planes", () => {
    const { player, object } = animated('Camera', { LENS: { 0: 50, 10: 100 }, CLIP_START: { 0: 0.1, 10: 1 }, CLIP_END: { 0: 100, 10: 50 } });
    const camera = player.camera(object.id)!;
    camera.aspect = 16 / 9;
    camera.updateProjectionMatrix();
    player.setFrame(0);
    expect(camera.fov).toBeCloseTo(verticalFov(50, 16 / 9), 12);
    // 36 mm across the wide side: 2·atan(18 / 50 / (16 / 9)) ≈ 22.9° tall.
    expect(camera.fov).toBeCloseTo(22.9, 1);
    expect([camera.near, camera.far]).toEqual([0.1, 100]);
    player.setFrame(10);
    expect(camera.fov).toBeCloseTo(verticalFov(100, 16 / 9), 12);
    expect(camera.near).toBeCloseTo(1, 12);
    expect(camera.far).toBe(50);
    // A tall picture: the sensor spans its height, and a new aspect gives the view for it.
    camera.aspect = 0.5;
    camera.updateProjectionMatrix();
    expect(camera.fov).toBeCloseTo(verticalFov(100, 0.5), 12);
    expect(camera.fov).toBeCloseTo((2 * Math.atan(18 / 100) * 180) / Math.PI, 12);
    expect(camera.clone().fov).toBeCloseTo(camera.fov, 12);
    player.dispose();
  });
});
