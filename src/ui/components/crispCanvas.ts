/** Layout sizes of watched canvases, in CSS pixels, as their ResizeObserver last reported them. */
const sizes = new WeakMap<HTMLCanvasElement, { width: number; height: number }>();

/**
 * Keeps a canvas's layout size known and calls onResize when it changes. crispCanvas then takes the size from here
 * instead of reading clientWidth, which after any DOM change forces a layout in the middle of a frame: a drag that
 * updates the panels and redraws three canvases would lay the page out again for each.
 */
export function watchCanvasSize(canvas: HTMLCanvasElement, onResize: () => void): () => void {
  const observer = new ResizeObserver((entries) => {
    const box = entries[entries.length - 1]!.contentRect;
    // Whole pixels, as clientWidth gives them: a canvas of fractional CSS size would be resampled when shown.
    sizes.set(canvas, { width: Math.round(box.width), height: Math.round(box.height) });
    onResize();
  });
  observer.observe(canvas);
  return () => {
    observer.disconnect();
    sizes.delete(canvas);
  };
}

/**
 * Prepares a canvas for drawing in CSS pixels at the device's pixel ratio, so lines stay crisp on any screen:
 * sizes its backing store to match its layout size and returns the context scaled accordingly.
 */
export function crispCanvas(canvas: HTMLCanvasElement): { g: CanvasRenderingContext2D; width: number; height: number } {
  const ratio = window.devicePixelRatio || 1;
  const size = sizes.get(canvas);
  const width = size ? size.width : canvas.clientWidth;
  const height = size ? size.height : canvas.clientHeight;
  if (canvas.width !== Math.round(width * ratio) || canvas.height !== Math.round(height * ratio)) {
    canvas.width = Math.round(width * ratio);
    canvas.height = Math.round(height * ratio);
  }
  const g = canvas.getContext('2d')!;
  g.setTransform(ratio, 0, 0, ratio, 0, 0);
  return { g, width, height };
}
