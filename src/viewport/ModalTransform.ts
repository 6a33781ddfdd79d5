import { type Camera, Vector2, type Vector3 } from 'three';
import type { KeyStroke } from '../editor/actions.js';
import { TransformInput, type TransformKind } from '../editor/TransformInput.js';
import { ViewPointer, type WorldTransform } from './ViewPointer.js';

/**
 * A transform that follows the pointer until confirmed, as Blender's G, R and S: of objects (ObjectTransform) or of
 * a path's points (PathPointsTransform). The editor feeds it the pointer and the keys typed meanwhile.
 */
export interface ModalTransform {
  /** Follows the pointer (client pixels); a typed number still wins. */
  move(clientX: number, clientY: number): void;
  /** Reads a key typed meanwhile (an axis, a number); true when it meant something. */
  key(stroke: KeyStroke): boolean;
  /** What it is doing, for the status line: "Move along X: 2". */
  describe(): string;
  /** Makes it one undo step. */
  commit(): void;
  /** Leaves nothing behind. */
  cancel(): void;
}

/**
 * What both modal transforms share: the typed input, the pointer read in the world about a centre (ViewPointer),
 * and each change shown at once; a subclass says what a world transform does to what it moves, and ends its edit.
 */
export abstract class PointerTransform implements ModalTransform {
  readonly input = new TransformInput();
  private readonly view: ViewPointer;
  private pointer: Vector2;

  constructor(
    private readonly kind: TransformKind,
    camera: Camera,
    element: HTMLElement,
    /** What it turns and scales about, in the world. */
    protected readonly centre: Vector3,
    clientX: number,
    clientY: number,
  ) {
    this.view = new ViewPointer(camera, element, centre, clientX, clientY);
    this.pointer = new Vector2(clientX, clientY);
  }

  move(clientX: number, clientY: number): void {
    this.pointer = new Vector2(clientX, clientY);
    this.show(this.view.transform(this.kind, this.input, this.pointer));
  }

  key(stroke: KeyStroke): boolean {
    if (!this.input.key(stroke)) return false;
    this.show(this.view.transform(this.kind, this.input, this.pointer));
    return true;
  }

  describe(): string {
    return this.input.describe(this.kind);
  }

  abstract commit(): void;
  abstract cancel(): void;

  /** Shows what the transform does now, from where everything was at its start. */
  protected abstract show(transform: WorldTransform): void;
}
