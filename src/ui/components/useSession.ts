import { useSyncExternalStore } from 'react';
import type { EditorSession } from '../../editor/EditorSession.js';

/** A source of editor state that counts its changes: the EditorSession, the graph editor's GraphSession. */
interface VersionedStore {
  subscribe(listener: () => void): () => void;
  readonly version: number;
}

/**
 * Re-renders the component when the store changes: the session's document or editor state (not every played
 * frame), or the graph editor's own state.
 */
export function useSession(store: VersionedStore): number {
  return useSyncExternalStore(
    (listener) => store.subscribe(listener),
    () => store.version,
  );
}

/** The current frame, for the few views that follow playback (the frame counter, the timeline marker). */
export function useFrame(session: EditorSession): number {
  return useSyncExternalStore(
    (listener) => session.subscribeFrame(listener),
    () => session.frame,
  );
}
