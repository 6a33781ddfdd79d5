/** What a part of the viewport does with the pointer's press, move, release and loss. */
export interface PressHandlers {
  readonly pointerdown: (e: PointerEvent) => void;
  readonly pointermove: (e: PointerEvent) => void;
  readonly pointerup: (e: PointerEvent) => void;
  readonly pointercancel: (e: PointerEvent) => void;
}

/**
 * Listens to the canvas's pointer before its other listeners (in the capture phase), so that a press a handler
 * takes (stopping it there) is its alone: no pick, no manipulator, no navigation. Returns what stops listening.
 */
export function listenFirst(element: HTMLElement, handlers: PressHandlers): () => void {
  const types = ['pointerdown', 'pointermove', 'pointerup', 'pointercancel'] as const;
  for (const type of types) element.addEventListener(type, handlers[type], { capture: true });
  return () => {
    for (const type of types) element.removeEventListener(type, handlers[type], { capture: true });
  };
}
