import { useState } from 'react';
import { type AutosaveEntry, age } from '../autosave.js';
import { Dialog } from './Dialog.js';

/** Offers the newest autosave (and the older ones) after the editor was closed or crashed with unsaved work. */
export function RecoveryDialog({
  entries,
  onRestore,
  onDecline,
}: {
  entries: AutosaveEntry[];
  onRestore: (entry: AutosaveEntry) => void;
  onDecline: () => void;
}) {
  const [showAll, setShowAll] = useState(false);
  const shown = showAll ? entries : entries.slice(0, 1);
  return (
    <Dialog title="Restore unsaved work?" onClose={onDecline}>
      <p>The editor was closed with changes that were not saved to a file.</p>
      <ul className="autosaves">
        {shown.map((entry, i) => (
          <li key={entry.id ?? i}>
            <span>
              {entry.fileName ?? 'Untitled'}, autosaved {age(entry.time)}
              {entry.unsaved ? '' : ' (saved to its file)'}
            </span>
            <button type="button" onClick={() => onRestore(entry)} aria-label={`Restore ${entry.fileName ?? 'Untitled'} from ${age(entry.time)}`}>
              Restore
            </button>
          </li>
        ))}
      </ul>
      <div className="buttons">
        {!showAll && entries.length > 1 && (
          <button type="button" onClick={() => setShowAll(true)}>
            Older autosaves…
          </button>
        )}
        <button type="button" onClick={onDecline}>
          Start without restoring
        </button>
      </div>
    </Dialog>
  );
}
