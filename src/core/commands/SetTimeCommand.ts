import { type Scene, type SceneTime, checkTime } from '../Scene.js';
import type { Command } from './Command.js';

/** Sets the frame range and/or frames per second. Keys outside the new range are kept, as in the seed. */
export class SetTimeCommand implements Command {
  readonly label = 'Set frame range';
  private before: SceneTime | null = null;

  constructor(private readonly time: Partial<SceneTime>) {}

  apply(scene: Scene): void {
    const next = { ...scene.time, ...this.time };
    checkTime(next);
    this.before = scene.time;
    scene.setTime(next);
  }

  revert(scene: Scene): void {
    scene.setTime(this.before!);
  }
}
