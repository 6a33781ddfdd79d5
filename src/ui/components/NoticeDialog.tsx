import type { Notices } from '../../editor/Notices.js';
import { Dialog } from './Dialog.js';
import { useSession } from './useSession.js';

/** The errors said on the session's notices, one dialog each, oldest first, until acknowledged. */
export function NoticeDialog({ notices }: { notices: Notices }) {
  useSession(notices);
  const error = notices.error;
  if (!error) return null;
  return (
    <Dialog key={error.id} title={error.title} onClose={() => notices.dismiss(error.id)}>
      <p role="alert" className="error-message">
        {error.message}
      </p>
      <form method="dialog">
        <button type="submit">OK</button>
      </form>
    </Dialog>
  );
}
