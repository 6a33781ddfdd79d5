import { Notifier } from './Notifier.js';
import { type Channel, ChannelError, keyIndexAtFrame } from '../core/Channel.js';
import { ChannelCommand } from '../core/commands/ChannelCommand.js';
import { type Command, CompositeCommand } from '../core/commands/Command.js';
import { InsertTimeCommand, type KeySelection, MoveKeysInTimeCommand, ScaleKeysInTimeCommand } from '../core/commands/RetimeCommand.js';
import type { Keyframe } from '../core/Keyframe.js';
import { type ChannelSlot, kind } from '../core/kinds.js';
import { type PropertyDefinition, PROPERTIES } from '../core/properties.js';
import { deleteKeys, duplicateKeys, pasteKeys, snapKeys } from '../core/keyEdits.js';
import { type SceneObject, channelIndex, keyingProblem } from '../core/SceneObject.js';
import type { ChannelType } from '../core/types.js';
import { DopeSheetView } from './DopeSheetView.js';
import type { EditorSession } from './EditorSession.js';
import type { GraphSession } from './GraphSession.js';
import { KeyColumns, SelectedColumns } from './KeyColumns.js';
import { propertyChannels } from './shownProperties.js';

export type RowKind = 'summary' | 'object' | 'group' | 'channel';

/**
 * One row of the dope sheet: the summary of all objects shown, an object, a group (a property of several components,
 * Translate or Colour) or a channel (a component, or a property of one: Focal Length).
 */
export interface DopeSheetRow {
  readonly kind: RowKind;
  /** Unique among the rows and the same when they are built anew, so that a row stays expanded. */
  readonly key: string;
  /** The row's full name: "Summary", "Ball", "Ball Translate", "Ball Translate Y", "Camera Focal Length". */
  readonly label: string;
  /** Indentation: 0 for the summary, 1 for an object, 3 for a channel in a group. */
  readonly depth: number;
  /** The object the row belongs to; null for the summary. */
  readonly object: SceneObject | null;
  /** A group's property and a channel's; null for the summary and objects. */
  readonly property: PropertyDefinition | null;
  /** A channel's place in its object's channels, property and name; null for the other rows. */
  readonly slot: ChannelSlot | null;
  /** The rows it stands for and shows when expanded; none for a channel. */
  readonly children: readonly DopeSheetRow[];
}

/** A diamond: its row, its frame and the keys it stands for. */
export interface Diamond {
  readonly row: DopeSheetRow;
  readonly frame: number;
  readonly ids: readonly number[];
}

/** The edits that follow the pointer: G, S, E and Shift+D. */
export type KeyTransform = 'move' | 'scale' | 'extend' | 'duplicate';

/** An edit following the pointer: one undo step when committed, nothing when cancelled. */
export interface KeyDrag {
  /** The pointer is over `pointerFrame`; `fine` leaves the keys where it puts them instead of on whole frames. */
  update(pointerFrame: number, fine: boolean): void;
  commit(): void;
  cancel(): void;
  /** Calls `listener` when the edit is cancelled, by its owner or by an undo in the middle of it. */
  onCancel(listener: () => void): void;
}

interface ClipboardEntry {
  readonly objectId: number;
  /** By name, so that keys paste onto the same channel of objects of other kinds. */
  readonly channel: ChannelType;
  readonly keys: readonly Keyframe[];
}

/** What a drag update applies when it changes nothing: the scene as the drag found it. */
const NOTHING: Command = new CompositeCommand('Nothing', []);

/**
 * The state and the edits of the dope sheet, without DOM: its rows (a summary, the objects, their properties in the
 * registry's order, a group for a property of several components, and the channels), which rows are expanded, hit
 * testing in frame and row space, selecting, and every edit as a command on the session's history. The key
 * selection is the graph editor's (GraphSession), so both editors and the timeline show the same keys selected;
 * snapping is its setting too. An edit a rule refuses (two keys on one frame) changes nothing and leaves its reason
 * in `message`.
 */
export class DopeSheetSession extends Notifier {
  readonly view = new DopeSheetView();
  /** Only the selected objects' keys, as Blender's "Only Show Selected" (on by default there too). */
  onlySelected = true;
  /** Why the last edit was refused, until the next edit. */
  message: string | null = null;
  /** Rows expanded or collapsed by the user, by key; the others are as `isExpanded` says by default. */
  private readonly expansion = new Map<string, boolean>();
  private clipboard: ClipboardEntry[] = [];
  private unsubscribeScene: (() => void) | null = null;
  /** The rows, built again when the objects shown, their names or which of their channels have keys change. */
  private tree: { summary: DopeSheetRow; objectSelection: readonly number[]; keyed: Map<number, string> } | null = null;
  /** The rows expanded rows show, in order: what is drawn from the top. */
  private shown: DopeSheetRow[] | null = null;
  /** Counts changes of keys and of the rows: merged columns older than it are checked again. */
  private contentVersion = 0;
  private readonly channelColumnCache = new Map<string, { channel: Channel; columns: KeyColumns }>();
  private readonly mergedColumnCache = new Map<string, { content: number; parts: readonly KeyColumns[]; columns: KeyColumns }>();
  private readonly selectedColumnCache = new Map<string, { selection: number; columns: KeyColumns; selected: SelectedColumns }>();

  constructor(readonly graph: GraphSession) {
    super();
    this.startDocument();
    this.session.subscribeDocument(() => this.startDocument());
  }

  get session(): EditorSession {
    return this.graph.session;
  }

  // Rows.

  /** The rows shown from the top: the summary first, then what each expanded row holds. */
  rows(): readonly DopeSheetRow[] {
    const summary = this.summary();
    if (this.shown === null) {
      const rows: DopeSheetRow[] = [];
      const add = (row: DopeSheetRow) => {
        rows.push(row);
        if (this.isExpanded(row)) for (const child of row.children) add(child);
      };
      add(summary);
      this.shown = rows;
    }
    return this.shown;
  }

  /** The row above all others: every key of the objects shown. */
  summary(): DopeSheetRow {
    const selection = this.session.selection.all;
    if (this.tree === null || (this.onlySelected && this.tree.objectSelection !== selection)) this.buildTree();
    return this.tree!.summary;
  }

  /** The objects shown: those with keys, and of them only the selected ones while `onlySelected` is on. */
  objects(): SceneObject[] {
    return this.summary().children.map((row) => row.object!);
  }

  /** Whether a row shows its children: by default the summary and the objects do, groups do not. */
  isExpanded(row: DopeSheetRow): boolean {
    return row.children.length > 0 && (this.expansion.get(row.key) ?? row.kind !== 'group');
  }

  toggleExpanded(row: DopeSheetRow): void {
    this.expansion.set(row.key, !this.isExpanded(row));
    this.shown = null;
    this.changed();
  }

  /** Expands every row, or collapses every row but the summary (so that the objects stay listed). */
  setAllExpanded(open: boolean): void {
    const visit = (row: DopeSheetRow) => {
      if (row.children.length === 0) return;
      this.expansion.set(row.key, open || row.kind === 'summary');
      row.children.forEach(visit);
    };
    visit(this.summary());
    this.shown = null;
    this.changed();
  }

  setOnlySelected(on: boolean): void {
    this.onlySelected = on;
    this.tree = null;
    this.shown = null;
    this.changed();
  }

  /** A row's diamonds and what lies between them, kept until its keys change. */
  columns(row: DopeSheetRow): KeyColumns {
    if (row.kind === 'channel') {
      const channel = row.object!.channels[row.slot!.index]!;
      const cached = this.channelColumnCache.get(row.key);
      if (cached && cached.channel === channel) return cached.columns;
      const columns = KeyColumns.ofChannel(channel);
      this.channelColumnCache.set(row.key, { channel, columns });
      return columns;
    }
    const cached = this.mergedColumnCache.get(row.key);
    if (cached && cached.content === this.contentVersion) return cached.columns;
    const parts = row.children.map((child) => this.columns(child));
    // Unchanged parts (a drag changes a few channels of a thousand objects) merge to what they merged to before.
    const same = cached !== undefined && cached.parts.length === parts.length && parts.every((p, i) => p === cached.parts[i]);
    const columns = same ? cached.columns : KeyColumns.merge(parts);
    this.mergedColumnCache.set(row.key, { content: this.contentVersion, parts, columns });
    return columns;
  }

  /** Which of a row's diamonds (and bars) are selected, kept until its keys or the key selection change. */
  selected(row: DopeSheetRow): SelectedColumns {
    const columns = this.columns(row);
    const selection = this.graph.selectionVersion;
    const cached = this.selectedColumnCache.get(row.key);
    if (cached && cached.selection === selection && cached.columns === columns) return cached.selected;
    const channels: Channel[] = [];
    forEachChannel(row, (_, __, channel) => channels.push(channel));
    const selected = SelectedColumns.count(columns, channels, this.graph.selection);
    this.selectedColumnCache.set(row.key, { selection, columns, selected });
    return selected;
  }

  // Hit testing, in frames and rows (see DopeSheetView).

  /** The diamond of row `rowIndex` nearest `frame`, if it lies within `reach` frames. */
  diamondAt(rowIndex: number, frame: number, reach: number): Diamond | null {
    const row = this.rows()[Math.floor(rowIndex)];
    if (!row) return null;
    const columns = this.columns(row);
    const i = columns.nearest(frame);
    if (i < 0 || Math.abs(columns.frame(i) - frame) > reach) return null;
    const at = columns.frame(i);
    return { row, frame: at, ids: this.keysOn(row, at) };
  }

  /** The keys a row has on a frame: for a row above channels, those of all its channels. */
  keysOn(row: DopeSheetRow, frame: number): number[] {
    const ids: number[] = [];
    forEachChannel(row, (_, __, channel) => {
      const i = keyIndexAtFrame(channel, frame);
      if (i >= 0) ids.push(channel.keyId(i));
    });
    return ids;
  }

  /** The keys of the rows whose middle lies between rows `row0` and `row1`, on frames from `frame0` to `frame1`. */
  keysInBox(frame0: number, frame1: number, row0: number, row1: number): number[] {
    const [first, last] = [Math.min(frame0, frame1), Math.max(frame0, frame1)];
    const rows = this.rows();
    const ids = new Set<number>();
    const top = Math.max(0, Math.ceil(Math.min(row0, row1) - 0.5));
    const bottom = Math.min(rows.length - 1, Math.floor(Math.max(row0, row1) - 0.5));
    for (let r = top; r <= bottom; r++) {
      forEachChannel(rows[r]!, (_, __, channel) => {
        for (let i = 0; i < channel.keyCount; i++) {
          const f = channel.frame(i);
          if (f >= first && f <= last) ids.add(channel.keyId(i));
        }
      });
    }
    return [...ids];
  }

  /** Every key a row stands for (a click on its name selects them). */
  keysOfRow(row: DopeSheetRow): number[] {
    return this.keysWhere(row, () => true);
  }

  /** Every key of the objects shown on `frame` (a column, as Alt+click selects it). */
  keysOnFrame(frame: number): number[] {
    return this.keysOn(this.summary(), frame);
  }

  // Selection.

  select(ids: Iterable<number>, mode: 'replace' | 'add' | 'remove'): void {
    this.graph.select(ids, mode);
  }

  /** Shift+click on a diamond: adds its keys, or removes them if all of them are selected. */
  toggle(ids: readonly number[]): void {
    const selection = this.graph.selection;
    this.graph.select(ids, ids.every((id) => selection.has(id)) ? 'remove' : 'add');
  }

  selectAll(): void {
    this.select(this.keysOfRow(this.summary()), 'replace');
  }

  /** The keys on or before the current frame (`[`), or on or after it (`]`), as Blender's select left and right. */
  selectSide(side: 'before' | 'after'): void {
    const current = this.session.frame;
    this.select(
      this.keysWhere(this.summary(), (frame) => (side === 'before' ? frame <= current : frame >= current)),
      'replace',
    );
  }

  /** Whether any key of the objects shown is selected. */
  hasSelectedKeys(): boolean {
    return this.selected(this.summary()).any;
  }

  /** The selected keys of the objects shown, per channel, as the retiming commands take them. */
  selectedKeys(): KeySelection[] {
    const selection = this.graph.selection;
    const result: KeySelection[] = [];
    if (selection.size === 0) return result;
    forEachChannel(this.summary(), (object, index, channel) => {
      const keyIds = new Set<number>();
      for (let i = 0; i < channel.keyCount; i++) if (selection.has(channel.keyId(i))) keyIds.add(channel.keyId(i));
      if (keyIds.size > 0) result.push({ objectId: object.id, channel: index, keyIds });
    });
    return result;
  }

  // Edits.

  deleteSelected(): void {
    const selected = this.selectedKeys();
    const commands = selected.map((s) => new ChannelCommand('Delete keys', s.objectId, s.channel, (c) => deleteKeys(c, s.keyIds)));
    if (this.run('Delete keys', commands)) this.select(selected.flatMap((s) => [...s.keyIds]), 'remove');
  }

  copy(): void {
    const selected = this.selectedKeys();
    if (selected.length === 0) return;
    const scene = this.session.scene;
    this.clipboard = selected.map((s) => {
      const object = scene.requireObject(s.objectId);
      return {
        objectId: s.objectId,
        channel: object.slots[channelIndex(object.type, s.channel)]!.type,
        keys: this.channelOf(s).keys.filter((k) => s.keyIds.has(k.id)),
      };
    });
    this.changed();
  }

  get canPaste(): boolean {
    return this.clipboard.length > 0;
  }

  /**
   * Pastes the copied keys onto the selected objects, the earliest at the current frame, each onto the channel of
   * its kind (keys on the pasted frames are replaced). Keys copied from one object go onto every selected object;
   * keys copied from several go back onto those of them that are selected. The pasted keys become the selection.
   */
  paste(): void {
    if (this.clipboard.length === 0) return;
    const sources = new Set(this.clipboard.map((e) => e.objectId));
    const first = this.clipboard.reduce((earliest, e) => Math.min(earliest, e.keys[0]!.frame), Infinity);
    const offset = this.session.frame - first;
    const pasted: number[] = [];
    const commands: Command[] = [];
    for (const target of this.session.selectedObjects()) {
      const entries = sources.size === 1 ? this.clipboard : this.clipboard.filter((e) => e.objectId === target.id);
      for (const entry of entries) {
        // An object of another kind may lack the channel (a locator has no rotation, a camera no colour).
        if (keyingProblem(target.type, entry.channel) !== null) continue;
        commands.push(
          new ChannelCommand('Paste keys', target.id, entry.channel, (c, scene) => {
            const result = pasteKeys(c, entry.keys, offset, () => scene.allocateId());
            pasted.push(...result.ids);
            return result.channel;
          }),
        );
      }
    }
    if (commands.length === 0) {
      this.message = sources.size === 1 ? 'Select the objects to paste the keys onto' : 'Select the objects the keys were copied from';
      this.changed();
      return;
    }
    if (this.run('Paste keys', commands)) this.select(pasted, 'replace');
  }

  /**
   * Inserts `frames` frames at the current frame in the objects shown: their keys on or after it move by `frames`,
   * the others stay. Negative `frames` removes time, refused where a key would reach or pass one that stays.
   */
  insertTime(frames: number): void {
    const objects = this.objects().map((o) => o.id);
    if (frames === 0 || objects.length === 0) return;
    this.run(frames < 0 ? 'Remove time' : 'Insert time', [new InsertTimeCommand(this.session.frame, frames, objects)]);
  }

  /** Shows every key of the objects shown, or the scene's frame range when there are none. */
  frameAll(): void {
    const columns = this.columns(this.summary());
    const { frameStart, frameEnd } = this.session.scene.time;
    if (columns.length === 0) this.view.fit(frameStart, frameEnd);
    else this.view.fit(columns.frame(0), columns.frame(columns.length - 1));
    this.changed();
  }

  // Edits that follow the pointer, each one undo step.

  /** The transform a key starts (G, S, E, Shift+D) with the pointer over `pointerFrame`; see the begin methods. */
  beginTransform(kind: KeyTransform, pointerFrame: number, minScaleDistance: number): KeyDrag {
    switch (kind) {
      case 'move':
        return this.beginMove(pointerFrame);
      case 'scale':
        return this.beginScale(pointerFrame, minScaleDistance);
      case 'extend':
        return this.beginExtend(pointerFrame);
      case 'duplicate':
        return this.beginDuplicate(pointerFrame);
    }
  }

  /** Moves the selected keys (or `keys`) in time by the pointer's offset from `startFrame`: whole frames while snapping. */
  beginMove(startFrame: number, keys = this.selectedKeys()): KeyDrag {
    return this.drag((pointerFrame, fine) => {
      const offset = this.snapOffset(pointerFrame - startFrame, fine);
      return offset === 0 || keys.length === 0 ? null : new MoveKeysInTimeCommand({ keys }, offset);
    });
  }

  /**
   * Blender's extend: moves the selected keys on the pointer's side of the current frame (those on it too), leaving
   * the others, so that the time before or after the current frame stretches or shrinks.
   */
  beginExtend(startFrame: number): KeyDrag {
    const current = this.session.frame;
    const before = startFrame < current;
    const keys = this.selectedKeys().flatMap((s) => {
      const keyIds = new Set(
        this.channelOf(s)
          .keys.filter((k) => s.keyIds.has(k.id) && (before ? k.frame <= current : k.frame >= current))
          .map((k) => k.id),
      );
      return keyIds.size > 0 ? [{ ...s, keyIds }] : [];
    });
    return this.beginMove(startFrame, keys);
  }

  /**
   * Scales the selected keys in time about the current frame, their handles with them, by the ratio of the
   * pointer's distance from the current frame to its distance at the start (at least `minDistance` frames, so a
   * start next to the current frame does not scale by huge steps). While snapping the keys land on whole frames.
   */
  beginScale(startFrame: number, minDistance: number): KeyDrag {
    const about = this.session.frame;
    const keys = this.selectedKeys();
    const distance = startFrame - about;
    const base = Math.abs(distance) >= minDistance ? distance : distance < 0 ? -minDistance : minDistance;
    return this.drag((pointerFrame, fine) => {
      const factor = (pointerFrame - about) / base;
      if (factor === 1 || keys.length === 0) return null;
      const scale = new ScaleKeysInTimeCommand({ keys }, factor, about);
      if (!this.graph.snap || fine) return scale;
      const snaps = keys.map((s) => new ChannelCommand('Snap keys', s.objectId, s.channel, (c) => snapKeys(c, s.keyIds)));
      return new CompositeCommand('Scale keys in time', [scale, ...snaps]);
    });
  }

  /**
   * Copies of the selected keys that follow the pointer from `startFrame` (Blender's Shift+D); the copies become the
   * selection. A copy may not land on a key's frame, so until the pointer has moved a frame there are no copies.
   */
  beginDuplicate(startFrame: number): KeyDrag {
    const scene = this.session.scene;
    const copies = this.selectedKeys().map((s) => ({ ...s, copyIds: new Map([...s.keyIds].map((id) => [id, scene.allocateId()])) }));
    const before = [...this.graph.selection];
    this.select(
      copies.flatMap((c) => [...c.copyIds.values()]),
      'replace',
    );
    return this.drag(
      (pointerFrame, fine) => {
        const offset = this.snapOffset(pointerFrame - startFrame, fine);
        if (offset === 0 || copies.length === 0) return null;
        const parts = copies.map((c) => new ChannelCommand('Duplicate keys', c.objectId, c.channel, (ch) => duplicateKeys(ch, c.copyIds, offset)));
        return new CompositeCommand('Duplicate keys', parts);
      },
      () => this.select(before, 'replace'),
    );
  }

  // Helpers.

  private snapOffset(offset: number, fine: boolean): number {
    return this.graph.snap && !fine ? Math.round(offset) : offset;
  }

  /**
   * A drag on the history whose updates `build` makes from the pointer (null: as at the start). Committed without a
   * change, it is cancelled, so that a click leaves nothing to undo; `restore` undoes what the drag did beside the
   * document (the selection of copies) when it ends that way.
   */
  private drag(build: (pointerFrame: number, fine: boolean) => Command | null, restore?: () => void): KeyDrag {
    this.message = null;
    const drag = this.session.history.beginDrag();
    let changes = false;
    // However it is cancelled (Escape, a click that moved nothing, or an undo in the middle of it).
    drag.onCancel(() => {
      restore?.();
      this.changed();
    });
    const commit = () => {
      if (!changes) {
        drag.cancel();
        return;
      }
      drag.commit();
      this.changed();
    };
    return {
      update: (pointerFrame, fine) => {
        const command = build(pointerFrame, fine);
        const message = this.message;
        try {
          drag.update(command ?? NOTHING);
          changes = command !== null;
          this.message = null;
        } catch (error) {
          // The previous update stays; the reason shows until an update goes through.
          if (!(error instanceof ChannelError)) throw error;
          this.message = error.message;
        }
        if (this.message !== message) this.changed();
      },
      commit,
      cancel: () => drag.cancel(),
      onCancel: (listener) => drag.onCancel(listener),
    };
  }

  /** The ids of the keys a row stands for whose frame passes `test`. */
  private keysWhere(row: DopeSheetRow, test: (frame: number) => boolean): number[] {
    const ids: number[] = [];
    forEachChannel(row, (_, __, channel) => {
      for (let i = 0; i < channel.keyCount; i++) if (test(channel.frame(i))) ids.push(channel.keyId(i));
    });
    return ids;
  }

  private channelOf(selection: KeySelection): Channel {
    const object = this.session.scene.requireObject(selection.objectId);
    return object.channels[channelIndex(object.type, selection.channel)]!;
  }

  /** Runs commands as one undo step; a refused edit changes nothing and sets `message`. */
  private run(label: string, commands: Command[]): boolean {
    this.message = null;
    try {
      if (commands.length === 0) return false;
      this.session.execute(commands.length === 1 ? commands[0]! : new CompositeCommand(label, commands));
      return true;
    } catch (error) {
      if (!(error instanceof ChannelError)) throw error;
      this.message = error.message;
      return false;
    } finally {
      this.changed();
    }
  }

  /** Starts again with another document: its ids mean other objects and keys. */
  private startDocument(): void {
    const scene = this.session.scene;
    this.unsubscribeScene?.();
    this.tree = null;
    this.shown = null;
    this.clipboard = [];
    this.expansion.clear();
    this.channelColumnCache.clear();
    this.mergedColumnCache.clear();
    this.selectedColumnCache.clear();
    this.unsubscribeScene = scene.subscribe((change) => {
      if (change.kind === 'frame' || change.kind === 'time') return;
      this.contentVersion++;
      // A channel edit changes the rows only when the channel gains its first key or loses its last.
      if (change.kind === 'channel' && this.tree?.keyed.get(change.id) === keyedChannels(scene.requireObject(change.id))) return;
      this.tree = null;
      this.shown = null;
    });
  }

  private buildTree(): void {
    const scene = this.session.scene;
    const objectSelection = this.session.selection.all;
    const selected = new Set(objectSelection);
    const keyed = new Map<number, string>();
    const objects: DopeSheetRow[] = [];
    for (const object of scene.objects) {
      const signature = keyedChannels(object);
      keyed.set(object.id, signature);
      if (!signature.includes('1') || (this.onlySelected && !selected.has(object.id))) continue;
      objects.push({ kind: 'object', key: String(object.id), label: object.name, depth: 1, object, property: null, slot: null, children: propertyRows(object) });
    }
    const summary: DopeSheetRow = { kind: 'summary', key: 'summary', label: 'Summary', depth: 0, object: null, property: null, slot: null, children: objects };
    this.tree = { summary, objectSelection, keyed };
    this.shown = null;
    this.contentVersion++;
  }
}

/**
 * An object's rows below it: of each property with keys, a group of its keyed components, or the channel itself for
 * a property of one component. Only channels with keys show, so the rotation its mode does not use shows only when
 * it has keys.
 */
function propertyRows(object: SceneObject): DopeSheetRow[] {
  const rows: DopeSheetRow[] = [];
  const bySlot = (slot: ChannelSlot, depth: number): DopeSheetRow => ({
    kind: 'channel',
    key: `${object.id}:${slot.type}`,
    label: `${object.name} ${slot.label}`,
    depth,
    object,
    property: slot.property,
    slot,
    children: [],
  });
  for (const name of kind(object.type).properties) {
    const property = PROPERTIES[name];
    const slots = propertyChannels(object, property).filter((c) => object.channels[c]!.keyCount > 0).map((c) => object.slots[c]!);
    if (slots.length === 0) continue;
    if (property.components.length === 1) rows.push(bySlot(slots[0]!, 2));
    else {
      const label = `${object.name} ${property.label}`;
      rows.push({ kind: 'group', key: `${object.id}:${property.name}`, label, depth: 2, object, property, slot: null, children: slots.map((s) => bySlot(s, 3)) });
    }
  }
  return rows;
}

/** Which of an object's channels have keys: '1' for a channel with keys, '0' for one without, in channel order. */
function keyedChannels(object: SceneObject): string {
  return object.channels.map((c) => (c.keyCount > 0 ? '1' : '0')).join('');
}

/** Calls `visit` for each channel a row stands for. */
function forEachChannel(row: DopeSheetRow, visit: (object: SceneObject, index: number, channel: Channel) => void): void {
  if (row.kind === 'channel') {
    const index = row.slot!.index;
    visit(row.object!, index, row.object!.channels[index]!);
    return;
  }
  for (const child of row.children) forEachChannel(child, visit);
}
