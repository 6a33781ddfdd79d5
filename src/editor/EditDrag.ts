import type { Drag } from '../core/History.js';
import type { EditorSession } from './EditorSession.js';
import type { ChannelEdit, PropertyEdit } from './keying.js';

/** A drag of fields or manipulators: each update replaces the last, commit makes it one undo step. */
export class EditDrag {
  private unkeyed: readonly ChannelEdit[] = [];

  constructor(
    private readonly session: EditorSession,
    private readonly drag: Drag,
    private readonly label: string,
  ) {
    // However the drag is cancelled (Escape, or an undo in the middle of it), the values it showed go too.
    drag.onCancel(() => {
      this.session.showUnkeyed([], this.unkeyed);
      this.unkeyed = [];
    });
  }

  update(edits: readonly ChannelEdit[], properties: readonly PropertyEdit[] = []): void {
    const { command, unkeyed } = this.session.planEdit(edits, this.label, properties);
    if (command) this.drag.update(command);
    this.session.showUnkeyed(unkeyed, this.unkeyed);
    this.unkeyed = unkeyed;
  }

  commit(): void {
    this.drag.commit();
  }

  cancel(): void {
    this.drag.cancel();
  }

  /** Calls `listener` when the drag is cancelled, by its owner or by an undo in the middle of it. */
  onCancel(listener: () => void): void {
    this.drag.onCancel(listener);
  }
}
