import { useSyncExternalStore } from 'react';
import type { FileService } from '../FileService.js';

/**
 * How far a file being opened, and a glTF file being exported, have come, each with Cancel. Not a modal dialog: the
 * open scene stays usable meanwhile. They fade in after a moment, so small files that are done at once do not flash.
 */
export function OpeningProgress({ files }: { files: FileService }) {
  const opening = useSyncExternalStore(
    (listener) => files.subscribeProgress(listener),
    () => files.opening,
  );
  const exporting = useSyncExternalStore(
    (listener) => files.subscribeProgress(listener),
    () => files.exportProgress,
  );
  return (
    <>
      {opening && (
        <ProgressStatus
          label="Opening a file"
          text={`${opening.phase === 'loading' ? 'Loading' : 'Reading'} ${opening.name}…`}
          name={`Opening ${opening.name}`}
          fraction={opening.fraction}
          cancel={() => files.cancelOpen()}
        />
      )}
      {exporting && (
        <ProgressStatus
          label="Exporting a file"
          text={`Exporting ${exporting.name}…`}
          name={`Exporting ${exporting.name}`}
          fraction={exporting.fraction}
          cancel={() => files.cancelExport()}
        />
      )}
    </>
  );
}

function ProgressStatus({ label, text, name, fraction, cancel }: { label: string; text: string; name: string; fraction: number; cancel: () => void }) {
  return (
    <div className="opening" role="status" aria-label={label}>
      <span>
        {text} {Math.floor(fraction * 100)} %
      </span>
      <progress max={1} value={fraction} aria-label={name} />
      <button type="button" onClick={cancel}>
        Cancel
      </button>
    </div>
  );
}
