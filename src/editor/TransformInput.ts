import type { KeyStroke } from './actions.js';

/** The transforms that follow the pointer after a key (Blender's G, R and S). */
export type TransformKind = 'move' | 'rotate' | 'scale';

export type Axis = 'X' | 'Y' | 'Z';

/**
 * What the keys typed during a modal transform mean, as Blender reads them: X, Y or Z constrains it to that axis
 * (the same letter again frees it), digits and '.' type a number that replaces the pointer's amount, '-' negates
 * it, Backspace takes back the last character. Enter and Escape belong to whoever runs the transform.
 */
export class TransformInput {
  private constraint: Axis | null = null;
  private digits = '';
  private negative = false;

  /** `axes`: the constraints the transform has (a key editor's are X for time and Y for value; the dope sheet's none). */
  constructor(private readonly axes: readonly Axis[] = ['X', 'Y', 'Z']) {}

  get axis(): Axis | null {
    return this.constraint;
  }

  /** The number typed so far, as shown ("-2.5"); empty when none is. */
  get typed(): string {
    return this.digits === '' && !this.negative ? '' : `${this.negative ? '-' : ''}${this.digits}`;
  }

  /** The typed number, or null while none is (the pointer decides). */
  get value(): number | null {
    const value = Number.parseFloat(this.digits);
    if (!Number.isFinite(value)) return null;
    return this.negative ? -value : value;
  }

  /** What a transform of `kind` is doing, for the status line: "Move along X: 2", "Rotate", "Scale: 1.5". */
  describe(kind: TransformKind): string {
    const name = { move: 'Move', rotate: 'Rotate', scale: 'Scale' }[kind];
    const along = this.constraint === null ? '' : ` ${kind === 'rotate' ? 'about' : 'along'} ${this.constraint}`;
    const typed = this.typed === '' ? '' : `: ${this.typed}`;
    return `${name}${along}${typed}`;
  }

  /** Reads one key; true when it changed the constraint or the number, false when it means nothing here. */
  key(stroke: KeyStroke): boolean {
    if (stroke.ctrlKey || stroke.metaKey || stroke.altKey) return false;
    const key = stroke.key;
    const axis = key.toUpperCase() as Axis;
    if (this.axes.some((a) => a === axis)) {
      this.constraint = this.constraint === axis ? null : axis;
      return true;
    }
    if (/^[0-9]$/.test(key) || (key === '.' && !this.digits.includes('.'))) {
      this.digits += key;
      return true;
    }
    if (key === '-') {
      this.negative = !this.negative;
      return true;
    }
    if (key === 'Backspace' && this.typed !== '') {
      if (this.digits === '') this.negative = false;
      else this.digits = this.digits.slice(0, -1);
      return true;
    }
    return false;
  }
}
