import { ChannelCommand } from '../core/commands/ChannelCommand.js';
import { CompositeCommand } from '../core/commands/Command.js';
import { keyIndexAtFrame } from '../core/Channel.js';
import type { Drag } from '../core/History.js';
import { insertKey, setKeyFields } from '../core/keyEdits.js';
import { propertyIndices } from '../core/kinds.js';
import { scenePose } from '../core/scenePose.js';
import type { Vec3 } from '../core/types.js';
import type { EditorSession } from './EditorSession.js';

/**
 * A drag of a key on an object's motion path, as Maya's editable motion trail: the object's translation at the key's
 * frame moves by the drag's offset in the world, taken into the frame its translation is in (its parent's, or its
 * path's) at that frame, so that the path's dot goes where the pointer puts it. Each translation channel's key on
 * that frame takes the new value, or one is inserted where a channel has none; a channel without any keys is also
 * keyed at its still value on the neighbouring translation keys' frames, so that the path bends between them and
 * stays where it was beyond. One undo step.
 */
export class MotionPathKeyDrag {
  private readonly drag: Drag;
  /** The frame's linear part inverted: a world offset to an offset of the translation (3×3, column-major). */
  private readonly toFrame: Float64Array;
  private readonly start: readonly number[];
  /** The frames of the object's translation keys just before and after the key's, where there are any. */
  private readonly neighbours: readonly number[];

  constructor(
    private readonly session: EditorSession,
    private readonly objectId: number,
    private readonly frame: number,
  ) {
    const { scene, evaluator } = session;
    const object = scene.requireObject(objectId);
    const m = scenePose(scene, evaluator, frame).frame(object);
    this.toFrame = invert3([m[0]!, m[1]!, m[2]!, m[4]!, m[5]!, m[6]!, m[8]!, m[9]!, m[10]!]);
    const translation = propertyIndices(object.type, 'translation');
    this.start = translation.map((c) => evaluator.evaluateChannel(objectId, c, frame));
    const frames = translation.flatMap((c) => object.channels[c]!.keys.map((k) => k.frame));
    const before = Math.max(...frames.filter((f) => f < frame));
    const after = Math.min(...frames.filter((f) => f > frame));
    this.neighbours = [before, after].filter(Number.isFinite);
    this.drag = session.history.beginDrag();
  }

  /** Moves the key by `delta` in the world from where it was at the start. */
  update(delta: Vec3): void {
    const { scene } = this.session;
    const object = scene.requireObject(this.objectId);
    const t = this.toFrame;
    const offset = [0, 1, 2].map((r) => t[r]! * delta.x + t[3 + r]! * delta.y + t[6 + r]! * delta.z);
    const commands = propertyIndices(object.type, 'translation').map(
      (c, k) =>
        new ChannelCommand('Move key on path', this.objectId, c, (channel) => {
          const value = this.start[k]! + offset[k]!;
          const at = keyIndexAtFrame(channel, this.frame);
          if (at >= 0) return setKeyFields(channel, new Set([channel.keyId(at)]), { value });
          let keyed = channel;
          if (channel.keyCount === 0) for (const f of this.neighbours) keyed = insertKey(keyed, scene.allocateId(), f, this.start[k]!);
          return insertKey(keyed, scene.allocateId(), this.frame, value);
        }),
    );
    this.drag.update(new CompositeCommand('Move key on path', commands));
  }

  commit(): void {
    this.drag.commit();
  }

  cancel(): void {
    this.drag.cancel();
  }
}

/** The inverse of a 3×3 matrix (column-major); the identity for one that has none (an axis scaled to nothing). */
function invert3(m: readonly number[]): Float64Array {
  const [a, b, c, d, e, f, g, h, i] = m as [number, number, number, number, number, number, number, number, number];
  const A = e * i - f * h, B = -(d * i - f * g), C = d * h - e * g;
  const det = a * A + b * B + c * C;
  if (det === 0 || !Number.isFinite(det)) return Float64Array.from([1, 0, 0, 0, 1, 0, 0, 0, 1]);
  // Column-major: m = [col0 (a, b, c), col1 (d, e, f), col2 (g, h, i)].
  return Float64Array.from([
    A / det, -(b * i - c * h) / det, (b * f - c * e) / det,
    B / det, (a * i - c * g) / det, -(a * f - c * d) / det,
    C / det, -(a * h - b * g) / det, (a * e - b * d) / det,
  ]);
}
