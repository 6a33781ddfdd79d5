/**
 * The editor engine: the editor's state and rules between the core and the views, with no DOM, three.js or React.
 * A tool drives the editor headless with it; the viewport and the UI subscribe to it and draw.
 */
export { EditorSession, type Tool, type ChannelState, type FrameRange } from './EditorSession.js';
export { EditDrag } from './EditDrag.js';
export { Selection } from './Selection.js';
export { MotionPaths, type MotionPath, type MotionPathRange, MAX_PATH_FRAMES } from './MotionPaths.js';
export { Playback, type FrameClock, ANIMATION_FRAME_CLOCK } from './Playback.js';
export { type ChannelEdit, type PropertyEdit, type KeyingPlan, planEdit, keyCommand } from './keying.js';
export { GraphSession, type CurveRef, type Hit, type GraphDrag, channelName, isEulerCurve } from './GraphSession.js';
export { shownProperties, propertyChannels } from './shownProperties.js';
export { GraphView } from './GraphView.js';
export { DopeSheetSession, type DopeSheetRow, type RowKind, type Diamond, type TimeDrag } from './DopeSheetSession.js';
export { KeyEditing, type KeyDrag, type ClipboardEntry, type PasteTarget } from './KeyEditing.js';
export { Notices, type Notice, type NoticeKind } from './Notices.js';
export { type KeyTransformKind, type TransformAmount, type TransformSpace, type BegunKeyTransform } from './keyTransforms.js';
export { KeyTransformTool } from './tools/KeyTransformTool.js';
export { GraphTool } from './tools/GraphTool.js';
export { DopeSheetTool, type DopeSheetLayout } from './tools/DopeSheetTool.js';
export { type PointerTool, type ToolPointer, type ToolState, type Box, type Point } from './tools/PointerTool.js';
export { DopeSheetView } from './DopeSheetView.js';
export { KeyColumns, SelectedColumns } from './KeyColumns.js';
export { type MovingParts, movingKeys } from './MovingParts.js';
export { type Keymap, KEYMAPS, isKeymap } from './keymap.js';
export { TransformInput, type TransformKind, type Axis } from './TransformInput.js';
export {
  ACTIONS,
  MENUS,
  CONTEXT_MENUS,
  type Action,
  type AppContext,
  type ViewControls,
  type FileActions,
  type KeyStroke,
  type ViewName,
  type Area,
  type KeyEditorArea,
  AREAS,
  areasOf,
  keyEditorOf,
  actionForKey,
  shortcutsOf,
  inMenu,
  matchesShortcut,
} from './actions.js';
