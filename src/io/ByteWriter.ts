/**
 * Encodes text into one growing UTF-8 buffer, piece by piece, so a file of hundreds of megabytes never exists as
 * one JavaScript string before it is encoded.
 */
export class ByteWriter {
  private buffer: Uint8Array;
  private length = 0;
  private readonly encoder = new TextEncoder();

  constructor(initialCapacity = 1 << 16) {
    this.buffer = new Uint8Array(initialCapacity);
  }

  /** Appends any text as UTF-8, through the native encoder (fast for long text). */
  text(text: string): void {
    const worst = text.length * 3;
    if (this.length + worst > this.buffer.length) this.grow(worst);
    this.length += this.encoder.encodeInto(text, this.buffer.subarray(this.length)).written;
  }

  /** The bytes written so far (a view, not a copy). */
  bytes(): Uint8Array {
    return this.buffer.subarray(0, this.length);
  }

  private grow(needed: number): void {
    const next = new Uint8Array(Math.max(this.buffer.length * 2, this.length + needed));
    next.set(this.buffer.subarray(0, this.length));
    this.buffer = next;
  }
}
