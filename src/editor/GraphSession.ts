import { Notifier } from './Notifier.js';
import { DEFAULT_CYCLES, type Channel, KEY_STRIDE, KeyField, interpolationAt, keyIndexAtFrame } from '../core/Channel.js';
import { ChannelCommand } from '../core/commands/ChannelCommand.js';
import { type Command, CompositeCommand } from '../core/commands/Command.js';
import { eulerFilter } from '../core/eulerFilter.js';
import type { Keyframe } from '../core/Keyframe.js';
import {
  constantSpeed,
  deleteKeys,
  duplicateKeys,
  flattenTangents,
  frameShiftLimits,
  insertKey,
  insertKeyOnCurve,
  moveKeys,
  placeKeys,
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
import { type SceneObject, channelIndex } from '../core/SceneObject.js';
import type { Cycles, Extrapolation, HandleType, Interpolation } from '../core/types.js';
import type { EditorSession } from './EditorSession.js';
import type { DragHooks, KeyDrag, KeyEditing } from './KeyEditing.js';
import type { BegunKeyTransform, KeyTransformKind, TransformAmount } from './keyTransforms.js';
import type { Point } from './tools/PointerTool.js';
import { segmentRanges } from './curveDrawing.js';
import { speedPieces, speedRange } from './speedCurves.js';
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

/**
 * A drag of keys or of a handle: updates with the pointer, then one undo step, or nothing if cancelled. Key drags
 * take offsets in frames and screen values; handle drags the point in frames and screen values.
 */
export type GraphDrag = KeyDrag<[a: number, b: number]>;

/** Keys of one curve, as a selection or the clipboard holds them. */
interface CurveKeys {
  readonly curve: CurveRef;
  readonly keys: readonly Keyframe[];
}

/** The selected keys of one curve, with their ids as the key edits take them. */
interface SelectedKeys extends CurveKeys {
  readonly ids: ReadonlySet<number>;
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
 * The state and the edits of the interpolation editor, without DOM: which curves show, which are locked, the view;
 * and every edit of the shared key selection (KeyEditing) as a command on the session's history.
 */
export class GraphSession extends Notifier {
  readonly view = new GraphView();
  private readonly hiddenCurves = new Set<string>();
  private readonly lockedCurves = new Set<string>();
  /** Handles drawn at a third of their length, as the seed's figures show them. */
  thirds = true;
  normalised = false;
  /**
   * Each curve drawn as its speed (value per second) instead of its value, read-only: keys and handles are neither
   * drawn nor hit. It and `normalised` exclude each other, as the speeds are read in the curves' own units.
   */
  speed = false;
  private activeCurve: string | null = null;
  /** During a drag, what of the curves it can change; the rest is not redrawn until the drag ends. */
  moving: MovingParts | null = null;
  /** Normalisation frozen during a drag, so the curve under the pointer does not rescale while it moves. */
  private frozenMaps: Map<string, { scale: number; offset: number }> | null = null;
  /** Whether the view was last framed on all curves (not on the selected keys); see followKeys. */
  private framedAll = false;
  /** How many keys the curves had when they were last framed or followed. */
  private keysFramed = 0;

  constructor(readonly keys: KeyEditing) {
    super();
    keys.session.subscribeDocument(() => this.startDocument());
    // The selection decides what is drawn selected, and which handles show.
    keys.subscribe(() => this.changed());
  }

  get session(): EditorSession {
    return this.keys.session;
  }

  /** The selected keys, by key id: the key editors' one selection. Change it through `select`. */
  get selection(): ReadonlySet<number> {
    return this.keys.selection;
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

  set<K extends 'thirds' | 'normalised' | 'speed'>(option: K, on: boolean): void {
    this.frozenMaps = null;
    this[option] = on;
    if (on && option === 'normalised') this.speed = false;
    if (on && option === 'speed') this.normalised = false;
    // Normalising changes every curve's scale, speeds are other values: show them all on the new scale.
    if (option !== 'thirds') this.frameAll();
    this.changed();
  }

  /** The selected objects whose channels the list shows. */
  objects(): SceneObject[] {
    return this.session.selectedObjects();
  }

  /** Starts again with another document: its key ids and curves are others. */
  private startDocument(): void {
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
    this.keys.select(ids, mode);
  }

  /** Every key of the curves shown and not locked (A, or Ctrl+A). */
  selectAll(): void {
    this.select(
      this.curves().flatMap((c) => (c.locked ? [] : channelOf(c).keys.map((k) => k.id))),
      'replace',
    );
  }

  /**
   * The key or handle nearest a canvas point, within reach. A key wins over a handle as near as it: with dense keys
   * short handles sit on their key, and a press there means the key.
   */
  hitTest(x: number, y: number, curves = this.curves()): Hit | null {
    // The speed view draws no keys or handles: nothing there to press.
    if (this.speed) return null;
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
    if (this.speed) return [];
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
    const groups = curves.map((curve) => ({ curve, ids: null }));
    if (this.speed) this.fitSpeeds(groups);
    else this.fit(groups);
    this.framedAll = true;
    this.keysFramed = keyCount(curves);
  }

  /** Frames the selected keys (in the speed view, the speeds between them), or all when none is selected. */
  frameSelected(): void {
    const selected = this.selectedKeys();
    if (selected.length === 0) {
      this.frameAll();
      return;
    }
    if (this.speed) this.fitSpeeds(selected);
    else this.fit(selected);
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

  /**
   * In the speed view: the frames from the first key framed to the last, and the speeds between them, sampled about
   * once per pixel of the view's width.
   */
  private fitSpeeds(groups: readonly { readonly curve: CurveRef; readonly ids: ReadonlySet<number> | null }[]): void {
    let [f0, f1, v0, v1] = [Infinity, -Infinity, Infinity, -Infinity];
    const fps = this.session.scene.time.framesPerSecond;
    const samples = Math.max(SPEED_FIT_SAMPLES, Math.ceil(this.view.width));
    for (const { curve, ids } of groups) {
      const channel = channelOf(curve);
      let [a, b] = [Infinity, -Infinity];
      for (let i = 0; i < channel.keyCount; i++) {
        if (ids !== null && !ids.has(channel.keyId(i))) continue;
        a = Math.min(a, channel.frame(i));
        b = Math.max(b, channel.frame(i));
      }
      if (a > b) continue;
      [f0, f1] = [Math.min(f0, a), Math.max(f1, b)];
      // One key framed alone: the speeds on either side of it, over as many frames as the view shows at the least.
      const [from, to] = b - a < MIN_SPEED_SPAN ? [(a + b - MIN_SPEED_SPAN) / 2, (a + b + MIN_SPEED_SPAN) / 2] : [a, b];
      const [min, max] = speedRange(speedPieces(this.session.evaluator, curve, fps, from, to, (to - from) / samples, samples));
      [v0, v1] = [Math.min(v0, min), Math.max(v1, max)];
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

  /** Constant Speed over the selected keys of each curve (keyEdits.ts): on a path's distance, one speed along it. */
  constantSpeed(): void {
    this.editSelected('Constant speed', (c, ids) => constantSpeed(c, ids));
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
    this.keys.run('Set extrapolation', curves.map((curve) => this.channelCommand('Set extrapolation', curve, (c) => setExtrapolation(c, extrapolation))));
  }

  /**
   * Blender's Make Cyclic, as a toggle: the curves with selected keys (or every curve shown) repeat on both sides
   * without end; if all of them already cycle, their cycles are removed.
   */
  toggleCycles(): void {
    const curves = this.targetCurves();
    const allCycle = curves.length > 0 && curves.every((curve) => channelOf(curve).cycles !== null);
    const cycles = allCycle ? null : DEFAULT_CYCLES;
    this.keys.run(allCycle ? 'Clear cycles' : 'Make cyclic', curves.map((curve) => this.channelCommand('Cycles', curve, (c) => setCycles(c, cycles))));
  }

  /** Sets fields of the cycles of the curves with selected keys (or every curve shown), adding cycles where none are. */
  setCycleFields(fields: Partial<Cycles>): void {
    this.keys.run(
      'Set cycles',
      this.targetCurves().map((curve) => this.channelCommand('Set cycles', curve, (c) => setCycles(c, { ...(c.cycles ?? DEFAULT_CYCLES), ...fields }))),
    );
  }

  /** Unwraps 360° jumps in the rotation curves with selected keys, or in every rotation curve shown. */
  eulerFilter(): void {
    const curves = this.targetCurves().filter(isEulerCurve);
    this.keys.run('Euler filter', curves.map((curve) => this.channelCommand('Euler filter', curve, (c) => eulerFilter(c))));
  }

  /** Copies the selected keys onto the key editors' one clipboard. */
  copy(): void {
    this.keys.copy(
      this.selectedKeys().map(({ curve, keys }) => ({ objectId: curve.object.id, channel: curve.object.slots[curve.channel]!.type, keys })),
    );
  }

  get canPaste(): boolean {
    return this.keys.canPaste;
  }

  /**
   * Pastes the copied keys onto the channels they came from, the earliest at the current frame (keys on the pasted
   * frames are replaced); the pasted keys become the selection. A locked curve takes no edit, pasted keys included.
   */
  paste(): void {
    const scene = this.session.scene;
    const present = this.keys.clipboard.filter((e) => scene.object(e.objectId) !== undefined);
    const open = present.filter((e) => !this.lockedCurves.has(channelName(e.objectId, channelIndex(scene.requireObject(e.objectId).type, e.channel))));
    this.keys.paste(open.map((entry) => ({ entry, objectId: entry.objectId })));
    if (open.length < present.length) this.keys.refuse(open.length === 0 ? 'The curves to paste onto are locked.' : 'Keys were not pasted onto the locked curves.');
  }

  // Inserting keys.

  /** Ctrl+click: a key on the curve under the point without changing its shape, else one on the active channel. */
  insertAt(x: number, y: number): void {
    // The speed view's curves are not the values a key would take.
    if (this.speed) return;
    const curves = this.curves();
    const near = this.curveNear(x, y, 6, curves);
    const rawFrame = this.view.frameAt(x);
    const frame = this.keys.snap ? Math.round(rawFrame) : Math.round(rawFrame * 1000) / 1000;
    if (near) {
      const valueAt = (f: number) => this.session.evaluator.evaluateChannel(near.object.id, near.channel, f);
      if (this.keys.run('Insert key', [this.channelCommand('Insert key', near, (c, scene) => insertKeyOnCurve(c, scene.allocateId(), frame, valueAt))])) {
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
    if (this.keys.run('Insert key', [new ChannelCommand('Insert key', objectId, channel, (c, scene) => insertKey(c, scene.allocateId(), frame, real))])) {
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
    const drag = this.offsetDrag(this.selectedKeys(), grabbed.frame);
    return { ...drag, update: (dFrame, dValue) => drag.update(dFrame, dValue, false) };
  }

  /**
   * The transform a key starts (G, S, R, E, Shift+D) with the pointer at `start` (canvas pixels); null when no key is
   * selected. G moves the selected keys in time and value; S scales them in time about the current frame and in
   * value about their middle; R turns them on screen about their middle; E moves in time those on the pointer's side
   * of the current frame; Shift+D moves copies of them.
   */
  beginTransform(kind: KeyTransformKind, start: Point): BegunKeyTransform | null {
    const selected = this.selectedKeys();
    // The speed view draws no keys to follow the pointer.
    if (selected.length === 0 || this.speed) return null;
    const v = this.view;
    const middle = selectionMiddle(selected);
    const pivot = { x: v.x(kind === 'scale' ? this.session.frame : middle.frame), y: v.y(middle.value) };
    const space = { framesPerPixel: v.scale.frames, valuesPerPixel: v.scale.values, pivot, snap: this.keys.snap };
    const offsets = (drag: KeyDrag<[dFrame: number, dValue: number, fine: boolean]>) => ({
      ...drag,
      update: (a: TransformAmount, fine: boolean) => (a.kind === 'offset' ? drag.update(a.frames, a.values, fine) : undefined),
    });
    switch (kind) {
      case 'move':
        return { kind, space, drag: offsets(this.offsetDrag(selected, null)) };
      case 'extend': {
        const before = v.frameAt(start.x) < this.session.frame;
        const current = this.session.frame;
        const side = selected.flatMap((s) => {
          const keys = s.keys.filter((k) => (before ? k.frame <= current : k.frame >= current));
          return keys.length > 0 ? [{ curve: s.curve, keys, ids: new Set(keys.map((k) => k.id)) }] : [];
        });
        const drag = this.offsetDrag(side, null);
        return { kind, space, drag: { ...drag, update: (a, fine) => (a.kind === 'offset' ? drag.update(a.frames, 0, fine) : undefined) } };
      }
      case 'duplicate':
        return { kind, space, drag: offsets(this.duplicateDrag(selected)) };
      case 'scale':
      case 'rotate':
        return { kind, space, drag: this.placementDrag(selected, kind, middle) };
    }
  }

  /** Moves keys by offsets in frames and screen values, short of their unselected neighbours; snapped as `snapFrom` says. */
  private offsetDrag(selected: readonly SelectedKeys[], snapFrom: number | null): KeyDrag<[dFrame: number, dValue: number, fine: boolean]> {
    const limits = shiftLimits(selected);
    return this.beginDrag(selected, true, (dFrame: number, dValue: number, fine: boolean) => {
      const shift = limitShift(dFrame, limits.min, limits.max, this.keys.snap && !fine ? (snapFrom ?? 0) : null);
      if (shift === 0 && dValue === 0) return null;
      const parts = selected.map(({ curve, ids }) => this.channelCommand('Move keys', curve, (c) => moveKeys(c, ids, shift, dValue / curve.scale)));
      return new CompositeCommand('Move keys', parts);
    });
  }

  /** Copies of the keys, moved by offsets in frames and screen values; the copies are the selection while they move. */
  private duplicateDrag(selected: readonly SelectedKeys[]): KeyDrag<[dFrame: number, dValue: number, fine: boolean]> {
    const scene = this.session.scene;
    const copies = selected.map((s) => ({ ...s, copyIds: new Map([...s.ids].map((id) => [id, scene.allocateId()])) }));
    const before = [...this.selection];
    this.select(
      copies.flatMap((c) => [...c.copyIds.values()]),
      'replace',
    );
    return this.beginDrag(
      selected,
      false,
      (dFrame: number, dValue: number, fine: boolean) => {
        const shift = this.keys.snap && !fine ? Math.round(dFrame) : dFrame;
        if (shift === 0 && dValue === 0) return null;
        const parts = copies.map((c) =>
          this.channelCommand('Duplicate keys', c.curve, (ch) => duplicateKeys(ch, c.copyIds, shift, dValue / c.curve.scale)),
        );
        return new CompositeCommand('Duplicate keys', parts);
      },
      { restore: () => this.select(before, 'replace') },
    );
  }

  /**
   * Scales (about the current frame in time, the keys' middle in value) or turns (on screen, about their middle) the
   * keys. A turn is made in pixels, so that it looks a turn however the view stretches frames against values.
   */
  private placementDrag(selected: readonly SelectedKeys[], kind: 'scale' | 'rotate', middle: { frame: number; value: number }): BegunKeyTransform['drag'] {
    const about = this.session.frame;
    const { frames: fpp, values: vpp } = this.view.scale;
    return this.beginDrag(selected, false, (a: TransformAmount, fine: boolean) => {
      let map: { ff: number; fv: number; vf: number; vv: number; frame: number };
      if (kind === 'scale' && a.kind === 'factor') {
        if (a.frames === 1 && a.values === 1) return null;
        map = { ff: a.frames, fv: 0, vf: 0, vv: a.values, frame: about };
      } else if (kind === 'rotate' && a.kind === 'angle') {
        if (a.radians === 0) return null;
        const [cos, sin] = [Math.cos(a.radians), Math.sin(a.radians)];
        map = { ff: cos, fv: -sin * (fpp / vpp), vf: sin * (vpp / fpp), vv: cos, frame: middle.frame };
      } else return null;
      const snap = kind === 'scale' && this.keys.snap && !fine;
      const parts = selected.map(({ curve, ids }) =>
        this.channelCommand(kind === 'scale' ? 'Scale keys' : 'Rotate keys', curve, (c) => {
          // The screen's map said in the curve's own values: a curve drawn normalised is scaled by curve.scale.
          const placement = { ...map, fv: map.fv * curve.scale, vf: map.vf / curve.scale, value: middle.value / curve.scale + curve.offset };
          const placed = placeKeys(c, ids, placement);
          return snap ? snapKeys(placed, ids) : placed;
        }),
      );
      return new CompositeCommand(kind === 'scale' ? 'Scale keys' : 'Rotate keys', parts);
    });
  }

  /** Dragging one handle to a point given in frames and screen values. */
  beginHandleDrag(hit: Extract<Hit, { kind: 'handle' }>): GraphDrag {
    const { curve, key, side } = hit;
    const length = this.thirds ? 3 : 1;
    return this.beginDrag([{ curve, keys: [key], ids: new Set([key.id]) }], true, (frame: number, value: number) => {
      const tangent = { x: (frame - key.frame) * length, y: (value / curve.scale + curve.offset - key.value) * length };
      return this.channelCommand('Drag tangent', curve, (c) => setTangent(c, key.id, side, tangent));
    });
  }

  /**
   * A drag of the keys `selected`: their curves keep the normalisation they had (so the curve under the pointer does
   * not rescale while it moves). With `inPlace` (the keys keep their order, none is added), only what they can change
   * is drawn again at each update.
   */
  private beginDrag<Args extends unknown[]>(
    selected: readonly SelectedKeys[],
    inPlace: boolean,
    build: (...args: Args) => Command | null,
    hooks: DragHooks = {},
  ): KeyDrag<Args> {
    this.frozenMaps = new Map(selected.map(({ curve }) => [curve.name, { scale: curve.scale, offset: curve.offset }]));
    this.moving = inPlace ? new Map(selected.map(({ curve, ids }) => [curve.name, movingKeys(channelOf(curve), ids)])) : null;
    return this.keys.drag(build, {
      ...hooks,
      ended: () => {
        this.frozenMaps = null;
        this.moving = null;
        hooks.ended?.();
        this.changed();
      },
    });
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
    this.keys.run(label, commands);
  }

  private channelCommand(label: string, curve: CurveRef, edit: (channel: Channel, scene: Scene) => Channel): ChannelCommand {
    return new ChannelCommand(label, curve.object.id, curve.channel, edit);
  }
}

const IDENTITY = { scale: 1, offset: 0 };
/** Speeds sampled at the least across the frames the speed view frames. */
const SPEED_FIT_SAMPLES = 256;
/** Frames, the fewest the view shows (GraphView.fit), over which the speeds about one key alone are framed. */
const MIN_SPEED_SPAN = 4;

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

/** How far the keys may move in time together: the tightest of each curve's limits. */
function shiftLimits(selected: readonly SelectedKeys[]): { min: number; max: number } {
  let min = -Infinity;
  let max = Infinity;
  for (const { curve, ids } of selected) {
    const limits = frameShiftLimits(channelOf(curve), ids);
    min = Math.max(min, limits.min);
    max = Math.min(max, limits.max);
  }
  return { min, max };
}

/** The middle of the box around the keys, in frames and values as drawn. */
function selectionMiddle(selected: readonly SelectedKeys[]): { frame: number; value: number } {
  let [f0, f1, v0, v1] = [Infinity, -Infinity, Infinity, -Infinity];
  for (const { curve, keys } of selected) {
    for (const key of keys) {
      const value = screenValue(curve, key.value);
      [f0, f1, v0, v1] = [Math.min(f0, key.frame), Math.max(f1, key.frame), Math.min(v0, value), Math.max(v1, value)];
    }
  }
  return { frame: (f0 + f1) / 2, value: (v0 + v1) / 2 };
}
