import { ChannelError } from '../core/Channel.js';
import { ChannelCommand } from '../core/commands/ChannelCommand.js';
import { type Command, CompositeCommand } from '../core/commands/Command.js';
import type { Keyframe } from '../core/Keyframe.js';
import { pasteKeys } from '../core/keyEdits.js';
import type { ChannelType } from '../core/types.js';
import type { EditorSession } from './EditorSession.js';
import { Notifier } from './Notifier.js';

/** Keys copied from one channel: by the channel's name, so that they paste onto the same channel of any kind. */
export interface ClipboardEntry {
  readonly objectId: number;
  readonly channel: ChannelType;
  /** In frame order. */
  readonly keys: readonly Keyframe[];
}

/** Where copied keys go: the channel of an object that an entry pastes onto. */
export interface PasteTarget {
  readonly entry: ClipboardEntry;
  readonly objectId: number;
}

/**
 * An edit that follows the pointer (a drag, or G, S, E, Shift+D): each update replaces the last, commit makes it one
 * undo step, cancel leaves the scene as it was.
 */
export interface KeyDrag<Args extends unknown[]> {
  update(...args: Args): void;
  commit(): void;
  cancel(): void;
  /** Calls `listener` when the edit is cancelled, by its owner or by an undo in the middle of it. */
  onCancel(listener: () => void): void;
}

/** What a drag does beside the document when it ends: `ended` however it ends, `restore` when nothing is kept. */
export interface DragHooks {
  ended?(): void;
  restore?(): void;
}

/** What an update applies when it changes nothing: the scene as the drag found it. */
const NOTHING: Command = new CompositeCommand('Nothing', []);

/**
 * What the key editors share, so that the graph editor and the dope sheet are two views of one thing: the key
 * selection (by key id, unique in a scene; the timeline marks it too), one clipboard, snapping to frames, and how an
 * edit runs. An edit a rule refuses (two keys on one frame) changes nothing; its reason is said on the session's
 * notices until an edit goes through.
 */
export class KeyEditing extends Notifier {
  private selected = new Set<number>();
  /** Counts changes of the key selection: views that keep what they drew of it know when to draw it again. */
  selectionVersion = 0;
  /** Whole frames for keys that are dragged or moved in time. */
  snap = true;
  private copied: readonly ClipboardEntry[] = [];

  constructor(readonly session: EditorSession) {
    super();
    session.subscribeDocument(() => this.startDocument());
  }

  get selection(): ReadonlySet<number> {
    return this.selected;
  }

  select(ids: Iterable<number>, mode: 'replace' | 'add' | 'remove' | 'toggle'): void {
    if (mode === 'replace') this.selected = new Set(ids);
    else
      for (const id of ids) {
        if (mode === 'add' || (mode === 'toggle' && !this.selected.has(id))) this.selected.add(id);
        else this.selected.delete(id);
      }
    this.selectionVersion++;
    this.changed();
  }

  setSnap(on: boolean): void {
    this.snap = on;
    this.changed();
  }

  /** Why the last edit was refused, until an edit goes through. */
  get message(): string | null {
    return this.session.notices.refusal('keys');
  }

  /** Says why an edit was refused, where the key editors show it. */
  refuse(message: string): void {
    this.session.notices.refuse('keys', message);
  }

  // The clipboard.

  get clipboard(): readonly ClipboardEntry[] {
    return this.copied;
  }

  get canPaste(): boolean {
    return this.copied.length > 0;
  }

  /** Copies keys, each entry's in frame order; an empty copy keeps what was copied before. */
  copy(entries: readonly ClipboardEntry[]): void {
    if (entries.length === 0) return;
    this.copied = entries;
    this.changed();
  }

  /**
   * Pastes copies of the clipboard's keys onto `targets`, shifted so that the earliest copied key lands on the current
   * frame (keys on the pasted frames are replaced), as one undo step; the pasted keys become the selection.
   */
  paste(targets: readonly PasteTarget[]): boolean {
    if (targets.length === 0) return false;
    const first = targets.reduce((earliest, t) => Math.min(earliest, t.entry.keys[0]!.frame), Infinity);
    const offset = this.session.frame - first;
    const pasted: number[] = [];
    const commands = targets.map(
      ({ entry, objectId }) =>
        new ChannelCommand('Paste keys', objectId, entry.channel, (c, scene) => {
          const result = pasteKeys(c, entry.keys, offset, () => scene.allocateId());
          pasted.push(...result.ids);
          return result.channel;
        }),
    );
    const done = this.run('Paste keys', commands);
    if (done) this.select(pasted, 'replace');
    return done;
  }

  // Running edits.

  /** Runs commands as one undo step; a refused edit changes nothing and says why. Whether it ran. */
  run(label: string, commands: readonly Command[]): boolean {
    if (commands.length === 0) return false;
    try {
      this.session.execute(commands.length === 1 ? commands[0]! : new CompositeCommand(label, commands));
      this.session.notices.clear('keys');
      return true;
    } catch (error) {
      if (!(error instanceof ChannelError)) throw error;
      this.refuse(error.message);
      return false;
    } finally {
      this.changed();
    }
  }

  /**
   * An edit that follows the pointer, whose updates `build` makes from their arguments (null: as at the start). An
   * update a rule refuses keeps the previous one and says why. Committed without a change, it is cancelled, so that a
   * click leaves nothing to undo.
   */
  drag<Args extends unknown[]>(build: (...args: Args) => Command | null, hooks: DragHooks = {}): KeyDrag<Args> {
    const drag = this.session.history.beginDrag();
    let changes = false;
    // However it is cancelled (Escape, a click that moved nothing, or an undo in the middle of it).
    drag.onCancel(() => {
      hooks.restore?.();
      hooks.ended?.();
      this.changed();
    });
    return {
      update: (...args) => {
        const command = build(...args);
        // Only a change of what is said is news here: the scene tells its own views of the update.
        const said = this.message;
        try {
          drag.update(command ?? NOTHING);
          changes = command !== null;
          this.session.notices.clear('keys');
        } catch (error) {
          if (!(error instanceof ChannelError)) throw error;
          this.refuse(error.message);
        }
        if (this.message !== said) this.changed();
      },
      commit: () => {
        if (!changes) {
          drag.cancel();
          return;
        }
        drag.commit();
        hooks.ended?.();
        this.changed();
      },
      cancel: () => drag.cancel(),
      onCancel: (listener) => drag.onCancel(listener),
    };
  }

  /** Starts again with another document: its key ids name other keys. */
  private startDocument(): void {
    this.selected = new Set();
    this.selectionVersion++;
    this.copied = [];
    this.session.notices.clear('keys');
    this.changed();
  }
}
