import { useSyncExternalStore } from 'react';
import type { FileService } from '../FileService.js';

/**
 * How far a file being opened has come, with Cancel. Not a modal dialog: the open scene stays usable until the new
 * one is complete. It fades in after a moment, so small files that open at once do not flash it.
 */
export function OpeningProgress({ files }: { files: FileService }) {
  const opening = useSyncExternalStore(
    (listener) => files.subscribeOpening(listener),
    () => files.opening,
  );
  if (!opening) return null;
  const percent = Math.floor(opening.fraction * 100);
  return (
    <div className="opening" role="status" aria-label="Opening a file">
      <span>
        {opening.phase === 'loading' ? 'Loading' : 'Reading'} {opening.name}… {percent} %
      </span>
      <progress max={1} value={opening.fraction} aria-label={`Opening ${opening.name}`} />
      <button type="button" onClick={() => files.cancelOpen()}>
        Cancel
      </button>
    </div>
  );
}
