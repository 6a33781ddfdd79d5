import type { Channel } from './Channel.js';
import type { Scene, SceneChange } from './Scene.js';
import { SEGMENT_STRIDE, SegmentKind, compileSegment, evaluateSegment } from './Segment.js';
import { channelIndex } from './SceneObject.js';
import { CHANNEL_COUNT, type ChannelType } from './types.js';

/**
 * Evaluates every channel of every object at a frame, as Blender evaluates its F-curves. The scene is compiled into
 * flat typed arrays (key frames, compiled segments, end slopes) that follow the scene through its change events:
 * a changed channel is recompiled in place, a change of object list or key count rebuilds the arrays.
 *
 * Channel c of object i is at index i * 9 + c, channels in CHANNEL_TYPES order. Each channel remembers the segment
 * it used last, so playback (successive frames) finds its segment in one or two comparisons and scrubbing
 * (random frames) falls back to a binary search.
 */
export class Evaluator {
  private ids: number[] = [];
  private indexById = new Map<number, number>();
  private keyStart = new Int32Array(0);
  private keyCount = new Int32Array(0);
  private frames = new Float64Array(0);
  private segments = new Float64Array(0);
  private kinds = new Uint8Array(0);
  private staticValues = new Float64Array(0);
  private leftSlope = new Float64Array(0);
  private rightSlope = new Float64Array(0);
  private cursor = new Int32Array(0);
  private needsRebuild = true;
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

  /** Object ids in the order of the output: object i's channels start at i * 9. */
  get objectIds(): readonly number[] {
    this.sync();
    return this.ids;
  }

  /** Number of values `evaluate` writes: objects × 9. */
  get outputLength(): number {
    this.sync();
    return this.ids.length * CHANNEL_COUNT;
  }

  /** Writes all channels of all objects at `frame` into `out` (length at least `outputLength`). */
  evaluate(frame: number, out: Float64Array): void {
    this.sync();
    const count = this.keyCount.length;
    if (out.length < count) throw new RangeError(`output holds ${out.length} values, the scene has ${count}`);
    for (let c = 0; c < count; c++) out[c] = this.channelValue(c, frame);
  }

  /** The value of one channel of one object at `frame`. */
  evaluateChannel(objectId: number, channel: ChannelType, frame: number): number {
    this.sync();
    const index = this.indexById.get(objectId);
    if (index === undefined) throw new RangeError(`no object with id ${objectId}`);
    return this.channelValue(index * CHANNEL_COUNT + channelIndex(channel), frame);
  }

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
        // Binary search for the last key at or before the frame; the first key is before it, the last after it.
        let lo = start;
        let hi = last;
        while (hi - lo > 1) {
          const mid = (lo + hi) >>> 1;
          if (frames[mid]! <= frame) lo = mid;
          else hi = mid;
        }
        i = lo;
      }
      this.cursor[c] = i - start;
    }
    return evaluateSegment(this.segments, i * SEGMENT_STRIDE, this.kinds[i] as SegmentKind, frame - frames[i]!);
  }

  private onChange(change: SceneChange): void {
    if (this.needsRebuild) return;
    switch (change.kind) {
      case 'objects':
        this.needsRebuild = true;
        break;
      case 'object':
        this.dirtyObjects.add(change.id);
        break;
      case 'channel':
        this.dirtyChannels.add(this.indexById.get(change.id)! * CHANNEL_COUNT + change.channel);
        break;
      case 'time':
      case 'frame':
        break;
    }
  }

  private sync(): void {
    if (this.needsRebuild) {
      this.rebuild();
      return;
    }
    for (const id of this.dirtyObjects) this.compileStaticValues(this.indexById.get(id)!);
    this.dirtyObjects.clear();
    for (const c of this.dirtyChannels) {
      const object = this.scene.objects[Math.floor(c / CHANNEL_COUNT)]!;
      const channel = object.channels[c % CHANNEL_COUNT]!;
      if (channel.keys.length !== this.keyCount[c]) {
        this.rebuild();
        return;
      }
      this.compileChannel(c, channel);
    }
    this.dirtyChannels.clear();
  }

  private rebuild(): void {
    const objects = this.scene.objects;
    const channelTotal = objects.length * CHANNEL_COUNT;
    let keyTotal = 0;
    for (const object of objects) for (const channel of object.channels) keyTotal += channel.keys.length;

    this.ids = objects.map((o) => o.id);
    this.indexById = new Map(this.ids.map((id, i) => [id, i]));
    this.keyStart = new Int32Array(channelTotal);
    this.keyCount = new Int32Array(channelTotal);
    this.frames = new Float64Array(keyTotal);
    this.segments = new Float64Array(keyTotal * SEGMENT_STRIDE);
    this.kinds = new Uint8Array(keyTotal);
    this.staticValues = new Float64Array(channelTotal);
    this.leftSlope = new Float64Array(channelTotal);
    this.rightSlope = new Float64Array(channelTotal);
    this.cursor = new Int32Array(channelTotal);

    let offset = 0;
    for (let i = 0; i < objects.length; i++) {
      const object = objects[i]!;
      this.compileStaticValues(i);
      for (let k = 0; k < CHANNEL_COUNT; k++) {
        const c = i * CHANNEL_COUNT + k;
        const channel = object.channels[k]!;
        this.keyStart[c] = offset;
        this.keyCount[c] = channel.keys.length;
        offset += channel.keys.length;
        this.compileChannel(c, channel);
      }
    }
    this.needsRebuild = false;
    this.dirtyChannels.clear();
    this.dirtyObjects.clear();
  }

  private compileStaticValues(objectIndex: number): void {
    const object = this.scene.objects[objectIndex]!;
    for (let k = 0; k < CHANNEL_COUNT; k++) this.staticValues[objectIndex * CHANNEL_COUNT + k] = object.staticValue(k);
  }

  /** Compiles a channel into its slots, which must already be sized for its key count. */
  private compileChannel(c: number, channel: Channel): void {
    const keys = channel.keys;
    const start = this.keyStart[c]!;
    const n = keys.length;
    this.cursor[c] = 0;
    for (let j = 0; j < n; j++) {
      const key = keys[j]!;
      this.frames[start + j] = key.frame;
      const offset = (start + j) * SEGMENT_STRIDE;
      if (j < n - 1) {
        this.kinds[start + j] = compileSegment(key, keys[j + 1]!, this.segments, offset);
      } else {
        // The last key starts no segment; its slot holds its value for extrapolation.
        this.segments.fill(0, offset, offset + SEGMENT_STRIDE);
        this.segments[offset + 1] = key.value;
        this.kinds[start + j] = SegmentKind.Constant;
      }
    }
    this.leftSlope[c] = n > 0 ? endSlope(channel, 'start') : 0;
    this.rightSlope[c] = n > 0 ? endSlope(channel, 'end') : 0;
  }
}

/**
 * The slope a channel continues with beyond its first or last key (Blender's rules): none with constant
 * extrapolation or when the end key's own interpolation is CONSTANT; the chord to the neighbour key when it is
 * LINEAR; otherwise the direction of the end key's outer handle (none if that handle has no length in time).
 */
export function endSlope(channel: Channel, end: 'start' | 'end'): number {
  const keys = channel.keys;
  const key = end === 'start' ? keys[0]! : keys[keys.length - 1]!;
  if (channel.extrapolation === 'CONSTANT' || key.interpolation === 'CONSTANT') return 0;
  if (key.interpolation === 'LINEAR') {
    if (keys.length < 2) return 0;
    const neighbour = end === 'start' ? keys[1]! : keys[keys.length - 2]!;
    return (neighbour.value - key.value) / (neighbour.frame - key.frame);
  }
  const handle = end === 'start' ? key.inTangent : key.outTangent;
  return handle.x === 0 ? 0 : handle.y / handle.x;
}
