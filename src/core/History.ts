import { type Command, CompositeCommand } from './commands/Command.js';
import type { Scene } from './Scene.js';

/** A state of the undo stack: its depth and the command on top. */
export interface SavePoint {
  readonly depth: number;
  readonly top: Command | null;
}

/**
 * The undo and redo stacks of a scene. Every change of the document goes through `execute` or a drag, so undo,
 * autosave and the unsaved-changes mark all follow from here.
 */
export class History {
  private readonly done: Command[] = [];
  private readonly undone: Command[] = [];
  private readonly listeners = new Set<() => void>();
  private activeDrag: Drag | null = null;
  /** Depth of the undo stack when the document was last saved; -1 when that state is no longer reachable. */
  private savedDepth = 0;
  /** Counts every step done, undone, redone or saved: tells watchers (autosave) that the document changed. */
  revision = 0;

  constructor(readonly scene: Scene) {}

  /** Whether there is a step to undo: a drag in progress is one (an undo cancels it). */
  get canUndo(): boolean {
    return this.done.length > 0 || this.activeDrag !== null;
  }

  get canRedo(): boolean {
    return this.undone.length > 0;
  }

  /** Whether a drag is in progress: another cannot begin until it ends. */
  get dragging(): boolean {
    return this.activeDrag !== null;
  }

  get undoLabel(): string | undefined {
    return this.done.at(-1)?.label;
  }

  get redoLabel(): string | undefined {
    return this.undone.at(-1)?.label;
  }

  /** True when the scene differs from what was last saved (or loaded). */
  get isModified(): boolean {
    return this.done.length !== this.savedDepth;
  }

  /** The document's state now, to be marked saved once a save that began now has completed. */
  savePoint(): SavePoint {
    return { depth: this.done.length, top: this.done.at(-1) ?? null };
  }

  /**
   * Marks the document as saved in the state of `point` (by default, now). Edits made while a save was being
   * written stay unsaved; if the saved state was undone and replaced, no state on the stacks is the saved one.
   */
  markSaved(point: SavePoint = this.savePoint()): void {
    const stillDone = point.depth <= this.done.length && (point.depth === 0 || this.done[point.depth - 1] === point.top);
    this.savedDepth = stillDone ? point.depth : -1;
    this.notify();
  }

  /** Marks the document as holding unsaved changes (a scene restored from an autosave, say). */
  markUnsaved(): void {
    this.savedDepth = -1;
    this.notify();
  }

  subscribe(listener: () => void): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  /** Applies a command and puts it on the undo stack; a command that throws leaves scene and history unchanged. */
  execute(command: Command): void {
    this.assertNoDrag();
    command.apply(this.scene);
    this.push(command);
  }

  /**
   * Undoes the last step. A drag in progress is the step an undo means: it is cancelled, as Escape cancels it, and
   * nothing before it is undone.
   */
  undo(): boolean {
    if (this.activeDrag) {
      this.activeDrag.cancel();
      return true;
    }
    const command = this.done.pop();
    if (!command) return false;
    command.revert(this.scene);
    this.undone.push(command);
    this.notify();
    return true;
  }

  /** Redoes the last undone step; a drag in progress is cancelled first, as Escape cancels it. */
  redo(): boolean {
    this.activeDrag?.cancel();
    const command = this.undone.pop();
    if (!command) return false;
    command.apply(this.scene);
    this.done.push(command);
    this.notify();
    return true;
  }

  /**
   * Starts an interactive edit (a drag) that becomes one undo step. Each `update` replaces the previous update's
   * command, so build every update from the state at the start of the drag.
   */
  beginDrag(): Drag {
    this.assertNoDrag();
    const drag = new Drag(this.scene, (command) => {
      this.activeDrag = null;
      if (command) this.push(command);
    });
    this.activeDrag = drag;
    return drag;
  }

  /**
   * Makes the last `count` steps one, under `label`, as an edit of several parts is one in Blender (a duplicate and
   * the move of its copies). A save between them leaves no state of the history saved.
   */
  join(count: number, label: string): void {
    this.assertNoDrag();
    if (!Number.isInteger(count) || count < 2 || count > this.done.length) throw new RangeError(`cannot join ${count} of ${this.done.length} steps`);
    const depth = this.done.length;
    const parts = this.done.splice(depth - count, count);
    this.done.push(new CompositeCommand(label, parts));
    if (this.savedDepth > depth - count && this.savedDepth < depth) this.savedDepth = -1;
    else if (this.savedDepth === depth) this.savedDepth = this.done.length;
    this.notify();
  }

  private push(command: Command): void {
    if (this.savedDepth > this.done.length) this.savedDepth = -1;
    this.done.push(command);
    this.undone.length = 0;
    this.notify();
  }

  private assertNoDrag(): void {
    if (this.activeDrag) throw new Error('a drag is in progress: commit or cancel it first');
  }

  private notify(): void {
    this.revision++;
    for (const listener of this.listeners) listener();
  }
}

/** A drag in progress: its current command is applied to the scene, the history sees it only on commit. */
export class Drag {
  private current: Command | null = null;
  private ended = false;
  private readonly cancelListeners: (() => void)[] = [];

  constructor(
    private readonly scene: Scene,
    private readonly finish: (command: Command | null) => void,
  ) {}

  /** Shows `command` instead of the previous update. If it throws, the previous update stays in place. */
  update(command: Command): void {
    this.assertOpen();
    const previous = this.current;
    previous?.revert(this.scene);
    try {
      command.apply(this.scene);
    } catch (error) {
      previous?.apply(this.scene);
      throw error;
    }
    this.current = command;
  }

  /** Ends the drag; its last update becomes one step on the undo stack. */
  commit(): void {
    this.assertOpen();
    this.ended = true;
    this.finish(this.current);
  }

  /** Ends the drag and restores the scene as it was at its start; then the `onCancel` listeners hear of it. */
  cancel(): void {
    this.assertOpen();
    this.current?.revert(this.scene);
    this.current = null;
    this.ended = true;
    this.finish(null);
    for (const listener of this.cancelListeners) listener();
  }

  /**
   * Calls `listener` when the drag is cancelled, by whoever cancels it: its owner (Escape), or an undo pressed in
   * the middle of it. What follows the pointer for the drag stops there.
   */
  onCancel(listener: () => void): void {
    this.cancelListeners.push(listener);
  }

  private assertOpen(): void {
    if (this.ended) throw new Error('this drag has ended');
  }
}
