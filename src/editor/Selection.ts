/** The selected objects, in the order they were picked; the last one is active (the panel shows it). */
export class Selection {
  private ids: number[] = [];

  get all(): readonly number[] {
    return this.ids;
  }

  get active(): number | null {
    return this.ids.at(-1) ?? null;
  }

  has(id: number): boolean {
    return this.ids.includes(id);
  }

  /** replace: select only these; toggle: add those not selected, remove those that are (Shift+click). */
  apply(ids: readonly number[], mode: 'replace' | 'toggle'): void {
    if (mode === 'replace') {
      this.ids = [...new Set(ids)];
      return;
    }
    for (const id of ids) {
      this.ids = this.has(id) ? this.ids.filter((i) => i !== id) : [...this.ids, id];
    }
  }

  /** Keeps only ids that still exist. */
  retain(exists: (id: number) => boolean): boolean {
    const kept = this.ids.filter(exists);
    const changed = kept.length !== this.ids.length;
    this.ids = kept;
    return changed;
  }
}
