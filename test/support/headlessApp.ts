import { readFileSync } from 'node:fs';
import { readScene } from '../../src/io/readScene.js';
import { type AppContext, DopeSheetSession, EditorSession, type FrameClock, GraphSession, KeyEditing, Playback } from '../../src/editor/index.js';

/**
 * A context for the actions with the bouncing ball and no viewport, no files and no dialogs: the editor driven as
 * a tool would drive it. `parts` replaces what a test watches (the popups it opens, the answer to a question).
 */
export function headlessApp(parts: Partial<AppContext> = {}): AppContext {
  const session = new EditorSession(readScene(readFileSync('examples/bouncing-ball.apg.xml', 'utf8')), 'ball');
  const clock: FrameClock = { now: () => 0, request: () => 0, cancel: () => {} };
  const noFiles = async () => {};
  const keys = new KeyEditing(session);
  const graph = new GraphSession(keys);
  return {
    session,
    viewport: null,
    files: { newScene: () => {}, open: noFiles, save: noFiles, saveAs: noFiles, exportGltf: noFiles },
    playback: new Playback(session, clock),
    graph,
    graphEditorOpen: false,
    toggleGraphEditor: () => {},
    dopeSheet: new DopeSheetSession(keys),
    dopeSheetOpen: false,
    toggleDopeSheet: () => {},
    transformKeys: () => {},
    showHelp: () => {},
    showExport: () => {},
    showRenderSettings: () => {},
    showExportVideo: () => {},
    showPopup: () => {},
    askNumber: async () => null,
    transformObjects: async () => false,
    renameActive: () => {},
    showPreferences: () => {},
    maximised: false,
    toggleMaximised: () => {},
    ...parts,
  };
}
