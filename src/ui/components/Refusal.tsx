import type { NoticeSource, Notices } from '../../editor/Notices.js';
import { useSession } from './useSession.js';

/**
 * Why the last edit of `source` was refused (two keys on one frame, a name the file cannot hold), beside where it was
 * made, until an edit goes through; `inline` in a line of text.
 */
export function Refusal({ notices, source = 'keys', inline = false }: { notices: Notices; source?: NoticeSource; inline?: boolean }) {
  useSession(notices);
  const message = notices.refusal(source);
  if (message === null) return null;
  const Tag = inline ? 'span' : 'p';
  return (
    <Tag role="alert" className="error-message">
      {message}
    </Tag>
  );
}
