import { useCallback, useEffect, useMemo, useRef, useState, useSyncExternalStore } from 'react';
import { Viewport } from '../../viewport/Viewport.js';
import { type Area, CONTEXT_MENUS, type KeyEditorArea, actionForKey } from '../../editor/actions.js';
import type { UiContext } from '../UiContext.js';
import { installAutomation } from '../automation.js';
import { Autosave, announceTab, recoverable } from '../autosave.js';
import { FileService } from '../FileService.js';
import { DopeSheetSession } from '../../editor/DopeSheetSession.js';
import { GraphSession } from '../../editor/GraphSession.js';
import type { EditorSession } from '../../editor/EditorSession.js';
import { KeyEditing } from '../../editor/KeyEditing.js';
import type { KeyTransformKind } from '../../editor/keyTransforms.js';
import { Playback } from '../../editor/Playback.js';
import { KeyTransformTool } from '../../editor/tools/KeyTransformTool.js';
import { Dock, type DockedEditor } from './Dock.js';
import { MenuBar } from './MenuBar.js';
import { NoticeDialog } from './NoticeDialog.js';
import { ObjectPanel } from './ObjectPanel.js';
import { OpeningProgress } from './OpeningProgress.js';
import { OpenPanel, type Panel } from './panels.js';
import { followPointerUntilClick } from './followPointer.js';
import { AutosaveNotice } from './AutosaveNotice.js';
import { Splitter } from './Splitter.js';
import { Timeline } from './Timeline.js';
import { ToolBar } from './ToolBar.js';
import { useFrame, useSession } from './useSession.js';

/** The parts of the window Ctrl+Space maximises: the viewport, or the dock with the graph editor or the dope sheet. */
type Region = 'viewport' | 'dock';

/** The part under a client position, if it is one that maximises. */
function regionAt(x: number, y: number): Region | null {
  const under = document.elementFromPoint(x, y);
  return under?.closest('.dock') ? 'dock' : under?.closest('.viewport') ? 'viewport' : null;
}

/** Each key editor's canvas, where its transforms read the pointer. */
const KEY_CANVASES: Readonly<Record<KeyEditorArea, string>> = { graph: 'canvas.graph-canvas', dopesheet: 'canvas.dope-sheet-canvas' };

/** What a transform that follows the pointer is doing, and over which part it says so. */
interface Transforming {
  readonly region: Region;
  readonly text: string;
}

/** The scene editor: menu, tool bar, viewport, object panel, timeline. */
export function App({ session }: { session: EditorSession }) {
  const viewportHost = useRef<HTMLDivElement>(null);
  const [viewport, setViewport] = useState<Viewport | null>(null);
  const [panelWidth, setPanelWidth] = useState(300);
  const [autosave, setAutosave] = useState<Autosave | null>(null);
  const [docked, setDocked] = useState<DockedEditor | null>(null);
  /** The dialog or popup menu open over the editor, if any: one at a time. */
  const [panel, setPanel] = useState<Panel | null>(null);
  const [maximised, setMaximised] = useState<Region | null>(null);
  /** The object whose name is being typed in the outliner (F2, double-click). */
  const [renaming, setRenaming] = useState<number | null>(null);
  /** What a running G, R or S is doing ("Move along X: 2"), shown over the part it works in. */
  const [transforming, setTransforming] = useState<Transforming | null>(null);
  const pointer = useRef({ x: 200, y: 200 });
  const viewportRef = useRef<Viewport | null>(null);

  const app: UiContext = useMemo(() => {
    const files = new FileService(session);
    const keys = new KeyEditing(session);
    const graph = new GraphSession(keys);
    const dopeSheet = new DopeSheetSession(keys);
    const toggle = (editor: DockedEditor) => setDocked((open) => (open === editor ? null : editor));
    /**
     * Runs a transform that follows the pointer until a click, saying what it does over `region` meanwhile; resolves
     * to whether it was committed.
     */
    const follow = (region: Region, transform: { move(e: PointerEvent): void; key(e: KeyboardEvent): boolean; commit(): void; cancel(): void; readout(): string }) =>
      new Promise<boolean>((ended) => {
        const say = () => setTransforming({ region, text: transform.readout() });
        say();
        const end = (finish: () => void, committed: boolean) => () => {
          finish();
          setTransforming(null);
          ended(committed);
        };
        followPointerUntilClick(
          (m) => {
            transform.move(m);
            if (region === 'dock') say();
          },
          end(() => transform.commit(), true),
          end(() => transform.cancel(), false),
          (e) => {
            if (transform.key(e)) say();
          },
        );
      });
    return {
      session,
      viewport: null,
      files,
      playback: new Playback(session),
      showHelp: () => setPanel({ kind: 'help' }),
      showExport: () => setPanel({ kind: 'export-frames' }),
      showExportVideo: () => setPanel({ kind: 'export-video' }),
      showRenderSettings: () => setPanel({ kind: 'render-settings' }),
      graphEditorOpen: false,
      toggleGraphEditor: () => toggle('graph'),
      graph,
      dopeSheetOpen: false,
      toggleDopeSheet: () => toggle('dopesheet'),
      dopeSheet,
      transformKeys: (editor: KeyEditorArea, kind: KeyTransformKind) => {
        const canvas = document.querySelector<HTMLCanvasElement>(KEY_CANVASES[editor]);
        if (!canvas) return;
        const rect = canvas.getBoundingClientRect();
        const at = (e: { clientX: number; clientY: number }) => ({ x: e.clientX - rect.left, y: e.clientY - rect.top });
        const start = at({ clientX: pointer.current.x, clientY: pointer.current.y });
        const begun = (editor === 'graph' ? graph : dopeSheet).beginTransform(kind, start);
        if (!begun) return;
        const tool = new KeyTransformTool(begun, start);
        // Shift+D leaves Shift down for a moment: it means fine only once it has been let go and pressed again.
        let shiftFromStart = kind === 'duplicate';
        void follow('dock', {
          move: (m) => {
            if (!m.shiftKey) shiftFromStart = false;
            tool.move(at(m), m.shiftKey && !shiftFromStart);
          },
          key: (e) => tool.key(e),
          commit: () => tool.commit(),
          cancel: () => tool.cancel(),
          readout: () => tool.readout,
        });
      },
      showPopup: (title, actionIds, at = pointer.current) => setPanel({ kind: 'popup', popup: { title, actionIds, x: at.x, y: at.y } }),
      askNumber: (title, text, initial) => new Promise((answer) => setPanel({ kind: 'question', question: { title, question: text, initial, answer } })),
      transformObjects: (kind) => {
        const transform = viewportRef.current?.beginTransform(kind, pointer.current.x, pointer.current.y);
        if (!transform) return Promise.resolve(false);
        return follow('viewport', {
          move: (m) => transform.move(m.clientX, m.clientY),
          key: (e) => transform.key(e),
          commit: () => transform.commit(),
          cancel: () => transform.cancel(),
          readout: () => transform.describe(),
        });
      },
      renameActive: () => {
        // The name is typed in the outliner: show it.
        setMaximised(null);
        setRenaming(session.selection.active);
      },
      showPreferences: () => setPanel({ kind: 'preferences' }),
      maximised: false,
      toggleMaximised: () => {
        const region = regionAt(pointer.current.x, pointer.current.y);
        setMaximised((current) => (current ? null : region));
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
      if (found.offers.length > 0) setPanel({ kind: 'recovery', found });
      return found.offers.length > 0;
    });
    installAutomation(app, autosave, checked);
    return () => autosave.dispose();
  }, [app, session]);

  useEffect(() => {
    const onKey = (e: KeyboardEvent) => {
      const target = e.target as HTMLElement;
      // Keys typed into a field, an open dialog or a menu are theirs; a dialog just closed (not yet gone) keeps none.
      if (target.closest('input, select, textarea, dialog[open], [role="menu"]')) return;
      // Tab moves the focus between controls, as keyboards expect; it enters a path's edit mode from the viewport.
      if (e.key === 'Tab' && target.closest('button, a, [tabindex]') && !target.closest('.viewport-host')) return;
      // The area under the pointer owns the keys (whatever was open or closed since), or the one holding the focus.
      const under = document.elementFromPoint(pointer.current.x, pointer.current.y);
      const within = (selector: string) => under?.closest(selector) != null || target.closest(selector) !== null;
      const area: Area = app.graphEditorOpen && within('.graph-editor') ? 'graph' : app.dopeSheetOpen && within('.dope-sheet') ? 'dopesheet' : 'scene';
      const action = actionForKey(e, area, session.keymap);
      if (!action) return;
      // A shortcut of the editor's does not fall through to the browser (Ctrl+S to saving the page) while it is
      // disabled; but for Tab, which then moves the focus as it always does.
      const enabled = action.enabled?.(app) !== false;
      if (!enabled && e.key === 'Tab') return;
      e.preventDefault();
      if (!enabled) return;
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

  // Closes the panel that asks, not one opened since (a popup's entry that asks a question).
  const closePanel = useCallback((closing: Panel) => setPanel((open) => (open === closing ? null : open)), []);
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
        {transforming?.region === 'viewport' && (
          <output className="transform-status" aria-live="polite">
            {transforming.text}
          </output>
        )}
      </main>
      <Splitter label="Resize object panel" orientation="vertical" size={panelWidth} min={220} max={640} onResize={setPanelWidth} />
      <ObjectPanel app={app} renaming={renaming} onRename={setRenaming} />
      {docked && <Dock app={app} editor={docked} onShow={setDocked} transforming={transforming?.region === 'dock' ? transforming.text : null} />}
      <Timeline app={app} />
      {autosave && <AutosaveNotice autosave={autosave} />}
      <OpeningProgress files={app.files} />
      {panel && <OpenPanel app={app} panel={panel} autosave={autosave} close={() => closePanel(panel)} open={setPanel} />}
      <NoticeDialog notices={session.notices} />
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
