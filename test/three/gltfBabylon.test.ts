import { NullEngine } from '@babylonjs/core/Engines/nullEngine.js';
import type { Light } from '@babylonjs/core/Lights/light.js';
import type { SpotLight } from '@babylonjs/core/Lights/spotLight.js';
import type { PBRMaterial } from '@babylonjs/core/Materials/PBR/pbrMaterial.js';
import { Matrix } from '@babylonjs/core/Maths/math.vector.js';
import type { TransformNode } from '@babylonjs/core/Meshes/transformNode.js';
import { AppendSceneAsync } from '@babylonjs/core/Loading/sceneLoader.js';
import { Scene as BabylonScene } from '@babylonjs/core/scene.js';
import '@babylonjs/loaders/glTF/index.js';
import { Matrix4 } from 'three';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { verticalFov } from '../../src/core/lens.js';
import { exportGltf } from '../../src/three/gltf/exportGltf.js';
import { editorFrames, lightsAndLensScene, linearColour } from '../support/gltfScene.js';

/** Babylon's animation groups run at this many frames a second of glTF time. */
const BABYLON_FPS = 60;
const ASPECT = 1.5;

/**
 * The exported file played by another engine: Babylon.js's glTF loader (KHR_lights_punctual, KHR_animation_pointer)
 * on its NullEngine, compared with the editor at whole frames. Babylon is left-handed: its loader puts the file under
 * a `__root__` node that mirrors Z, so matrices are compared in glTF's space, with that node's taken out.
 */
describe('the exported file in Babylon.js', () => {
  const scene = lightsAndLensScene();
  const engine = new NullEngine();
  const babylon = new BabylonScene(engine);
  const editor = editorFrames(scene);

  beforeAll(async () => {
    await AppendSceneAsync(exportGltf(scene, { aspectRatio: ASPECT }).bytes, babylon, { pluginExtension: '.glb' });
  });
  afterAll(() => {
    editor.dispose();
    babylon.dispose();
    engine.dispose();
  });

  /** Poses Babylon's scene at an editor frame and gives a node's world matrix in glTF's space. */
  const poseAt = (frame: number) => {
    const group = babylon.animationGroups[0]!;
    group.start(false, 1, group.from, group.to);
    group.goToFrame(((frame - scene.time.frameStart) / scene.time.framesPerSecond) * BABYLON_FPS);
    group.pause();
    const root = babylon.getMeshByName('__root__')!;
    const fromRoot = Matrix.Invert(root.computeWorldMatrix(true));
    return (name: string) => {
      const node = babylon.getTransformNodeByName(name) ?? babylon.getMeshByName(name);
      expect(node, name).toBeTruthy();
      const chain: TransformNode[] = [];
      for (let n: TransformNode | null = node; n; n = n.parent as TransformNode | null) chain.unshift(n);
      for (const n of chain) n.computeWorldMatrix(true);
      // A node that holds a camera gets a scale of −1 on X from Babylon's loader, so that the mirroring root does not
      // flip the camera's view; that is Babylon's, not the file's.
      const own = babylon.cameras.some((c) => c.parent === node) ? Matrix.Scaling(-1, 1, 1) : Matrix.Identity();
      return Array.from(own.multiply(node!.getWorldMatrix()).multiply(fromRoot).asArray());
    };
  };

  const largest = (a: readonly number[], b: readonly number[]) => Math.max(...a.map((x, i) => Math.abs(x - b[i]!)));

  it.each([1, 17, 33, 48])('at frame %i the nodes, lights, colours and lens are the editor\'s within 1e-4', (frame) => {
    const world = poseAt(frame);
    const now = editor.at(frame);
    const worst = { node: 0, light: 0, colour: 0, lens: 0 };
    for (const object of scene.objects) {
      const w = now.world(object);
      const { x, y, z } = object.localPivot;
      const hasChild = x !== 0 || y !== 0 || z !== 0;
      worst.node = Math.max(worst.node, largest(world(object.name), w.clone().multiply(new Matrix4().makeTranslation(x, y, z)).elements));
      const child = { Cube: 'mesh', SpotLight: 'light', Camera: 'camera' }[object.type as string];
      if (hasChild && child) worst.node = Math.max(worst.node, largest(world(`${object.name}.${child}`), w.elements));
    }
    const objectNamed = (name: string) => scene.objects.find((o) => o.name === name)!;
    for (const name of ['Bulb', 'Spot', 'Sun']) {
      const light = babylon.getLightByName(name) as Light;
      const object = objectNamed(name);
      worst.light = Math.max(worst.light, Math.abs(light.intensity - now.value(object, 'intensity')) / now.value(object, 'intensity'));
      worst.colour = Math.max(worst.colour, largest(light.diffuse.asArray(), linearColour(now, object)));
    }
    const spot = babylon.getLightByName('Spot') as SpotLight;
    worst.light = Math.max(worst.light, Math.abs(spot.angle / 2 - ((now.value(objectNamed('Spot'), 'spotSize') / 2) * Math.PI) / 180));
    for (const name of ['Box', 'Ball']) {
      const mesh = babylon.getMeshByName(name === 'Box' ? 'Box.mesh' : name)!;
      worst.colour = Math.max(worst.colour, largest((mesh.material as PBRMaterial).albedoColor.asArray(), linearColour(now, objectNamed(name))));
    }
    const camera = babylon.cameras.find((c) => c.name === 'Shot')!;
    worst.lens = Math.abs(camera.fov - (verticalFov(now.value(objectNamed('Shot'), 'lens'), ASPECT) * Math.PI) / 180);
    for (const [what, error] of Object.entries(worst)) expect(error, what).toBeLessThan(1e-4);
  });
});
