import { useEffect, useLayoutEffect, useRef } from 'react';
import { ACTIONS, type AppContext, shortcutsOf } from '../../editor/actions.js';
import { ariaKeys } from './ariaKeys.js';

export interface Popup {
  title: string;
  actionIds: readonly string[];
  x: number;
  y: number;
}

/**
 * A small menu of actions at the pointer (Blender's T and V menus, the right button's menus), each with its key in
 * the active keymap; Escape or a click elsewhere closes it.
 */
export function PopupMenu({ app, popup, onClose }: { app: AppContext; popup: Popup; onClose: () => void }) {
  const element = useRef<HTMLDivElement>(null);
  useEffect(() => {
    element.current?.querySelector('button')?.focus();
    const close = (e: PointerEvent) => {
      if (!element.current?.contains(e.target as Node)) onClose();
    };
    window.addEventListener('pointerdown', close);
    return () => window.removeEventListener('pointerdown', close);
  }, [onClose]);
  // Kept inside the window, measured as drawn: a menu opened near an edge opens towards the inside.
  useLayoutEffect(() => {
    const menu = element.current;
    if (!menu) return;
    const { width, height } = menu.getBoundingClientRect();
    menu.style.left = `${Math.max(0, Math.min(popup.x, window.innerWidth - width))}px`;
    menu.style.top = `${Math.max(0, Math.min(popup.y, window.innerHeight - height))}px`;
  }, [popup.x, popup.y]);
  const actions = popup.actionIds.map((id) => ACTIONS.find((a) => a.id === id)!);
  const keys = actions.map((a) => shortcutsOf(a, app.session.keymap)[0]);
  return (
    <div
      ref={element}
      className="dropdown popup"
      role="menu"
      aria-label={popup.title}
      onContextMenu={(e) => e.preventDefault()}
      style={{ left: popup.x, top: popup.y }}
      onKeyDown={(e) => {
        e.stopPropagation();
        if (e.key === 'Escape') onClose();
        if (e.key === 'ArrowDown' || e.key === 'ArrowUp') {
          const buttons = [...element.current!.querySelectorAll('button')];
          const at = buttons.indexOf(document.activeElement as HTMLButtonElement);
          buttons[(at + (e.key === 'ArrowDown' ? 1 : buttons.length - 1)) % buttons.length]?.focus();
          e.preventDefault();
        }
      }}
    >
      <div className="popup-title">{popup.title}</div>
      {actions.map((a, i) => [
        a.group && (
          <div key={`${a.id}-group`} className="popup-group" role="presentation">
            {a.group}
          </div>
        ),
        <button
          type="button"
          role="menuitem"
          key={a.id}
          aria-keyshortcuts={ariaKeys(keys[i])}
          disabled={a.enabled?.(app) === false}
          onClick={() => {
            onClose();
            a.run(app);
          }}
        >
          <span className="check" />
          <span className="label">{a.label.replace(/^[^:]+: /, '')}</span>
          <span className="shortcut" aria-hidden="true">
            {keys[i] ?? ''}
          </span>
        </button>,
      ])}
    </div>
  );
}
