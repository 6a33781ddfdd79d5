import { ChannelCommand } from '../core/commands/ChannelCommand.js';
import { type Command, CompositeCommand } from '../core/commands/Command.js';
import { keyIndexAtFrame } from '../core/Channel.js';
import { Evaluator } from '../core/Evaluator.js';
import { History } from '../core/History.js';
import { deleteKeys } from '../core/keyEdits.js';
import { SetObjectPropertiesCommand } from '../core/commands/ObjectCommands.js';
import { nameProblem } from '../core/limits.js';
import { type ClearParentMode, type ParentMode, clearParentCommand, parentCommand } from '../core/commands/ParentCommands.js';
import { transformValues } from '../core/localTransform.js';
import { type Scene, SceneError } from '../core/Scene.js';
import { type ScenePose, scenePose } from '../core/scenePose.js';
import { PROPERTIES } from '../core/properties.js';
import { convertRotation, rotationProperty } from '../core/rotationModes.js';
import type { ObjectProperties, SceneObject } from '../core/SceneObject.js';
import type { RotationMode } from '../core/types.js';
import { EditDrag } from './EditDrag.js';
import type { Keymap } from './keymap.js';
import { type ChannelEdit, type KeyingPlan, type PropertyEdit, keyCommand, planEdit } from './keying.js';
import { PathEditing } from './PathEditing.js';
import { MotionPaths } from './MotionPaths.js';
import { Selection } from './Selection.js';
import { Notices } from './Notices.js';
import { propertyChannels } from './shownProperties.js';
import { uniqueName } from '../core/uniqueNames.js';

export type Tool = 'select' | 'translate' | 'rotate' | 'scale' | 'pivot';

export type Orientation = 'global' | 'local';

export interface FrameRange {
  readonly start: number;
  readonly end: number;
}

/** The editor's own state (not the document's): kept, not undoable. */
interface EditorState {
  readonly tool: Tool;
  readonly autoKey: boolean;
  /** The axes the manipulator moves and turns along: the world's, or the active object's own (Blender's Global and Local). */
  readonly orientation: Orientation;
  readonly playing: boolean;
  readonly loop: boolean;
  readonly fileName: string | null;
  readonly viewRange: FrameRange;
  readonly keymap: Keymap;
}

/** What a channel's field shows about it. */
export type ChannelState = 'static' | 'animated' | 'keyed' | 'changed';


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
  /** Before the parts below: they subscribe to these as they are made. */
  private readonly documentListeners = new Set<() => void>();
  private readonly listeners = new Set<() => void>();
  readonly selection = new Selection();
  /** Every error and refusal the editor says, for the views to show. */
  readonly notices = new Notices();
  /** The paths of the selected objects' pivots, for the viewport to draw. */
  readonly motionPaths = new MotionPaths(this);
  /** A path's edit mode: the path edited and its selected points and handles. */
  readonly pathEditing = new PathEditing(this);
  private state: EditorState = { tool: 'translate', autoKey: false, orientation: 'global', playing: false, loop: true, fileName: null, viewRange: { start: 0, end: 48 }, keymap: 'maya' };
  /**
   * Values shown instead of the curve until the frame changes (Blender's behaviour without auto-key), by object id
   * and then channel index.
   */
  private readonly overrides = new Map<number, Map<number, number>>();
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
    this.overrides.clear();
    this.selection.apply([], 'replace');
    this.state = { ...this.state, fileName, viewRange: { start: scene.time.frameStart, end: scene.time.frameEnd } };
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
    for (const listener of this.documentListeners) listener();
    this.changed();
  }

  /**
   * Hears when another document has been opened: what the key editors, motion paths and other parts of the editor
   * keep of the one before (selected keys, hidden curves, pinned paths) names its ids, which mean other things now.
   */
  subscribeDocument(listener: () => void): () => void {
    this.documentListeners.add(listener);
    return () => this.documentListeners.delete(listener);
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
      // Every view hears of the change even when one of them fails on it: a view left behind would show another
      // document than the rest. The failure is raised afterwards, where the page reports errors.
      for (const listener of this.listeners) {
        try {
          listener();
        } catch (error) {
          queueMicrotask(() => {
            throw error;
          });
        }
      }
    });
  }

  get frame(): number {
    return this.scene.frameCurrent;
  }

  setFrame(frame: number): void {
    this.scene.setFrameCurrent(frame);
  }

  get tool(): Tool {
    return this.state.tool;
  }

  get autoKey(): boolean {
    return this.state.autoKey;
  }

  /** Whether playback runs; Playback sets it. */
  get playing(): boolean {
    return this.state.playing;
  }

  get loop(): boolean {
    return this.state.loop;
  }

  /** The open file's name, or null for a scene never saved. */
  get fileName(): string | null {
    return this.state.fileName;
  }

  /** Frames shown by the timeline; may be narrower than the scene's range (changes outside it are kept). */
  get viewRange(): FrameRange {
    return this.state.viewRange;
  }

  /** The key bindings in use: Maya's or Blender's. */
  get keymap(): Keymap {
    return this.state.keymap;
  }

  setKeymap(keymap: Keymap): void {
    this.setState({ keymap });
  }

  setTool(tool: Tool): void {
    this.setState({ tool });
  }

  get orientation(): Orientation {
    return this.state.orientation;
  }

  setOrientation(orientation: Orientation): void {
    this.setState({ orientation });
  }

  setAutoKey(autoKey: boolean): void {
    this.setState({ autoKey });
  }

  setPlaying(playing: boolean): void {
    this.setState({ playing });
  }

  setLoop(loop: boolean): void {
    this.setState({ loop });
  }

  setFileName(fileName: string | null): void {
    this.setState({ fileName });
  }

  /** Shows `start`..`end` in the timeline, kept inside the scene's range. */
  setViewRange(start: number, end: number): void {
    const { frameStart, frameEnd } = this.scene.time;
    this.setState({ viewRange: { start: Math.max(frameStart, Math.min(start, end)), end: Math.min(frameEnd, Math.max(start, end)) } });
  }

  /** One frame on (1) or back (-1) from the current one, to a whole frame, inside the timeline's range. */
  stepFrame(direction: 1 | -1): void {
    const { start, end } = this.viewRange;
    this.setFrame(direction > 0 ? Math.min(end, Math.floor(this.frame) + 1) : Math.max(start, Math.ceil(this.frame) - 1));
  }

  private setState(change: Partial<EditorState>): void {
    this.state = { ...this.state, ...change };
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

  /**
   * Renames an object as one undo step, to a name no other object has: a name taken becomes its next free number, as
   * Blender makes it ("Ball" beside a "Ball" is "Ball.001"). An empty name or one the file cannot hold is refused
   * with a SceneError that says why, and changes nothing.
   */
  rename(id: number, name: string): void {
    const problem = name.trim() === '' ? 'a name may not be empty' : nameProblem(name);
    if (problem !== null) throw new SceneError(problem);
    const taken = new Set(this.scene.objects.filter((o) => o.id !== id).map((o) => o.name));
    const unique = uniqueName(name, taken);
    if (this.scene.requireObject(id).name !== unique) this.execute(new SetObjectPropertiesCommand(id, { name: unique }, 'Rename'));
  }

  /**
   * Turns an object by another rotation mode (an Euler order or the quaternion) as one undo step, keeping its pose at
   * the current frame: the rotation it shows now is said in the new mode's channels, as an edit of them under the
   * keying policy (static values change; animated ones show the values until the frame changes, or are keyed with
   * auto-key on).
   */
  setRotationMode(id: number, mode: RotationMode): void {
    const object = this.scene.requireObject(id);
    if (object.rotationMode === mode) return;
    const from = propertyChannels(object, PROPERTIES[rotationProperty(object.rotationMode)]);
    const to = propertyChannels(object, PROPERTIES[rotationProperty(mode)]);
    const shown = from.map((c) => this.channelValue(id, c));
    const reference = to.map((c) => this.channelValue(id, c));
    // A kind that does not turn has no rotation to carry over.
    const values = from.length === 0 || to.length === 0 ? [] : convertRotation(object.rotationMode, shown, mode, reference);
    const edits = values.map((value, i) => ({ id, channel: to[i]!, value }));
    const { command, unkeyed } = this.planEdit(edits, 'Set rotation mode', [{ id, properties: { rotationMode: mode } }]);
    if (command) this.history.execute(command);
    this.showUnkeyed(unkeyed);
  }

  /** The scene's pose at the current frame as it is shown, with the changes not keyed yet. */
  pose(): ScenePose {
    return scenePose(this.scene, this.evaluator, this.frame, (values) => this.applyOverrides(values));
  }

  /**
   * Parents objects to `parentId` as one undo step (Ctrl+P, a drop on a row of the outliner, the Parent field), or
   * refuses with the reason (a loop) and changes nothing.
   */
  parent(ids: readonly number[], parentId: number, mode: ParentMode): void {
    this.execute(parentCommand(this.scene, this.pose(), ids, parentId, mode));
  }

  /**
   * Clears the parents of objects as one undo step (Alt+P). Clear and Keep Transformation sets the objects'
   * translation, rotation and scale to where they were, as an edit under the keying policy: keys with auto-key on, a
   * change shown until the frame changes on animated channels, as Blender's does.
   */
  clearParent(ids: readonly number[], mode: ClearParentMode): void {
    if (mode !== 'keep-transform') {
      this.execute(clearParentCommand(this.scene, this.pose(), ids, mode));
      return;
    }
    const pose = this.pose();
    const objects = ids.map((id) => this.scene.requireObject(id)).filter((o) => o.parent !== null);
    if (objects.length === 0) throw new SceneError('none of the selected objects has a parent');
    const edits: ChannelEdit[] = [];
    for (const object of objects) {
      const values = transformValues(object, pose.world(object.id), 0);
      for (const property of Object.values(PROPERTIES)) {
        if (values[property.name] === undefined) continue;
        const shown = property.read(values as ObjectProperties);
        propertyChannels(object, property).forEach((channel, i) => edits.push({ id: object.id, channel, value: shown[i]! }));
      }
    }
    const properties = objects.map((o) => ({ id: o.id, properties: { parent: null, parentInverse: null } }));
    const { command, unkeyed } = this.planEdit(edits, 'Clear Parent and Keep Transformation', properties);
    if (command) this.history.execute(command);
    this.showUnkeyed(unkeyed);
  }

  /** The value a channel shows at the current frame: an unkeyed change, or the curve, or the static value. */
  channelValue(id: number, channel: number): number {
    return this.overrides.get(id)?.get(channel) ?? this.evaluator.evaluateChannel(id, channel, this.frame);
  }

  /** Writes the overrides into the evaluated values of a frame (the evaluator's layout, objectOffsets). */
  applyOverrides(values: Float64Array): void {
    for (const [id, channels] of this.overrides) {
      if (this.scene.object(id) === undefined) continue;
      const offset = this.evaluator.offsetOf(id);
      for (const [channel, value] of channels) values[offset + channel] = value;
    }
  }

  channelState(id: number, channel: number): ChannelState {
    const keys = this.scene.requireObject(id).channels[channel]!;
    if (keys.keyCount === 0) return 'static';
    if (this.overrides.get(id)?.has(channel)) return 'changed';
    return keyIndexAtFrame(keys, this.frame) >= 0 ? 'keyed' : 'animated';
  }

  /**
   * Sets channel values as an animator's edit does: with auto-key on, keys at the current frame; otherwise a
   * static channel's property changes, and an animated channel shows the value until the frame changes.
   */
  edit(edits: readonly ChannelEdit[], label = 'Edit'): void {
    const { command, unkeyed } = this.planEdit(edits, label);
    if (command) this.history.execute(command);
    this.showUnkeyed(unkeyed);
  }

  /** An interactive edit (a drag) that becomes one undo step. */
  beginEdit(label: string): EditDrag {
    return new EditDrag(this, this.history.beginDrag(), label);
  }

  /** Keys channels at the current frame with the values they show. */
  keyChannels(id: number, channels: readonly number[]): void {
    const commands = channels.map((c) => keyCommand(id, c, this.frame, this.channelValue(id, c)));
    this.history.execute(new CompositeCommand('Insert keys', commands));
    for (const c of channels) this.deleteOverride(id, c);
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
      const keyId = channel.keyId(index);
      commands.push(new ChannelCommand('Delete key', id, c, (ch) => deleteKeys(ch, new Set([keyId]))));
    }
    if (commands.length > 0) this.history.execute(new CompositeCommand('Delete keys', commands));
  }

  /** @internal What an edit amounts to under the keying policy, at the current frame. */
  planEdit(edits: readonly ChannelEdit[], label: string, properties: readonly PropertyEdit[] = []): KeyingPlan {
    return planEdit(this.scene, this.frame, this.autoKey, edits, label, properties);
  }

  /** @internal Shows unkeyed values on animated channels, replacing those `previous` showed. */
  showUnkeyed(edits: readonly ChannelEdit[], previous: readonly ChannelEdit[] = []): void {
    for (const e of previous) this.deleteOverride(e.id, e.channel);
    for (const e of edits) {
      const channels = this.overrides.get(e.id) ?? new Map<number, number>();
      channels.set(e.channel, e.value);
      this.overrides.set(e.id, channels);
    }
    if (edits.length > 0 || previous.length > 0) {
      for (const listener of this.frameListeners) listener(this.frame);
      this.changed();
    }
  }

  private deleteOverride(id: number, channel: number): void {
    const channels = this.overrides.get(id);
    if (channels?.delete(channel) && channels.size === 0) this.overrides.delete(id);
  }

  private clampViewRange(): void {
    const { frameStart, frameEnd } = this.scene.time;
    const start = Math.max(frameStart, Math.min(this.viewRange.start, frameEnd));
    const end = Math.min(frameEnd, Math.max(this.viewRange.end, start));
    this.state = { ...this.state, viewRange: { start, end: end > start ? end : frameEnd } };
  }
}
