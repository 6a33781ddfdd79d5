import { Suspense, lazy, useCallback, useEffect, useMemo, useRef, useState, useSyncExternalStore } from 'react';
import { Viewport } from '../../viewport/Viewport.js';
import { CONTEXT_MENUS, actionForKey } from '../../editor/actions.js';
import type { UiContext } from '../UiContext.js';
import { installAutomation } from '../automation.js';
import { Autosave, type Recoverable, announceTab, recoverable } from '../autosave.js';
import { FileService } from '../FileService.js';
import { DopeSheetSession, type KeyTransform } from '../../editor/DopeSheetSession.js';
import { GraphSession } from '../../editor/GraphSession.js';
import type { EditorSession } from '../../editor/EditorSession.js';
import { Playback } from '../../editor/Playback.js';
import { Dialog } from './Dialog.js';
import { Dock, type DockedEditor } from './Dock.js';
import { ExportDialog } from './ExportDialog.js';
import { RenderSettingsDialog } from './RenderSettingsDialog.js';
import { HelpOverlay } from './HelpOverlay.js';
import { MenuBar } from './MenuBar.js';
import { NumberQuestion, type Question } from './NumberQuestion.js';
import { ObjectPanel } from './ObjectPanel.js';
import { OpeningProgress } from './OpeningProgress.js';
import { type Popup, PopupMenu } from './PopupMenu.js';
import { PreferencesDialog } from './PreferencesDialog.js';
import { followPointerUntilClick } from './followPointer.js';
import { RecoveryDialog } from './RecoveryDialog.js';
import { AutosaveNotice } from './AutosaveNotice.js';
import { Splitter } from './Splitter.js';
import type { StillRangeSettings } from './StillRangeFields.js';
import { Timeline } from './Timeline.js';
import { ToolBar } from './ToolBar.js';
import { useFrame, useSession } from './useSession.js';

// The video encoder's library is loaded when the dialog first opens, not with the editor.
const ExportVideoDialog = lazy(async () => ({ default: (await import('./ExportVideoDialog.js')).ExportVideoDialog }));

/** The areas Ctrl+Space maximises: the viewport, or the dock with the graph editor or the dope sheet. */
type Area = 'viewport' | 'dock';

/** The area under a client position, if it is one that maximises. */
function areaAt(x: number, y: number): Area | null {
  const under = document.elementFromPoint(x, y);
  return under?.closest('.dock') ? 'dock' : under?.closest('.viewport') ? 'viewport' : null;
}

/** The scene editor: menu, tool bar, viewport, object panel, timeline. */
export function App({ session }: { session: EditorSession }) {
  const [error, setError] = useState<{ title: string; message: string } | null>(null);
  const [help, setHelp] = useState(false);
  /** Export frames is open, with the settings it starts from (none: its own). */
  const [exporting, setExporting] = useState<{ initial?: StillRangeSettings } | null>(null);
  const [exportingVideo, setExportingVideo] = useState(false);
  const [renderSettings, setRenderSettings] = useState(false);
  const viewportHost = useRef<HTMLDivElement>(null);
  const [viewport, setViewport] = useState<Viewport | null>(null);
  const [panelWidth, setPanelWidth] = useState(300);
  const [recovery, setRecovery] = useState<Recoverable | null>(null);
  const [autosave, setAutosave] = useState<Autosave | null>(null);
  const [docked, setDocked] = useState<DockedEditor | null>(null);
  const [popup, setPopup] = useState<Popup | null>(null);
  const [question, setQuestion] = useState<Question | null>(null);
  const [preferences, setPreferences] = useState(false);
  const [maximised, setMaximised] = useState<Area | null>(null);
  /** The object whose name is being typed in the outliner (F2, double-click). */
  const [renaming, setRenaming] = useState<number | null>(null);
  /** What a running G, R or S is doing ("Move along X: 2"), shown over the viewport. */
  const [transforming, setTransforming] = useState<string | null>(null);
  const pointer = useRef({ x: 200, y: 200 });
  const transforms = useRef<((kind: KeyTransform) => void) | null>(null);
  const viewportRef = useRef<Viewport | null>(null);

  const app: UiContext = useMemo(() => {
    const files = new FileService(session, (title, message) => setError({ title, message }));
    const graph = new GraphSession(session);
    const toggle = (editor: DockedEditor) => setDocked((open) => (open === editor ? null : editor));
    return {
      session,
      viewport: null,
      files,
      playback: new Playback(session),
      showHelp: () => setHelp(true),
      showExport: () => setExporting({}),
      showExportVideo: () => setExportingVideo(true),
      showRenderSettings: () => setRenderSettings(true),
      graphEditorOpen: false,
      toggleGraphEditor: () => toggle('graph'),
      graph,
      dopeSheetOpen: false,
      toggleDopeSheet: () => toggle('dopesheet'),
      dopeSheet: new DopeSheetSession(graph),
      transformKeys: (kind: KeyTransform) => transforms.current?.(kind),
      showPopup: (title, actionIds, at = pointer.current) => setPopup({ title, actionIds, x: at.x, y: at.y }),
      showError: (title, message) => setError({ title, message }),
      askNumber: (title, text, initial) => new Promise((answer) => setQuestion({ title, question: text, initial, answer })),
      transformObjects: (kind) => {
        const transform = viewportRef.current?.beginTransform(kind, pointer.current.x, pointer.current.y);
        if (!transform) return;
        setTransforming(transform.describe());
        const end = (finish: () => void) => () => {
          finish();
          setTransforming(null);
        };
        followPointerUntilClick(
          (m) => transform.move(m.clientX, m.clientY),
          end(() => transform.commit()),
          end(() => transform.cancel()),
          (e) => {
            if (transform.key(e)) setTransforming(transform.describe());
          },
        );
      },
      renameActive: () => {
        // The name is typed in the outliner: show it.
        setMaximised(null);
        setRenaming(session.selection.active);
      },
      showPreferences: () => setPreferences(true),
      maximised: false,
      toggleMaximised: () => {
        const area = areaAt(pointer.current.x, pointer.current.y);
        setMaximised((current) => (current ? null : area));
      },
    };
  }, [session]);
  app.viewport = viewport;
  app.graphEditorOpen = docked === 'graph';
  app.dopeSheetOpen = docked === 'dopesheet';
  // A maximised dock that was closed leaves the layout as it was.
  const shownMaximised = maximised === 'dock' && !docked ? null : maximised;
  app.maximised = shownMaximised !== null;

  useEffect(() => {
    const v = new Viewport(viewportHost.current!, session);
    // The right button on an object selects it (keeping a selection it belongs to) and offers what to do with it.
    v.onContextMenu = (id, x, y) => {
      if (id === null) {
        app.showPopup('Add', CONTEXT_MENUS.empty, { x, y });
        return;
      }
      if (!session.selection.has(id)) session.select([id]);
      app.showPopup(session.scene.object(id)?.name ?? 'Object', CONTEXT_MENUS.object, { x, y });
    };
    viewportRef.current = v;
    setViewport(v);
    return () => {
      viewportRef.current = null;
      v.dispose();
    };
  }, [app, session]);

  useEffect(() => {
    const autosave = new Autosave(session);
    setAutosave(autosave);
    // Work left unsaved by a crash, a killed browser or a closed tab: offer it back.
    // Only once this tab holds its lock do the others see it alive; what no live tab owns is offered back.
    const checked = announceTab().then(async (tab) => {
      autosave.useTab(tab);
      const found = await recoverable(tab);
      if (found.offers.length > 0) setRecovery(found);
      return found.offers.length > 0;
    });
    installAutomation(app, autosave, checked);
    return () => autosave.dispose();
  }, [app, session]);

  useEffect(() => {
    const onKey = (e: KeyboardEvent) => {
      const target = e.target as HTMLElement;
      if (target.closest('input, select, textarea, dialog, [role="menu"]')) return;
      // A docked editor's shortcuts win where the pointer is over it (whatever was open or closed since), or the focus.
      const under = document.elementFromPoint(pointer.current.x, pointer.current.y);
      const within = (selector: string) => under?.closest(selector) != null || target.closest(selector) !== null;
      const scope = app.graphEditorOpen && within('.graph-editor') ? 'graph' : app.dopeSheetOpen && within('.dope-sheet') ? 'dopesheet' : undefined;
      const action = actionForKey(e, scope, session.keymap);
      if (!action) return;
      // A shortcut of the editor's does not fall through to the browser (Ctrl+S to saving the page) while it is disabled.
      e.preventDefault();
      if (action.enabled?.(app) === false) return;
      // A drag has the keys while it lasts, as Blender's modal tools do: only undo and redo, which cancel it, act.
      if (session.history.dragging && action.id !== 'undo' && action.id !== 'redo') return;
      action.run(app);
    };
    // The editor has nothing to print: Ctrl+P is Set Parent To, never the browser's print dialog, wherever the focus
    // is (fields stop their keys from reaching the window: this listens before them).
    const noPrint = (e: KeyboardEvent) => {
      if ((e.ctrlKey || e.metaKey) && e.code === 'KeyP') e.preventDefault();
    };
    const beforeUnload = (e: BeforeUnloadEvent) => {
      if (session.history.isModified) e.preventDefault();
    };
    const onPointer = (e: PointerEvent) => {
      pointer.current = { x: e.clientX, y: e.clientY };
    };
    window.addEventListener('keydown', noPrint, true);
    window.addEventListener('keydown', onKey);
    window.addEventListener('pointermove', onPointer);
    window.addEventListener('beforeunload', beforeUnload);
    return () => {
      window.removeEventListener('keydown', noPrint, true);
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
      data-maximised={shownMaximised ?? undefined}
      style={{ '--panel-width': `${panelWidth}px` } as React.CSSProperties}
      onDragOver={(e) => e.preventDefault()}
      onDrop={onDrop}
    >
      <MenuBar app={app} />
      <ToolBar app={app} />
      <main className="viewport" aria-label="Viewport">
        <div className="viewport-host" ref={viewportHost} />
        <ViewportCorner app={app} />
        {transforming && (
          <output className="transform-status" aria-live="polite">
            {transforming}
          </output>
        )}
      </main>
      <Splitter label="Resize object panel" orientation="vertical" size={panelWidth} min={220} max={640} onResize={setPanelWidth} />
      <ObjectPanel app={app} renaming={renaming} onRename={setRenaming} />
      {docked && <Dock app={app} editor={docked} onShow={setDocked} transforms={transforms} />}
      <Timeline app={app} />
      {popup && <PopupMenu app={app} popup={popup} onClose={closePopup} />}
      {help && <HelpOverlay keymap={session.keymap} onClose={() => setHelp(false)} />}
      {preferences && <PreferencesDialog session={session} onClose={() => setPreferences(false)} />}
      {recovery && (
        <RecoveryDialog
          found={recovery}
          onDecline={() => {
            autosave?.adopt(recovery.offers.map((e) => e.tab ?? ''));
            setRecovery(null);
          }}
          onRestore={(entry) => {
            // The restored work lives on in this tab; the other offers stay theirs, offered again until declined.
            autosave?.adopt([entry.tab ?? '']);
            setRecovery(null);
            const restore = async () => {
              const opened = entry.file ? await app.files.openAutosaved(entry.file, entry.fileName) : app.files.openText(entry.text ?? '', entry.fileName);
              if (opened) session.history.markUnsaved();
            };
            void restore();
          }}
        />
      )}
      {autosave && <AutosaveNotice autosave={autosave} />}
      <OpeningProgress files={app.files} />
      {exporting && <ExportDialog app={app} initial={exporting.initial} onClose={() => setExporting(null)} />}
      {exportingVideo && (
        <Suspense fallback={null}>
          <ExportVideoDialog
            app={app}
            onClose={() => setExportingVideo(false)}
            onExportFrames={(initial) => {
              setExportingVideo(false);
              setExporting({ initial });
            }}
          />
        </Suspense>
      )}
      {renderSettings && <RenderSettingsDialog app={app} onClose={() => setRenderSettings(false)} />}
      {question && <NumberQuestion question={question} onClose={() => setQuestion(null)} />}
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

/** Frame counter and what the view shows (the camera looked through, or Blender's name of the view). */
function ViewportCorner({ app }: { app: UiContext }) {
  const frame = useFrame(app.session);
  const viewport = app.viewport;
  const subscribe = useCallback((listener: () => void) => viewport?.subscribeView(listener) ?? (() => {}), [viewport]);
  const view = useSyncExternalStore(subscribe, () => viewport?.viewLabel ?? '');
  return (
    <div className="corner" aria-live="off">
      <span aria-label="Frame counter">Frame {Math.round(frame)}</span>
      <span aria-label="Active camera">{view}</span>
    </div>
  );
}
