import { useEffect, useState } from 'react';
import type { Autosave, AutosaveStatus } from '../autosave.js';

/** How long "Autosave works again" stays. */
const RECOVERED_MS = 8000;

/**
 * Says once, where it is seen, that autosave has stopped working and why, and says when it works again: an editor
 * whose safety net is gone must not look as if it still had one.
 */
export function AutosaveNotice({ autosave }: { autosave: Autosave }) {
  const [status, setStatus] = useState<AutosaveStatus>(autosave.status);
  const [recovered, setRecovered] = useState(false);
  const [dismissed, setDismissed] = useState(false);
  useEffect(
    () =>
      autosave.subscribeStatus((next) => {
        setStatus(next);
        setDismissed(false);
        setRecovered(next.working);
      }),
    [autosave],
  );
  useEffect(() => {
    if (!recovered) return;
    const timer = setTimeout(() => setRecovered(false), RECOVERED_MS);
    return () => clearTimeout(timer);
  }, [recovered]);

  if (!status.working && !dismissed) {
    return (
      <div className="autosave-notice failing" role="alert">
        <span>Autosave is off: {status.reason}. Changes are kept only until this tab closes; save them to a file.</span>
        <button type="button" onClick={() => setDismissed(true)}>
          Dismiss
        </button>
      </div>
    );
  }
  if (recovered) {
    return (
      <div className="autosave-notice" role="status">
        Autosave works again.
      </div>
    );
  }
  return null;
}
