import type { Camera } from 'three';
import type { EditDrag } from '../editor/EditDrag.js';
import type { EditorSession } from '../editor/EditorSession.js';
import type { TransformKind } from '../editor/TransformInput.js';
import type { ChannelEdit } from '../editor/keying.js';
import { PointerTransform } from './ModalTransform.js';
import type { ObjectView } from './ObjectView.js';
import { type StartState, moveEdits, rotateEdits, scaleEdits, startStates } from './poseEdits.js';
import type { WorldTransform } from './ViewPointer.js';

/**
 * A move, rotation or scale of the selected objects that follows the pointer, as Blender's G, R and S do: the
 * pointer's travel since the start moves them in the view's plane, turns them about the view's axis (by the angle
 * the pointer went round the centre) or scales them (by how much nearer or farther from the centre it is). X, Y or Z
 * keeps to that world axis; a typed number replaces the pointer's amount (units, degrees or a factor). It is one
 * edit of the session, as a manipulator drag is: `commit` makes it one undo step, `cancel` leaves nothing behind.
 */
export class ObjectTransform extends PointerTransform {
  private readonly states: StartState[];
  private readonly edit: EditDrag;

  constructor(
    kind: TransformKind,
    session: EditorSession,
    views: Map<number, ObjectView>,
    ids: readonly number[],
    camera: Camera,
    element: HTMLElement,
    clientX: number,
    clientY: number,
  ) {
    // The active object's pivot is the centre, as for the manipulator.
    super(kind, camera, element, views.get(ids.at(-1)!)!.pivotWorld(), clientX, clientY);
    this.states = startStates(session, views, ids);
    this.edit = session.beginEdit({ move: 'Move', rotate: 'Rotate', scale: 'Scale' }[kind]);
  }

  commit(): void {
    this.edit.commit();
  }

  cancel(): void {
    this.edit.cancel();
  }

  protected show(t: WorldTransform): void {
    this.edit.update(this.edits(t));
  }

  private edits(t: WorldTransform): ChannelEdit[] {
    if (t.kind === 'move') return moveEdits(this.states, t.offset);
    if (t.kind === 'rotate') return rotateEdits(this.states, this.centre, t.turn);
    return scaleEdits(this.states, this.centre, t.factor);
  }
}
