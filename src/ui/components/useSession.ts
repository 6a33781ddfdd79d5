import { useSyncExternalStore } from 'react';
import type { EditorSession } from '../session/EditorSession.js';

/** Re-renders the component when the session's document or editor state changes (not on every played frame). */
export function useSession(session: EditorSession): number {
  return useSyncExternalStore(
    (listener) => session.subscribe(listener),
    () => session.version,
  );
}

/** The current frame, for the few views that follow playback (the frame counter, the timeline marker). */
export function useFrame(session: EditorSession): number {
  return useSyncExternalStore(
    (listener) => session.subscribeFrame(listener),
    () => session.frame,
  );
}
