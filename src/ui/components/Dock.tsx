import { CONTEXT_MENUS } from '../../editor/actions.js';
import type { UiContext } from '../UiContext.js';
import { DopeSheet } from './DopeSheet.js';
import { GraphEditor } from './GraphEditor.js';

/** The editors that dock below the viewport, one at a time. */
export type DockedEditor = 'graph' | 'dopesheet';

const TABS: readonly [DockedEditor, string][] = [
  ['graph', 'Graph Editor'],
  ['dopesheet', 'Dope Sheet'],
];

/**
 * The dock below the viewport: the graph editor or the dope sheet, switched by tabs, and a button that closes it;
 * `transforming` says what a transform of keys that follows the pointer is doing.
 */
export function Dock({ app, editor, onShow, transforming }: { app: UiContext; editor: DockedEditor; onShow: (editor: DockedEditor | null) => void; transforming: string | null }) {
  return (
    <div className="dock">
      <div className="dock-tabs">
        <div role="tablist" aria-label="Docked editor">
          {TABS.map(([id, label]) => (
            <button type="button" role="tab" key={id} aria-selected={editor === id} onClick={() => onShow(id)}>
              {label}
            </button>
          ))}
        </div>
        {transforming && (
          <output className="key-transform-status" aria-live="polite">
            {transforming}
          </output>
        )}
        <span className="spacer" />
        <button type="button" className="close" aria-label="Close the docked editor" title="Close" onClick={() => onShow(null)}>
          ×
        </button>
      </div>
      {editor === 'graph' ? (
        <GraphEditor graph={app.graph} onContextMenu={(x, y) => app.showPopup('Keys', CONTEXT_MENUS.keys, { x, y })} />
      ) : (
        <DopeSheet dopeSheet={app.dopeSheet} />
      )}
    </div>
  );
}
