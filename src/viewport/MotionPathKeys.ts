import { type Camera, Vector3 } from 'three';
import type { EditorSession } from '../editor/EditorSession.js';
import { MotionPathKeyDrag } from '../editor/MotionPathKeyDrag.js';
import { listenFirst } from './pressFirst.js';
import { depthOf, fromClient, toClient } from './screenSpace.js';

/** Pixels from a key's dot within which a press takes it. */
const PICK_PIXELS = 7;
/** Pixels a press travels before it is a drag (a press that does not move leaves the key, and picks nothing). */
const DRAG_SLOP = 3;

/**
 * Keys dragged on the motion paths in the viewport, as Maya's editable motion trail: a press on a key's dot and a
 * drag moves that key in space on the view's plane (MotionPathKeyDrag), one undo step. Such presses are the paths':
 * objects under the dot are not picked, the manipulator does not start.
 */
export class MotionPathKeys {
  private press: { x: number; y: number; objectId: number; frame: number; depth: number; drag: MotionPathKeyDrag | null } | null = null;
  private readonly stopListening: () => void;

  constructor(
    private readonly session: EditorSession,
    private readonly element: HTMLElement,
    private readonly camera: () => Camera,
    private readonly redraw: () => void,
  ) {
    this.stopListening = listenFirst(element, { pointerdown: this.down, pointermove: this.moveTo, pointerup: this.up, pointercancel: this.lost });
  }

  dispose(): void {
    this.stopListening();
  }

  /** Where the dot of an object's key on a frame is drawn, in client pixels; null when no path shown has it. */
  keyScreenPosition(objectId: number, frame: number): { x: number; y: number } | null {
    const path = this.session.motionPaths.paths().find((p) => p.objectId === objectId && p.keyFrames.includes(frame));
    if (path === undefined) return null;
    const s = this.toScreen(this.world(path.points, frame - path.start));
    return { x: s.x, y: s.y };
  }

  private readonly down = (e: PointerEvent) => {
    if (e.button !== 0 || e.altKey || this.session.pathEditing.path !== null || this.session.history.dragging) return;
    const hit = this.keyAt(e.clientX, e.clientY);
    if (hit === null) return;
    e.stopImmediatePropagation();
    // The release comes here too when it is outside the canvas.
    this.element.setPointerCapture?.(e.pointerId);
    this.press = { x: e.clientX, y: e.clientY, ...hit, drag: null };
  };

  /** The pointer taken away: a drag under way is undone. */
  private readonly lost = () => {
    const press = this.press;
    this.press = null;
    press?.drag?.cancel();
  };

  private readonly moveTo = (e: PointerEvent) => {
    const press = this.press;
    if (press === null) return;
    e.stopImmediatePropagation();
    if (press.drag === null) {
      if (Math.hypot(e.clientX - press.x, e.clientY - press.y) <= DRAG_SLOP) return;
      press.drag = new MotionPathKeyDrag(this.session, press.objectId, press.frame);
    }
    // An undo in the middle of the drag ended it: the rest of the press moves nothing.
    if (press.drag.ended) return;
    const delta = this.onPlane(e.clientX, e.clientY, press.depth).sub(this.onPlane(press.x, press.y, press.depth));
    press.drag.update({ x: delta.x, y: delta.y, z: delta.z });
    this.redraw();
  };

  private readonly up = (e: PointerEvent) => {
    const press = this.press;
    if (press === null || e.button !== 0) return;
    e.stopImmediatePropagation();
    this.press = null;
    press.drag?.commit();
  };

  /** The key dot nearest a client position within PICK_PIXELS, with its depth in the view; or null. */
  private keyAt(x: number, y: number): { objectId: number; frame: number; depth: number } | null {
    let best: { objectId: number; frame: number; depth: number; distance: number } | null = null;
    for (const path of this.session.motionPaths.paths()) {
      for (const frame of path.keyFrames) {
        const world = this.world(path.points, frame - path.start);
        const s = this.toScreen(world);
        const distance = Math.hypot(s.x - x, s.y - y);
        if (distance <= PICK_PIXELS && (best === null || distance < best.distance)) {
          best = { objectId: path.objectId, frame, depth: depthOf(world, this.camera()), distance };
        }
      }
    }
    return best;
  }

  private world(points: Float64Array, i: number): Vector3 {
    return new Vector3(points[i * 3]!, points[i * 3 + 1]!, points[i * 3 + 2]!);
  }

  private toScreen(world: Vector3): { x: number; y: number } {
    return toClient(world, this.camera(), this.element);
  }

  private onPlane(x: number, y: number, depth: number): Vector3 {
    return fromClient(x, y, depth, this.camera(), this.element);
  }
}
