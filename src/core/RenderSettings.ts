import { kind } from './kinds.js';
import type { Scene } from './Scene.js';
import type { SceneObject } from './SceneObject.js';
import { colorProblem } from './SceneObject.js';
import type { Color } from './types.js';

/**
 * How the scene is rendered, saved with it: the picture's size, the camera looked through, the background, and
 * what the picture shows. The viewport keeps its helpers whatever these say; renders (frames, video, the command
 * line) follow them.
 */
export interface RenderSettings {
  readonly width: number;
  readonly height: number;
  /** The camera rendered through; null (or an id that names no camera, say after it was deleted) is the scene's first camera. */
  readonly camera: number | null;
  /** In sRGB, each component from 0 to 1, as a colour picker shows it. */
  readonly background: Color;
  readonly antialias: boolean;
  /** Soft shadows from the key light, cast and received by every shape. */
  readonly shadows: boolean;
  /** Grid, axes, locators, camera bodies, motion paths and selection outlines in the picture too. */
  readonly helpers: boolean;
}

/** The smallest and largest picture: browsers draw at most 8,192 pixels a side on most machines, some 16,384. */
export const MIN_RENDER_SIZE = 16;
export const MAX_RENDER_SIZE = 16_384;

/** The fastest a video plays: encoders and containers count time in steps that a faster rate would fall between. */
export const MAX_VIDEO_FPS = 1000;

/** The editor's own background (#2a2d33), so that a render looks as the viewport does. */
export const DEFAULT_BACKGROUND: Color = { r: 42 / 255, g: 45 / 255, b: 51 / 255 };

export const DEFAULT_RENDER: RenderSettings = {
  width: 1280,
  height: 720,
  camera: null,
  background: DEFAULT_BACKGROUND,
  antialias: true,
  shadows: true,
  helpers: false,
};

/** Why these settings cannot be a scene's, or null when they can. The camera is checked against a scene by renderCamera. */
export function renderSettingsProblem(settings: Partial<RenderSettings>): string | null {
  for (const what of ['width', 'height'] as const) {
    const size = settings[what];
    if (size === undefined) continue;
    if (!Number.isInteger(size) || size < MIN_RENDER_SIZE || size > MAX_RENDER_SIZE) {
      return `the render ${what} must be a whole number of pixels from ${MIN_RENDER_SIZE} to ${MAX_RENDER_SIZE}, not ${size}`;
    }
  }
  if (settings.camera !== undefined && settings.camera !== null && !(Number.isSafeInteger(settings.camera) && settings.camera > 0)) {
    return `the render camera must be an object id, not ${settings.camera}`;
  }
  if (settings.background !== undefined) {
    const problem = colorProblem(settings.background);
    if (problem !== null) return `the render background: ${problem}`;
  }
  return null;
}

/**
 * The id of the camera a render looks through: the settings' camera while it names one, else the scene's first
 * camera, else null (the editor's view). Blender renders through the scene camera in the same way.
 */
export function renderCamera(scene: Scene, settings: RenderSettings = scene.render): number | null {
  const cameras = sceneCameras(scene);
  if (settings.camera !== null && cameras.some((o) => o.id === settings.camera)) return settings.camera;
  return cameras[0]?.id ?? null;
}

/** The scene's cameras, in the scene's order. */
export function sceneCameras(scene: Scene): SceneObject[] {
  return scene.objects.filter((o) => kind(o.type).role === 'camera');
}
