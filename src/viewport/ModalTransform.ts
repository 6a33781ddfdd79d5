import type { KeyStroke } from '../editor/actions.js';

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
