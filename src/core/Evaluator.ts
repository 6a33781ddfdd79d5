import { type Channel, KEY_STRIDE, KeyField, interpolationAt } from './Channel.js';
import { MIN_SPAN } from './limits.js';
import type { Scene, SceneChange } from './Scene.js';
import type { SceneObject } from './SceneObject.js';
import { SEGMENT_STRIDE, SegmentKind, compileSegment, easedSlope, evaluateEased, evaluateSegment, evaluateSegmentWithSlope } from './Segment.js';
import { channelIndex } from './SceneObject.js';
import { CYCLE_MODES, type ChannelRef } from './types.js';

/**
 * Evaluates every channel of every object at a frame, as Blender evaluates its F-curves. Each channel is compiled
 * into a region of its own in flat typed arrays (key frames, compiled segments), found through per-channel tables
 * (where its region starts, its key count, static value, end slopes), and the Evaluator follows the scene through
 * its change events, so that an edit costs what it changes:
 * - a changed channel is recompiled in its region, or in a new one at the end when it outgrew it;
 * - a change of the object list reorders the per-channel tables and compiles only objects it has not seen.
 * Regions left behind are reclaimed by compacting when they are as large as those in use.
 *
 * Object i's channels start at `objectOffsets[i]`, in its kind's channel order (kindChannels): a Cube has fifteen, a
 * Locator three. Channels without keys are copied from a table of static values; only animated channels are
 * evaluated one by one, so properties a scene does not animate cost nothing per frame. Each channel remembers the
 * segment it used last, so playback (successive frames) finds its segment in one or two comparisons and scrubbing
 * (random frames) falls back to a binary search.
 */
export class Evaluator {
  private ids: number[] = [];
  private indexById = new Map<number, number>();
  /** Where each object's channels start, and (at the end) the number of channels: objects + 1 entries. */
  private offsets = new Int32Array(1);
  /** The channels with keys, in index order; rebuilt when one gains or loses its keys or channels move. */
  private animated = new Int32Array(0);
  private animatedCount = 0;
  private animatedStale = true;
  /** The objects and channels compiled, by channel index: what an event's change is compared with. */
  private compiledObjects: SceneObject[] = [];
  private compiledChannels: (Channel | null)[] = [];

  // Per channel.
  private keyStart = new Int32Array(0);
  private keyCount = new Int32Array(0);
  private keyCapacity = new Int32Array(0);
  private staticValues = new Float64Array(0);
  private leftSlope = new Float64Array(0);
  private rightSlope = new Float64Array(0);
  /**
   * A channel's cycles, read from tables rather than from its Channel (a pointer chase per channel and frame):
   * the modes before and after as indices in CYCLE_MODES (NONE without cycles), and the counts.
   */
  private cycleBefore = new Uint8Array(0);
  private cycleAfter = new Uint8Array(0);
  private cycleBeforeCount = new Float64Array(0);
  private cycleAfterCount = new Float64Array(0);
  /** 1 where the channel has eased segments or cycles (and keys): those take specialValue. */
  private special = new Uint8Array(0);
  /** What `cycle` found: the frame to evaluate and the value to add. */
  private cycledFrame = 0;
  private cycleOffset = 0;
  /** +1, or −1 where a MIRROR cycle runs the keys backwards: what a slope there is multiplied by. */
  private cycleDirection = 1;
  /** The slope the last value asked with one has (value per frame). */
  private readonly slope = new Float64Array(1);
  private cursor = new Int32Array(0);

  // Per key, in regions: a channel's keys are keyStart[c] .. keyStart[c] + keyCount[c] - 1.
  private frames = new Float64Array(0);
  private segments = new Float64Array(0);
  private kinds = new Uint8Array(0);
  /** Slots handed out to regions, and slots in regions no channel uses any more. */
  private slotsUsed = 0;
  private slotsFree = 0;

  /** Channels compiled since construction: the work edits cost, which tests and benchmarks count. */
  private compiled = 0;
  private needsRebuild = true;
  private objectsChanged = false;
  private readonly dirtyChannels = new Set<number>();
  private readonly dirtyObjects = new Set<number>();
  private readonly unsubscribe: () => void;

  constructor(private readonly scene: Scene) {
    this.unsubscribe = scene.subscribe((change) => this.onChange(change));
  }

  /** Stops following the scene. */
  dispose(): void {
    this.unsubscribe();
  }

  /** Object ids in the order of the output: object i's channels start at `objectOffsets[i]`. */
  get objectIds(): readonly number[] {
    this.sync();
    return this.ids;
  }

  /** Where each object's channels start in the output, in the order of objectIds, and then the output's length. */
  get objectOffsets(): Int32Array {
    this.sync();
    return this.offsets;
  }

  /** Where the channels of the object with id `objectId` start in the output. */
  offsetOf(objectId: number): number {
    this.sync();
    const index = this.indexById.get(objectId);
    if (index === undefined) throw new RangeError(`no object with id ${objectId}`);
    return this.offsets[index]!;
  }

  /** Number of values `evaluate` writes: every channel of every object. */
  get outputLength(): number {
    this.sync();
    return this.offsets[this.ids.length]!;
  }

  /** Bytes of the compiled arrays, for memory reports. */
  get byteLength(): number {
    this.sync();
    const cycles = this.cycleBefore.byteLength * 2 + this.cycleBeforeCount.byteLength * 2;
    const perChannel = this.keyStart.byteLength * 3 + this.staticValues.byteLength * 3 + this.cursor.byteLength + this.animated.byteLength + cycles;
    return perChannel + this.offsets.byteLength + this.frames.byteLength + this.segments.byteLength + this.kinds.byteLength;
  }

  /** How many channels have been compiled so far (a rebuild compiles them all, an edit only those it changed). */
  get channelsCompiled(): number {
    return this.compiled;
  }

  /** Writes all channels of all objects at `frame` into `out` (length at least `outputLength`). */
  evaluate(frame: number, out: Float64Array): void {
    this.sync();
    const count = this.offsets[this.ids.length]!;
    if (out.length < count) throw new RangeError(`output holds ${out.length} values, the scene has ${count}`);
    if (this.animatedStale) this.collectAnimated(count);
    out.set(this.staticValues.subarray(0, count));
    const animated = this.animated;
    // Channels with eased segments or cycles take a path of their own, so that the path every other channel takes
    // stays as small as the JIT needs it to be fast (one more segment kind there costs plain channels 13 %).
    for (let a = 0; a < this.animatedCount; a++) {
      const c = animated[a]!;
      out[c] = this.special[c] === 1 ? this.specialValue(c, frame) : this.channelValue(c, frame);
    }
  }

  /**
   * Writes the values at `frame` of the channels at `channels[0..count)` (indices into the output, as objectOffsets
   * and offsetOf give them) into `values`, and when `slopes` is given their slopes (value per frame) too, in one
   * search of each channel's segment: for samplers, which need a curve's slope beside its value. At a key, or a
   * cycle's boundary, the slope is that of either side; ask a little before or after it for one side's. Channels
   * without keys get their static value and a slope of 0.
   */
  evaluateChannels(channels: ArrayLike<number>, count: number, frame: number, values: Float64Array, slopes: Float64Array | null = null): void {
    this.sync();
    const withSlopes = slopes !== null;
    for (let a = 0; a < count; a++) {
      const c = channels[a]!;
      if (this.keyCount[c] === 0) {
        values[c] = this.staticValues[c]!;
        if (withSlopes) slopes[c] = 0;
        continue;
      }
      values[c] = this.special[c] === 1 ? this.specialValue(c, frame, withSlopes) : withSlopes ? this.channelValueAndSlope(c, frame) : this.channelValue(c, frame);
      if (withSlopes) slopes[c] = this.slope[0]!;
    }
  }

  /** Lists the channels with keys. */
  private collectAnimated(count: number): void {
    if (this.animated.length < count) this.animated = new Int32Array(Math.max(count, this.animated.length * 2));
    let n = 0;
    for (let c = 0; c < count; c++) if (this.keyCount[c]! > 0) this.animated[n++] = c;
    this.animatedCount = n;
    this.animatedStale = false;
  }

  /** The value of one channel (by name or index) of one object at `frame`. */
  evaluateChannel(objectId: number, channel: ChannelRef, frame: number): number {
    this.sync();
    const index = this.indexById.get(objectId);
    if (index === undefined) throw new RangeError(`no object with id ${objectId}`);
    const c = this.offsets[index]! + channelIndex(this.compiledObjects[index]!.type, channel);
    return this.special[c] === 1 ? this.specialValue(c, frame) : this.channelValue(c, frame);
  }

  /**
   * The value of a channel without eased segments or cycles at `frame`: its keys' segments, or beyond them its
   * extrapolation.
   */
  private channelValue(c: number, frame: number): number {
    const n = this.keyCount[c]!;
    if (n === 0) return this.staticValues[c]!;
    const frames = this.frames;
    const start = this.keyStart[c]!;
    const firstFrame = frames[start]!;
    if (frame <= firstFrame) return this.segments[start * SEGMENT_STRIDE + 1]! - this.leftSlope[c]! * (firstFrame - frame);
    const last = start + n - 1;
    const lastFrame = frames[last]!;
    if (frame >= lastFrame) return this.segments[last * SEGMENT_STRIDE + 1]! + this.rightSlope[c]! * (frame - lastFrame);

    let i = start + this.cursor[c]!;
    if (!(frames[i]! <= frame && frame < frames[i + 1]!)) {
      if (frame >= frames[i + 1]! && frame < frames[i + 2]!) {
        i++;
      } else {
        i = lastKeyAtOrBefore(frames, start, last, frame);
      }
      this.cursor[c] = i - start;
    }
    return evaluateSegment(this.segments, i * SEGMENT_STRIDE, this.kinds[i] as SegmentKind, frame - frames[i]!);
  }

  /**
   * channelValue with its slope into `slope[0]`, in one solve. Apart from channelValue, whose size the JIT inlines
   * into evaluate: with this path inside it, scrubbing took a quarter longer.
   */
  private channelValueAndSlope(c: number, frame: number): number {
    const start = this.keyStart[c]!;
    const last = start + this.keyCount[c]! - 1;
    const frames = this.frames;
    if (frame <= frames[start]! || frame >= frames[last]!) {
      this.slope[0] = frame <= frames[start]! ? this.leftSlope[c]! : this.rightSlope[c]!;
      return this.channelValue(c, frame);
    }
    const i = lastKeyAtOrBefore(frames, start, last, frame);
    return evaluateSegmentWithSlope(this.segments, i * SEGMENT_STRIDE, this.kinds[i] as SegmentKind, frame - frames[i]!, this.slope);
  }

  /** The value of a channel with eased segments or cycles at `frame` (and its slope into `slope[0]` when asked). */
  private specialValue(c: number, frame: number, withSlope = false): number {
    const start = this.keyStart[c]!;
    const last = start + this.keyCount[c]! - 1;
    this.cycle(c, frame);
    const t = this.cycledFrame;
    const offset = this.cycleOffset;
    const direction = this.cycleDirection;
    if (!(t > this.frames[start]! && t < this.frames[last]!)) {
      if (!withSlope) return this.channelValue(c, t) + offset;
      const value = this.channelValueAndSlope(c, t) + offset;
      this.slope[0] = this.slope[0]! * direction;
      return value;
    }
    const i = lastKeyAtOrBefore(this.frames, start, last, t);
    const kind = this.kinds[i] as SegmentKind;
    const at = i * SEGMENT_STRIDE;
    const dt = t - this.frames[i]!;
    if (kind !== SegmentKind.Eased) {
      if (!withSlope) return evaluateSegment(this.segments, at, kind, dt) + offset;
      const value = evaluateSegmentWithSlope(this.segments, at, kind, dt, this.slope) + offset;
      this.slope[0] = this.slope[0]! * direction;
      return value;
    }
    if (withSlope) this.slope[0] = easedSlope(this.segments, at, dt) * direction;
    return evaluateEased(this.segments, at, dt) + offset;
  }

  /**
   * Where a channel's cycles (Blender's CYCLES F-modifier, fcm_cycles_time) take `frame`: beyond the keys, into the
   * key range (a repetition, or its mirror image), with REPEAT_OFFSET's rise of a cycle per cycle to add. Inside
   * the keys, past the count of cycles, or where a side repeats nothing, the frame stays and the curve's own
   * extrapolation goes on. Sets cycledFrame and cycleOffset (fields, not a new object per channel and frame).
   */
  private cycle(c: number, frame: number): void {
    this.cycledFrame = frame;
    this.cycleOffset = 0;
    this.cycleDirection = 1;
    const start = this.keyStart[c]!;
    const last = start + this.keyCount[c]! - 1;
    const first = this.frames[start]!;
    const end = this.frames[last]!;
    const side = frame < first ? -1 : frame > end ? 1 : 0;
    if (side === 0) return;
    const mode = side < 0 ? this.cycleBefore[c]! : this.cycleAfter[c]!;
    const span = end - first;
    if (mode === CYCLE.NONE || span === 0) return;
    const from = side < 0 ? first : end;
    const cycle = (side * (frame - from)) / span;
    const count = side < 0 ? this.cycleBeforeCount[c]! : this.cycleAfterCount[c]!;
    if (count !== 0 && cycle > count) return;
    // The remainder keeps the sign of frame - from, as C's fmod does.
    const within = (frame - from) % span;
    let offset = 0;
    if (mode === CYCLE.REPEAT_OFFSET) {
      const rise = this.segments[last * SEGMENT_STRIDE + 1]! - this.segments[start * SEGMENT_STRIDE + 1]!;
      offset = (side < 0 ? Math.floor((frame - from) / span) : Math.ceil((frame - from) / span)) * rise;
    }
    let t: number;
    if (within === 0) {
      t = side > 0 ? end : first;
      if (mode === CYCLE.MIRROR && Math.trunc(cycle) % 2 === 1) t = side > 0 ? first : end;
    } else if (mode === CYCLE.MIRROR && Math.trunc(cycle + 1) % 2 === 1) {
      t = (side < 0 ? first : end) - within;
      this.cycleDirection = -1;
    } else {
      t = first + within;
    }
    if (t < first) t += span;
    this.cycledFrame = t;
    this.cycleOffset = offset;
  }

  private onChange(change: SceneChange): void {
    if (this.needsRebuild) return;
    switch (change.kind) {
      case 'objects':
        this.objectsChanged = true;
        break;
      case 'object':
        this.dirtyObjects.add(change.id);
        break;
      case 'channel':
        // An object inserted since the last sync is compiled whole when the object list is synced.
        if (this.indexById.has(change.id)) this.dirtyChannels.add(this.offsets[this.indexById.get(change.id)!]! + change.channel);
        break;
      case 'time':
      case 'frame':
      case 'render':
        break;
    }
  }

  private sync(): void {
    if (this.needsRebuild) {
      this.rebuild();
      return;
    }
    // Channels first, at the indices they were marked at; then the object list, which may reorder them.
    for (const c of this.dirtyChannels) {
      const index = objectAt(this.offsets, this.ids.length, c);
      this.compileChannel(c, this.compiledObjects[index]!.channels[c - this.offsets[index]!]!);
    }
    this.dirtyChannels.clear();
    for (const id of this.dirtyObjects) {
      const index = this.indexById.get(id);
      if (index !== undefined) this.compileStaticValues(index, this.compiledObjects[index]!);
    }
    this.dirtyObjects.clear();
    if (this.objectsChanged) this.syncObjects();
    if (this.slotsFree > this.slotsUsed / 2 && this.slotsFree > 4096) this.rebuild();
  }

  /** Rebuilds everything: on the first use, and to compact the regions. */
  private rebuild(): void {
    const objects = this.scene.objects;
    let keyTotal = 0;
    let channelTotal = 0;
    this.offsets = new Int32Array(objects.length + 1);
    for (let i = 0; i < objects.length; i++) {
      this.offsets[i] = channelTotal;
      channelTotal += objects[i]!.channels.length;
      for (const channel of objects[i]!.channels) keyTotal += channel.keyCount;
    }
    this.offsets[objects.length] = channelTotal;
    this.resizeChannelTables(channelTotal);
    // Room to grow: a channel that outgrows its region moves to the end without copying the arrays at once.
    const capacity = keyTotal + (keyTotal >> 3) + 64;
    this.frames = new Float64Array(capacity);
    this.segments = new Float64Array(capacity * SEGMENT_STRIDE);
    this.kinds = new Uint8Array(capacity);
    this.slotsUsed = 0;
    this.slotsFree = 0;
    this.ids = objects.map((o) => o.id);
    this.indexById = new Map(this.ids.map((id, i) => [id, i]));
    this.compiledObjects = objects.slice();
    this.compiledChannels = new Array(channelTotal).fill(null);
    this.animatedStale = true;
    for (let i = 0; i < objects.length; i++) this.compileObject(i, objects[i]!);
    this.needsRebuild = false;
    this.objectsChanged = false;
    this.dirtyChannels.clear();
    this.dirtyObjects.clear();
  }

  /**
   * Follows a change of the object list. Commands insert, remove or replace a few objects at a time, so the lists
   * before and after share a head and a tail: the per-channel tables of the tail move (one copy each), the objects
   * between are compiled, and the regions of those that left are freed. Objects kept keep their compiled regions.
   */
  private syncObjects(): void {
    const objects = this.scene.objects;
    const old = this.compiledObjects;
    let head = 0;
    while (head < old.length && head < objects.length && old[head] === objects[head]) head++;
    let tail = 0;
    while (tail < old.length - head && tail < objects.length - head && old[old.length - 1 - tail] === objects[objects.length - 1 - tail]) tail++;
    const oldEnd = old.length - tail;
    const newEnd = objects.length - tail;
    // Thousands of objects at once (a paste, a new document): compiling all is as cheap, and simpler.
    if (newEnd - head > 4096) {
      this.rebuild();
      return;
    }

    const oldOffsets = this.offsets;
    const from = oldOffsets[head]!;
    const oldTailStart = oldOffsets[oldEnd]!;
    const oldTotal = oldOffsets[old.length]!;
    for (let c = from; c < oldTailStart; c++) this.slotsFree += this.keyCapacity[c]!;
    for (let i = head; i < oldEnd; i++) this.indexById.delete(old[i]!.id);
    const added = objects.slice(head, newEnd);
    let addedChannels = 0;
    for (const object of added) addedChannels += object.channels.length;
    const newTailStart = from + addedChannels;
    const newTotal = newTailStart + (oldTotal - oldTailStart);
    this.growChannelTables(newTotal);
    if (oldTailStart !== newTailStart) {
      for (const table of this.channelTables()) table.copyWithin(newTailStart, oldTailStart, oldTotal);
    }
    const offsets = new Int32Array(objects.length + 1);
    offsets.set(oldOffsets.subarray(0, head + 1));
    for (let i = head; i < newEnd; i++) offsets[i + 1] = offsets[i]! + objects[i]!.channels.length;
    for (let i = newEnd; i < objects.length; i++) offsets[i + 1] = oldOffsets[i - newEnd + oldEnd + 1]! - oldTailStart + newTailStart;
    this.offsets = offsets;
    this.compiledObjects.splice(head, oldEnd - head, ...added);
    this.compiledChannels.splice(from, oldTailStart - from, ...new Array<null>(addedChannels).fill(null));
    this.ids.splice(head, oldEnd - head, ...added.map((o) => o.id));
    // A new object has no region yet.
    this.keyCapacity.fill(0, from, newTailStart);
    for (let i = head; i < newEnd; i++) this.compileObject(i, objects[i]!);
    this.animatedStale = true;
    const moved = oldEnd === newEnd ? newEnd : objects.length;
    for (let i = head; i < moved; i++) this.indexById.set(objects[i]!.id, i);
    this.objectsChanged = false;
  }

  private channelTables(): (Int32Array | Float64Array | Uint8Array)[] {
    return [
      this.keyStart, this.keyCount, this.keyCapacity, this.staticValues, this.leftSlope, this.rightSlope, this.cursor, this.special,
      this.cycleBefore, this.cycleAfter, this.cycleBeforeCount, this.cycleAfterCount,
    ];
  }

  /** New, empty per-channel tables for `channels` channels. */
  private resizeChannelTables(channels: number): void {
    this.keyStart = new Int32Array(channels);
    this.keyCount = new Int32Array(channels);
    this.keyCapacity = new Int32Array(channels);
    this.staticValues = new Float64Array(channels);
    this.leftSlope = new Float64Array(channels);
    this.rightSlope = new Float64Array(channels);
    this.special = new Uint8Array(channels);
    this.cursor = new Int32Array(channels);
    this.cycleBefore = new Uint8Array(channels);
    this.cycleAfter = new Uint8Array(channels);
    this.cycleBeforeCount = new Float64Array(channels);
    this.cycleAfterCount = new Float64Array(channels);
  }

  /** Makes room for `channels` channels in the tables, keeping their contents; grows geometrically. */
  private growChannelTables(channels: number): void {
    if (channels <= this.keyStart.length) return;
    const capacity = Math.max(channels, this.keyStart.length * 2);
    const grow = <T extends Int32Array | Float64Array | Uint8Array>(table: T, make: (n: number) => T): T => {
      const bigger = make(capacity);
      bigger.set(table);
      return bigger;
    };
    this.keyStart = grow(this.keyStart, (n) => new Int32Array(n));
    this.keyCount = grow(this.keyCount, (n) => new Int32Array(n));
    this.keyCapacity = grow(this.keyCapacity, (n) => new Int32Array(n));
    this.staticValues = grow(this.staticValues, (n) => new Float64Array(n));
    this.leftSlope = grow(this.leftSlope, (n) => new Float64Array(n));
    this.rightSlope = grow(this.rightSlope, (n) => new Float64Array(n));
    this.special = grow(this.special, (n) => new Uint8Array(n));
    this.cursor = grow(this.cursor, (n) => new Int32Array(n));
    this.cycleBefore = grow(this.cycleBefore, (n) => new Uint8Array(n));
    this.cycleAfter = grow(this.cycleAfter, (n) => new Uint8Array(n));
    this.cycleBeforeCount = grow(this.cycleBeforeCount, (n) => new Float64Array(n));
    this.cycleAfterCount = grow(this.cycleAfterCount, (n) => new Float64Array(n));
  }

  private compileObject(index: number, object: SceneObject): void {
    this.compileStaticValues(index, object);
    const offset = this.offsets[index]!;
    for (let k = 0; k < object.channels.length; k++) this.compileChannel(offset + k, object.channels[k]!);
  }

  private compileStaticValues(index: number, object: SceneObject): void {
    this.compiledObjects[index] = object;
    const offset = this.offsets[index]!;
    // A property at a time: reading one makes its array of components.
    for (const slot of object.slots) {
      if (slot.component !== 0) continue;
      const values = slot.property.read(object);
      for (let k = 0; k < values.length; k++) this.staticValues[offset + slot.index + k] = values[k]!;
    }
  }

  /** Compiles a channel into its region, or into a new one when it has outgrown it. */
  private compileChannel(c: number, channel: Channel): void {
    if (this.compiledChannels[c] === channel) return;
    if ((channel.keyCount > 0) !== (this.keyCount[c]! > 0)) this.animatedStale = true;
    this.compiledChannels[c] = channel;
    this.compiled++;
    const n = channel.keyCount;
    if (n > this.keyCapacity[c]!) {
      this.slotsFree += this.keyCapacity[c]!;
      // Slack when a region is outgrown: a channel that gains one key is likely to gain more.
      const capacity = this.keyCapacity[c] === 0 ? n : n + Math.max(2, n >> 3);
      this.keyStart[c] = this.allocate(capacity);
      this.keyCapacity[c] = capacity;
    }
    this.keyCount[c] = n;
    this.cursor[c] = 0;
    const keys = channel.data;
    const start = this.keyStart[c]!;
    let eased = false;
    for (let j = 0; j < n; j++) {
      this.frames[start + j] = keys[j * KEY_STRIDE + KeyField.frame]!;
      const offset = (start + j) * SEGMENT_STRIDE;
      if (j < n - 1) {
        const kind = compileSegment(keys, j, this.segments, offset);
        this.kinds[start + j] = kind;
        eased ||= kind === SegmentKind.Eased;
      } else {
        // The last key starts no segment; its slot holds its value for extrapolation.
        this.segments.fill(0, offset, offset + SEGMENT_STRIDE);
        this.segments[offset + 1] = keys[j * KEY_STRIDE + KeyField.value]!;
        this.kinds[start + j] = SegmentKind.Constant;
      }
    }
    this.leftSlope[c] = n > 0 ? endSlope(channel, 'start') : 0;
    this.rightSlope[c] = n > 0 ? endSlope(channel, 'end') : 0;
    this.special[c] = n > 0 && (channel.cycles !== null || eased) ? 1 : 0;
    const cycles = channel.cycles;
    this.cycleBefore[c] = cycles === null ? CYCLE.NONE : CYCLE_INDEX.get(cycles.before)!;
    this.cycleAfter[c] = cycles === null ? CYCLE.NONE : CYCLE_INDEX.get(cycles.after)!;
    this.cycleBeforeCount[c] = cycles?.beforeCount ?? 0;
    this.cycleAfterCount[c] = cycles?.afterCount ?? 0;
  }

  /** Hands out `count` key slots at the end of the arrays, growing them geometrically when they are full. */
  private allocate(count: number): number {
    const start = this.slotsUsed;
    const needed = start + count;
    if (needed > this.frames.length) {
      const capacity = Math.max(needed, this.frames.length * 2);
      const frames = new Float64Array(capacity);
      frames.set(this.frames.subarray(0, start));
      const segments = new Float64Array(capacity * SEGMENT_STRIDE);
      segments.set(this.segments.subarray(0, start * SEGMENT_STRIDE));
      const kinds = new Uint8Array(capacity);
      kinds.set(this.kinds.subarray(0, start));
      this.frames = frames;
      this.segments = segments;
      this.kinds = kinds;
    }
    this.slotsUsed = needed;
    return start;
  }
}

/**
 * The slope a channel continues with beyond its first or last key (Blender's rules): none with constant
 * extrapolation or when the end key's own interpolation is CONSTANT; the chord to the neighbour key when it is
 * LINEAR; otherwise the direction of the end key's outer handle (none if that handle has no length in time). A
 * chord or handle shorter in time than MIN_SPAN counts as vertical too: its slope could overflow over the range.
 */
export function endSlope(channel: Channel, end: 'start' | 'end'): number {
  const n = channel.keyCount;
  const i = end === 'start' ? 0 : n - 1;
  const interpolation = interpolationAt(channel.data, i);
  if (channel.extrapolation === 'CONSTANT' || interpolation === 'CONSTANT') return 0;
  const at = i * KEY_STRIDE;
  const keys = channel.data;
  let dx: number;
  let dy: number;
  if (interpolation === 'LINEAR') {
    if (n < 2) return 0;
    const neighbour = (end === 'start' ? 1 : n - 2) * KEY_STRIDE;
    dx = keys[neighbour + KeyField.frame]! - keys[at + KeyField.frame]!;
    dy = keys[neighbour + KeyField.value]! - keys[at + KeyField.value]!;
  } else {
    dx = keys[at + (end === 'start' ? KeyField.inX : KeyField.outX)]!;
    dy = keys[at + (end === 'start' ? KeyField.inY : KeyField.outY)]!;
  }
  return Math.abs(dx) < MIN_SPAN ? 0 : dy / dx;
}

/** Cycle modes by their index in CYCLE_MODES, as the cycle tables hold them. */
const CYCLE_INDEX = new Map(CYCLE_MODES.map((mode, i) => [mode, i]));
const CYCLE = { NONE: CYCLE_INDEX.get('NONE')!, REPEAT_OFFSET: CYCLE_INDEX.get('REPEAT_OFFSET')!, MIRROR: CYCLE_INDEX.get('MIRROR')! } as const;

/** The index of the object whose channels (from `offsets`, `count` objects) hold channel `c`. */
function objectAt(offsets: Int32Array, count: number, c: number): number {
  let lo = 0;
  let hi = count;
  while (hi - lo > 1) {
    const mid = (lo + hi) >>> 1;
    if (offsets[mid]! <= c) lo = mid;
    else hi = mid;
  }
  return lo;
}

/** The index of the last key at or before `frame`, by binary search between `lo` (before it) and `hi` (after it). */
function lastKeyAtOrBefore(frames: Float64Array, lo: number, hi: number, frame: number): number {
  while (hi - lo > 1) {
    const mid = (lo + hi) >>> 1;
    if (frames[mid]! <= frame) lo = mid;
    else hi = mid;
  }
  return lo;
}
