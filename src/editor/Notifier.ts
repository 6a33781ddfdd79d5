/**
 * What a key editor's state shares: a version that counts its changes (a view compares it to know whether to draw
 * again) and the listeners that hear of each change.
 */
export class Notifier {
  version = 0;
  private readonly listeners = new Set<() => void>();

  subscribe(listener: () => void): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  changed(): void {
    this.version++;
    for (const listener of this.listeners) listener();
  }
}
