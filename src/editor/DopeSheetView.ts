/**
 * The visible window of the dope sheet: the channel names in a column at the left, a frame ruler along the top and
 * below it the rows of keys, frames running left to right. Maps frames to canvas x and canvas y to rows, and pans,
 * zooms and scrolls. No DOM: the editor view draws with it and tests check it in Node.
 */
export class DopeSheetView {
  frameStart = -2;
  frameEnd = 50;
  /** The canvas in CSS pixels. */
  width = 1;
  height = 1;
  /** Pixels the rows are scrolled up by. */
  scrollTop = 0;
  /** Width of the channel names' column. */
  readonly listWidth = 200;
  /** Height of the frame ruler at the top. */
  readonly headerHeight = 22;
  readonly rowHeight = 20;

  /** The canvas x of a frame. */
  x(frame: number): number {
    return this.listWidth + ((frame - this.frameStart) / (this.frameEnd - this.frameStart)) * this.keysWidth;
  }

  frameAt(x: number): number {
    return this.frameStart + ((x - this.listWidth) / this.keysWidth) * (this.frameEnd - this.frameStart);
  }

  /** Frames per pixel. */
  get framesPerPixel(): number {
    return (this.frameEnd - this.frameStart) / this.keysWidth;
  }

  /** The row at a canvas y, as a fraction (row 2 spans 2..3, its middle at 2.5); negative above the rows. */
  rowAt(y: number): number {
    return (y - this.headerHeight + this.scrollTop) / this.rowHeight;
  }

  /** The canvas y of the top of a row. */
  rowTop(row: number): number {
    return this.headerHeight + row * this.rowHeight - this.scrollTop;
  }

  /** The rows at least partly on screen, out of `count`: first and one past the last. */
  visibleRows(count: number): [number, number] {
    const first = Math.max(0, Math.floor(this.rowAt(this.headerHeight)));
    const last = Math.min(count, Math.ceil(this.rowAt(this.height)));
    return [first, Math.max(first, last)];
  }

  /** Moves the frames shown by a drag of `dx` pixels: the keys follow the pointer. */
  pan(dx: number): void {
    const frames = dx * this.framesPerPixel;
    this.frameStart -= frames;
    this.frameEnd -= frames;
  }

  /** Zooms the frames about a canvas x, which stays where it is; factor < 1 zooms in. */
  zoom(factor: number, x: number): void {
    const f = this.frameAt(x);
    this.frameStart = f + (this.frameStart - f) * factor;
    this.frameEnd = f + (this.frameEnd - f) * factor;
  }

  /** Scrolls the rows by `dy` pixels, no further than the first row at the top and the last at the bottom. */
  scroll(dy: number, rowCount: number): void {
    this.scrollTop = this.clampScroll(this.scrollTop + dy, rowCount);
  }

  /** The scroll position `scrollTop` may take with `rowCount` rows. */
  clampScroll(scrollTop: number, rowCount: number): number {
    const max = Math.max(0, rowCount * this.rowHeight - (this.height - this.headerHeight));
    return Math.min(Math.max(0, scrollTop), max);
  }

  /** Shows the frames from `first` to `last` with a margin, never fewer than ten. */
  fit(first: number, last: number): void {
    const frames = Math.max(last - first, 10) * 1.1;
    const middle = (first + last) / 2;
    this.frameStart = middle - frames / 2;
    this.frameEnd = middle + frames / 2;
  }

  private get keysWidth(): number {
    return Math.max(1, this.width - this.listWidth);
  }
}
