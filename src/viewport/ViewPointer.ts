import { type Camera, Quaternion, Vector2, Vector3 } from 'three';
import type { Axis, TransformInput, TransformKind } from '../editor/TransformInput.js';
import { depthOf, fromClient, toClient } from './screenSpace.js';

const AXES: Record<Axis, Vector3> = { X: new Vector3(1, 0, 0), Y: new Vector3(0, 1, 0), Z: new Vector3(0, 0, 1) };

/** Pixels from the centre below which a scale measures from this distance instead, so a start beside it does not jump. */
const MIN_SCALE_PIXELS = 10;

/** What a modal transform does in the world: a move by an offset, a turn about the centre, a scale about it. */
export type WorldTransform =
  | { readonly kind: 'move'; readonly offset: Vector3 }
  | { readonly kind: 'rotate'; readonly turn: Quaternion }
  | { readonly kind: 'scale'; readonly factor: Vector3 };

/**
 * The pointer of a modal transform (Blender's G, R, S) read in the world, as objects and a path's points are moved:
 * its travel since the start moves on the view's plane through the centre, the angle it went round the centre
 * turns about the view's axis, how much nearer or farther from the centre it is scales; an axis typed keeps to that
 * world axis, a number typed replaces the pointer's amount (units, degrees or a factor).
 */
export class ViewPointer {
  private readonly start: Vector2;

  constructor(
    private readonly camera: Camera,
    private readonly element: HTMLElement,
    /** What it turns and scales about, in the world. */
    readonly centre: Vector3,
    clientX: number,
    clientY: number,
  ) {
    this.start = new Vector2(clientX, clientY);
  }

  /** What the transform does with the pointer at `pointer` (client pixels) and what was typed. */
  transform(kind: TransformKind, input: TransformInput, pointer: Vector2): WorldTransform {
    const axis = input.axis === null ? null : AXES[input.axis];
    const typed = input.value;
    if (kind === 'move') {
      if (typed !== null) return { kind, offset: (axis ?? AXES.X).clone().multiplyScalar(typed) };
      const delta = this.onViewPlane(pointer).sub(this.onViewPlane(this.start));
      return { kind, offset: axis ? axis.clone().multiplyScalar(delta.dot(axis)) : delta };
    }
    if (kind === 'rotate') {
      const towardViewer = this.camera.getWorldDirection(new Vector3()).negate();
      const about = axis ?? towardViewer;
      // Anticlockwise on screen is a positive turn about an axis pointing at the viewer; one pointing away turns back.
      const angle = typed !== null ? (typed * Math.PI) / 180 : this.angle(pointer) * Math.sign(about.dot(towardViewer) || 1);
      return { kind, turn: new Quaternion().setFromAxisAngle(about, angle) };
    }
    const amount = typed ?? this.factor(pointer);
    return { kind, factor: axis ? new Vector3(1, 1, 1).add(axis.clone().multiplyScalar(amount - 1)) : new Vector3(amount, amount, amount) };
  }

  /** The centre on screen, in client pixels. */
  private centreOnScreen(): Vector2 {
    return toClient(this.centre, this.camera, this.element);
  }

  /** The world point under a client position at the centre's depth. */
  private onViewPlane(client: Vector2): Vector3 {
    return fromClient(client.x, client.y, depthOf(this.centre, this.camera), this.camera, this.element);
  }

  /** Radians the pointer went anticlockwise round the centre, on screen, since the start. */
  private angle(pointer: Vector2): number {
    const c = this.centreOnScreen();
    const from = Math.atan2(-(this.start.y - c.y), this.start.x - c.x);
    const to = Math.atan2(-(pointer.y - c.y), pointer.x - c.x);
    return to - from;
  }

  /** How many times farther from the centre the pointer is than at the start. */
  private factor(pointer: Vector2): number {
    const c = this.centreOnScreen();
    return pointer.distanceTo(c) / Math.max(this.start.distanceTo(c), MIN_SCALE_PIXELS);
  }
}
