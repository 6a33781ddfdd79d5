import type { KeyStroke } from '../actions.js';
import { AMOUNT_OF, type BegunKeyTransform, type KeyTransformKind, type TransformAmount } from '../keyTransforms.js';
import { TransformInput } from '../TransformInput.js';
import type { Point } from './PointerTool.js';

/** Pixels from the pivot that a scale measures at least, so that a start beside it does not scale by huge steps. */
export const MIN_SCALE_PIXELS = 10;

const NAMES: Readonly<Record<KeyTransformKind, string>> = { move: 'Move', scale: 'Scale', rotate: 'Rotate', extend: 'Extend', duplicate: 'Duplicate' };

/**
 * A key editor's modal transform (G, S, R, E, Shift+D), as Blender's: it follows the pointer, no button held, from
 * where it started; X constrains it to time and Y to value (in the graph editor), digits type the amount, which then
 * replaces the pointer's (frames for the moves, a factor for a scale, degrees for a rotation); the readout says what
 * it does. Whoever runs it ends it with `commit` (a click, Enter) or `cancel` (Escape, the right button).
 */
export class KeyTransformTool {
  readonly input: TransformInput;
  private pointer: Point;
  private fine = false;
  private amount: TransformAmount;

  constructor(
    private readonly begun: BegunKeyTransform,
    private readonly start: Point,
  ) {
    this.input = new TransformInput(begun.space.valuesPerPixel > 0 ? ['X', 'Y'] : []);
    this.pointer = start;
    this.amount = this.measure();
  }

  get kind(): KeyTransformKind {
    return this.begun.kind;
  }

  /** The amount applied now. */
  get current(): TransformAmount {
    return this.amount;
  }

  /** The pointer is at `point` (canvas pixels); `fine` leaves the keys where it puts them instead of on whole frames. */
  move(point: Point, fine: boolean): void {
    this.pointer = point;
    this.fine = fine;
    this.apply();
  }

  /** Reads a key typed during the transform; whether it meant something here. */
  key(stroke: KeyStroke): boolean {
    if (!this.input.key(stroke)) return false;
    this.apply();
    return true;
  }

  commit(): void {
    this.begun.drag.commit();
  }

  cancel(): void {
    this.begun.drag.cancel();
  }

  onCancel(listener: () => void): void {
    this.begun.drag.onCancel(listener);
  }

  /** What the transform does, for the status line: "Move: 5 frames", "Scale in time: 2", "Rotate: 30°". */
  get readout(): string {
    const typed = this.input.typed;
    const a = this.amount;
    const axis = this.input.axis;
    const along = axis === 'X' ? ' in time' : axis === 'Y' ? ' in value' : '';
    const name = `${NAMES[this.kind]}${along}`;
    if (a.kind === 'angle') return `${name}: ${typed || format((a.radians * 180) / Math.PI)}°`;
    if (a.kind === 'factor') return `${name}: ${typed || format(axis === 'Y' ? a.values : a.frames)}`;
    if (axis === 'Y') return `${name}: ${typed || format(a.values)}`;
    const frames = `${typed || format(a.frames)} frames`;
    return axis === null && this.begun.space.valuesPerPixel > 0 && typed === '' ? `${name}: ${frames}, value ${format(a.values)}` : `${name}: ${frames}`;
  }

  private apply(): void {
    this.amount = this.measure();
    // A typed amount is exact: it is not snapped.
    this.begun.drag.update(this.amount, this.fine || this.input.value !== null);
  }

  /** The amount the pointer (or the number typed) gives, constrained as the axis says. */
  private measure(): TransformAmount {
    const { space } = this.begun;
    const typed = this.input.value;
    const axis = this.input.axis;
    const { start, pointer } = this;
    const pivot = space.pivot;
    switch (AMOUNT_OF[this.kind]) {
      case 'offset': {
        let frames = (pointer.x - start.x) * space.framesPerPixel;
        let values = (start.y - pointer.y) * space.valuesPerPixel;
        if (typed !== null) [frames, values] = axis === 'Y' ? [0, typed] : [typed, 0];
        else if (space.snap && !this.fine) frames = Math.round(frames);
        if (axis === 'X') values = 0;
        if (axis === 'Y') frames = 0;
        return { kind: 'offset', frames, values };
      }
      case 'factor': {
        const factor = typed ?? this.pointerFactor();
        return { kind: 'factor', frames: axis === 'Y' ? 1 : factor, values: axis === 'X' ? 1 : factor };
      }
      case 'angle': {
        if (typed !== null) return { kind: 'angle', radians: (typed * Math.PI) / 180 };
        // Screen y grows downwards; the angle is counted counter-clockwise.
        const from = Math.atan2(pivot.y - start.y, start.x - pivot.x);
        const to = Math.atan2(pivot.y - pointer.y, pointer.x - pivot.x);
        const turn = to - from;
        return { kind: 'angle', radians: Math.atan2(Math.sin(turn), Math.cos(turn)) };
      }
    }
  }

  /**
   * The ratio of the pointer's distance from the pivot to the start's. In time alone (the dope sheet) it is signed,
   * so that crossing the current frame mirrors the keys, as Blender's does.
   */
  private pointerFactor(): number {
    const { pivot, valuesPerPixel } = this.begun.space;
    const { start, pointer } = this;
    if (valuesPerPixel === 0) {
      const base = start.x - pivot.x;
      const measured = Math.abs(base) >= MIN_SCALE_PIXELS ? base : base < 0 ? -MIN_SCALE_PIXELS : MIN_SCALE_PIXELS;
      return (pointer.x - pivot.x) / measured;
    }
    const base = Math.max(Math.hypot(start.x - pivot.x, start.y - pivot.y), MIN_SCALE_PIXELS);
    return Math.hypot(pointer.x - pivot.x, pointer.y - pivot.y) / base;
  }
}

/** A number for the readout: three decimals at most, no trailing zeros. */
function format(x: number): string {
  return String(Number(x.toFixed(3)) + 0);
}
