import { ACTIONS, type Action, MENUS, keyEditorOf, shortcutsOf } from '../../editor/actions.js';
import type { Keymap } from '../../editor/keymap.js';
import { Dialog } from './Dialog.js';

type Rows = readonly (readonly [string, readonly string[]])[];

/** The mouse in the viewport, per keymap (Maya's also answers Blender's middle button). */
const VIEWPORT_MOUSE: Record<Keymap, Rows> = {
  maya: [
    ['Select / add or remove', ['Click', 'Shift+Click']],
    ['Orbit', ['Alt+Left', 'Middle']],
    ['Pan', ['Alt+Middle', 'Shift+Middle']],
    ['Dolly', ['Alt+Right', 'Wheel']],
    ['Context menu', ['Right click']],
  ],
  blender: [
    ['Select / add or remove', ['Click', 'Shift+Click']],
    ['Orbit', ['Middle']],
    ['Pan', ['Shift+Middle']],
    ['Zoom', ['Wheel', 'Ctrl+Middle']],
    ['Step frames', ['Alt+Wheel']],
    ['Context menu', ['Right click']],
  ],
};

/** Keys while G, R or S follows the pointer. */
const MODAL_TRANSFORM: Rows = [
  ['Keep to an axis (again: free)', ['X', 'Y', 'Z']],
  ['Type the amount', ['0–9', '.', '-', 'Backspace']],
  ['Confirm', ['Enter', 'Click']],
  ['Cancel', ['Escape', 'Right click']],
];

/** Keys while a key editor's G, S, R, E or Shift+D follows the pointer. */
const KEY_MODAL_TRANSFORM: Rows = [
  ['Keep to time / to value (graph editor)', ['X', 'Y']],
  ['Type the amount (frames, factor, degrees)', ['0–9', '.', '-', 'Backspace']],
  ['Off whole frames', ['Shift']],
  ['Confirm', ['Enter', 'Click']],
  ['Cancel', ['Escape', 'Right click']],
];

const GRAPH_MOUSE: Rows = [
  ['Select keys / add or remove', ['Click', 'Shift+Click']],
  ['Box select / add / remove', ['Drag', 'Shift+Drag', 'Ctrl+Drag']],
  ['Move keys / one axis', ['Drag a key', 'Shift']],
  ['Cancel a drag', ['Escape', 'Right button']],
  ['Insert a key', ['Ctrl+Click']],
  ['Scrub', ['Drag the frame line']],
  ['Pan / zoom', ['Middle', 'Alt+Left', 'Wheel']],
  ['Context menu', ['Right click']],
];

const DOPE_SHEET_MOUSE: Rows = [
  ['Select keys / add or remove', ['Click', 'Shift+Click']],
  ['Box select / add / remove', ['Drag', 'Shift+Drag', 'Ctrl+Drag']],
  ['Select a column (all keys on a frame)', ['Alt+Click']],
  ['Move keys / without snapping', ['Drag a key', 'Shift']],
  ['End a transform (G, S, E, Shift+D) / cancel', ['Click', 'Escape', 'Right button']],
  ['Expand a row / select its keys', ['Click the triangle', 'Click the name']],
  ['Scrub', ['Drag on the ruler']],
  ['Scroll / pan / zoom', ['Wheel', 'Shift+Wheel', 'Ctrl+Wheel', 'Middle']],
];

/**
 * A cheat sheet of the active keymap: every action with keys there, once, with its keys (from ACTIONS: the editors
 * of the dock apart, since their keys mean other things over them); then the mouse. Sections flow in columns.
 */
export function HelpOverlay({ keymap, onClose }: { keymap: Keymap; onClose: () => void }) {
  const keyed = ACTIONS.filter((a) => shortcutsOf(a, keymap).length > 0);
  const rows = (actions: readonly Action[]): Rows => actions.map((a) => [a.label, shortcutsOf(a, keymap)]);
  return (
    <Dialog title={`Keyboard shortcuts (${keymap === 'maya' ? 'Maya' : 'Blender'} keymap)`} className="help" onClose={onClose}>
      {/* Focusable, so the keyboard scrolls it too. */}
      <div className="help-columns" role="region" aria-label="Shortcuts" tabIndex={0}>
        {MENUS.map((menu) => (
          <Section key={menu} caption={menu} rows={rows(keyed.filter((a) => a.menu === menu && keyEditorOf(a) === null))} />
        ))}
        <Section caption="Graph editor (pointer over it)" rows={rows(keyed.filter((a) => keyEditorOf(a) === 'graph'))} />
        <Section caption="Dope sheet (pointer over it)" rows={rows(keyed.filter((a) => keyEditorOf(a) === 'dopesheet'))} />
        <Section caption="While moving, scaling, rotating keys" rows={KEY_MODAL_TRANSFORM} mouse />
        {keymap === 'blender' && <Section caption="While moving, rotating, scaling" rows={MODAL_TRANSFORM} mouse />}
        <Section caption="Mouse in the viewport" rows={VIEWPORT_MOUSE[keymap]} mouse />
        <Section caption="Mouse in the graph editor" rows={GRAPH_MOUSE} mouse />
        <Section caption="Mouse in the dope sheet" rows={DOPE_SHEET_MOUSE} mouse />
      </div>
      <form method="dialog" className="buttons">
        {/* Focus on Close, not on the sheet: Escape or Enter closes it at once. */}
        <button type="submit" data-initial-focus>
          Close
        </button>
      </form>
    </Dialog>
  );
}

/** One table of the sheet; nothing when it has no rows. `mouse`: not actions, so the tests of the action rows skip it. */
function Section({ caption, rows, mouse = false }: { caption: string; rows: Rows; mouse?: boolean }) {
  if (rows.length === 0) return null;
  return (
    <table className={mouse ? 'mouse' : 'actions'}>
      <caption>{caption}</caption>
      <tbody>
        {rows.map(([label, keys]) => (
          <tr key={label}>
            <th scope="row">{label}</th>
            <td>
              {keys.map((k) => (
                <kbd key={k}>{k}</kbd>
              ))}
            </td>
          </tr>
        ))}
      </tbody>
    </table>
  );
}
