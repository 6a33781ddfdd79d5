import { ACTIONS, type AppContext } from '../../editor/actions.js';
import { useSession } from './useSession.js';

/** The tool bar: every action with a tool-bar label, from ACTIONS; toggles show their state. */
export function ToolBar({ app }: { app: AppContext }) {
  useSession(app.session);
  return (
    <div className="toolbar" role="toolbar" aria-label="Tools">
      {ACTIONS.filter((a) => a.toolbar && a.id !== 'play').map((a) => {
        const checked = a.checked?.(app);
        return (
          <button
            type="button"
            key={a.id}
            aria-label={a.label}
            aria-pressed={checked}
            className={`${checked ? 'on' : ''} ${a.id === 'auto-key' ? 'record' : ''}`}
            title={`${a.label}${a.shortcuts ? ` (${a.shortcuts[0]})` : ''}`}
            onClick={() => a.run(app)}
          >
            {a.toolbar}
            {a.shortcuts && <kbd>{a.shortcuts[0]}</kbd>}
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
