import { ChannelCommand } from '../../core/commands/ChannelCommand.js';
import { type Command, CompositeCommand } from '../../core/commands/Command.js';
import { SetObjectPropertiesCommand } from '../../core/commands/ObjectCommands.js';
import { keyIndexAtFrame } from '../../core/Channel.js';
import { Evaluator } from '../../core/Evaluator.js';
import { type Drag, History } from '../../core/History.js';
import { deleteKeys, insertKey } from '../../core/keyEdits.js';
import type { Scene } from '../../core/Scene.js';
import type { ObjectProperties, SceneObject } from '../../core/SceneObject.js';
import { CHANNEL_TYPES, type Vec3 } from '../../core/types.js';
import { Selection } from './Selection.js';

export type Tool = 'select' | 'translate' | 'rotate' | 'scale' | 'pivot';

/** What a channel's field shows about it. */
export type ChannelState = 'static' | 'animated' | 'keyed' | 'changed';

/** A new value for one channel of one object, as a field or a manipulator asks for it. */
export interface ChannelEdit {
  readonly id: number;
  /** Index in CHANNEL_TYPES. */
  readonly channel: number;
  readonly value: number;
}

/** Static properties set along with an edit (the pivot, which has no channel). */
export interface PropertyEdit {
  readonly id: number;
  readonly properties: Partial<ObjectProperties>;
}

const VECTORS = ['translation', 'rotation', 'scale'] as const;
const AXES = ['x', 'y', 'z'] as const;

/**
 * The editor around one scene: its history and evaluator, the selection, the tool, auto-key and the values an
 * animator has changed on animated channels without keying them. No DOM here: views subscribe and draw.
 *
 * Two kinds of notification: `subscribe` for the document and editor state (panels re-render), `subscribeFrame`
 * for the current frame alone (the viewport and the frame counter follow it during playback).
 */
export class EditorSession {
  scene!: Scene;
  history!: History;
  evaluator!: Evaluator;
  readonly selection = new Selection();
  tool: Tool = 'translate';
  autoKey = false;
  playing = false;
  loop = true;
  fileName: string | null = null;
  /** Frames shown by the timeline; may be narrower than the scene's range (changes outside it are kept). */
  viewRange = { start: 0, end: 48 };
  /** Values shown instead of the curve until the frame changes (Blender's behaviour without auto-key). */
  private readonly overrides = new Map<number, number>();
  private readonly listeners = new Set<() => void>();
  private readonly frameListeners = new Set<(frame: number) => void>();
  private unsubscribeScene: (() => void) | null = null;
  private unsubscribeHistory: (() => void) | null = null;
  /** Increases with every change listeners should see; React reads it as the store's snapshot. */
  version = 0;
  private notifyPending = false;

  constructor(scene: Scene, fileName: string | null = null) {
    this.open(scene, fileName);
  }

  /** Makes `scene` the open document, with a fresh history. */
  open(scene: Scene, fileName: string | null): void {
    this.unsubscribeScene?.();
    this.unsubscribeHistory?.();
    this.evaluator?.dispose();
    this.scene = scene;
    this.history = new History(scene);
    this.evaluator = new Evaluator(scene);
    this.fileName = fileName;
    this.overrides.clear();
    this.selection.apply([], 'replace');
    this.viewRange = { start: scene.time.frameStart, end: scene.time.frameEnd };
    this.unsubscribeScene = scene.subscribe((change) => {
      if (change.kind === 'frame') {
        this.overrides.clear();
        for (const listener of this.frameListeners) listener(scene.frameCurrent);
        if (!this.playing) this.changed();
        return;
      }
      if (change.kind === 'objects' && this.selection.retain((id) => scene.object(id) !== undefined)) this.changed();
      if (change.kind === 'time') this.clampViewRange();
      this.changed();
    });
    this.unsubscribeHistory = this.history.subscribe(() => this.changed());
    this.changed();
  }

  subscribe(listener: () => void): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  subscribeFrame(listener: (frame: number) => void): () => void {
    this.frameListeners.add(listener);
    return () => this.frameListeners.delete(listener);
  }

  /**
   * Tells the views that editor state changed (also for state kept here, such as the tool). Listeners hear of it once
   * per task, at its end: one drag update of a thousand keys changes ninety channels, and the views should follow
   * once, not ninety times.
   */
  changed(): void {
    this.version++;
    if (this.notifyPending) return;
    this.notifyPending = true;
    queueMicrotask(() => {
      this.notifyPending = false;
      for (const listener of this.listeners) listener();
    });
  }

  get frame(): number {
    return this.scene.frameCurrent;
  }

  setFrame(frame: number): void {
    this.scene.setFrameCurrent(frame);
  }

  setTool(tool: Tool): void {
    this.tool = tool;
    this.changed();
  }

  setAutoKey(on: boolean): void {
    this.autoKey = on;
    this.changed();
  }

  select(ids: readonly number[], mode: 'replace' | 'toggle' = 'replace'): void {
    this.selection.apply(ids, mode);
    this.changed();
  }

  selectedObjects(): SceneObject[] {
    return this.selection.all.map((id) => this.scene.object(id)).filter((o): o is SceneObject => o !== undefined);
  }

  execute(command: Command): void {
    this.history.execute(command);
  }

  /** The value a channel shows at the current frame: an unkeyed change, or the curve, or the static value. */
  channelValue(id: number, channel: number): number {
    return this.overrides.get(overrideKey(id, channel)) ?? this.evaluator.evaluateChannel(id, CHANNEL_TYPES[channel]!, this.frame);
  }

  /** Writes the overrides into the evaluated values of a frame (object order of the evaluator). */
  applyOverrides(values: Float64Array): void {
    if (this.overrides.size === 0) return;
    const ids = this.evaluator.objectIds;
    for (const [key, value] of this.overrides) {
      const index = ids.indexOf(Math.floor(key / 16));
      if (index >= 0) values[index * 9 + (key % 16)] = value;
    }
  }

  channelState(id: number, channel: number): ChannelState {
    const keys = this.scene.requireObject(id).channels[channel]!;
    if (keys.keys.length === 0) return 'static';
    if (this.overrides.has(overrideKey(id, channel))) return 'changed';
    return keyIndexAtFrame(keys, this.frame) >= 0 ? 'keyed' : 'animated';
  }

  /**
   * Sets channel values as an animator's edit does: with auto-key on, keys at the current frame; otherwise a
   * static channel's property changes, and an animated channel shows the value until the frame changes.
   */
  edit(edits: readonly ChannelEdit[], label = 'Edit'): void {
    const { command, overrides } = this.planEdit(edits, label);
    if (command) this.history.execute(command);
    this.setOverrides(overrides);
  }

  /** An interactive edit (a drag) that becomes one undo step. */
  beginEdit(label: string): EditDrag {
    return new EditDrag(this, this.history.beginDrag(), label);
  }

  /** Keys channels at the current frame with the values they show. */
  keyChannels(id: number, channels: readonly number[]): void {
    const commands = channels.map((c) => this.keyCommand(id, c, this.channelValue(id, c)));
    this.history.execute(new CompositeCommand('Insert keys', commands));
    for (const c of channels) this.overrides.delete(overrideKey(id, c));
    this.changed();
  }

  /** Removes the keys of channels at the current frame. */
  unkeyChannels(id: number, channels: readonly number[]): void {
    const object = this.scene.requireObject(id);
    const commands: Command[] = [];
    for (const c of channels) {
      const channel = object.channels[c]!;
      const index = keyIndexAtFrame(channel, this.frame);
      if (index < 0) continue;
      const keyId = channel.keys[index]!.id;
      commands.push(new ChannelCommand('Delete key', id, CHANNEL_TYPES[c]!, (ch) => deleteKeys(ch, new Set([keyId]))));
    }
    if (commands.length > 0) this.history.execute(new CompositeCommand('Delete keys', commands));
  }

  /** @internal The command and overrides an edit amounts to. */
  planEdit(
    edits: readonly ChannelEdit[],
    label: string,
    properties: readonly PropertyEdit[] = [],
  ): { command: Command | null; overrides: [number, number][] } {
    const commands: Command[] = [];
    const overrides: [number, number][] = [];
    const statics = new Map<number, Partial<ObjectProperties>>(properties.map((p) => [p.id, { ...p.properties }]));
    for (const e of edits) {
      const object = this.scene.requireObject(e.id);
      const animated = object.channels[e.channel]!.keys.length > 0;
      if (this.autoKey) commands.push(this.keyCommand(e.id, e.channel, e.value));
      else if (animated) overrides.push([overrideKey(e.id, e.channel), e.value]);
      else {
        const properties = statics.get(e.id) ?? {};
        const vector = VECTORS[Math.floor(e.channel / 3)]!;
        const axis = AXES[e.channel % 3]!;
        const base: Vec3 = properties[vector] ?? object[vector];
        properties[vector] = { ...base, [axis]: e.value };
        statics.set(e.id, properties);
      }
    }
    for (const [id, properties] of statics) commands.push(new SetObjectPropertiesCommand(id, properties, label));
    const command = commands.length === 0 ? null : commands.length === 1 ? commands[0]! : new CompositeCommand(label, commands);
    return { command, overrides };
  }

  /** @internal */
  setOverrides(overrides: readonly [number, number][], previous: readonly [number, number][] = []): void {
    for (const [key] of previous) this.overrides.delete(key);
    for (const [key, value] of overrides) this.overrides.set(key, value);
    if (overrides.length > 0 || previous.length > 0) {
      for (const listener of this.frameListeners) listener(this.frame);
      this.changed();
    }
  }

  private keyCommand(id: number, channel: number, value: number): Command {
    const frame = this.frame;
    return new ChannelCommand('Insert key', id, CHANNEL_TYPES[channel]!, (c, scene) => insertKey(c, scene.allocateId(), frame, value));
  }

  private clampViewRange(): void {
    const { frameStart, frameEnd } = this.scene.time;
    const start = Math.max(frameStart, Math.min(this.viewRange.start, frameEnd));
    const end = Math.min(frameEnd, Math.max(this.viewRange.end, start));
    this.viewRange = { start, end: end > start ? end : frameEnd };
  }
}

/** A drag of fields or manipulators: each update replaces the last, commit makes it one undo step. */
export class EditDrag {
  private overrides: [number, number][] = [];

  constructor(
    private readonly session: EditorSession,
    private readonly drag: Drag,
    private readonly label: string,
  ) {}

  update(edits: readonly ChannelEdit[], properties: readonly PropertyEdit[] = []): void {
    const { command, overrides } = this.session.planEdit(edits, this.label, properties);
    if (command) this.drag.update(command);
    this.session.setOverrides(overrides, this.overrides);
    this.overrides = overrides;
  }

  commit(): void {
    this.drag.commit();
  }

  cancel(): void {
    this.drag.cancel();
    this.session.setOverrides([], this.overrides);
    this.overrides = [];
  }
}

function overrideKey(id: number, channel: number): number {
  return id * 16 + channel;
}
