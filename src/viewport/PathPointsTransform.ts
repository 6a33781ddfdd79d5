import { type Camera, Matrix4, Vector3 } from 'three';
import type { Vec3 } from '../core/types.js';
import type { PathMove } from '../editor/PathEditing.js';
import type { TransformKind } from '../editor/TransformInput.js';
import { PointerTransform } from './ModalTransform.js';
import type { WorldTransform } from './ViewPointer.js';

/** The undo step's name; a move made by dragging a point is named so too (PathMove.update). */
const LABELS: Record<TransformKind, string> = { move: 'Move path points', rotate: 'Rotate path points', scale: 'Scale path points' };

/**
 * G, R and S in a path's edit mode: the selected points and handles moved, turned or scaled about their middle by
 * the pointer (ViewPointer, as objects are), with an axis or a number typed; the world's transform is said in the
 * path's own frame, so that under a turned, scaled path the points still go where the pointer says. One undo step;
 * `cancel` leaves nothing.
 */
export class PathPointsTransform extends PointerTransform {
  private readonly toLocal: Matrix4;

  constructor(
    private readonly transformKind: TransformKind,
    private readonly drag: PathMove,
    /** The path's world matrix. */
    private readonly world: Matrix4,
    camera: Camera,
    element: HTMLElement,
    clientX: number,
    clientY: number,
  ) {
    super(transformKind, camera, element, middle(drag, world), clientX, clientY);
    this.toLocal = world.clone().invert();
  }

  commit(): void {
    this.drag.commit();
  }

  cancel(): void {
    this.drag.cancel();
  }

  protected show(t: WorldTransform): void {
    const c = this.centre;
    // In the world: about the centre; said in the path's frame, L⁻¹ · M · L.
    const inWorld =
      t.kind === 'move'
        ? new Matrix4().makeTranslation(t.offset.x, t.offset.y, t.offset.z)
        : new Matrix4()
            .makeTranslation(c.x, c.y, c.z)
            .multiply(t.kind === 'rotate' ? new Matrix4().makeRotationFromQuaternion(t.turn) : new Matrix4().makeScale(t.factor.x, t.factor.y, t.factor.z))
            .multiply(new Matrix4().makeTranslation(-c.x, -c.y, -c.z));
    const local = this.toLocal.clone().multiply(inWorld).multiply(this.world);
    const v = new Vector3();
    this.drag.map((p: Vec3) => {
      v.set(p.x, p.y, p.z).applyMatrix4(local);
      return { x: v.x, y: v.y, z: v.z };
    }, LABELS[this.transformKind]);
  }
}

/** The middle of the parts moved, in the world: what they turn and scale about. */
function middle(move: PathMove, world: Matrix4): Vector3 {
  const points = move.startSpline.points();
  const sum = new Vector3();
  for (const { point, part } of move.parts) {
    const p = points[point]![part];
    sum.add(new Vector3(p.x, p.y, p.z));
  }
  return sum.divideScalar(move.parts.length).applyMatrix4(world);
}
