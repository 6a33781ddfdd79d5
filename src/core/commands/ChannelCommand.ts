import { type Channel } from '../Channel.js';
import type { Scene } from '../Scene.js';
import type { ChannelType } from '../types.js';
import type { Command } from './Command.js';

/**
 * Replaces one channel of one object with a new version built from the current one. Every key edit (insert, move,
 * delete, tangents, handle types, interpolation, extrapolation) is one of these: `edit` is run on the first apply,
 * the old and new channels are kept, and undo and redo swap them.
 */
export class ChannelCommand implements Command {
  private before: Channel | null = null;
  private after: Channel | null = null;

  constructor(
    readonly label: string,
    readonly objectId: number,
    readonly channel: ChannelType,
    private readonly edit: (channel: Channel, scene: Scene) => Channel,
  ) {}

  apply(scene: Scene): void {
    const current = scene.requireObject(this.objectId).channel(this.channel);
    const next = this.after ?? this.edit(current, scene);
    scene.setChannel(this.objectId, next);
    this.before = current;
    this.after = next;
  }

  revert(scene: Scene): void {
    scene.setChannel(this.objectId, this.before!);
  }
}
