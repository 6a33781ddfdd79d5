import { useCallback, useSyncExternalStore } from 'react';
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
  return useFrameShown(session, () => session.frame);
}

/**
 * What a view shows of the current frame (a field's text and state, whether a channel has a key there), read again
 * whenever the frame changes: the component renders again only when that changes. So a field that follows playback
 * writes to the page only in the frames where what it shows changes.
 */
export function useFrameShown<T extends string | number | boolean>(session: EditorSession, shown: () => T): T {
  const subscribe = useCallback((listener: () => void) => session.subscribeFrame(listener), [session]);
  return useSyncExternalStore(subscribe, shown);
}
