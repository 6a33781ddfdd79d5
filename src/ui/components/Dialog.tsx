import { type ReactNode, useEffect, useRef } from 'react';

/**
 * A modal dialog (the native <dialog>, so focus and Escape behave as the platform does). Focus starts on the first
 * control, or on the one marked `data-initial-focus`.
 */
export function Dialog({ title, className, onClose, children }: { title: string; className?: string; onClose: () => void; children: ReactNode }) {
  const ref = useRef<HTMLDialogElement>(null);
  // The latest onClose, read when the dialog closes: listening once, from the mount, so that a render between the
  // dialog's closing and its close event neither opens it again nor misses the event.
  const closed = useRef(onClose);
  closed.current = onClose;
  useEffect(() => {
    const dialog = ref.current!;
    if (!dialog.open) {
      dialog.showModal();
      dialog.querySelector<HTMLElement>('[data-initial-focus]')?.focus();
    }
    const close = () => closed.current();
    dialog.addEventListener('close', close);
    return () => dialog.removeEventListener('close', close);
  }, []);
  return (
    // Its keys are its own while it is open; a closed one (between its closing and its removal) holds none back.
    <dialog ref={ref} className={className} aria-label={title} onKeyDown={(e) => ref.current?.open && e.stopPropagation()}>
      <h2>{title}</h2>
      {children}
    </dialog>
  );
}
