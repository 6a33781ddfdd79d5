/**
 * Builds the example scenes through the same commands the editor uses, and writes them to examples/.
 * Run: node --import tsx scripts/examples.ts
 */
import { writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { ChannelCommand } from '../src/core/commands/ChannelCommand.js';
import { CreateObjectCommand } from '../src/core/commands/ObjectCommands.js';
import { parentCommand } from '../src/core/commands/ParentCommands.js';
import { SetRenderCommand } from '../src/core/commands/SetRenderCommand.js';
import { Evaluator } from '../src/core/Evaluator.js';
import { scenePose } from '../src/core/scenePose.js';
import { SetTimeCommand } from '../src/core/commands/SetTimeCommand.js';
import { History } from '../src/core/History.js';
import { createKeyframe } from '../src/core/Keyframe.js';
import { Scene } from '../src/core/Scene.js';
import type { ObjectProperties } from '../src/core/SceneObject.js';
import { createChannel } from '../src/core/Channel.js';
import type { ChannelType, Color, Extrapolation, HandleType, Interpolation, ObjectType, Tangent } from '../src/core/types.js';
import { srgbFromLinear } from '../src/core/colour.js';
import { writeScene } from '../src/io/writeScene.js';

interface KeySpec {
  frame: number;
  value: number;
  handle?: HandleType;
  interpolation?: Interpolation;
  inTangent?: Tangent;
  outTangent?: Tangent;
}

/** The sRGB colour of linear components: these examples' colours were chosen in linear light. */
function lit(r: number, g: number, b: number): Color {
  return { r: srgbFromLinear(r), g: srgbFromLinear(g), b: srgbFromLinear(b) };
}

class SceneBuilder {
  readonly scene = new Scene();
  readonly history = new History(this.scene);

  create(type: ObjectType, properties: Partial<ObjectProperties>): number {
    const command = new CreateObjectCommand(this.scene, type, properties);
    this.history.execute(command);
    return command.objectId;
  }

  /** Parents `child` to `parent` keeping where it stands now, as Ctrl+P → Object (Keep Transform). */
  parent(child: number, parent: number): void {
    const evaluator = new Evaluator(this.scene);
    this.history.execute(parentCommand(this.scene, scenePose(this.scene, evaluator, this.scene.frameCurrent), [child], parent, 'keep-transform'));
    evaluator.dispose();
  }

  keys(objectId: number, channel: ChannelType, specs: KeySpec[], extrapolation: Extrapolation = 'CONSTANT'): void {
    this.history.execute(
      new ChannelCommand(`Key ${channel}`, objectId, channel, (_, scene) =>
        createChannel(
          channel,
          specs.map(({ frame, value, ...fields }) => createKeyframe(scene.allocateId(), frame, value, fields)),
          extrapolation,
        ),
      ),
    );
  }
}

/**
 * A ball bouncing across a floor, after the animation principles of the seed (4.2): a constant horizontal speed
 * with eased heights draws arcs; slow in and out at the tops; broken tangents give the sharp change of direction at
 * each contact; squash at contact and stretch just before and after it, about a pivot at the ball's bottom
 * (so the ball stays on the floor while it squashes).
 * A camera follows a locator that tracks the ball.
 */
export function bouncingBall(): Scene {
  const b = new SceneBuilder();
  b.history.execute(new SetTimeCommand({ frameStart: 0, frameEnd: 48, framesPerSecond: 24 }));
  b.create('Plane', { name: 'Floor', scale: { x: 16, y: 1, z: 6 }, color: lit(0.35, 0.37, 0.4) });
  const ball = b.create('Sphere', {
    name: 'Ball',
    color: lit(1, 0.5, 0),
    pivot: { x: 0, y: -0.5, z: 0 },
    translation: { x: -6, y: 4, z: 0 },
  });
  const linear = { interpolation: 'LINEAR' as const };
  b.keys(ball, 'TRANSLATE_X', [{ frame: 0, value: -6, ...linear }, { frame: 48, value: 6, ...linear }], 'LINEAR');
  // Falling h in 12 frames ends with speed 2h/12 per frame; the contact tangents (a third of 12 frames) carry it.
  const contact = (frame: number, fall: number, rise: number): KeySpec => ({
    frame,
    value: 0.5,
    handle: 'FREE',
    inTangent: { x: -4, y: (8 * fall) / 12 },
    outTangent: { x: 4, y: (8 * rise) / 12 },
  });
  b.keys(ball, 'TRANSLATE_Y', [
    { frame: 0, value: 4 },
    contact(12, 3.5, 2.5),
    { frame: 24, value: 3 },
    contact(36, 2.5, 1.5),
    { frame: 48, value: 2 },
  ]);
  const squash = (frame: number, y: number): [KeySpec, KeySpec] => {
    // Keep the volume: the other two axes scale by 1/sqrt(y).
    const xz = Math.round((1 / Math.sqrt(y)) * 1000) / 1000;
    return [
      { frame, value: y },
      { frame, value: xz },
    ];
  };
  const scaleFrames: [number, number][] = [
    [0, 1], [9, 1.18], [12, 0.6], [15, 1.15], [19, 1], [33, 1.12], [36, 0.7], [39, 1.1], [43, 1],
  ];
  const pairs = scaleFrames.map(([f, y]) => squash(f, y));
  b.keys(ball, 'SCALE_Y', pairs.map((p) => p[0]));
  b.keys(ball, 'SCALE_X', pairs.map((p) => p[1]));
  b.keys(ball, 'SCALE_Z', pairs.map((p) => p[1]));

  const locator = b.create('Locator', { name: 'Camera target', translation: { x: -3, y: 1.5, z: 0 } });
  b.keys(locator, 'TRANSLATE_X', [{ frame: 0, value: -3 }, { frame: 48, value: 3 }]);
  // 28 mm: about the 40° vertical view at 16:9 of cameras from before lenses.
  const camera = b.create('Camera', { name: 'Camera', translation: { x: -2, y: 3.5, z: 12 }, target: locator, lens: 28 });
  b.keys(camera, 'TRANSLATE_X', [{ frame: 0, value: -2 }, { frame: 48, value: 2 }]);
  b.history.execute(new SetRenderCommand({ camera }));
  return b.scene;
}

/** A teapot on a turntable, seen by a camera that circles a locator at the teapot: rotation and look-at. */
export function teapotTurntable(): Scene {
  const b = new SceneBuilder();
  b.history.execute(new SetTimeCommand({ frameStart: 1, frameEnd: 96, framesPerSecond: 24 }));
  const pot = b.create('Teapot', { name: 'Teapot', color: lit(0.85, 0.2, 0.25), translation: { x: 0, y: 0.75, z: 0 } });
  b.keys(pot, 'ROTATE_Y', [
    { frame: 1, value: 0, interpolation: 'LINEAR' },
    { frame: 96, value: 360, interpolation: 'LINEAR' },
  ], 'LINEAR');
  b.create('Cube', { name: 'Turntable', scale: { x: 3, y: 0.2, z: 3 }, translation: { x: 0, y: 0.1, z: 0 } });
  const locator = b.create('Locator', { name: 'Look here', translation: { x: 0, y: 1, z: 0 } });
  const camera = b.create('Camera', { name: 'Orbit camera', translation: { x: 0, y: 3, z: 8 }, target: locator, lens: 28 });
  b.keys(camera, 'TRANSLATE_X', [{ frame: 1, value: -6 }, { frame: 48, value: 6 }, { frame: 96, value: -6 }]);
  b.keys(camera, 'TRANSLATE_Y', [{ frame: 1, value: 2 }, { frame: 48, value: 4 }, { frame: 96, value: 2 }]);
  b.history.execute(new SetRenderCommand({ camera }));
  return b.scene;
}

/**
 * A sphere under a spot light that swells and dims, changing colour as it turns in quaternions, seen by a camera
 * that zooms in: colour, light, lens and quaternion rotation animated.
 */
export function stageLights(): Scene {
  const b = new SceneBuilder();
  b.history.execute(new SetTimeCommand({ frameStart: 0, frameEnd: 72, framesPerSecond: 24 }));
  b.create('Plane', { name: 'Stage', scale: { x: 12, y: 1, z: 12 } });
  const ball = b.create('Sphere', { name: 'Ball', translation: { x: 0, y: 1, z: 0 }, rotationMode: 'QUATERNION' });
  b.keys(ball, 'COLOR_R', [{ frame: 0, value: 0.9 }, { frame: 36, value: 0.2 }, { frame: 72, value: 0.9 }]);
  b.keys(ball, 'COLOR_G', [{ frame: 0, value: 0.3 }, { frame: 36, value: 0.6 }, { frame: 72, value: 0.3 }]);
  b.keys(ball, 'COLOR_B', [{ frame: 0, value: 0.1 }, { frame: 36, value: 0.9 }, { frame: 72, value: 0.1 }]);
  // Half a turn about Y: W from 1 to 0 while Y goes from 0 to 1, normalised in between.
  b.keys(ball, 'QUATERNION_W', [{ frame: 0, value: 1 }, { frame: 72, value: 0 }]);
  b.keys(ball, 'QUATERNION_Y', [{ frame: 0, value: 0 }, { frame: 72, value: 1 }]);
  const spot = b.create('SpotLight', { name: 'Spot', translation: { x: 0, y: 6, z: 0 }, rotation: { x: -90, y: 0, z: 0 }, spotSize: 50 });
  b.keys(spot, 'INTENSITY', [{ frame: 0, value: 20 }, { frame: 36, value: 150 }, { frame: 72, value: 20 }]);
  b.keys(spot, 'SPOT_SIZE', [{ frame: 0, value: 30 }, { frame: 36, value: 70 }, { frame: 72, value: 30 }]);
  b.create('PointLight', { name: 'Fill', translation: { x: -4, y: 3, z: 4 }, color: { r: 0.6, g: 0.7, b: 1 }, intensity: 15 });
  const locator = b.create('Locator', { name: 'Look here', translation: { x: 0, y: 1, z: 0 } });
  const camera = b.create('Camera', { name: 'Camera', translation: { x: 0, y: 3, z: 9 }, target: locator, lens: 24 });
  b.keys(camera, 'LENS', [{ frame: 0, value: 24 }, { frame: 72, value: 60 }]);
  b.history.execute(new SetRenderCommand({ camera }));
  return b.scene;
}

/**
 * A desk lamp of three joints that looks about and nods, its bulb a spot light: a hierarchy. Each arm turns about its
 * lower end (its pivot) and carries what is above it; each part was parented keeping where it stood (Ctrl+P → Keep
 * Transform), so the parent inverse undoes the arms' thin scales and the parts above are not stretched with them.
 */
export function deskLamp(): Scene {
  const b = new SceneBuilder();
  b.history.execute(new SetTimeCommand({ frameStart: 0, frameEnd: 96, framesPerSecond: 24 }));
  b.create('Plane', { name: 'Desk', scale: { x: 10, y: 1, z: 10 }, color: lit(0.35, 0.22, 0.12) });
  const metal = lit(0.75, 0.75, 0.78);
  const base = b.create('Cube', { name: 'Base', color: metal, translation: { x: 0, y: 0.08, z: 0 }, scale: { x: 1.2, y: 0.16, z: 1.2 } });
  // ZXY: the tilt about Z first, then the swivel about the upright.
  const lower = b.create('Cube', { name: 'Lower arm', color: metal, rotationMode: 'ZXY', pivot: { x: 0, y: -0.5, z: 0 }, translation: { x: 0, y: 0.66, z: 0 }, scale: { x: 0.12, y: 1.6, z: 0.12 } });
  const upper = b.create('Cube', { name: 'Upper arm', color: metal, pivot: { x: 0, y: -0.5, z: 0 }, translation: { x: 0, y: 2.26, z: 0 }, scale: { x: 0.1, y: 1.4, z: 0.1 } });
  const head = b.create('Sphere', { name: 'Shade', color: lit(0.8, 0.12, 0.1), translation: { x: 0, y: 3.16, z: 0 }, scale: { x: 0.5, y: 0.35, z: 0.5 } });
  const bulb = b.create('SpotLight', { name: 'Bulb', translation: { x: 0, y: 3.0, z: 0 }, rotation: { x: -90, y: 0, z: 0 }, spotSize: 60, intensity: 60, color: { r: 1, g: 0.9, b: 0.7 } });
  b.parent(lower, base);
  b.parent(upper, lower);
  b.parent(head, upper);
  b.parent(bulb, head);
  // The whole lamp swivels on its base; the joints nod and look.
  b.keys(lower, 'ROTATE_Y', [{ frame: 0, value: 0 }, { frame: 48, value: 120 }, { frame: 96, value: 0 }]);
  b.keys(lower, 'ROTATE_Z', [{ frame: 0, value: 15 }, { frame: 48, value: -25 }, { frame: 96, value: 15 }]);
  b.keys(upper, 'ROTATE_Z', [{ frame: 0, value: -70 }, { frame: 24, value: -30 }, { frame: 48, value: 40 }, { frame: 72, value: -10 }, { frame: 96, value: -70 }]);
  b.keys(head, 'ROTATE_Z', [{ frame: 0, value: 40 }, { frame: 48, value: -30 }, { frame: 96, value: 40 }]);
  b.create('PointLight', { name: 'Room', translation: { x: -4, y: 5, z: 5 }, intensity: 40 });
  const locator = b.create('Locator', { name: 'Look here', translation: { x: 0, y: 1.5, z: 0 } });
  const camera = b.create('Camera', { name: 'Camera', translation: { x: 4, y: 3.2, z: 6.5 }, target: locator, lens: 35 });
  b.history.execute(new SetRenderCommand({ camera }));
  return b.scene;
}

export const EXAMPLES: Record<string, () => Scene> = {
  'bouncing-ball.apg.xml': bouncingBall,
  'teapot-turntable.apg.xml': teapotTurntable,
  'stage-lights.apg.xml': stageLights,
  'desk-lamp.apg.xml': deskLamp,
};

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  for (const [file, build] of Object.entries(EXAMPLES)) {
    writeFileSync(new URL(`../examples/${file}`, import.meta.url), writeScene(build()));
    console.log(`wrote examples/${file}`);
  }
}
