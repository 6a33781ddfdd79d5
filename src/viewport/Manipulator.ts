import { Box3, type Camera, Group, type Object3D, type Quaternion, Raycaster, type Scene as ThreeScene, Vector3 } from 'three';
import { TransformControls } from 'three/examples/jsm/controls/TransformControls.js';
import type { EditDrag } from '../editor/EditDrag.js';
import type { EditorSession, Tool } from '../editor/EditorSession.js';
import type { ObjectView } from './ObjectView.js';
import { type StartState, canTransform, moveEdits, pivotEdits, rotateEdits, scaleEdits, startStates } from './poseEdits.js';

/**
 * Translate, rotate, scale and pivot handles for the selection (three.js TransformControls on a proxy at the
 * active object's pivot). A drag is one edit of the session: every pointer move replaces the previous update,
 * and releasing commits one undo step. With several objects selected all of them move. Escape, the right button or
 * an undo during a drag cancel it, as in the graph editor: everything goes back to where it was.
 */
export class Manipulator {
  readonly controls: TransformControls;
  private readonly proxy = new Group();
  private start: { states: StartState[]; position: Vector3; quaternion: Quaternion; edit: EditDrag } | null = null;

  constructor(
    camera: Camera,
    private readonly element: HTMLElement,
    scene: ThreeScene,
    private readonly session: EditorSession,
    private readonly views: Map<number, ObjectView>,
    private readonly onChange: () => void,
  ) {
    this.controls = new TransformControls(camera, element);
    this.controls.setSize(0.9);
    scene.add(this.proxy);
    scene.add(this.controls.getHelper());
    this.controls.addEventListener('change', () => this.onChange());
    this.controls.addEventListener('mouseDown', () => this.begin());
    this.controls.addEventListener('objectChange', () => this.update());
    this.controls.addEventListener('mouseUp', () => this.end());
  }

  /** Whether a handle is dragged or under the pointer: a left click there grabs it, and picks nothing behind. */
  get dragging(): boolean {
    return this.controls.dragging || this.controls.axis !== null;
  }

  /** Whether a handle is being dragged (under the pointer alone is not). */
  get grabbing(): boolean {
    return this.controls.dragging;
  }

  /**
   * The world centre of the grab area of one handle ('X', 'Y', 'Z' and the like) of the current tool, or null when
   * the handles are hidden: where a script or a test puts the pointer to drag it. Read from TransformControls'
   * own picker shapes, so it is where a click really grabs.
   */
  handleCentre(axis: string): Vector3 | null {
    if (!this.controls.object) return null;
    const gizmo = (this.controls as unknown as { _gizmo: { picker: Record<string, Object3D> } })._gizmo;
    const pickers = gizmo.picker[this.controls.mode]?.children.filter((c) => c.name === axis) ?? [];
    if (pickers.length === 0) return null;
    this.controls.getHelper().updateMatrixWorld(true);
    if (this.controls.mode === 'rotate') {
      // A ring (radius 0.5 in its own plane): the first point around it that a click reaches before other rings.
      const all = gizmo.picker.rotate!.children;
      const raycaster = new Raycaster();
      const eye = this.controls.camera.getWorldPosition(new Vector3());
      for (let k = 0; k < 32; k++) {
        const angle = ((k + 0.5) / 32) * 2 * Math.PI;
        const point = pickers[0]!.localToWorld(new Vector3(0.5 * Math.cos(angle), 0.5 * Math.sin(angle), 0));
        raycaster.set(eye, point.clone().sub(eye).normalize());
        if (raycaster.intersectObjects(all, false)[0]?.object.name === axis) return point;
      }
      return null;
    }
    // An axis has a grab area on each side; take the one on its positive side.
    const direction = new Vector3(axis === 'X' ? 1 : 0, axis === 'Y' ? 1 : 0, axis === 'Z' ? 1 : 0);
    if (this.controls.space === 'local') direction.applyQuaternion(this.proxy.quaternion);
    const centres = pickers.map((p) => new Box3().setFromObject(p).getCenter(new Vector3()));
    const reach = (c: Vector3) => c.clone().sub(this.proxy.position).dot(direction);
    return centres.reduce((best, c) => (reach(c) > reach(best) ? c : best));
  }

  setCamera(camera: Camera): void {
    this.controls.camera = camera;
  }

  /** Puts the handles on the active object, in the session's tool, or hides them. */
  sync(): void {
    if (this.start) return;
    const objects = this.session.selectedObjects().filter((o) => o.visible);
    const tool: Tool = this.session.tool;
    const active = objects.at(-1);
    // In a path's edit mode the points are moved, not the objects.
    const usable = active && tool !== 'select' && this.session.pathEditing.path === null && canTransform(active, tool === 'translate' ? 'move' : tool);
    if (!usable) {
      this.controls.detach();
      return;
    }
    const view = this.views.get(active.id);
    if (!view) return;
    // Where the world pose put it: the handles sit at its pivot, turned as it is.
    view.pivotWorld(this.proxy.position);
    view.worldQuaternion(this.proxy.quaternion);
    this.proxy.scale.set(1, 1, 1);
    this.proxy.updateMatrixWorld();
    this.controls.setMode(tool === 'pivot' || tool === 'translate' ? 'translate' : tool);
    // Scale handles stretch the object's own axes; moves and turns follow the orientation (the world's axes for
    // several objects, which have no one set of axes).
    const local = tool === 'scale' || (this.session.orientation === 'local' && objects.length === 1);
    this.controls.setSpace(local ? 'local' : 'world');
    if (this.controls.object !== this.proxy) this.controls.attach(this.proxy);
  }

  private begin(): void {
    const states = startStates(this.session, this.views, this.session.selection.all);
    const label = { translate: 'Move', rotate: 'Rotate', scale: 'Scale', pivot: 'Move pivot', select: 'Edit' }[this.session.tool];
    const edit = this.session.beginEdit(label);
    edit.onCancel(() => this.cancelled());
    this.start = { states, position: this.proxy.position.clone(), quaternion: this.proxy.quaternion.clone(), edit };
    window.addEventListener('keydown', this.escape, true);
    this.element.addEventListener('pointermove', this.secondButton);
  }

  private readonly escape = (e: KeyboardEvent): void => {
    if (e.key !== 'Escape') return;
    e.preventDefault();
    e.stopPropagation();
    this.start?.edit.cancel();
  };

  /** The right button pressed during a drag arrives as a move with more buttons down. */
  private readonly secondButton = (e: PointerEvent): void => {
    if (e.buttons & 2) this.start?.edit.cancel();
  };

  /** The drag was cancelled (Escape, the right button, an undo): the handles let go and go back to where it began. */
  private cancelled(): void {
    const start = this.start;
    if (!start) return;
    this.stopListening();
    this.start = null;
    // TransformControls would follow the pointer until the button is released; not dragging, it only hovers.
    this.controls.dragging = false;
    this.proxy.position.copy(start.position);
    this.proxy.quaternion.copy(start.quaternion);
    this.proxy.scale.set(1, 1, 1);
    this.sync();
    this.onChange();
  }

  private stopListening(): void {
    window.removeEventListener('keydown', this.escape, true);
    this.element.removeEventListener('pointermove', this.secondButton);
  }

  private update(): void {
    const start = this.start;
    if (!start) return;
    const tool = this.session.tool;
    // Several objects turn and scale about the active one's pivot.
    if (tool === 'translate') {
      start.edit.update(moveEdits(start.states, this.proxy.position.clone().sub(start.position)));
    } else if (tool === 'rotate') {
      const turn = this.proxy.quaternion.clone().multiply(start.quaternion.clone().invert());
      start.edit.update(rotateEdits(start.states, start.position, turn));
    } else if (tool === 'scale') {
      start.edit.update(scaleEdits(start.states, start.position, this.proxy.scale));
    } else if (tool === 'pivot') {
      const { edits, properties } = pivotEdits(start.states.at(-1)!, this.proxy.position.clone().sub(start.position));
      start.edit.update(edits, properties);
    }
  }

  private end(): void {
    const start = this.start;
    this.start = null;
    this.stopListening();
    if (start) start.edit.commit();
    this.sync();
  }
}

