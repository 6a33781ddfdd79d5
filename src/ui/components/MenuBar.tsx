import { Fragment, useEffect, useState } from 'react';
import { ACTIONS, MENUS, inMenu, shortcutsOf } from '../../editor/actions.js';
import type { UiContext } from '../UiContext.js';
import { type RecentFile, recentFiles } from '../recentFiles.js';
import { ariaKeys } from './ariaKeys.js';
import { useSession } from './useSession.js';

/** The menu bar, generated from ACTIONS. */
export function MenuBar({ app }: { app: UiContext }) {
  useSession(app.session);
  const [open, setOpen] = useState<string | null>(null);
  const [recent, setRecent] = useState<RecentFile[]>([]);

  useEffect(() => {
    if (open === 'File') void recentFiles().then(setRecent);
    if (!open) return;
    const close = (e: PointerEvent) => {
      if (!(e.target as Element).closest('.menubar')) setOpen(null);
    };
    window.addEventListener('pointerdown', close);
    return () => window.removeEventListener('pointerdown', close);
  }, [open]);

  return (
    <nav className="menubar" role="menubar" aria-label="Main menu">
      {MENUS.map((menu) => (
        <div className="menu" key={menu}>
          <button
            type="button"
            role="menuitem"
            aria-haspopup="menu"
            aria-expanded={open === menu}
            onClick={() => setOpen(open === menu ? null : menu)}
            onPointerEnter={() => open && setOpen(menu)}
          >
            {menu}
          </button>
          {open === menu && (
            <div className="dropdown" role="menu" aria-label={menu}>
              {ACTIONS.filter((a) => a.menu === menu && inMenu(a, app)).map((a) => {
                const enabled = a.enabled?.(app) ?? true;
                const checked = a.checked?.(app);
                const key = shortcutsOf(a, app.session.keymap)[0];
                return (
                  <Fragment key={a.id}>
                    {a.separator && <div className="separator" role="separator" />}
                    <button
                      type="button"
                      role={checked === undefined ? 'menuitem' : 'menuitemcheckbox'}
                      aria-checked={checked}
                      aria-keyshortcuts={ariaKeys(key)}
                      disabled={!enabled}
                      onClick={() => {
                        setOpen(null);
                        a.run(app);
                      }}
                    >
                      <span className="check" aria-hidden="true">{checked ? '✓' : ''}</span>
                      <span className="label">{a.label}</span>
                      {/* Named by its label alone; the key is told by aria-keyshortcuts. */}
                      <span className="shortcut" aria-hidden="true">
                        {key ?? ''}
                      </span>
                    </button>
                  </Fragment>
                );
              })}
              {menu === 'File' && recent.length > 0 && (
                <>
                  <div className="separator" role="separator" />
                  {recent.map((r) => (
                    <button
                      type="button"
                      role="menuitem"
                      key={r.name}
                      aria-label={`Open recent ${r.name}`}
                      onClick={() => {
                        setOpen(null);
                        void app.files.openRecent(r);
                      }}
                    >
                      <span className="check" />
                      <span className="label">{r.name}</span>
                    </button>
                  ))}
                </>
              )}
            </div>
          )}
        </div>
      ))}
    </nav>
  );
}
