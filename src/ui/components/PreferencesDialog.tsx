import { useState } from 'react';
import type { EditorSession } from '../../editor/EditorSession.js';
import { KEYMAPS } from '../../editor/keymap.js';
import { storeKeymap } from '../preferences.js';
import { Dialog } from './Dialog.js';
import { useSession } from './useSession.js';

const KEYMAP_NOTES = {
  maya: 'W, E, R tools; Alt with the mouse buttons navigates.',
  blender: 'G, R, S move, rotate and scale with the mouse; I keys, H hides; the middle button navigates.',
} as const;

/** Edit → Preferences: the keymap, applied at once and kept in the browser. */
export function PreferencesDialog({ session, onClose }: { session: EditorSession; onClose: () => void }) {
  useSession(session);
  const [unkept, setUnkept] = useState(false);
  return (
    <Dialog title="Preferences" onClose={onClose}>
      <fieldset className="preferences">
        <legend>Keymap</legend>
        {KEYMAPS.map((k) => (
          <label key={k.id}>
            <input
              type="radio"
              name="keymap"
              value={k.id}
              checked={session.keymap === k.id}
              onChange={() => {
                session.setKeymap(k.id);
                setUnkept(!storeKeymap(k.id));
              }}
            />
            <span>
              {k.label} <span className="muted">— {KEYMAP_NOTES[k.id]}</span>
            </span>
          </label>
        ))}
      </fieldset>
      {unkept && (
        <p role="alert" className="error-message">
          The browser keeps no data here: the keymap applies until the page is closed.
        </p>
      )}
      <form method="dialog" className="buttons">
        <button type="submit">Close</button>
      </form>
    </Dialog>
  );
}
