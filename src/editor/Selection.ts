/**
 * The selected objects, in the order they were picked; the last one is active (the panel shows it). A set, so that
 * asking whether an object is selected (the viewport and the outliner ask for every object they draw) costs the
 * same with twenty thousand selected as with one; `all` is the same array until the selection changes, so that
 * views can tell a change by it.
 */
export class Selection {
  /** Insertion order is pick order. */
  private readonly ids = new Set<number>();
  private list: readonly number[] | null = [];

  get all(): readonly number[] {
    return (this.list ??= [...this.ids]);
  }

  get active(): number | null {
    return this.all.at(-1) ?? null;
  }

  get size(): number {
    return this.ids.size;
  }

  has(id: number): boolean {
    return this.ids.has(id);
  }

  /** replace: select only these; toggle: add those not selected, remove those that are (Shift+click). */
  apply(ids: readonly number[], mode: 'replace' | 'toggle'): void {
    if (mode === 'replace') this.ids.clear();
    for (const id of ids) {
      if (mode === 'toggle' && this.ids.delete(id)) continue;
      this.ids.add(id);
    }
    this.list = null;
  }

  /** Keeps only ids that still exist; whether any went. */
  retain(exists: (id: number) => boolean): boolean {
    let changed = false;
    for (const id of this.ids) {
      if (exists(id)) continue;
      this.ids.delete(id);
      changed = true;
    }
    if (changed) this.list = null;
    return changed;
  }
}
