import { type ReactNode, Suspense, lazy } from 'react';
import type { Autosave, Recoverable } from '../autosave.js';
import type { UiContext } from '../UiContext.js';
import { ExportDialog } from './ExportDialog.js';
import { HelpOverlay } from './HelpOverlay.js';
import { NumberQuestion, type Question } from './NumberQuestion.js';
import { type Popup, PopupMenu } from './PopupMenu.js';
import { PreferencesDialog } from './PreferencesDialog.js';
import { RecoveryDialog } from './RecoveryDialog.js';
import { RenderSettingsDialog } from './RenderSettingsDialog.js';
import type { StillRangeSettings } from './StillRangeFields.js';

// The video encoder's library is loaded when the dialog first opens, not with the editor.
const ExportVideoDialog = lazy(async () => ({ default: (await import('./ExportVideoDialog.js')).ExportVideoDialog }));

/** The panels that open over the editor, one at a time: each dialog and popup menu, with what it opens on. */
export type Panel =
  | { readonly kind: 'help' }
  | { readonly kind: 'preferences' }
  | { readonly kind: 'render-settings' }
  | { readonly kind: 'export-frames'; readonly initial?: StillRangeSettings }
  | { readonly kind: 'export-video' }
  | { readonly kind: 'question'; readonly question: Question }
  | { readonly kind: 'popup'; readonly popup: Popup }
  | { readonly kind: 'recovery'; readonly found: Recoverable };

/** What a panel is drawn with: the editor, how to close it (or open another in its place), and the autosave. */
export interface PanelContext<P extends Panel = Panel> {
  readonly app: UiContext;
  readonly panel: P;
  readonly autosave: Autosave | null;
  /** Closes this panel; a panel opened since stays open. */
  close(): void;
  open(panel: Panel): void;
}

type PanelViews = { readonly [K in Panel['kind']]: (context: PanelContext<Extract<Panel, { kind: K }>>) => ReactNode };

/** How each panel is drawn: the registry the editor draws its open panel from. */
export const PANELS: PanelViews = {
  help: ({ app, close }) => <HelpOverlay keymap={app.session.keymap} onClose={close} />,
  preferences: ({ app, close }) => <PreferencesDialog session={app.session} onClose={close} />,
  'render-settings': ({ app, close }) => <RenderSettingsDialog app={app} onClose={close} />,
  'export-frames': ({ app, panel, close }) => <ExportDialog app={app} initial={panel.initial} onClose={close} />,
  'export-video': ({ app, close, open }) => (
    <Suspense fallback={null}>
      <ExportVideoDialog app={app} onClose={close} onExportFrames={(initial) => open({ kind: 'export-frames', initial })} />
    </Suspense>
  ),
  question: ({ panel, close }) => <NumberQuestion question={panel.question} onClose={close} />,
  popup: ({ app, panel, close }) => <PopupMenu app={app} popup={panel.popup} onClose={close} />,
  recovery: ({ app, panel, autosave, close }) => (
    <RecoveryDialog
      found={panel.found}
      onDecline={() => {
        autosave?.adopt(panel.found.offers.map((e) => e.tab ?? ''));
        close();
      }}
      onRestore={(entry) => {
        // The restored work lives on in this tab; the other offers stay theirs, offered again until declined.
        autosave?.adopt([entry.tab ?? '']);
        close();
        const restore = async () => {
          const opened = entry.file ? await app.files.openAutosaved(entry.file, entry.fileName) : app.files.openText(entry.text ?? '', entry.fileName);
          if (opened) app.session.history.markUnsaved();
        };
        void restore();
      }}
    />
  ),
};

/** Draws the open panel from the registry. */
export function OpenPanel(context: PanelContext): ReactNode {
  const view = PANELS[context.panel.kind] as (context: PanelContext) => ReactNode;
  return view(context);
}
