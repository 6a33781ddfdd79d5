import { AmbientLight, DirectionalLight, HemisphereLight, Scene as ThreeScene, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import { createPlayer } from '../../src/three/Player.js';
import { createLights, fitShadows, hasSceneLights, lightStage } from '../../src/three/stage.js';

describe('the stage', () => {
  it('lights a scene without lights of its own as it always has, and one with lights by them and a faint fill', () => {
    const scene = new Scene();
    scene.insertObject(new SceneObject(scene.allocateId(), 'Cube'));
    const lights = createLights();
    lightStage(lights, hasSceneLights(scene));
    const [sky, ambient, key] = lights as [HemisphereLight, AmbientLight, DirectionalLight];
    expect([sky.intensity, ambient.intensity, key.intensity]).toEqual([0.9, 0.15, 1.3]);
    expect(lights.every((l) => l.visible)).toBe(true);

    scene.insertObject(new SceneObject(scene.allocateId(), 'PointLight'));
    lightStage(lights, hasSceneLights(scene));
    expect([sky.visible, ambient.visible, key.visible]).toEqual([true, false, false]);
    expect(sky.intensity).toBeLessThan(0.9);
    scene.removeObject(scene.objects[1]!.id);
    lightStage(lights, hasSceneLights(scene));
    expect([sky.intensity, ambient.visible, key.visible]).toEqual([0.9, true, true]);
  });

  it("frames a scene sun's shadow around the shapes from where the scene puts it", () => {
    const scene = new Scene();
    const cube = new SceneObject(scene.allocateId(), 'Cube', { translation: { x: 5, y: 1, z: -3 }, scale: { x: 2, y: 2, z: 2 } });
    const sun = new SceneObject(scene.allocateId(), 'SunLight', { translation: { x: -2, y: 6, z: 1 }, rotation: { x: -60, y: 20, z: 0 } });
    scene.insertObject(cube);
    scene.insertObject(sun);
    const player = createPlayer(scene);
    const world = new ThreeScene().add(player.root);
    const light = player.node(sun.id)!.parts.light as DirectionalLight;
    const before = light.getWorldPosition(new Vector3());
    fitShadows(createLights(), world);
    expect(light.getWorldPosition(new Vector3()).distanceTo(before)).toBe(0);
    light.shadow.updateMatrices(light);
    // The view is as wide as the cube's bounding sphere (radius √3), and every corner of the cube lies in it.
    const camera = light.shadow.camera;
    expect(camera.right - camera.left).toBeCloseTo(2 * Math.sqrt(3), 9);
    for (let i = 0; i < 8; i++) {
      const corner = new Vector3(i & 1 ? 6 : 4, i & 2 ? 2 : 0, i & 4 ? -2 : -4).project(light.shadow.camera);
      for (const c of [corner.x, corner.y, corner.z]) expect(Math.abs(c)).toBeLessThanOrEqual(1 + 1e-9);
    }
    player.dispose();
  });
});
