import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { NullEngine } from '@babylonjs/core/Engines/nullEngine.js';
import { AppendSceneAsync } from '@babylonjs/core/Loading/sceneLoader.js';
import { Scene as BabylonScene } from '@babylonjs/core/scene.js';
import '@babylonjs/loaders/glTF/index.js';
import { describe, expect, it } from 'vitest';
import { createChannel } from '../../src/core/Channel.js';
import { Evaluator } from '../../src/core/Evaluator.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import { DEFAULT_RENDER } from '../../src/core/RenderSettings.js';
import { BLENDER_NAME_BYTES } from '../../src/core/uniqueNames.js';
import { exportGltf } from '../../src/three/gltf/exportGltf.js';
import { blenderReference } from '../support/blender.js';
import { addObject } from '../support/gltfScene.js';

/** The JSON chunk of a .glb. */
function gltfJson(bytes: Uint8Array): { nodes: { name: string; mesh?: number; children?: number[]; extensions?: Record<string, { visible?: boolean }> }[]; cameras: { perspective: { aspectRatio: number } }[]; extensionsUsed?: string[] } {
  const length = new DataView(bytes.buffer, bytes.byteOffset).getUint32(12, true);
  return JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + length)));
}

const utf8Bytes = (name: string) => new TextEncoder().encode(name).length;
const LONG = 'Hauptfigur_Oberkörper_Schulter_links_Kontrollobjekt_für_Animation_';

/**
 * Objects whose names Blender would cut and merge: two long names that differ only past 63 bytes (one of them with
 * two-byte letters at the cut), a long name of four-byte characters, and "Ball.mesh" beside a Ball with a pivot,
 * whose content node is named after it.
 */
function namesScene(): Scene {
  const scene = new Scene();
  scene.setTime({ frameStart: 0, frameEnd: 10, framesPerSecond: 24 });
  for (const name of [`${LONG}A`, `${LONG}B`, '🎬'.repeat(20), 'Ball.mesh']) addObject(scene, 'Cube', { name });
  addObject(scene, 'Sphere', { name: 'Ball', pivot: { x: 0, y: 0.5, z: 0 } });
  return scene;
}

describe('the nodes of an exported file, as other programs read them', () => {
  it('are named uniquely within the 63 bytes of a name Blender keeps, and Blender imports every one of them', () => {
    const bytes = exportGltf(namesScene()).bytes;
    const names = gltfJson(bytes).nodes.map((n) => n.name);
    expect(new Set(names).size).toBe(names.length);
    for (const name of names) {
      expect(utf8Bytes(name)).toBeLessThanOrEqual(BLENDER_NAME_BYTES);
      // Cut between characters: no half of a pair of UTF-16 units, nothing the encoder replaces.
      expect(new TextDecoder().decode(new TextEncoder().encode(name))).toBe(name);
    }
    expect(names).toContain('Ball.mesh');
    expect(names.filter((n) => n.startsWith('Ball.mesh')).length).toBe(2);
    const file = join(mkdtempSync(join(tmpdir(), 'apg-names-')), 'names.glb');
    writeFileSync(file, bytes);
    const { data: imported } = blenderReference<string[]>('scripts/blender-gltf-names.py', 'test/reference/blender-gltf-names.json', [file]);
    expect(imported).toEqual([...names].sort());
  });

  it('jump at their keys in Blender too: a CONSTANT key shows its value on its own frame, whatever the range and rate', () => {
    // Translation X jumps at frames 24 and 97; Y eases along, so the translation is sampled, not a STEP track.
    for (const [start, fps] of [
      [-10, 24],
      [1, 30],
    ] as const) {
      const scene = new Scene();
      scene.setTime({ frameStart: start, frameEnd: 120, framesPerSecond: fps });
      addObject(scene, 'Cube', { name: 'Jumper' }, {
        TRANSLATE_X: [
          [0, 0, 'CONSTANT'],
          [24, 5, 'CONSTANT'],
          [97, 2, 'CONSTANT'],
        ],
        TRANSLATE_Y: [
          [0, 0],
          [48, 3],
        ],
      });
      const file = join(mkdtempSync(join(tmpdir(), 'apg-jump-')), 'jump.glb');
      writeFileSync(file, exportGltf(scene).bytes);
      // Blender's frame f is the file's time f / fps: the editor's frame start + f.
      const frames = 120 - start;
      const { data } = blenderReference<[number, number, number][]>('scripts/blender-gltf-frames.py', `test/reference/blender-gltf-jumps-${start}-${fps}.json`, [file, 'Jumper', String(fps), '0', String(frames)]);
      const x = data.map(([value]) => value);
      const expected = x.map((_, f) => (f + start < 24 ? 0 : f + start < 97 ? 5 : 2));
      for (let f = 0; f <= frames; f++) expect(Math.abs(x[f]! - expected[f]!), `frame ${f + start} at ${fps} fps`).toBeLessThan(1e-5);
    }
  });

  it('show a Bezier curve in Blender as in the editor at every whole frame, its tangents being dropped there', () => {
    // Bezier keys whose time handles sit at thirds: a CUBICSPLINE track at the keys would be exact in engines that
    // honour its tangents, and off by up to 1.6 at whole frames in Blender, which sets its own handles.
    const scene = new Scene();
    scene.setTime({ frameStart: -10, frameEnd: 30, framesPerSecond: 24 });
    const key = (frame: number, value: number, before: number, after: number, slope: number) =>
      createKeyframe(scene.allocateId(), frame, value, {
        handle: 'FREE',
        inTangent: { x: -before / 3, y: (-before / 3) * slope * 8 },
        outTangent: { x: after / 3, y: (after / 3) * slope * 4 },
      });
    const channel = createChannel('TRANSLATE_Y', [key(-4, 0, 6, 10, 0.2), key(6, 3, 10, 14, -0.4), key(20, -1, 14, 6, 0.1)], 'LINEAR');
    const cube = new SceneObject(scene.allocateId(), 'Cube', { name: 'Curve' }, [null, channel]);
    scene.insertObject(cube);
    const file = join(mkdtempSync(join(tmpdir(), 'apg-curve-')), 'curve.glb');
    writeFileSync(file, exportGltf(scene).bytes);
    const { data } = blenderReference<[number, number, number][]>('scripts/blender-gltf-frames.py', 'test/reference/blender-gltf-bezier.json', [file, 'Curve', '24', '0', '40']);
    const evaluator = new Evaluator(scene);
    data.forEach(([, y], f) => expect(Math.abs(y - evaluator.evaluateChannel(cube.id, 'TRANSLATE_Y', f - 10)), `frame ${f - 10}`).toBeLessThan(1e-5 * 10));
  });

  it("give cameras the aspect of the scene's render settings", () => {
    const scene = new Scene();
    scene.setTime({ frameStart: 0, frameEnd: 10, framesPerSecond: 24 });
    scene.setRender({ ...DEFAULT_RENDER, width: 640, height: 360 });
    addObject(scene, 'Camera', { name: 'Camera' });
    expect(gltfJson(exportGltf(scene).bytes).cameras[0]!.perspective.aspectRatio).toBeCloseTo(16 / 9, 12);
    scene.setRender({ ...DEFAULT_RENDER, width: 1000, height: 1000 });
    expect(gltfJson(exportGltf(scene).bytes).cameras[0]!.perspective.aspectRatio).toBe(1);
  });

  it('hide hidden objects through KHR_node_visibility, in Babylon.js too, and a hidden parent still shows its children', async () => {
    const scene = new Scene();
    scene.setTime({ frameStart: 0, frameEnd: 10, framesPerSecond: 24 });
    addObject(scene, 'Cube', { name: 'Hidden', visible: false });
    const parent = addObject(scene, 'Cube', { name: 'HiddenParent', visible: false });
    addObject(scene, 'Sphere', { name: 'Child', parent: parent.id });
    addObject(scene, 'Sphere', { name: 'Shown' });
    const bytes = exportGltf(scene, { includeHidden: true }).bytes;
    const json = gltfJson(bytes);
    expect(json.extensionsUsed).toContain('KHR_node_visibility');
    const node = (name: string) => json.nodes.find((n) => n.name === name)!;
    const hidden = (name: string) => node(name).extensions?.KHR_node_visibility?.visible === false;
    expect(hidden('Hidden')).toBe(true);
    // The hidden parent's own node stays visible (it carries the child); its mesh hangs below it, hidden.
    expect(hidden('HiddenParent')).toBe(false);
    expect(node('HiddenParent').mesh).toBeUndefined();
    expect(hidden('HiddenParent.mesh')).toBe(true);
    expect(hidden('Child') || hidden('Shown')).toBe(false);

    const engine = new NullEngine();
    const babylon = new BabylonScene(engine);
    try {
      await AppendSceneAsync(bytes, babylon, { pluginExtension: '.glb' });
      // What Babylon draws: its meshes with geometry, each visible or not, with its ancestors' visibility.
      const seen = (name: string) => {
        const mesh = babylon.meshes.find((m) => m.name.startsWith(name) && m.getTotalVertices() > 0)!;
        for (let at: { isVisible?: boolean; parent: unknown } | null = mesh; at; at = at.parent as typeof at) if (at.isVisible === false) return false;
        return true;
      };
      expect([seen('Hidden'), seen('HiddenParent.mesh'), seen('Child'), seen('Shown')]).toEqual([false, false, true, true]);
    } finally {
      babylon.dispose();
      engine.dispose();
    }
  });
});
