import { useCallback, useEffect, useMemo, useRef, useState } from 'react';
import { Viewport } from '../../viewport/Viewport.js';
import { actionForKey } from '../../editor/actions.js';
import type { UiContext } from '../UiContext.js';
import { installAutomation } from '../automation.js';
import { Autosave, type Recoverable, announceTab, recoverable } from '../autosave.js';
import { FileService } from '../FileService.js';
import { GraphSession } from '../../editor/GraphSession.js';
import type { EditorSession } from '../../editor/EditorSession.js';
import { Playback } from '../../editor/Playback.js';
import { Dialog } from './Dialog.js';
import { ExportDialog } from './ExportDialog.js';
import { GraphEditor } from './GraphEditor.js';
import { HelpOverlay } from './HelpOverlay.js';
import { MenuBar } from './MenuBar.js';
import { ObjectPanel } from './ObjectPanel.js';
import { OpeningProgress } from './OpeningProgress.js';
import { type Popup, PopupMenu } from './PopupMenu.js';
import { RecoveryDialog } from './RecoveryDialog.js';
import { AutosaveNotice } from './AutosaveNotice.js';
import { Splitter } from './Splitter.js';
import { Timeline } from './Timeline.js';
import { ToolBar } from './ToolBar.js';
import { useFrame, useSession } from './useSession.js';

/** The scene editor: menu, tool bar, viewport, object panel, timeline. */
export function App({ session }: { session: EditorSession }) {
  const [error, setError] = useState<{ title: string; message: string } | null>(null);
  const [help, setHelp] = useState(false);
  const [exporting, setExporting] = useState(false);
  const viewportHost = useRef<HTMLDivElement>(null);
  const [viewport, setViewport] = useState<Viewport | null>(null);
  const [panelWidth, setPanelWidth] = useState(300);
  const [recovery, setRecovery] = useState<Recoverable | null>(null);
  const [autosave, setAutosave] = useState<Autosave | null>(null);
  const [graphOpen, setGraphOpen] = useState(false);
  const [popup, setPopup] = useState<Popup | null>(null);
  const pointer = useRef({ x: 200, y: 200 });

  const app: UiContext = useMemo(() => {
    const files = new FileService(session, (title, message) => setError({ title, message }));
    return {
      session,
      viewport: null,
      files,
      playback: new Playback(session),
      showHelp: () => setHelp(true),
      showExport: () => setExporting(true),
      graphEditorOpen: false,
      toggleGraphEditor: () => setGraphOpen((open) => !open),
      graph: new GraphSession(session),
      showPopup: (title, actionIds) => setPopup({ title, actionIds, ...pointer.current }),
    };
  }, [session]);
  app.viewport = viewport;
  app.graphEditorOpen = graphOpen;

  useEffect(() => {
    const v = new Viewport(viewportHost.current!, session);
    app.files.aspectRatio = () => v.aspect;
    setViewport(v);
    return () => v.dispose();
  }, [app, session]);

  useEffect(() => {
    const autosave = new Autosave(session);
    installAutomation(app, autosave);
    setAutosave(autosave);
    // Work left unsaved by a crash, a killed browser or a closed tab: offer it back.
    // Only once this tab holds its lock do the others see it alive; what no live tab owns is offered back.
    void announceTab().then(async (tab) => {
      autosave.useTab(tab);
      const found = await recoverable(tab);
      if (found.offers.length > 0) setRecovery(found);
    });
    return () => autosave.dispose();
  }, [app, session]);

  useEffect(() => {
    const onKey = (e: KeyboardEvent) => {
      const target = e.target as HTMLElement;
      if (target.closest('input, select, textarea, dialog, [role="menu"]')) return;
      // The graph editor's shortcuts win where the pointer is over it (whatever was open or closed since), or the focus.
      const under = document.elementFromPoint(pointer.current.x, pointer.current.y);
      const inGraph = app.graphEditorOpen && (under?.closest('.graph-editor') != null || target.closest('.graph-editor') !== null);
      const action = actionForKey(e, inGraph);
      if (!action || action.enabled?.(app) === false) return;
      e.preventDefault();
      action.run(app);
    };
    const beforeUnload = (e: BeforeUnloadEvent) => {
      if (session.history.isModified) e.preventDefault();
    };
    const onPointer = (e: PointerEvent) => {
      pointer.current = { x: e.clientX, y: e.clientY };
    };
    window.addEventListener('keydown', onKey);
    window.addEventListener('pointermove', onPointer);
    window.addEventListener('beforeunload', beforeUnload);
    return () => {
      window.removeEventListener('keydown', onKey);
      window.removeEventListener('pointermove', onPointer);
      window.removeEventListener('beforeunload', beforeUnload);
    };
  }, [app, session]);

  useSession(session);
  useEffect(() => {
    document.title = `${session.fileName ?? 'Untitled'}${session.history.isModified ? ' •' : ''} — Animation Playground`;
  });

  const closePopup = useCallback(() => setPopup(null), []);
  const onDrop = useCallback(
    (e: React.DragEvent) => {
      e.preventDefault();
      const file = e.dataTransfer.files[0];
      if (file && app.files.confirmDiscard()) void app.files.openFile(file);
    },
    [app],
  );

  return (
    <div
      className="app"
      style={{ '--panel-width': `${panelWidth}px` } as React.CSSProperties}
      onDragOver={(e) => e.preventDefault()}
      onDrop={onDrop}
    >
      <MenuBar app={app} />
      <ToolBar app={app} />
      <main className="viewport" aria-label="Viewport">
        <div className="viewport-host" ref={viewportHost} />
        <ViewportCorner app={app} />
      </main>
      <Splitter label="Resize object panel" orientation="vertical" size={panelWidth} min={220} max={640} onResize={setPanelWidth} />
      <ObjectPanel session={session} />
      {graphOpen && <GraphEditor graph={app.graph} />}
      <Timeline app={app} />
      {popup && <PopupMenu app={app} popup={popup} onClose={closePopup} />}
      {help && <HelpOverlay onClose={() => setHelp(false)} />}
      {recovery && (
        <RecoveryDialog
          found={recovery}
          onDecline={() => {
            autosave?.adopt(recovery.offers.map((e) => e.tab ?? ''));
            setRecovery(null);
          }}
          onRestore={(entry) => {
            // The restored work lives on in this tab; the other offers were declined.
            autosave?.adopt(recovery.offers.map((e) => e.tab ?? ''));
            setRecovery(null);
            if (app.files.openText(entry.text, entry.fileName)) session.history.markUnsaved();
          }}
        />
      )}
      {autosave && <AutosaveNotice autosave={autosave} />}
      <OpeningProgress files={app.files} />
      {exporting && <ExportDialog app={app} onClose={() => setExporting(false)} />}
      {error && (
        <Dialog title={error.title} onClose={() => setError(null)}>
          <p role="alert" className="error-message">
            {error.message}
          </p>
          <form method="dialog">
            <button type="submit">OK</button>
          </form>
        </Dialog>
      )}
    </div>
  );
}

/** Frame counter and the camera being looked through; the only view that follows every played frame. */
function ViewportCorner({ app }: { app: UiContext }) {
  const frame = useFrame(app.session);
  useSession(app.session);
  const id = app.viewport?.lookThrough ?? null;
  const camera = id === null ? 'Perspective' : (app.session.scene.object(id)?.name ?? 'Camera');
  return (
    <div className="corner" aria-live="off">
      <span aria-label="Frame counter">Frame {Math.round(frame)}</span>
      <span aria-label="Active camera">{camera}</span>
    </div>
  );
}
