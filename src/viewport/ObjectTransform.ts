import { type Camera, Quaternion, Vector2, Vector3 } from 'three';
import type { KeyStroke } from '../editor/actions.js';
import type { EditDrag } from '../editor/EditDrag.js';
import type { EditorSession } from '../editor/EditorSession.js';
import { type Axis, TransformInput, type TransformKind } from '../editor/TransformInput.js';
import type { ChannelEdit } from '../editor/keying.js';
import type { ObjectView } from './ObjectView.js';
import { type StartState, moveEdits, rotateEdits, scaleEdits, startStates } from './poseEdits.js';

const AXES: Record<Axis, Vector3> = { X: new Vector3(1, 0, 0), Y: new Vector3(0, 1, 0), Z: new Vector3(0, 0, 1) };

/** Pixels from the centre below which a scale measures from this distance instead, so a start beside it does not jump. */
const MIN_SCALE_PIXELS = 10;

/**
 * A move, rotation or scale of the selected objects that follows the pointer, as Blender's G, R and S do: the
 * pointer's travel since the start moves them in the view's plane, turns them about the view's axis (by the angle
 * the pointer went round the centre) or scales them (by how much nearer or farther from the centre it is). X, Y or Z
 * keeps to that world axis; a typed number replaces the pointer's amount (units, degrees or a factor). It is one
 * edit of the session, as a manipulator drag is: `commit` makes it one undo step, `cancel` leaves nothing behind.
 */
export class ObjectTransform {
  readonly input = new TransformInput();
  private readonly states: StartState[];
  private readonly centre: Vector3;
  private readonly edit: EditDrag;
  private readonly start: Vector2;
  private pointer: Vector2;

  constructor(
    private readonly kind: TransformKind,
    private readonly session: EditorSession,
    views: Map<number, ObjectView>,
    ids: readonly number[],
    private readonly camera: Camera,
    private readonly element: HTMLElement,
    clientX: number,
    clientY: number,
  ) {
    this.states = startStates(session, views, ids);
    // The active object's pivot is the centre, as for the manipulator.
    this.centre = views.get(ids.at(-1)!)!.pivotWorld();
    this.start = new Vector2(clientX, clientY);
    this.pointer = this.start.clone();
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
    const axis = this.input.axis === null ? null : AXES[this.input.axis];
    const typed = this.input.value;
    if (this.kind === 'move') {
      if (typed !== null) return moveEdits(this.states, (axis ?? AXES.X).clone().multiplyScalar(typed));
      const delta = this.onViewPlane(this.pointer).sub(this.onViewPlane(this.start));
      return moveEdits(this.states, axis ? axis.clone().multiplyScalar(delta.dot(axis)) : delta);
    }
    if (this.kind === 'rotate') {
      const towardViewer = this.camera.getWorldDirection(new Vector3()).negate();
      const about = axis ?? towardViewer;
      // Anticlockwise on screen is a positive turn about an axis pointing at the viewer; one pointing away turns back.
      const angle = typed !== null ? (typed * Math.PI) / 180 : this.pointerAngle() * Math.sign(about.dot(towardViewer) || 1);
      return rotateEdits(this.states, this.centre, new Quaternion().setFromAxisAngle(about, angle));
    }
    const amount = typed ?? this.pointerFactor();
    const factor = axis ? new Vector3(1, 1, 1).add(axis.clone().multiplyScalar(amount - 1)) : new Vector3(amount, amount, amount);
    return scaleEdits(this.states, this.centre, factor);
  }

  /** The centre on screen, in client pixels. */
  private centreOnScreen(): Vector2 {
    const p = this.centre.clone().project(this.camera);
    const rect = this.element.getBoundingClientRect();
    return new Vector2(rect.left + ((p.x + 1) / 2) * rect.width, rect.top + ((1 - p.y) / 2) * rect.height);
  }

  /** The world point under a client position at the centre's depth. */
  private onViewPlane(client: Vector2): Vector3 {
    const rect = this.element.getBoundingClientRect();
    const depth = this.centre.clone().project(this.camera).z;
    return new Vector3(((client.x - rect.left) / rect.width) * 2 - 1, -((client.y - rect.top) / rect.height) * 2 + 1, depth).unproject(this.camera);
  }

  /** Radians the pointer went anticlockwise round the centre, on screen, since the start. */
  private pointerAngle(): number {
    const c = this.centreOnScreen();
    const from = Math.atan2(-(this.start.y - c.y), this.start.x - c.x);
    const to = Math.atan2(-(this.pointer.y - c.y), this.pointer.x - c.x);
    return to - from;
  }

  /** How many times farther from the centre the pointer is than at the start. */
  private pointerFactor(): number {
    const c = this.centreOnScreen();
    return this.pointer.distanceTo(c) / Math.max(this.start.distanceTo(c), MIN_SCALE_PIXELS);
  }
}
