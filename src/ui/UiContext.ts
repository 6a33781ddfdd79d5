import type { AppContext } from '../editor/actions.js';
import type { Viewport } from '../viewport/Viewport.js';
import type { FileService } from './FileService.js';

/** What the browser editor's components work on: the actions' context with the real viewport and file service. */
export interface UiContext extends AppContext {
  viewport: Viewport | null;
  files: FileService;
}
