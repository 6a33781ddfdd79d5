/**
 * The visible window of the graph editor: which frames and values map onto the canvas, and how panning and zooming
 * change that. No DOM: the editor view draws with it and tests check it in Node.
 */
export class GraphView {
  frameStart = -5;
  frameEnd = 55;
  valueMin = -2;
  valueMax = 6;
  width = 1;
  height = 1;
  /** Whether the window is as the last `fit` left it: panning and zooming take it elsewhere. */
  fitted = false;

  x(frame: number): number {
    return ((frame - this.frameStart) / (this.frameEnd - this.frameStart)) * this.width;
  }

  y(value: number): number {
    return this.height - ((value - this.valueMin) / (this.valueMax - this.valueMin)) * this.height;
  }

  frameAt(x: number): number {
    return this.frameStart + (x / this.width) * (this.frameEnd - this.frameStart);
  }

  valueAt(y: number): number {
    return this.valueMin + ((this.height - y) / this.height) * (this.valueMax - this.valueMin);
  }

  /** Frames and values per pixel. */
  get scale(): { frames: number; values: number } {
    return { frames: (this.frameEnd - this.frameStart) / this.width, values: (this.valueMax - this.valueMin) / this.height };
  }

  /** Moves the window by a drag of (dx, dy) pixels: the content follows the pointer. */
  pan(dx: number, dy: number): void {
    this.fitted = false;
    const { frames, values } = this.scale;
    this.frameStart -= dx * frames;
    this.frameEnd -= dx * frames;
    this.valueMin += dy * values;
    this.valueMax += dy * values;
  }

  /** Zooms about a canvas point, which stays where it is; factor < 1 zooms in. */
  zoom(factor: number, x: number, y: number, axis: 'both' | 'frames' | 'values' = 'both'): void {
    this.fitted = false;
    if (axis !== 'values') {
      const f = this.frameAt(x);
      this.frameStart = f + (this.frameStart - f) * factor;
      this.frameEnd = f + (this.frameEnd - f) * factor;
    }
    if (axis !== 'frames') {
      const v = this.valueAt(y);
      this.valueMin = v + (this.valueMin - v) * factor;
      this.valueMax = v + (this.valueMax - v) * factor;
    }
  }

  /** Shows the box (with a margin) about its centre, never narrower than four frames or a tenth of a value. */
  fit(frameMin: number, frameMax: number, valueMin: number, valueMax: number): void {
    const frames = Math.max(frameMax - frameMin, 4) * 1.16;
    const values = Math.max(valueMax - valueMin, 0.1) * 1.3;
    const [frame, value] = [(frameMin + frameMax) / 2, (valueMin + valueMax) / 2];
    this.frameStart = frame - frames / 2;
    this.frameEnd = frame + frames / 2;
    this.valueMin = value - values / 2;
    this.valueMax = value + values / 2;
    this.fitted = true;
  }
}

/** A tick step of 1, 2 or 5 × 10^k whose spacing on screen is at least `minPixels`. */
export function tickStep(unitsPerPixel: number, minPixels: number): number {
  const raw = unitsPerPixel * minPixels;
  const power = 10 ** Math.floor(Math.log10(raw));
  for (const m of [1, 2, 5, 10]) if (m * power >= raw) return m * power;
  return 10 * power;
}
