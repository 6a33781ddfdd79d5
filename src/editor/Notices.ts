import { Notifier } from './Notifier.js';

/**
 * How a notice is shown. An error stops the user: a file that could not be opened, a parent that would make a loop;
 * it stays until acknowledged. A refusal is an edit a rule turned down (two keys on one frame): it is shown beside
 * the editor it came from and goes with that editor's next edit that goes through.
 */
export type NoticeKind = 'error' | 'refusal';

/** Where a refusal came from, and so where it is shown: the key editors, or the name being typed in the outliner. */
export type NoticeSource = 'keys' | 'rename';

/** A rule's message ("a name may not be empty") as a sentence of a notice. */
export function sentence(message: string): string {
  return `${message[0]!.toUpperCase()}${message.slice(1)}${/[.!?]$/.test(message) ? '' : '.'}`;
}

export interface Notice {
  /** Unique in the session, so that a view can dismiss the one it shows. */
  readonly id: number;
  readonly kind: NoticeKind;
  readonly title: string;
  readonly message: string;
  readonly source: NoticeSource | null;
}

/**
 * The one channel for every error and refusal the editor says: the files, the actions, the panels and the key
 * editors all say them here, and the views show them as their kind asks. A view that is not open leaves an error
 * waiting, so nothing said is lost.
 */
export class Notices extends Notifier {
  private shown: readonly Notice[] = [];
  private nextId = 1;

  get all(): readonly Notice[] {
    return this.shown;
  }

  /** The oldest error not yet acknowledged: the one a dialog shows. */
  get error(): Notice | null {
    return this.shown.find((n) => n.kind === 'error') ?? null;
  }

  /** Says an error, to be acknowledged. */
  sayError(title: string, message: string): Notice {
    const notice: Notice = { id: this.nextId++, kind: 'error', title, message, source: null };
    this.shown = [...this.shown, notice];
    this.changed();
    return notice;
  }

  /** Says why an edit of `source` was refused, in place of its last refusal. */
  refuse(source: NoticeSource, message: string): void {
    if (this.refusal(source) === message) return;
    const notice: Notice = { id: this.nextId++, kind: 'refusal', title: 'Refused', message, source };
    this.shown = [...this.shown.filter((n) => n.source !== source), notice];
    this.changed();
  }

  /** Why the last edit of `source` was refused, while no edit of it has gone through since. */
  refusal(source: NoticeSource): string | null {
    return this.shown.find((n) => n.kind === 'refusal' && n.source === source)?.message ?? null;
  }

  /** An edit of `source` went through: its refusal is no longer true. */
  clear(source: NoticeSource): void {
    if (this.refusal(source) === null) return;
    this.shown = this.shown.filter((n) => n.source !== source);
    this.changed();
  }

  dismiss(id: number): void {
    const kept = this.shown.filter((n) => n.id !== id);
    if (kept.length === this.shown.length) return;
    this.shown = kept;
    this.changed();
  }
}
