import { ACTIONS, type Action, MENUS } from '../../editor/actions.js';
import { Dialog } from './Dialog.js';

/** Every action with its shortcuts, from ACTIONS (the dope sheet's apart: its keys mean other things there); plus the mouse. */
export function HelpOverlay({ onClose }: { onClose: () => void }) {
  return (
    <Dialog title="Keyboard shortcuts" onClose={onClose}>
      <div className="help-columns">
        {MENUS.map((menu) => (
          <ShortcutTable key={menu} caption={menu} actions={ACTIONS.filter((a) => a.menu === menu && a.scope !== 'dopesheet')} />
        ))}
        <ShortcutTable caption="Dope sheet" actions={ACTIONS.filter((a) => a.scope === 'dopesheet')} />
        <table>
          <caption>Mouse in the viewport</caption>
          <tbody>
            <tr><td>Select / add or remove</td><td><kbd>Click</kbd> <kbd>Shift+Click</kbd></td></tr>
            <tr><td>Orbit</td><td><kbd>Alt+Left</kbd> <kbd>Middle</kbd></td></tr>
            <tr><td>Pan</td><td><kbd>Alt+Middle</kbd> <kbd>Shift+Middle</kbd></td></tr>
            <tr><td>Dolly</td><td><kbd>Alt+Right</kbd> <kbd>Wheel</kbd></td></tr>
          </tbody>
        </table>
        <table>
          <caption>Mouse in the graph editor</caption>
          <tbody>
            <tr><td>Select keys / add or remove</td><td><kbd>Click</kbd> <kbd>Shift+Click</kbd></td></tr>
            <tr><td>Box select / add / remove</td><td><kbd>Drag</kbd> <kbd>Shift+Drag</kbd> <kbd>Ctrl+Drag</kbd></td></tr>
            <tr><td>Move keys / one axis</td><td><kbd>Drag a key</kbd> <kbd>Shift</kbd></td></tr>
            <tr><td>Cancel a drag</td><td><kbd>Escape</kbd> <kbd>Right button</kbd></td></tr>
            <tr><td>Insert a key</td><td><kbd>Ctrl+Click</kbd></td></tr>
            <tr><td>Scrub</td><td><kbd>Drag the frame line</kbd></td></tr>
            <tr><td>Pan / zoom</td><td><kbd>Middle</kbd> <kbd>Alt+Left</kbd> <kbd>Wheel</kbd></td></tr>
          </tbody>
        </table>
        <table>
          <caption>Mouse in the dope sheet</caption>
          <tbody>
            <tr><td>Select keys / add or remove</td><td><kbd>Click</kbd> <kbd>Shift+Click</kbd></td></tr>
            <tr><td>Box select / add / remove</td><td><kbd>Drag</kbd> <kbd>Shift+Drag</kbd> <kbd>Ctrl+Drag</kbd></td></tr>
            <tr><td>Select a column (all keys on a frame)</td><td><kbd>Alt+Click</kbd></td></tr>
            <tr><td>Move keys / without snapping</td><td><kbd>Drag a key</kbd> <kbd>Shift</kbd></td></tr>
            <tr><td>End a transform (G, S, E, Shift+D) / cancel</td><td><kbd>Click</kbd> <kbd>Escape</kbd> <kbd>Right button</kbd></td></tr>
            <tr><td>Expand a row / select its keys</td><td><kbd>Click the triangle</kbd> <kbd>Click the name</kbd></td></tr>
            <tr><td>Scrub</td><td><kbd>Drag on the ruler</kbd></td></tr>
            <tr><td>Scroll / pan / zoom</td><td><kbd>Wheel</kbd> <kbd>Shift+Wheel</kbd> <kbd>Ctrl+Wheel</kbd> <kbd>Middle</kbd></td></tr>
          </tbody>
        </table>
      </div>
      <form method="dialog">
        <button type="submit">Close</button>
      </form>
    </Dialog>
  );
}

/** The actions that have shortcuts, each with its keys; nothing when none has one. */
function ShortcutTable({ caption, actions }: { caption: string; actions: readonly Action[] }) {
  const shown = actions.filter((a) => a.shortcuts);
  if (shown.length === 0) return null;
  return (
    <table>
      <caption>{caption}</caption>
      <tbody>
        {shown.map((a) => (
          <tr key={a.id}>
            <td>{a.label}</td>
            <td>
              {a.shortcuts!.map((s) => (
                <kbd key={s}>{s}</kbd>
              ))}
            </td>
          </tr>
        ))}
      </tbody>
    </table>
  );
}
