import { ConvertFrameRateCommand } from '../core/commands/ConvertFrameRateCommand.js';
import { ScaleKeysInTimeCommand } from '../core/commands/RetimeCommand.js';
import type { Scene } from '../core/Scene.js';
import { objectId, parseNumber } from './arguments.js';

/**
 * The `retime` command's edits of a loaded scene, through the commands the editor uses, so that the command line
 * refuses what the editor refuses (ChannelError, SceneError) and changes nothing then. Each returns what it did, for
 * the summary line.
 */

/** Scales the keys of the objects `objectIds` (all when none are given) in time by `scale` about frame `about` (0 by default). */
export function scaleSceneKeys(scene: Scene, scale: string, about: string | undefined, objectIds: readonly string[] | undefined): string {
  const factor = parseNumber('--scale', scale);
  const frame = about === undefined ? 0 : parseNumber('--about', about);
  const objects = objectIds === undefined ? ('all' as const) : objectIds.map((text) => objectId(scene, text));
  new ScaleKeysInTimeCommand({ objects }, factor, frame).apply(scene);
  const which = objectIds === undefined ? 'all objects' : `${objectIds.length === 1 ? 'object' : 'objects'} ${objectIds.join(', ')}`;
  return `keys of ${which} scaled in time by ${factor} about frame ${frame}`;
}

/** Converts the scene to `fps` frames per second, so that it plays the same in seconds. */
export function convertSceneFrameRate(scene: Scene, fps: string): string {
  const from = scene.time.framesPerSecond;
  const to = parseNumber('--fps', fps);
  new ConvertFrameRateCommand(to).apply(scene);
  return `converted from ${from} to ${to} fps`;
}
