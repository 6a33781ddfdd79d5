import { ChannelCommand } from '../core/commands/ChannelCommand.js';
import { CompositeCommand } from '../core/commands/Command.js';
import { keyIndexAtFrame } from '../core/Channel.js';
import type { Drag } from '../core/History.js';
import { insertKey, setKeyFields } from '../core/keyEdits.js';
import { propertyIndices } from '../core/kinds.js';
import { identityMatrix, invertAffine } from '../core/matrix.js';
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
  /** The frame inverted: its linear part takes a world offset to an offset of the translation (4×4, column-major). */
  private readonly toFrame: Float64Array;
  private cancelled = false;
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
    // A frame scaled to nothing takes no offset anywhere: the key then moves by the offset as it is.
    this.toFrame = invertAffine(scenePose(scene, evaluator, frame).frame(object), 0, new Float64Array(16)) ?? identityMatrix();
    const translation = propertyIndices(object.type, 'translation');
    this.start = translation.map((c) => evaluator.evaluateChannel(objectId, c, frame));
    const frames = translation.flatMap((c) => object.channels[c]!.keys.map((k) => k.frame));
    const before = Math.max(...frames.filter((f) => f < frame));
    const after = Math.min(...frames.filter((f) => f > frame));
    this.neighbours = [before, after].filter(Number.isFinite);
    this.drag = session.history.beginDrag();
    this.drag.onCancel(() => (this.cancelled = true));
  }

  /** Whether it was cancelled, by its owner or by an undo in the middle of it: it then takes no more updates. */
  get ended(): boolean {
    return this.cancelled;
  }

  /** Moves the key by `delta` in the world from where it was at the start. */
  update(delta: Vec3): void {
    if (this.cancelled) return;
    const { scene } = this.session;
    const object = scene.requireObject(this.objectId);
    const t = this.toFrame;
    const offset = [0, 1, 2].map((r) => t[r]! * delta.x + t[4 + r]! * delta.y + t[8 + r]! * delta.z);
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
    if (!this.cancelled) this.drag.commit();
  }

  cancel(): void {
    if (!this.cancelled) this.drag.cancel();
  }
}
