import { type Channel } from '../Channel.js';
import type { Scene } from '../Scene.js';
import { channelIndex } from '../SceneObject.js';
import type { ChannelRef } from '../types.js';
import type { Command } from './Command.js';

/**
 * Replaces one channel of one object with a new version built from the current one. Every key edit (insert, move,
 * delete, tangents, handle types, interpolation, extrapolation) is one of these: `edit` is run on the first apply,
 * the old and new channels are kept, and undo and redo swap them.
 */
export class ChannelCommand implements Command {
  /** The channel as the command was given it, by name or index; resolved against the object's kind. */
  readonly channel: ChannelRef;
  private before: Channel | null = null;
  private after: Channel | null = null;

  constructor(
    readonly label: string,
    readonly objectId: number,
    channel: ChannelRef,
    private readonly edit: (channel: Channel, scene: Scene) => Channel,
  ) {
    this.channel = channel;
  }

  apply(scene: Scene): void {
    const object = scene.requireObject(this.objectId);
    const current = object.channels[channelIndex(object.type, this.channel)]!;
    const next = this.after ?? this.edit(current, scene);
    scene.setChannel(this.objectId, next);
    this.before = current;
    this.after = next;
  }

  revert(scene: Scene): void {
    scene.setChannel(this.objectId, this.before!);
  }
}
