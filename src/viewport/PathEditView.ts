import { BufferGeometry, type Camera, Float32BufferAttribute, Group, LineBasicMaterial, LineSegments, Matrix3, Points, PointsMaterial, Vector2, Vector3 } from 'three';
import type { PathPart } from '../core/path/pathEdits.js';
import type { PathHandleType, PathSpline } from '../core/path/PathSpline.js';
import type { Vec3 } from '../core/types.js';
import type { EditorSession } from '../editor/EditorSession.js';
import type { PathMove } from '../editor/PathEditing.js';
import type { ObjectView } from './ObjectView.js';
import { listenFirst } from './pressFirst.js';
import { depthOf, fromClient, toClient } from './screenSpace.js';

/** Pixels from a point or handle within which a press picks it, and from the curve within which a click inserts. */
const PICK_PIXELS = 8;
/** Pixels a press may travel and still be a click. */
const CLICK_SLOP = 4;
/** Samples per segment when finding the point of the curve nearest a click. */
const CURVE_SAMPLES = 64;
const POINT_COLOUR = 0xffffff;
/** Handles in Blender's colours by type: aligned pink, vector green, auto yellow; free grey (Blender's black, unseen on our background). */
const HANDLE_COLOURS: Readonly<Record<PathHandleType, number>> = { FREE: 0xa0a0a0, ALIGNED: 0xd0a0ff, VECTOR: 0x70d070, AUTO: 0xe8e050 };
const SELECTED_COLOUR = 0xff8c1a;

/**
 * A path's edit mode in the viewport (PathEditing holds its state): the edited path's points and handles, with
 * lines from each point to its handles, drawn in the path's frame; a press on a point or a handle selects it and a
 * drag moves it on the view's plane (one undo step); a click on the curve inserts a point there, Ctrl+click adds one
 * after the last, a click elsewhere clears the selection. While a path is edited, left presses are its: objects are
 * neither picked nor moved.
 */
export class PathEditView {
  private readonly group = new Group();
  private readonly lines = new LineSegments(new BufferGeometry(), new LineBasicMaterial({ vertexColors: true }));
  private readonly marks = new Points(new BufferGeometry(), new PointsMaterial({ size: 7, sizeAttenuation: false, vertexColors: true }));
  private shown: { spline: PathSpline; selection: number } | null = null;
  private readonly stopListening: () => void;
  /**
   * The press under way: where, on what (and how deep in the view it lies), whether that was selected already, with
   * which keys, and its drag once it moves.
   */
  private press: {
    x: number;
    y: number;
    part: PathPart | null;
    depth: number;
    wasSelected: boolean;
    ctrl: boolean;
    shift: boolean;
    move: PathMove | null;
  } | null = null;

  constructor(
    private readonly session: EditorSession,
    private readonly views: ReadonlyMap<number, ObjectView>,
    private readonly element: HTMLElement,
    private readonly camera: () => Camera,
    private readonly redraw: () => void,
  ) {
    this.group.add(this.lines, this.marks);
    this.group.renderOrder = 10;
    this.stopListening = listenFirst(element, { pointerdown: this.down, pointermove: this.moveTo, pointerup: this.up, pointercancel: this.lost });
  }

  dispose(): void {
    this.stopListening();
    this.lines.geometry.dispose();
    this.marks.geometry.dispose();
  }

  /** Puts the marks on the edited path (in its node, so they follow its world matrix), or takes them away. */
  sync(): void {
    const path = this.session.pathEditing.path;
    const view = path === null ? undefined : this.views.get(path.id);
    if (path === null || view === undefined) {
      this.group.removeFromParent();
      this.shown = null;
      return;
    }
    if (this.group.parent !== view.root) view.root.add(this.group);
    const selection = this.session.pathEditing.selectionVersion;
    if (this.shown?.spline === path.spline && this.shown.selection === selection) return;
    this.shown = { spline: path.spline!, selection };
    const segments: number[] = [];
    const segmentColours: number[] = [];
    const positions: number[] = [];
    const colours: number[] = [];
    const colour = (hex: number) => [((hex >> 16) & 255) / 255, ((hex >> 8) & 255) / 255, (hex & 255) / 255];
    path.spline!.points().forEach((p, point) => {
      const handle = colour(HANDLE_COLOURS[p.handle]);
      for (const part of PARTS) {
        const at = p[part];
        positions.push(at.x, at.y, at.z);
        const selected = this.session.pathEditing.isSelected({ point, part });
        colours.push(...(selected ? colour(SELECTED_COLOUR) : part === 'position' ? colour(POINT_COLOUR) : handle));
        if (part === 'position') continue;
        segments.push(p.position.x, p.position.y, p.position.z, at.x, at.y, at.z);
        segmentColours.push(...handle, ...handle);
      }
    });
    this.lines.geometry.dispose();
    this.lines.geometry = new BufferGeometry()
      .setAttribute('position', new Float32BufferAttribute(segments, 3))
      .setAttribute('color', new Float32BufferAttribute(segmentColours, 3));
    this.marks.geometry.dispose();
    this.marks.geometry = new BufferGeometry()
      .setAttribute('position', new Float32BufferAttribute(positions, 3))
      .setAttribute('color', new Float32BufferAttribute(colours, 3));
  }

  /** Where a part of the edited path is drawn, in client pixels; null outside edit mode. For scripts and tests. */
  partScreenPosition(part: PathPart): { x: number; y: number } | null {
    const path = this.session.pathEditing.path;
    if (path === null) return null;
    const p = path.spline!.points()[part.point];
    return p === undefined ? null : this.toScreen(this.toWorld(p[part.part]));
  }

  private readonly down = (e: PointerEvent) => {
    if (e.button !== 0 || e.altKey || this.session.pathEditing.path === null) return;
    e.stopImmediatePropagation();
    // The release comes here too when it is outside the canvas.
    this.element.setPointerCapture?.(e.pointerId);
    const editing = this.session.pathEditing;
    const part = this.partAt(e.clientX, e.clientY);
    const spline = editing.path!.spline!;
    const depth = part === null ? 0 : depthOf(this.toWorld(spline.points()[part.point]![part.part]), this.camera());
    const wasSelected = part !== null && editing.isSelected(part);
    this.press = { x: e.clientX, y: e.clientY, part, depth, wasSelected, ctrl: e.ctrlKey || e.metaKey, shift: e.shiftKey, move: null };
    // An unselected part is selected at the press, so that a drag moves it; a selected one waits for the release.
    if (part !== null && !wasSelected) editing.select([part], e.shiftKey ? 'toggle' : 'replace');
  };

  /** The pointer taken away (by the system, a touch turned scroll): a drag under way is undone. */
  private readonly lost = () => {
    const press = this.press;
    this.press = null;
    press?.move?.cancel();
  };

  private readonly moveTo = (e: PointerEvent) => {
    const press = this.press;
    if (press === null) return;
    e.stopImmediatePropagation();
    if (press.part === null) return;
    if (press.move === null) {
      if (Math.hypot(e.clientX - press.x, e.clientY - press.y) <= CLICK_SLOP) return;
      press.move = this.session.pathEditing.beginMove();
      if (press.move === null) return;
    }
    // An undo in the middle of the drag ended it: the rest of the press moves nothing.
    if (press.move.ended) return;
    press.move.update(this.localOffset(press.depth, press, { x: e.clientX, y: e.clientY }));
    this.redraw();
  };

  private readonly up = (e: PointerEvent) => {
    const press = this.press;
    if (press === null || e.button !== 0) return;
    e.stopImmediatePropagation();
    this.press = null;
    if (press.move !== null) {
      press.move.commit();
      return;
    }
    const editing = this.session.pathEditing;
    if (press.part !== null) {
      // A click on a part that was selected: it alone, or with Shift, it out of the selection. One that was not
      // was selected at the press.
      if (press.wasSelected) editing.select([press.part], press.shift ? 'toggle' : 'replace');
      return;
    }
    if (press.ctrl) {
      editing.append(this.onPlaneOfLast(e.clientX, e.clientY));
      return;
    }
    const onCurve = this.curveAt(e.clientX, e.clientY);
    if (onCurve !== null) editing.insert(onCurve.segment, onCurve.t);
    else if (!press.shift) editing.select([], 'replace');
  };

  /** The part nearest a client position within PICK_PIXELS, points before handles; or null. */
  private partAt(x: number, y: number): PathPart | null {
    const path = this.session.pathEditing.path!;
    let best: { part: PathPart; distance: number } | null = null;
    path.spline!.points().forEach((p, point) => {
      for (const part of PARTS) {
        const s = this.toScreen(this.toWorld(p[part]));
        // A point wins over its own handles where they lie on it.
        const distance = Math.hypot(s.x - x, s.y - y) + (part === 'position' ? 0 : 0.5);
        if (distance <= PICK_PIXELS && (best === null || distance < best.distance)) best = { part: { point, part }, distance };
      }
    });
    return (best as { part: PathPart } | null)?.part ?? null;
  }

  /** The segment and curve parameter of the curve's point nearest a client position within PICK_PIXELS, inside a segment; or null. */
  private curveAt(x: number, y: number): { segment: number; t: number } | null {
    const spline = this.session.pathEditing.path!.spline!;
    const at = new Float64Array(3);
    let best: { segment: number; t: number; distance: number } | null = null;
    for (let segment = 0; segment < spline.segmentCount; segment++) {
      for (let k = 1; k < CURVE_SAMPLES; k++) {
        const t = k / CURVE_SAMPLES;
        spline.positionAt(segment, t, at);
        const s = this.toScreen(this.toWorld({ x: at[0]!, y: at[1]!, z: at[2]! }));
        const distance = Math.hypot(s.x - x, s.y - y);
        if (distance <= PICK_PIXELS && (best === null || distance < best.distance)) best = { segment, t, distance };
      }
    }
    return best;
  }

  /** The offset in the path's frame from under `from` to under `to` on the view's plane at `depth` (where the part pressed was). */
  private localOffset(depth: number, from: { x: number; y: number }, to: { x: number; y: number }): Vec3 {
    const path = this.session.pathEditing.path!;
    const world = this.unproject(to, depth).sub(this.unproject(from, depth));
    const toLocal = new Matrix3().setFromMatrix4(this.views.get(path.id)!.root.matrixWorld).invert();
    const local = world.applyMatrix3(toLocal);
    return { x: local.x, y: local.y, z: local.z };
  }

  /** The point under a client position on the view's plane through the path's last point, in the path's frame. */
  private onPlaneOfLast(x: number, y: number): Vec3 {
    const path = this.session.pathEditing.path!;
    const points = path.spline!.points();
    const last = this.toWorld(points[points.length - 1]!.position);
    const world = this.unproject({ x, y }, depthOf(last, this.camera()));
    const local = this.views.get(path.id)!.root.worldToLocal(world);
    return { x: local.x, y: local.y, z: local.z };
  }

  private toWorld(v: Vec3): Vector3 {
    const path = this.session.pathEditing.path!;
    return this.views.get(path.id)!.root.localToWorld(new Vector3(v.x, v.y, v.z));
  }

  private toScreen(world: Vector3): Vector2 {
    return toClient(world, this.camera(), this.element);
  }

  private unproject(client: { x: number; y: number }, depth: number): Vector3 {
    return fromClient(client.x, client.y, depth, this.camera(), this.element);
  }
}

const PARTS = ['position', 'handleIn', 'handleOut'] as const;
