import { ACTIONS, type AppContext, shortcutsOf } from '../../editor/actions.js';
import { ariaKeys } from './ariaKeys.js';
import { useSession } from './useSession.js';

/**
 * The tool bar: every action with a tool-bar label, from ACTIONS, with its key in the active keymap; toggles show
 * their state. A button's name is what it shows (its label and key), its tooltip the action's full label.
 */
export function ToolBar({ app }: { app: AppContext }) {
  useSession(app.session);
  return (
    <div className="toolbar" role="toolbar" aria-label="Tools">
      {ACTIONS.filter((a) => a.toolbar && a.id !== 'play').map((a) => {
        const checked = a.checked?.(app);
        const key = shortcutsOf(a, app.session.keymap)[0];
        return (
          <button
            type="button"
            key={a.id}
            aria-pressed={checked}
            aria-keyshortcuts={ariaKeys(key)}
            className={`${checked ? 'on' : ''} ${a.id === 'auto-key' ? 'record' : ''}`}
            title={`${a.label}${key ? ` (${key})` : ''}`}
            onClick={() => a.run(app)}
          >
            {a.toolbar} {key && <kbd>{key}</kbd>}
          </button>
        );
      })}
      <span className="spacer" />
      <button type="button" aria-label="Keyboard shortcuts" title="Keyboard shortcuts (?)" onClick={() => app.showHelp()}>
        ?
      </button>
    </div>
  );
}
