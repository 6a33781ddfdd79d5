import { type Channel, ChannelError } from '../Channel.js';
import { type RetimedKeys, checkFrames, checkTimeScale, insertTime, moveKeysInTime, scaleKeysInTime } from '../retime.js';
import type { Scene } from '../Scene.js';
import { channelIndex } from '../SceneObject.js';
import type { ChannelRef } from '../types.js';
import type { Command } from './Command.js';

/** Keys chosen in one channel of one object. */
export interface KeySelection {
  readonly objectId: number;
  readonly channel: ChannelRef;
  readonly keyIds: ReadonlySet<number>;
}

/** Which keys a retiming moves: every key of the given objects (or of all objects), or the keys chosen per channel. */
export type RetimeScope = { readonly objects: 'all' | readonly number[] } | { readonly keys: readonly KeySelection[] };

export const ALL_OBJECTS: RetimeScope = Object.freeze({ objects: 'all' });

interface ChannelChange {
  readonly objectId: number;
  readonly channel: number;
  readonly before: Channel;
  readonly after: Channel;
}

/**
 * Retimes keys across objects and channels as one step. Every channel's new version is built, and so every rule
 * checked, before any channel is replaced: a refused retiming changes nothing. The first apply decides the new
 * channels; redo and undo swap them. `checkArguments` refuses bad arguments even where there are no keys to retime.
 */
export class RetimeCommand implements Command {
  private changes: readonly ChannelChange[] | null = null;

  constructor(
    readonly label: string,
    private readonly scope: RetimeScope,
    private readonly retime: (channel: Channel, keys: RetimedKeys) => Channel,
    private readonly checkArguments: () => void,
  ) {}

  apply(scene: Scene): void {
    this.checkArguments();
    const changes = this.changes ?? this.plan(scene);
    let done = 0;
    try {
      for (const change of changes) {
        scene.setChannel(change.objectId, change.after);
        done++;
      }
    } catch (error) {
      for (let i = done - 1; i >= 0; i--) scene.setChannel(changes[i]!.objectId, changes[i]!.before);
      throw error;
    }
    this.changes = changes;
  }

  revert(scene: Scene): void {
    const changes = this.changes!;
    for (let i = changes.length - 1; i >= 0; i--) scene.setChannel(changes[i]!.objectId, changes[i]!.before);
  }

  private plan(scene: Scene): ChannelChange[] {
    const changes: ChannelChange[] = [];
    for (const { objectId, channel, keys } of this.targets(scene)) {
      const object = scene.requireObject(objectId);
      const before = object.channels[channel]!;
      let after: Channel;
      try {
        after = this.retime(before, keys);
      } catch (error) {
        // The channel's rules name the channel; the scene has many, so say whose it is.
        if (error instanceof ChannelError) throw new ChannelError(`object ${objectId} "${object.name}", ${error.message}`, error.frame);
        throw error;
      }
      if (after !== before) changes.push({ objectId, channel, before, after });
    }
    return changes;
  }

  /** The channels to retime and their keys, each channel once (keys chosen twice are merged). */
  private targets(scene: Scene): { objectId: number; channel: number; keys: RetimedKeys }[] {
    if ('objects' in this.scope) {
      const ids = this.scope.objects === 'all' ? scene.objects.map((o) => o.id) : [...new Set(this.scope.objects)];
      return ids.flatMap((objectId) =>
        scene
          .requireObject(objectId)
          .channels.flatMap((c, channel) => (c.keyCount > 0 ? [{ objectId, channel, keys: 'all' as const }] : [])),
      );
    }
    const chosen = new Map<string, { objectId: number; channel: number; keys: Set<number> }>();
    for (const selection of this.scope.keys) {
      const channel = channelIndex(scene.requireObject(selection.objectId).type, selection.channel);
      const id = `${selection.objectId}:${channel}`;
      const target = chosen.get(id) ?? { objectId: selection.objectId, channel, keys: new Set<number>() };
      for (const key of selection.keyIds) target.keys.add(key);
      chosen.set(id, target);
    }
    return [...chosen.values()];
  }
}

/** Moves keys in time by `offset` frames (Blender's G in the dope sheet). */
export class MoveKeysInTimeCommand extends RetimeCommand {
  constructor(scope: RetimeScope, offset: number) {
    super(
      'Move keys in time',
      scope,
      (channel, keys) => moveKeysInTime(channel, keys, offset),
      () => checkFrames('a time offset', offset),
    );
  }
}

/** Scales keys in time by `factor` about the frame `about` (Blender's S in the dope sheet), keeping each curve's shape. */
export class ScaleKeysInTimeCommand extends RetimeCommand {
  constructor(scope: RetimeScope, factor: number, about: number) {
    super(
      'Scale keys in time',
      scope,
      (channel, keys) => scaleKeysInTime(channel, keys, factor, about),
      () => {
        checkTimeScale(factor);
        checkFrames('the frame to scale about', about);
      },
    );
  }
}

/**
 * Inserts `frames` frames of time at `frame` in the given objects (or all): their keys on or after it move, keys
 * before it stay. Negative `frames` removes time, refused where a key would reach or pass a key that stays.
 */
export class InsertTimeCommand extends RetimeCommand {
  constructor(frame: number, frames: number, objects: 'all' | readonly number[] = 'all') {
    super(
      frames < 0 ? 'Remove time' : 'Insert time',
      { objects },
      (channel) => insertTime(channel, frame, frames),
      () => {
        checkFrames('the frame to insert time at', frame);
        checkFrames('the time to insert', frames);
      },
    );
  }
}
