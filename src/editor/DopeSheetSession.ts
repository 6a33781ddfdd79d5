import { Notifier } from './Notifier.js';
import { type Channel, keyIndexAtFrame } from '../core/Channel.js';
import { ChannelCommand } from '../core/commands/ChannelCommand.js';
import { CompositeCommand } from '../core/commands/Command.js';
import { InsertTimeCommand, type KeySelection, MoveKeysInTimeCommand, ScaleKeysInTimeCommand } from '../core/commands/RetimeCommand.js';
import { type ChannelSlot, kind } from '../core/kinds.js';
import { type PropertyDefinition, PROPERTIES } from '../core/properties.js';
import { deleteKeys, duplicateKeys, snapKeys } from '../core/keyEdits.js';
import { type SceneObject, channelIndex, keyingProblem } from '../core/SceneObject.js';
import { DopeSheetView } from './DopeSheetView.js';
import type { EditorSession } from './EditorSession.js';
import type { KeyDrag, KeyEditing } from './KeyEditing.js';
import type { BegunKeyTransform, KeyTransformKind, TransformAmount } from './keyTransforms.js';
import type { Point } from './tools/PointerTool.js';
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

/** A drag of keys in time: frames from where it started; `fine` leaves them off whole frames. */
export type TimeDrag = KeyDrag<[frames: number, fine: boolean]>;

/**
 * The state and the edits of the dope sheet, without DOM: its rows (a summary, the objects, their properties in the
 * registry's order, a group for a property of several components, and the channels), which rows are expanded, hit
 * testing in frame and row space, selecting, and every edit as a command on the session's history. The key
 * selection, the clipboard and snapping are the key editors' shared ones (KeyEditing), so both editors and the
 * timeline show the same keys selected. An edit a rule refuses (two keys on one frame) changes nothing and says why
 * on the session's notices.
 */
export class DopeSheetSession extends Notifier {
  readonly view = new DopeSheetView();
  /** Only the selected objects' keys, as Blender's "Only Show Selected" (on by default there too). */
  onlySelected = true;
  /** Rows expanded or collapsed by the user, by key; the others are as `isExpanded` says by default. */
  private readonly expansion = new Map<string, boolean>();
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

  constructor(readonly keys: KeyEditing) {
    super();
    this.startDocument();
    this.session.subscribeDocument(() => this.startDocument());
    // The selection decides which diamonds are drawn selected.
    keys.subscribe(() => this.changed());
  }

  get session(): EditorSession {
    return this.keys.session;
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
    const selection = this.keys.selectionVersion;
    const cached = this.selectedColumnCache.get(row.key);
    if (cached && cached.selection === selection && cached.columns === columns) return cached.selected;
    const channels: Channel[] = [];
    forEachChannel(row, (_, __, channel) => channels.push(channel));
    const selected = SelectedColumns.count(columns, channels, this.keys.selection);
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
    this.keys.select(ids, mode);
  }

  /** Shift+click on a diamond: adds its keys, or removes them if all of them are selected. */
  toggle(ids: readonly number[]): void {
    const selection = this.keys.selection;
    this.keys.select(ids, ids.every((id) => selection.has(id)) ? 'remove' : 'add');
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
    const selection = this.keys.selection;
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
    if (this.keys.run('Delete keys', commands)) this.select(selected.flatMap((s) => [...s.keyIds]), 'remove');
  }

  /** Copies the selected keys onto the key editors' one clipboard. */
  copy(): void {
    const scene = this.session.scene;
    this.keys.copy(
      this.selectedKeys().map((s) => {
        const object = scene.requireObject(s.objectId);
        return {
          objectId: s.objectId,
          channel: object.slots[channelIndex(object.type, s.channel)]!.type,
          keys: this.channelOf(s).keys.filter((k) => s.keyIds.has(k.id)),
        };
      }),
    );
  }

  get canPaste(): boolean {
    return this.keys.canPaste;
  }

  /**
   * Pastes the copied keys onto the selected objects, the earliest at the current frame, each onto the channel of
   * its kind (keys on the pasted frames are replaced). Keys copied from one object go onto every selected object;
   * keys copied from several go back onto those of them that are selected. The pasted keys become the selection.
   */
  paste(): void {
    const clipboard = this.keys.clipboard;
    if (clipboard.length === 0) return;
    const sources = new Set(clipboard.map((e) => e.objectId));
    const targets = this.session.selectedObjects().flatMap((target) =>
      (sources.size === 1 ? clipboard : clipboard.filter((e) => e.objectId === target.id))
        // An object of another kind may lack the channel (a locator has no rotation, a camera no colour).
        .filter((entry) => keyingProblem(target.type, entry.channel) === null)
        .map((entry) => ({ entry, objectId: target.id })),
    );
    if (targets.length === 0) {
      this.keys.refuse(sources.size === 1 ? 'Select the objects to paste the keys onto' : 'Select the objects the keys were copied from');
      return;
    }
    this.keys.paste(targets);
  }

  /**
   * Inserts `frames` frames at the current frame in the objects shown: their keys on or after it move by `frames`,
   * the others stay. Negative `frames` removes time, refused where a key would reach or pass one that stays.
   */
  insertTime(frames: number): void {
    const objects = this.objects().map((o) => o.id);
    if (frames === 0 || objects.length === 0) return;
    this.keys.run(frames < 0 ? 'Remove time' : 'Insert time', [new InsertTimeCommand(this.session.frame, frames, objects)]);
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

  /**
   * The transform a key starts (G, S, E, Shift+D) with the pointer at `start` (canvas pixels), in time alone; null
   * when no key is selected or the dope sheet has no such transform (R).
   */
  beginTransform(kind: KeyTransformKind, start: Point): BegunKeyTransform | null {
    if (kind === 'rotate' || !this.hasSelectedKeys()) return null;
    const v = this.view;
    const space = { framesPerPixel: v.framesPerPixel, valuesPerPixel: 0, pivot: { x: v.x(this.session.frame), y: start.y }, snap: this.keys.snap };
    const offsets = (drag: TimeDrag) => ({ ...drag, update: (a: TransformAmount, fine: boolean) => drag.update(a.kind === 'offset' ? a.frames : 0, fine) });
    switch (kind) {
      case 'move':
        return { kind, space, drag: offsets(this.beginMove()) };
      case 'extend':
        return { kind, space, drag: offsets(this.beginExtend(v.frameAt(start.x) < this.session.frame ? 'before' : 'after')) };
      case 'duplicate':
        return { kind, space, drag: offsets(this.beginDuplicate()) };
      case 'scale': {
        const drag = this.beginScale();
        return { kind, space, drag: { ...drag, update: (a, fine) => drag.update(a.kind === 'factor' ? a.frames : 1, fine) } };
      }
    }
  }

  /** Moves the selected keys (or `keys`) in time by the frames given: whole frames while snapping. */
  beginMove(keys = this.selectedKeys()): TimeDrag {
    return this.keys.drag((frames: number, fine: boolean) => {
      const offset = this.snapOffset(frames, fine);
      return offset === 0 || keys.length === 0 ? null : new MoveKeysInTimeCommand({ keys }, offset);
    });
  }

  /**
   * Blender's extend: moves the selected keys on one side of the current frame (those on it too), leaving the
   * others, so that the time before or after the current frame stretches or shrinks.
   */
  beginExtend(side: 'before' | 'after'): TimeDrag {
    const current = this.session.frame;
    const keys = this.selectedKeys().flatMap((s) => {
      const keyIds = new Set(
        this.channelOf(s)
          .keys.filter((k) => s.keyIds.has(k.id) && (side === 'before' ? k.frame <= current : k.frame >= current))
          .map((k) => k.id),
      );
      return keyIds.size > 0 ? [{ ...s, keyIds }] : [];
    });
    return this.beginMove(keys);
  }

  /**
   * Scales the selected keys in time about the current frame by the factor given, their handles with them. While
   * snapping the keys land on whole frames.
   */
  beginScale(): TimeDrag {
    const about = this.session.frame;
    const keys = this.selectedKeys();
    return this.keys.drag((factor: number, fine: boolean) => {
      if (factor === 1 || keys.length === 0) return null;
      const scale = new ScaleKeysInTimeCommand({ keys }, factor, about);
      if (!this.keys.snap || fine) return scale;
      const snaps = keys.map((s) => new ChannelCommand('Snap keys', s.objectId, s.channel, (c) => snapKeys(c, s.keyIds)));
      return new CompositeCommand('Scale keys in time', [scale, ...snaps]);
    });
  }

  /**
   * Copies of the selected keys moved in time by the frames given (Blender's Shift+D); the copies become the
   * selection. A copy may not land on a key's frame, so until the pointer has moved a frame there are no copies.
   */
  beginDuplicate(): TimeDrag {
    const scene = this.session.scene;
    const copies = this.selectedKeys().map((s) => ({ ...s, copyIds: new Map([...s.keyIds].map((id) => [id, scene.allocateId()])) }));
    const before = [...this.keys.selection];
    this.select(
      copies.flatMap((c) => [...c.copyIds.values()]),
      'replace',
    );
    return this.keys.drag(
      (frames: number, fine: boolean) => {
        const offset = this.snapOffset(frames, fine);
        if (offset === 0 || copies.length === 0) return null;
        const parts = copies.map((c) => new ChannelCommand('Duplicate keys', c.objectId, c.channel, (ch) => duplicateKeys(ch, c.copyIds, offset)));
        return new CompositeCommand('Duplicate keys', parts);
      },
      { restore: () => this.select(before, 'replace') },
    );
  }

  // Helpers.

  private snapOffset(offset: number, fine: boolean): number {
    return this.keys.snap && !fine ? Math.round(offset) : offset;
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

  /** Starts again with another document: its ids mean other objects and keys. */
  private startDocument(): void {
    const scene = this.session.scene;
    this.unsubscribeScene?.();
    this.tree = null;
    this.shown = null;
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
