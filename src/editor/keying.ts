import { ChannelCommand } from '../core/commands/ChannelCommand.js';
import { type Command, CompositeCommand } from '../core/commands/Command.js';
import { SetObjectPropertiesCommand } from '../core/commands/ObjectCommands.js';
import { insertKey } from '../core/keyEdits.js';
import type { Scene } from '../core/Scene.js';
import { type ObjectProperties, channelSlot } from '../core/SceneObject.js';

/**
 * The keying policy: what an animator's edit of a channel value amounts to (Blender keeps this apart from its
 * editors, in keyframing.cc). With auto-key on, the edit keys the channel at the current frame. With it off, a
 * static channel's property changes, and an animated channel only shows the value until the frame changes.
 */

/** A new value for one channel of one object, as a field or a manipulator asks for it. */
export interface ChannelEdit {
  readonly id: number;
  /** Index in the object's channels (its kind's layout, kindChannels). */
  readonly channel: number;
  readonly value: number;
}

/** Static properties set along with an edit (the pivot, which has no channel). */
export interface PropertyEdit {
  readonly id: number;
  readonly properties: Partial<ObjectProperties>;
}

export interface KeyingPlan {
  /** What changes the document, or null when nothing does. */
  readonly command: Command | null;
  /** The edits of animated channels that are shown, not keyed. */
  readonly unkeyed: readonly ChannelEdit[];
}

export function planEdit(
  scene: Scene,
  frame: number,
  autoKey: boolean,
  edits: readonly ChannelEdit[],
  label: string,
  properties: readonly PropertyEdit[] = [],
): KeyingPlan {
  const commands: Command[] = [];
  const unkeyed: ChannelEdit[] = [];
  const statics = new Map<number, Partial<ObjectProperties>>(properties.map((p) => [p.id, { ...p.properties }]));
  for (const e of edits) {
    const object = scene.requireObject(e.id);
    const { property, component } = channelSlot(object.type, e.channel);
    const animated = object.channels[e.channel]!.keyCount > 0;
    if (autoKey) commands.push(keyCommand(e.id, e.channel, frame, e.value));
    else if (animated) unkeyed.push(e);
    else {
      // The component changes within its property's static value, after the edits of this plan before it.
      const changed = statics.get(e.id) ?? {};
      const values = [...property.read({ ...object.properties(), ...changed })];
      values[component] = e.value;
      statics.set(e.id, { ...changed, ...property.write(values) });
    }
  }
  for (const [id, changed] of statics) commands.push(new SetObjectPropertiesCommand(id, changed, label));
  const command = commands.length === 0 ? null : commands.length === 1 ? commands[0]! : new CompositeCommand(label, commands);
  return { command, unkeyed };
}

/** A key of `value` on a channel at `frame` (replacing a key on that frame). */
export function keyCommand(id: number, channel: number, frame: number, value: number): Command {
  return new ChannelCommand('Insert key', id, channel, (c, scene) => insertKey(c, scene.allocateId(), frame, value));
}
