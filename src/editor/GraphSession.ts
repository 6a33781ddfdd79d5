import { Notifier } from './Notifier.js';
import { ChannelError, DEFAULT_CYCLES, type Channel, KEY_STRIDE, KeyField, interpolationAt, keyIndexAtFrame } from '../core/Channel.js';
import { ChannelCommand } from '../core/commands/ChannelCommand.js';
import { type Command, CompositeCommand } from '../core/commands/Command.js';
import { eulerFilter } from '../core/eulerFilter.js';
import type { Drag } from '../core/History.js';
import type { Keyframe } from '../core/Keyframe.js';
import {
  deleteKeys,
  flattenTangents,
  frameShiftLimits,
  insertKey,
  insertKeyOnCurve,
  moveKeys,
  pasteKeys,
  setCycles,
  setEasing,
  setExtrapolation,
  setHandleType,
  setInterpolation,
  setKeyFields,
  setTangent,
  snapKeys,
} from '../core/keyEdits.js';
import type { Scene } from '../core/Scene.js';
import type { ValueRange } from '../core/Segment.js';
import type { SceneObject } from '../core/SceneObject.js';
import type { Cycles, Extrapolation, HandleType, Interpolation } from '../core/types.js';
import type { EditorSession } from './EditorSession.js';
import { segmentRanges } from './curveDrawing.js';
import { GraphView } from './GraphView.js';
import { type MovingParts, movingKeys } from './MovingParts.js';

/**
 * A curve on screen: one animated channel of one object. Its values are drawn as `(value - offset) * scale`, the
 * identity unless the view is normalised (each curve scaled to -1..1).
 */
export interface CurveRef {
  readonly object: SceneObject;
  /** Index in the object's channels (its kind's layout, kindChannels). */
  readonly channel: number;
  /** "objectId:channel", the name of the channel in the channel list. */
  readonly name: string;
  /** Drawn, but its keys cannot be selected or edited. */
  readonly locked: boolean;
  readonly scale: number;
  readonly offset: number;
}

export type Hit =
  | { kind: 'key'; curve: CurveRef; key: Keyframe }
  | { kind: 'handle'; curve: CurveRef; key: Keyframe; side: 'in' | 'out' };

/** A drag of keys or of a handle: updates with the pointer, then one undo step, or nothing if cancelled. */
export interface GraphDrag {
  /** Key drags take offsets in frames and screen values; handle drags the point in frames and screen values. */
  update(a: number, b: number): void;
  commit(): void;
  cancel(): void;
  /** Calls `listener` when the drag is cancelled, by its owner or by an undo in the middle of it. */
  onCancel(listener: () => void): void;
}

/** Keys of one curve, as a selection or the clipboard holds them. */
interface CurveKeys {
  readonly curve: CurveRef;
  readonly keys: readonly Keyframe[];
}

/** The selected keys of one curve, with their ids as the key edits take them. */
interface SelectedKeys extends CurveKeys {
  readonly ids: ReadonlySet<number>;
}

interface ClipboardEntry {
  readonly objectId: number;
  readonly channel: number;
  readonly keys: readonly Keyframe[];
}

/** Pixels from a key or handle within which the pointer hits it. */
const KEY_HIT = 7;
const HANDLE_HIT = 7;
/** Pixels by which a key counts as nearer than a handle at the same distance. */
const KEY_PREFERENCE = 3;
/** Closest that a dragged key comes to a neighbour without snapping, in frames. */
const MIN_GAP = 0.01;

export const channelName = (objectId: number, channel: number) => `${objectId}:${channel}`;

/** Whether a curve is of Euler angles, which the Euler filter works on (a quaternion's components are not angles). */
export function isEulerCurve(curve: CurveRef): boolean {
  return curve.object.slots[curve.channel]!.property.name === 'rotation';
}

/**
 * The state and the edits of the interpolation editor, without DOM: which curves show, which are locked, the view,
 * the selected keys (by key id, unique in a scene), the clipboard; and every edit as a command on the session's
 * history. An edit a rule refuses (two keys on one frame) changes nothing and leaves its reason in `message`.
 */
export class GraphSession extends Notifier {
  readonly view = new GraphView();
  private readonly hiddenCurves = new Set<string>();
  private readonly lockedCurves = new Set<string>();
  private selected = new Set<number>();
  /** Counts changes of the key selection: views that keep what they drew of it know when to draw it again. */
  selectionVersion = 0;
  /** Whole frames for keys that are dragged or moved in time, here and in the dope sheet. */
  snap = true;
  /** Handles drawn at a third of their length, as the seed's figures show them. */
  thirds = true;
  normalised = false;
  private activeCurve: string | null = null;
  /** Why the last edit was refused, until the next edit. */
  message: string | null = null;
  private clipboard: ClipboardEntry[] = [];
  /** During a drag, what of the curves it can change; the rest is not redrawn until the drag ends. */
  moving: MovingParts | null = null;
  /** Normalisation frozen during a drag, so the curve under the pointer does not rescale while it moves. */
  private frozenMaps: Map<string, { scale: number; offset: number }> | null = null;
  /** Whether the view was last framed on all curves (not on the selected keys); see followKeys. */
  private framedAll = false;
  /** How many keys the curves had when they were last framed or followed. */
  private keysFramed = 0;

  constructor(readonly session: EditorSession) {
    super();
    session.subscribeDocument(() => this.startDocument());
  }

  /**
   * The selected keys, by key id: the editor's one key selection, which the dope sheet and the timeline show and
   * change too. Change it through `select`.
   */
  get selection(): ReadonlySet<number> {
    return this.selected;
  }

  /** The curves hidden from the editor, by channelName. */
  get hidden(): ReadonlySet<string> {
    return this.hiddenCurves;
  }

  /** The curves drawn but not editable, by channelName. */
  get locked(): ReadonlySet<string> {
    return this.lockedCurves;
  }

  /** The channel Ctrl+click in empty space keys: the last one clicked in the list or through a key. */
  get active(): string | null {
    return this.activeCurve;
  }

  setActive(name: string | null): void {
    if (name === this.activeCurve) return;
    this.activeCurve = name;
    this.changed();
  }

  /** Shows or hides a curve, or with `solo` shows it alone among the selected objects' channels; it becomes active. */
  toggleShown(name: string, solo: boolean): void {
    if (solo) {
      this.hiddenCurves.clear();
      for (const o of this.objects()) {
        for (let c = 0; c < o.channels.length; c++) if (channelName(o.id, c) !== name) this.hiddenCurves.add(channelName(o.id, c));
      }
    } else if (!this.hiddenCurves.delete(name)) this.hiddenCurves.add(name);
    this.activeCurve = name;
    this.changed();
  }

  toggleLocked(name: string): void {
    if (!this.lockedCurves.delete(name)) this.lockedCurves.add(name);
    this.changed();
  }

  set<K extends 'snap' | 'thirds' | 'normalised'>(option: K, on: boolean): void {
    this.frozenMaps = null;
    this[option] = on;
    // Normalising changes every curve's scale: show them all on the new one.
    if (option === 'normalised') this.frameAll();
    this.changed();
  }

  /** The selected objects whose channels the list shows. */
  objects(): SceneObject[] {
    return this.session.selectedObjects();
  }

  /** Starts again with another document: its key ids and curves are others. */
  private startDocument(): void {
    this.selected = new Set();
    this.selectionVersion++;
    this.clipboard = [];
    this.activeCurve = null;
    this.hiddenCurves.clear();
    this.lockedCurves.clear();
    this.changed();
  }

  /** The curves drawn: the shown, animated channels of the selected objects. */
  curves(): CurveRef[] {
    const curves: CurveRef[] = [];
    for (const object of this.objects()) {
      object.channels.forEach((channel, index) => {
        const name = channelName(object.id, index);
        if (channel.keyCount === 0 || this.hidden.has(name)) return;
        const map = this.frozenMaps?.get(name) ?? (this.normalised ? normalisation(channel) : IDENTITY);
        curves.push({ object, channel: index, name, locked: this.locked.has(name), ...map });
      });
    }
    return curves;
  }

  /** Selected keys, by curve, of the curves shown and not locked. */
  selectedKeys(curves = this.curves()): SelectedKeys[] {
    const result: SelectedKeys[] = [];
    if (this.selection.size === 0) return result;
    for (const curve of curves) {
      if (curve.locked) continue;
      const keys = channelOf(curve).keys.filter((k) => this.selection.has(k.id));
      if (keys.length > 0) result.push({ curve, keys, ids: new Set(keys.map((k) => k.id)) });
    }
    return result;
  }

  // Selection.

  select(ids: Iterable<number>, mode: 'replace' | 'add' | 'remove' | 'toggle'): void {
    if (mode === 'replace') this.selected = new Set(ids);
    else for (const id of ids) {
      if (mode === 'add' || (mode === 'toggle' && !this.selected.has(id))) this.selected.add(id);
      else this.selected.delete(id);
    }
    this.selectionVersion++;
    this.changed();
  }

  /**
   * The key or handle nearest a canvas point, within reach. A key wins over a handle as near as it: with dense keys
   * short handles sit on their key, and a press there means the key.
   */
  hitTest(x: number, y: number, curves = this.curves()): Hit | null {
    const v = this.view;
    const f = this.thirds ? 1 / 3 : 1;
    let best: Hit | null = null;
    let bestDistance = Infinity;
    for (const curve of curves) {
      if (curve.locked) continue;
      for (const key of channelOf(curve).keys) {
        const dx = Math.abs(v.x(key.frame) - x);
        if (dx <= KEY_HIT) {
          const keyDistance = Math.max(dx, Math.abs(v.y(screenValue(curve, key.value)) - y));
          if (keyDistance <= KEY_HIT && keyDistance - KEY_PREFERENCE < bestDistance) {
            best = { kind: 'key', curve, key };
            bestDistance = keyDistance - KEY_PREFERENCE;
          }
        }
        if (!this.selection.has(key.id)) continue;
        for (const side of ['in', 'out'] as const) {
          const t = side === 'in' ? key.inTangent : key.outTangent;
          const d = Math.hypot(v.x(key.frame + t.x * f) - x, v.y(screenValue(curve, key.value + t.y * f)) - y);
          if (d <= HANDLE_HIT && d < bestDistance) {
            best = { kind: 'handle', curve, key, side };
            bestDistance = d;
          }
        }
      }
    }
    return best;
  }

  /** The ids of the keys inside a box of canvas pixels. */
  keysInBox(x0: number, y0: number, x1: number, y1: number, curves = this.curves()): number[] {
    const [left, right] = [Math.min(x0, x1), Math.max(x0, x1)];
    const [top, bottom] = [Math.min(y0, y1), Math.max(y0, y1)];
    const ids: number[] = [];
    for (const curve of curves) {
      if (curve.locked) continue;
      for (const key of channelOf(curve).keys) {
        const x = this.view.x(key.frame);
        const y = this.view.y(screenValue(curve, key.value));
        if (x >= left && x <= right && y >= top && y <= bottom) ids.push(key.id);
      }
    }
    return ids;
  }

  /** The curve passing within `pixels` of a canvas point, if any. */
  curveNear(x: number, y: number, pixels = 6, curves = this.curves()): CurveRef | null {
    const frame = this.view.frameAt(x);
    for (const curve of curves) {
      if (curve.locked) continue;
      const value = this.session.evaluator.evaluateChannel(curve.object.id, curve.channel, frame);
      if (Math.abs(this.view.y(screenValue(curve, value)) - y) <= pixels) return curve;
    }
    return null;
  }

  // View.

  frameAll(): void {
    const curves = this.curves();
    this.fit(curves.map((curve) => ({ curve, ids: null })));
    this.framedAll = true;
    this.keysFramed = keyCount(curves);
  }

  /** Frames the selected keys, or all when none is selected. */
  frameSelected(): void {
    const selected = this.selectedKeys();
    if (selected.length === 0) {
      this.frameAll();
      return;
    }
    this.fit(selected);
    this.framedAll = false;
  }

  /**
   * Frames all curves again when keys have been added or removed since they were framed, if the view still shows
   * them as frameAll left it (not panned, zoomed or framed on the selected keys since): a view framed on a first
   * key widens to show the keys that follow. Never during a drag, which must not move the view under the pointer.
   * The editor calls it whenever the document may have changed.
   */
  followKeys(): void {
    const keys = keyCount(this.curves());
    if (keys === this.keysFramed) return;
    this.keysFramed = keys;
    if (this.framedAll && this.view.fitted && !this.moving) this.frameAll();
  }

  /**
   * Shows the keys, the curve between them (a Bezier's or an easing's overshoot too) and the handles drawn (those of
   * selected keys, at the length drawn). A loop, not Math.min(...): a spread of 100,000 keys overflows.
   */
  private fit(groups: readonly { readonly curve: CurveRef; readonly ids: ReadonlySet<number> | null }[]): void {
    let [f0, f1, v0, v1] = [Infinity, -Infinity, Infinity, -Infinity];
    const include = (curve: CurveRef, frame: number, value: number) => {
      f0 = Math.min(f0, frame);
      f1 = Math.max(f1, frame);
      const y = screenValue(curve, value);
      v0 = Math.min(v0, y);
      v1 = Math.max(v1, y);
    };
    const third = this.thirds ? 1 / 3 : 1;
    const range: ValueRange = [0, 0];
    for (const { curve, ids } of groups) {
      // Read from the packed keys and the curve's drawing index: a curve may have a million keys.
      const channel = channelOf(curve);
      const data = channel.data;
      const segments = segmentRanges(channel);
      const framed = (i: number) => i < channel.keyCount && (ids === null || ids.has(channel.keyId(i)));
      for (let i = 0; i < channel.keyCount; i++) {
        if (!framed(i)) continue;
        const at = i * KEY_STRIDE;
        const [frame, value] = [data[at + KeyField.frame]!, data[at + KeyField.value]!];
        include(curve, frame, value);
        if (this.selection.has(data[at + KeyField.id]!)) {
          include(curve, frame + data[at + KeyField.inX]! * third, value + data[at + KeyField.inY]! * third);
          include(curve, frame + data[at + KeyField.outX]! * third, value + data[at + KeyField.outY]! * third);
        }
        if (framed(i + 1)) {
          const [min, max] = segments.range(i, i + 1, range);
          include(curve, frame, min);
          include(curve, frame, max);
        }
      }
    }
    if (f0 > f1) return;
    this.view.fit(f0, f1, v0, v1);
    this.changed();
  }

  // Edits of the selected keys.

  deleteSelected(): void {
    this.editSelected('Delete keys', (c, ids) => deleteKeys(c, ids));
    this.select([], 'replace');
  }

  setInterpolation(interpolation: Interpolation): void {
    this.editSelected('Set interpolation', (c, ids) => setInterpolation(c, ids, interpolation));
  }

  /** The easing mode or shape of the selected keys' segments. */
  setEasing(fields: Partial<Pick<Keyframe, 'easing' | 'back' | 'amplitude' | 'period'>>): void {
    this.editSelected('Set easing', (c, ids) => setEasing(c, ids, fields));
  }

  setHandleType(handle: HandleType): void {
    this.editSelected('Set handle type', (c, ids) => setHandleType(c, ids, handle));
  }

  flatten(): void {
    this.editSelected('Flatten tangents', (c, ids) => flattenTangents(c, ids));
  }

  snapSelected(): void {
    this.editSelected('Snap keys', (c, ids) => snapKeys(c, ids));
  }

  /** Sets the frame or the value of every selected key (the value panel). */
  setFields(fields: { frame?: number; value?: number }): void {
    this.editSelected('Set keys', (c, ids) => setKeyFields(c, ids, fields));
  }

  /** Sets one coordinate of a tangent of every selected key, keeping the other. */
  setTangentField(side: 'in' | 'out', axis: 'x' | 'y', value: number): void {
    this.editSelected('Set tangent', (c, ids) => {
      let next = c;
      for (const id of ids) {
        const key = next.keys.find((k) => k.id === id)!;
        const tangent = side === 'in' ? key.inTangent : key.outTangent;
        next = setTangent(next, id, side, { ...tangent, [axis]: value });
      }
      return next;
    });
  }

  /** Extrapolation of the curves with selected keys, or of every curve shown when no key is selected. */
  setExtrapolation(extrapolation: Extrapolation): void {
    const curves = this.targetCurves();
    this.run('Set extrapolation', curves.map((curve) => this.channelCommand('Set extrapolation', curve, (c) => setExtrapolation(c, extrapolation))));
  }

  /**
   * Blender's Make Cyclic, as a toggle: the curves with selected keys (or every curve shown) repeat on both sides
   * without end; if all of them already cycle, their cycles are removed.
   */
  toggleCycles(): void {
    const curves = this.targetCurves();
    const allCycle = curves.length > 0 && curves.every((curve) => channelOf(curve).cycles !== null);
    const cycles = allCycle ? null : DEFAULT_CYCLES;
    this.run(allCycle ? 'Clear cycles' : 'Make cyclic', curves.map((curve) => this.channelCommand('Cycles', curve, (c) => setCycles(c, cycles))));
  }

  /** Sets fields of the cycles of the curves with selected keys (or every curve shown), adding cycles where none are. */
  setCycleFields(fields: Partial<Cycles>): void {
    this.run(
      'Set cycles',
      this.targetCurves().map((curve) => this.channelCommand('Set cycles', curve, (c) => setCycles(c, { ...(c.cycles ?? DEFAULT_CYCLES), ...fields }))),
    );
  }

  /** Unwraps 360° jumps in the rotation curves with selected keys, or in every rotation curve shown. */
  eulerFilter(): void {
    const curves = this.targetCurves().filter(isEulerCurve);
    this.run('Euler filter', curves.map((curve) => this.channelCommand('Euler filter', curve, (c) => eulerFilter(c))));
  }

  copy(): void {
    const selected = this.selectedKeys();
    if (selected.length === 0) return;
    this.clipboard = selected.map(({ curve, keys }) => ({ objectId: curve.object.id, channel: curve.channel, keys }));
    this.changed();
  }

  get canPaste(): boolean {
    return this.clipboard.length > 0;
  }

  /**
   * Pastes the copied keys onto the channels they came from, the earliest at the current frame (keys on the pasted
   * frames are replaced); the pasted keys become the selection.
   */
  paste(): void {
    const present = this.clipboard.filter((e) => this.session.scene.object(e.objectId));
    // A locked curve takes no edit, pasted keys included.
    const entries = present.filter((e) => !this.lockedCurves.has(channelName(e.objectId, e.channel)));
    if (entries.length < present.length) {
      this.message = entries.length === 0 ? 'The curves to paste onto are locked.' : 'Keys were not pasted onto the locked curves.';
      this.changed();
    }
    if (entries.length === 0) return;
    // Keys are sorted in each entry: the first is its earliest.
    const first = entries.reduce((earliest, e) => Math.min(earliest, e.keys[0]!.frame), Infinity);
    const offset = this.session.frame - first;
    const pasted: number[] = [];
    const commands = entries.map(
      (e) =>
        new ChannelCommand('Paste keys', e.objectId, e.channel, (c, scene) => {
          const result = pasteKeys(c, e.keys, offset, () => scene.allocateId());
          pasted.push(...result.ids);
          return result.channel;
        }),
    );
    if (this.run('Paste keys', commands, entries.length < present.length)) this.select(pasted, 'replace');
  }

  // Inserting keys.

  /** Ctrl+click: a key on the curve under the point without changing its shape, else one on the active channel. */
  insertAt(x: number, y: number): void {
    const curves = this.curves();
    const near = this.curveNear(x, y, 6, curves);
    const rawFrame = this.view.frameAt(x);
    const frame = this.snap ? Math.round(rawFrame) : Math.round(rawFrame * 1000) / 1000;
    if (near) {
      const valueAt = (f: number) => this.session.evaluator.evaluateChannel(near.object.id, near.channel, f);
      if (this.run('Insert key', [this.channelCommand('Insert key', near, (c, scene) => insertKeyOnCurve(c, scene.allocateId(), frame, valueAt))])) {
        this.selectKeyAt(near.object.id, near.channel, frame);
      }
      return;
    }
    // The active channel, or the first curve shown; an unkeyed channel has no curve and takes the value as it is.
    const name = this.active ?? curves[0]?.name;
    if (!name || this.locked.has(name)) return;
    const [objectId, channel] = name.split(':').map(Number) as [number, number];
    if (!this.objects().some((o) => o.id === objectId)) return;
    const curve = curves.find((c) => c.name === name);
    const value = this.view.valueAt(y);
    const real = curve ? value / curve.scale + curve.offset : value;
    if (this.run('Insert key', [new ChannelCommand('Insert key', objectId, channel, (c, scene) => insertKey(c, scene.allocateId(), frame, real))])) {
      this.selectKeyAt(objectId, channel, frame);
    }
  }

  /** The key just inserted becomes the selection, as in Blender, ready to be dragged or typed into. */
  private selectKeyAt(objectId: number, channel: number, frame: number): void {
    const keys = this.session.scene.requireObject(objectId).channels[channel]!;
    const index = keyIndexAtFrame(keys, frame);
    if (index >= 0) this.select([keys.keyId(index)], 'replace');
  }

  // Drags.

  /**
   * Moving the selected keys: `update` takes the pointer's offset in frames and screen values. The keys stop short
   * of their unselected neighbours; with snapping the grabbed key lands on whole frames.
   */
  beginKeyDrag(grabbed: Keyframe): GraphDrag {
    const selected = this.selectedKeys();
    this.frozenMaps = new Map(selected.map(({ curve }) => [curve.name, { scale: curve.scale, offset: curve.offset }]));
    this.moving = new Map(selected.map(({ curve, ids }) => [curve.name, movingKeys(channelOf(curve), ids)]));
    let min = -Infinity;
    let max = Infinity;
    for (const { curve, ids } of selected) {
      const limits = frameShiftLimits(channelOf(curve), ids);
      min = Math.max(min, limits.min);
      max = Math.min(max, limits.max);
    }
    const drag = this.beginDrag();
    return {
      update: (dFrame, dValue) => {
        const shift = limitShift(dFrame, min, max, this.snap ? grabbed.frame : null);
        const parts = selected.map(({ curve, ids }) => this.channelCommand('Move keys', curve, (c) => moveKeys(c, ids, shift, dValue / curve.scale)));
        this.updateDrag(drag, new CompositeCommand('Move keys', parts));
      },
      commit: () => this.commitDrag(drag),
      cancel: () => drag.cancel(),
      onCancel: (listener) => drag.onCancel(listener),
    };
  }

  /** Dragging one handle to a point given in frames and screen values. */
  beginHandleDrag(hit: Extract<Hit, { kind: 'handle' }>): GraphDrag {
    const { curve, key, side } = hit;
    this.frozenMaps = new Map([[curve.name, { scale: curve.scale, offset: curve.offset }]]);
    this.moving = new Map([[curve.name, movingKeys(channelOf(curve), new Set([key.id]))]]);
    const length = this.thirds ? 3 : 1;
    const drag = this.beginDrag();
    return {
      update: (frame, value) => {
        const tangent = { x: (frame - key.frame) * length, y: (value / curve.scale + curve.offset - key.value) * length };
        this.updateDrag(drag, this.channelCommand('Drag tangent', curve, (c) => setTangent(c, key.id, side, tangent)));
      },
      commit: () => this.commitDrag(drag),
      cancel: () => drag.cancel(),
      onCancel: (listener) => drag.onCancel(listener),
    };
  }

  private updateDrag(drag: Drag, command: Command): void {
    try {
      drag.update(command);
    } catch (error) {
      // The previous position stays; the reason shows until the next edit.
      if (!(error instanceof ChannelError)) throw error;
      this.message = error.message;
    }
  }

  /** A drag on the history; however it is cancelled (Escape, or an undo in the middle of it), the drag state goes. */
  private beginDrag(): Drag {
    const drag = this.session.history.beginDrag();
    drag.onCancel(() => this.dragEnded());
    return drag;
  }

  private commitDrag(drag: Drag): void {
    drag.commit();
    this.dragEnded();
  }

  private dragEnded(): void {
    this.frozenMaps = null;
    this.moving = null;
    this.changed();
  }

  // Helpers.

  /** Curves with selected keys, or every unlocked curve shown when no key is selected. */
  private targetCurves(): CurveRef[] {
    const selected = this.selectedKeys();
    if (selected.length > 0) return selected.map((s) => s.curve);
    return this.curves().filter((c) => !c.locked);
  }

  private editSelected(label: string, edit: (channel: Channel, ids: ReadonlySet<number>) => Channel): void {
    const commands = this.selectedKeys().map(({ curve, ids }) => this.channelCommand(label, curve, (c) => edit(c, ids)));
    this.run(label, commands);
  }

  private channelCommand(label: string, curve: CurveRef, edit: (channel: Channel, scene: Scene) => Channel): ChannelCommand {
    return new ChannelCommand(label, curve.object.id, curve.channel, edit);
  }

  /** Runs commands as one undo step; a refused edit changes nothing and sets `message`. */
  private run(label: string, commands: Command[], keepMessage = false): boolean {
    if (commands.length === 0) return false;
    if (!keepMessage) this.message = null;
    try {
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
}

const IDENTITY = { scale: 1, offset: 0 };

function keyCount(curves: readonly CurveRef[]): number {
  return curves.reduce((n, curve) => n + channelOf(curve).keyCount, 0);
}

function channelOf(curve: CurveRef): Channel {
  return curve.object.channels[curve.channel]!;
}

/** A value as drawn on the curve's scale. */
export function screenValue(curve: CurveRef, value: number): number {
  return (value - curve.offset) * curve.scale;
}

/**
 * The map that puts a channel's keys into -1..1, with the handles that shape it (those of Bezier segments, at full
 * length), as Blender's normalisation does.
 */
function normalisation(channel: Channel): { scale: number; offset: number } {
  const known = normalisations.get(channel);
  if (known) return known;
  let min = Infinity;
  let max = -Infinity;
  const include = (v: number) => {
    min = Math.min(min, v);
    max = Math.max(max, v);
  };
  // From the packed keys, once per channel (channels are immutable): drawn at every redraw, curves may be long.
  const data = channel.data;
  const n = channel.keyCount;
  for (let i = 0; i < n; i++) {
    const at = i * KEY_STRIDE;
    const value = data[at + KeyField.value]!;
    include(value);
    if (i > 0 && interpolationAt(data, i - 1) === 'BEZIER') include(value + data[at + KeyField.inY]!);
    if (i < n - 1 && interpolationAt(data, i) === 'BEZIER') include(value + data[at + KeyField.outY]!);
  }
  const range = max - min;
  const map = range > 1e-9 ? { scale: 2 / range, offset: (min + max) / 2 } : { scale: 1, offset: min };
  normalisations.set(channel, map);
  return map;
}

const normalisations = new WeakMap<Channel, { scale: number; offset: number }>();

/**
 * Limits a frame offset to the open interval (min, max), keeping a small gap. With snapping (`snapFrom` is the
 * grabbed key's frame) the grabbed key lands on whole frames, stepping back a frame where that would reach a limit.
 */
export function limitShift(shift: number, min: number, max: number, snapFrom: number | null): number {
  if (snapFrom === null) return max - min > 2 * MIN_GAP ? Math.min(Math.max(shift, min + MIN_GAP), max - MIN_GAP) : 0;
  let d = Math.round(snapFrom + shift) - snapFrom;
  // The last whole frame before a limit: t < snapFrom + max, t > snapFrom + min.
  if (d >= max) d = Math.ceil(snapFrom + max) - 1 - snapFrom;
  if (d <= min) d = Math.floor(snapFrom + min) + 1 - snapFrom;
  return d > min && d < max ? d : 0;
}
