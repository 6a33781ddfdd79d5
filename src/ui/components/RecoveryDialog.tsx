import { useState } from 'react';
import { type AutosaveEntry, type Recoverable, age } from '../autosave.js';
import { Dialog } from './Dialog.js';

/**
 * Offers back the work that closed or crashed tabs left unsaved: each such tab's newest autosave (and, on request,
 * their older ones). Work of tabs that are still open is theirs and not offered.
 */
export function RecoveryDialog({
  found,
  onRestore,
  onDecline,
}: {
  found: Recoverable;
  onRestore: (entry: AutosaveEntry) => void;
  onDecline: () => void;
}) {
  const [showAll, setShowAll] = useState(false);
  const shown = showAll ? [...found.offers, ...found.older] : found.offers;
  const several = found.offers.length > 1;
  return (
    <Dialog title="Restore unsaved work?" onClose={onDecline}>
      <p>
        {several
          ? `${found.offers.length} editor tabs were closed with changes that were not saved to a file. Restore one here; the others are offered again when the editor next opens, until you start without restoring.`
          : 'The editor was closed with changes that were not saved to a file.'}
      </p>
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
        {!showAll && found.older.length > 0 && (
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
