/**
 * A handle between two panels: drag it, or focus it and use the arrow keys, to resize. It reports the size the
 * panel on its `side` should take, in pixels.
 */
export function Splitter({
  label,
  orientation,
  size,
  min,
  max,
  onResize,
}: {
  label: string;
  /** 'vertical': a vertical bar between side-by-side panels (resizes width). */
  orientation: 'vertical' | 'horizontal';
  size: number;
  min: number;
  max: number;
  onResize: (size: number) => void;
}) {
  const clamp = (n: number) => Math.round(Math.min(max, Math.max(min, n)));
  return (
    <div
      className={`splitter ${orientation}`}
      role="separator"
      aria-label={label}
      aria-orientation={orientation}
      aria-valuenow={size}
      aria-valuemin={min}
      aria-valuemax={max}
      tabIndex={0}
      onPointerDown={(e) => {
        e.currentTarget.setPointerCapture(e.pointerId);
        const start = orientation === 'vertical' ? e.clientX : e.clientY;
        const startSize = size;
        const move = (m: PointerEvent) => {
          const now = orientation === 'vertical' ? m.clientX : m.clientY;
          // The panel lies right of or below the bar: moving the bar towards it makes it smaller.
          onResize(clamp(startSize - (now - start)));
        };
        const up = () => {
          window.removeEventListener('pointermove', move);
          window.removeEventListener('pointerup', up);
        };
        window.addEventListener('pointermove', move);
        window.addEventListener('pointerup', up);
      }}
      onKeyDown={(e) => {
        const grow = orientation === 'vertical' ? 'ArrowLeft' : 'ArrowUp';
        const shrink = orientation === 'vertical' ? 'ArrowRight' : 'ArrowDown';
        if (e.key === grow) onResize(clamp(size + 20));
        else if (e.key === shrink) onResize(clamp(size - 20));
        else return;
        e.preventDefault();
        e.stopPropagation();
      }}
    />
  );
}
