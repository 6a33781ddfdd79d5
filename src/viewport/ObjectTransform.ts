import { type Camera, Vector2, type Vector3 } from 'three';
import type { KeyStroke } from '../editor/actions.js';
import type { EditDrag } from '../editor/EditDrag.js';
import type { EditorSession } from '../editor/EditorSession.js';
import { TransformInput, type TransformKind } from '../editor/TransformInput.js';
import type { ChannelEdit } from '../editor/keying.js';
import type { ObjectView } from './ObjectView.js';
import { type StartState, moveEdits, rotateEdits, scaleEdits, startStates } from './poseEdits.js';
import type { ModalTransform } from './ModalTransform.js';
import { ViewPointer } from './ViewPointer.js';

/**
 * A move, rotation or scale of the selected objects that follows the pointer, as Blender's G, R and S do: the
 * pointer's travel since the start moves them in the view's plane, turns them about the view's axis (by the angle
 * the pointer went round the centre) or scales them (by how much nearer or farther from the centre it is). X, Y or Z
 * keeps to that world axis; a typed number replaces the pointer's amount (units, degrees or a factor). It is one
 * edit of the session, as a manipulator drag is: `commit` makes it one undo step, `cancel` leaves nothing behind.
 */
export class ObjectTransform implements ModalTransform {
  readonly input = new TransformInput();
  private readonly states: StartState[];
  private readonly centre: Vector3;
  private readonly edit: EditDrag;
  private readonly view: ViewPointer;
  private pointer: Vector2;

  constructor(
    private readonly kind: TransformKind,
    private readonly session: EditorSession,
    views: Map<number, ObjectView>,
    ids: readonly number[],
    camera: Camera,
    element: HTMLElement,
    clientX: number,
    clientY: number,
  ) {
    this.states = startStates(session, views, ids);
    // The active object's pivot is the centre, as for the manipulator.
    this.centre = views.get(ids.at(-1)!)!.pivotWorld();
    this.view = new ViewPointer(camera, element, this.centre, clientX, clientY);
    this.pointer = new Vector2(clientX, clientY);
    this.edit = session.beginEdit({ move: 'Move', rotate: 'Rotate', scale: 'Scale' }[kind]);
  }

  /** Follows the pointer (client pixels); a typed number still wins. */
  move(clientX: number, clientY: number): void {
    this.pointer = new Vector2(clientX, clientY);
    this.apply();
  }

  /** Reads a key typed during the transform (axis, number); true when it meant something. */
  key(stroke: KeyStroke): boolean {
    if (!this.input.key(stroke)) return false;
    this.apply();
    return true;
  }

  /** What it is doing, for the status line: "Move along X: 2". */
  describe(): string {
    return this.input.describe(this.kind);
  }

  commit(): void {
    this.edit.commit();
  }

  cancel(): void {
    this.edit.cancel();
  }

  private apply(): void {
    this.edit.update(this.edits());
  }

  private edits(): ChannelEdit[] {
    const t = this.view.transform(this.kind, this.input, this.pointer);
    if (t.kind === 'move') return moveEdits(this.states, t.offset);
    if (t.kind === 'rotate') return rotateEdits(this.states, this.centre, t.turn);
    return scaleEdits(this.states, this.centre, t.factor);
  }
}
