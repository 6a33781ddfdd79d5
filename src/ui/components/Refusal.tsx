import type { Notices } from '../../editor/Notices.js';
import { useSession } from './useSession.js';

/** Why the key editors' last edit was refused (two keys on one frame), beside them, until an edit goes through. */
export function Refusal({ notices }: { notices: Notices }) {
  useSession(notices);
  const message = notices.refusal('keys');
  return (
    message && (
      <p role="alert" className="error-message">
        {message}
      </p>
    )
  );
}
