import { type RenderSettings, renderSettingsProblem } from '../RenderSettings.js';
import { type Scene, SceneError } from '../Scene.js';
import type { Command } from './Command.js';

/** Changes some of the render settings, as one undo step. */
export class SetRenderCommand implements Command {
  readonly label = 'Change render settings';
  private before: RenderSettings | null = null;

  constructor(private readonly settings: Partial<RenderSettings>) {}

  apply(scene: Scene): void {
    const problem = renderSettingsProblem(this.settings);
    if (problem !== null) throw new SceneError(problem);
    this.before = scene.render;
    scene.setRender({ ...scene.render, ...this.settings });
  }

  revert(scene: Scene): void {
    scene.setRender(this.before!);
  }
}
