import type { Scene } from '../Scene.js';

/**
 * One undoable change of the document. `apply` performs it (and, the first time, decides everything it needs, such
 * as new ids, so that a redo repeats it exactly); `revert` restores the scene as it was before. Either checks its
 * preconditions before changing anything and throws without a change when they fail.
 */
export interface Command {
  /** For menus and the history list: "Move keys", "Create Cube". */
  readonly label: string;
  apply(scene: Scene): void;
  revert(scene: Scene): void;
}

/** Several commands as one step, applied in order and reverted in reverse order. */
export class CompositeCommand implements Command {
  constructor(
    readonly label: string,
    private readonly parts: readonly Command[],
  ) {}

  apply(scene: Scene): void {
    let done = 0;
    try {
      for (const part of this.parts) {
        part.apply(scene);
        done++;
      }
    } catch (error) {
      // All or nothing: undo the parts that went through.
      for (let i = done - 1; i >= 0; i--) this.parts[i]!.revert(scene);
      throw error;
    }
  }

  revert(scene: Scene): void {
    for (let i = this.parts.length - 1; i >= 0; i--) this.parts[i]!.revert(scene);
  }
}
