import { BakePathCommand } from '../core/commands/BakePathCommand.js';
import { PathFromMotionCommand } from '../core/commands/PathFromMotionCommand.js';
import { CompositeCommand } from '../core/commands/Command.js';
import { CreateObjectCommand, DeleteObjectsCommand, DuplicateObjectsCommand, SetObjectPropertiesCommand } from '../core/commands/ObjectCommands.js';
import { type ClearParentMode, type ParentMode } from '../core/commands/ParentCommands.js';
import { descendants } from '../core/hierarchy.js';
import { SceneError } from '../core/Scene.js';
import { CREATABLE_TYPES, OBJECT_TYPES, type ObjectType, kind } from '../core/kinds.js';
import { PATH_HANDLE_TYPES } from '../core/path/PathSpline.js';
import { PROPERTIES, type PropertyName } from '../core/properties.js';
import { sceneCameras } from '../core/RenderSettings.js';
import { rotationProperty } from '../core/rotationModes.js';
import type { SceneObject } from '../core/SceneObject.js';
import { EASINGS, type Easing, type Extrapolation, type HandleType, type Interpolation, type Vec3 } from '../core/types.js';
import type { DopeSheetSession } from './DopeSheetSession.js';
import { type GraphSession, isEulerCurve } from './GraphSession.js';
import type { EditorSession, Tool } from './EditorSession.js';
import type { Keymap } from './keymap.js';
import { sentence } from './Notices.js';
import type { KeyTransformKind } from './keyTransforms.js';
import type { Playback } from './Playback.js';
import { propertyChannels } from './shownProperties.js';
import type { TransformKind } from './TransformInput.js';

export type ViewName = 'perspective' | 'front' | 'side' | 'top';

/** What the actions ask of a 3D view; the viewport implements it. */
export interface ViewControls {
  /** The point the view orbits about: new objects are created there. */
  readonly focus: Vec3;
  /** The camera looked through, or null for the editor's own view. */
  readonly lookThrough: number | null;
  setLookThrough(cameraId: number | null): void;
  setView(view: ViewName): void;
  frameObjects(all: boolean): void;
}

/** What the actions ask of the files: the browser's file service implements it. */
export interface FileActions {
  newScene(): void;
  open(): Promise<void>;
  save(): Promise<void>;
  saveAs(): Promise<void>;
  /** Writes the scene as glTF 2.0 (.glb); the scene file and its saved state are not touched. */
  exportGltf(): Promise<void>;
}

/** A key press as the shortcuts read it (a DOM KeyboardEvent is one). */
export interface KeyStroke {
  readonly key: string;
  readonly code: string;
  readonly ctrlKey: boolean;
  readonly metaKey: boolean;
  readonly shiftKey: boolean;
  readonly altKey: boolean;
}

/** What actions work on. */
export interface AppContext {
  session: EditorSession;
  viewport: ViewControls | null;
  files: FileActions;
  playback: Playback;
  showHelp(): void;
  showExport(): void;
  showRenderSettings(): void;
  showExportVideo(): void;
  graphEditorOpen: boolean;
  toggleGraphEditor(): void;
  graph: GraphSession;
  /** The dope sheet, docked where the graph editor is: one of the two is open at a time. */
  dopeSheetOpen: boolean;
  toggleDopeSheet(): void;
  dopeSheet: DopeSheetSession;
  /** Starts an edit of a key editor's selected keys that follows the pointer until a click (G, S, R, E, Shift+D). */
  transformKeys(editor: KeyEditorArea, kind: KeyTransformKind): void;
  /** A menu of some actions at the pointer (or at `at`, client pixels), as Blender's T and V menus are. */
  showPopup(title: string, actionIds: readonly string[], at?: { x: number; y: number }): void;
  /** Asks for a number, with `initial` filled in; null when the question is dismissed. */
  askNumber(title: string, question: string, initial: number): Promise<number | null>;
  /**
   * Starts a move, rotation or scale of the selected objects that follows the pointer (Blender's G, R, S); resolves
   * when it ends, to whether it was committed (false when cancelled, or when none could start).
   */
  transformObjects(kind: TransformKind): Promise<boolean>;
  /** Lets the active object's name be typed (F2). */
  renameActive(): void;
  showPreferences(): void;
  /** Whether one area (the viewport or the dock) fills the window. */
  maximised: boolean;
  /** Maximises the area under the pointer, or restores the layout when one is maximised (Ctrl+Space). */
  toggleMaximised(): void;
}

/**
 * The areas of the window, each with its keys, as Blender's editors have theirs: the scene (the viewport, the
 * outliner and the object panel, the timeline), where the letters edit objects, and the two key editors of the
 * dock, where the same letters edit keys. The area under the pointer (or holding the focus) owns the keys.
 */
export type Area = 'scene' | 'graph' | 'dopesheet';

/** The key editors' areas. */
export type KeyEditorArea = Exclude<Area, 'scene'>;

export const AREAS: readonly Area[] = ['scene', 'graph', 'dopesheet'];
const EVERYWHERE = AREAS;
const SCENE: readonly Area[] = ['scene'];

/**
 * One user action: its name, menu, shortcuts and what it does. Menus, the tool bar, the keyboard and the help overlay
 * are all generated from ACTIONS, so they never disagree.
 */
export interface Action {
  id: string;
  label: string;
  menu: (typeof MENUS)[number];
  /**
   * Where the shortcuts answer; by default where the menu's actions do (MENU_AREAS). An action of one key editor
   * alone is listed in the menus while that editor is the one in the dock.
   */
  areas?: readonly Area[];
  /** "Ctrl+Shift+Z", "Shift+D", "Space", "?"; Ctrl also matches Cmd. The first is the one shown. */
  shortcuts?: string[];
  /** The shortcuts of a keymap where they differ from `shortcuts` (an empty list: none there). */
  keymaps?: Partial<Record<Keymap, string[]>>;
  /** Shown in the tool bar, with this short text. */
  toolbar?: string;
  run(app: AppContext): void;
  enabled?(app: AppContext): boolean;
  /** For toggles: whether it is on. */
  checked?(app: AppContext): boolean;
  /** Starts a new group in its menu: a line is drawn above it. */
  separator?: boolean;
  /** In a popup menu, the heading of the group this action starts (Blender's T menu has three). */
  group?: string;
}

export const MENUS = ['File', 'Edit', 'Create', 'View', 'Keys', 'Channel', 'Playback', 'Render', 'Help'] as const;

/**
 * Where a menu's actions answer unless they say otherwise: files, playback, rendering and help everywhere; editing,
 * creating and viewing the scene in the scene's areas. The key editors' menus name their editor on each action.
 */
const MENU_AREAS: Readonly<Record<(typeof MENUS)[number], readonly Area[]>> = {
  File: EVERYWHERE,
  Edit: SCENE,
  Create: SCENE,
  View: SCENE,
  Keys: SCENE,
  Channel: SCENE,
  Playback: EVERYWHERE,
  Render: EVERYWHERE,
  Help: EVERYWHERE,
};

/** The areas where an action's shortcuts answer. */
export function areasOf(action: Action): readonly Area[] {
  return action.areas ?? MENU_AREAS[action.menu];
}

/** The key editor an action belongs to alone, or null for the scene's and everywhere's: the help lists them apart. */
export function keyEditorOf(action: Action): KeyEditorArea | null {
  const areas = areasOf(action);
  return areas.length === 1 && areas[0] !== 'scene' ? areas[0]! : null;
}

const hasSelection = (app: AppContext) => app.session.selection.all.length > 0;
const graphOpen = (app: AppContext) => app.graphEditorOpen;
const hasSelectedKeys = (app: AppContext) => app.graphEditorOpen && app.graph.selectedKeys().length > 0;

const dopeSheetOpen = (app: AppContext) => app.dopeSheetOpen;
const hasDopeSheetKeys = (app: AppContext) => app.dopeSheetOpen && app.dopeSheet.hasSelectedKeys();

/** A Keys menu action of the dope sheet: enabled while it is open (and, by default, has selected keys). */
function dopeSheet(id: string, label: string, run: (dopeSheet: DopeSheetSession, app: AppContext) => void, extra: Partial<Action> = {}): Action {
  return { id: `dopesheet-${id}`, label, menu: 'Keys', areas: ['dopesheet'], enabled: hasDopeSheetKeys, run: (app) => run(app.dopeSheet, app), ...extra };
}

/** Asks how many frames to insert at the current frame, and inserts them. */
async function insertTime(app: AppContext): Promise<void> {
  const frames = await app.askNumber('Insert time', `Frames to insert at frame ${app.session.frame} (negative: remove)`, 10);
  if (frames !== null) app.dopeSheet.insertTime(frames);
}

/** A Keys menu action: works on the graph editor, enabled while it is open (and, by default, has selected keys). */
function keys(id: string, label: string, run: (graph: GraphSession, app: AppContext) => void, extra: Partial<Action> = {}): Action {
  return { id: `keys-${id}`, label, menu: 'Keys', areas: ['graph'], enabled: hasSelectedKeys, run: (app) => run(app.graph, app), ...extra };
}

const titleCase = (name: string) => name[0] + name.slice(1).toLowerCase().replace(/_(\w)/g, (_, c: string) => ` ${c}`);

/** Blender's T menu: its three groups, each headed, in Blender's order. */
const INTERPOLATION_GROUPS: readonly [string, readonly Interpolation[]][] = [
  ['Interpolation', ['CONSTANT', 'LINEAR', 'BEZIER']],
  ['Easing (by strength)', ['SINE', 'QUAD', 'CUBIC', 'QUART', 'QUINT', 'EXPO', 'CIRC']],
  ['Dynamic effects', ['BACK', 'BOUNCE', 'ELASTIC']],
];
const INTERPOLATION_ACTIONS = INTERPOLATION_GROUPS.flatMap(([group, interpolations]) =>
  interpolations.map((i, n) =>
    keys(`interpolation-${i.toLowerCase()}`, `Interpolation: ${titleCase(i)}`, (g) => g.setInterpolation(i), n === 0 ? { group, separator: true } : {}),
  ),
);
const EASING_ACTIONS = EASINGS.map((e: Easing) =>
  keys(`easing-${e.toLowerCase().replace(/_/g, '-')}`, `Easing: ${e === 'AUTO' ? 'Automatic' : titleCase(e)}`, (g) => g.setEasing({ easing: e })),
);
const HANDLE_ACTIONS = (
  [
    ['FREE', 'Free'],
    ['ALIGNED', 'Aligned'],
    ['VECTOR', 'Vector'],
    ['AUTO', 'Auto'],
    ['AUTO_CLAMPED', 'Auto Clamped'],
  ] as const
).map(([h, label]: readonly [HandleType, string]) => keys(`handle-${h.toLowerCase().replace('_', '-')}`, `Handle: ${label}`, (g) => g.setHandleType(h)));
/** The handle types of a path's points in its edit mode (Blender's V there), from the Edit menu or V's popup. */
const PATH_HANDLE_ACTIONS: Action[] = PATH_HANDLE_TYPES.map((h) => ({
  id: `path-handle-${h.toLowerCase()}`,
  label: `Path Handle: ${h[0]}${h.slice(1).toLowerCase()}`,
  menu: 'Edit',
  run: ({ session }) => session.pathEditing.setHandleType(h),
  enabled: ({ session }) => session.pathEditing.selected.length > 0,
}));
const EXTRAPOLATION_ACTIONS = (['CONSTANT', 'LINEAR'] as const).map((e: Extrapolation) =>
  keys(`extrapolation-${e.toLowerCase()}`, `Extrapolation: ${e[0]}${e.slice(1).toLowerCase()}`, (g) => g.setExtrapolation(e), {
    enabled: (app) => app.graphEditorOpen && app.graph.curves().length > 0,
  }),
);

/** The kind a new object of an aiming kind (a camera) looks at: it is created along with it. */
const TARGET_TYPE = OBJECT_TYPES.find((t) => kind(t).canBeTarget)!;

/** The Create menu's entry of a kind; a line parts its kinds by role (shapes, camera, locator, lights). */
function create(type: ObjectType, index: number): Action {
  const { label, aims, role } = kind(type);
  return {
    id: `create-${type.toLowerCase()}`,
    label: aims ? `${label} (with ${kind(TARGET_TYPE).label.toLowerCase()})` : label,
    menu: 'Create',
    separator: index > 0 && kind(CREATABLE_TYPES[index - 1]!).role !== role,
    run: ({ session, viewport }) => {
      const at = viewport?.focus;
      const translation = at ? { x: round(at.x), y: kind(type).floor ? 0 : round(at.y), z: round(at.z) } : undefined;
      if (aims) {
        const target = new CreateObjectCommand(session.scene, TARGET_TYPE, { translation });
        const aimer = new CreateObjectCommand(session.scene, type, {
          target: target.objectId,
          translation: translation && { x: translation.x, y: translation.y + 2, z: translation.z + 8 },
        });
        session.execute(new CompositeCommand(`Create ${label.toLowerCase()}`, [target, aimer]));
        session.select([aimer.objectId]);
        return;
      }
      const command = new CreateObjectCommand(session.scene, type, { translation });
      session.execute(command);
      session.select([command.objectId]);
    },
  };
}

function tool(id: Tool, label: string, key: string, short: string): Action {
  return {
    id: `tool-${id}`,
    label,
    menu: 'Edit',
    shortcuts: [key],
    // Blender's Q, W, E, R and D mean other things (R rotates at once); its tools are in the tool bar.
    keymaps: { blender: [] },
    toolbar: short,
    run: ({ session }) => session.setTool(id),
    checked: ({ session }) => session.tool === id,
    separator: id === 'select',
  };
}

function round(x: number): number {
  return Math.round(x * 1000) / 1000;
}

/**
 * Keys properties of the selected objects at the current frame (Blender's I menu): of each object, those of the
 * properties `properties` names for it that its kind has. Enabled while a selected object has one of them.
 */
function insertKey(id: string, label: string, properties: (object: SceneObject) => readonly PropertyName[], extra: Partial<Action> = {}): Action {
  const channels = (o: SceneObject) => properties(o).flatMap((name) => propertyChannels(o, PROPERTIES[name]));
  return {
    id,
    label: `Insert Key: ${label}`,
    menu: 'Edit',
    run: ({ session }) => {
      for (const o of session.selectedObjects()) {
        const own = channels(o);
        if (own.length > 0) session.keyChannels(o.id, own);
      }
    },
    enabled: ({ session }) => session.selectedObjects().some((o) => channels(o).length > 0),
    ...extra,
  };
}

/** Rotation keys the channels of the object's rotation mode: its Euler angles or its quaternion. */
const ROTATION = (o: SceneObject): PropertyName[] => [rotationProperty(o.rotationMode)];
const LOC_ROT_SCALE = (o: SceneObject): PropertyName[] => ['translation', rotationProperty(o.rotationMode), 'scale'];

/** The properties beyond the transform that the I menu keys, as Blender keys the property under the pointer. */
const PROPERTY_KEYING: readonly PropertyName[] = ['color', 'lens', 'intensity'];
const PROPERTY_KEY_ACTIONS = PROPERTY_KEYING.map((name) => insertKey(`insert-key-${name}`, PROPERTIES[name].label, () => [name]));

/** A move, rotation or scale of the selected objects that follows the pointer: Blender's G, R and S. */
function transform(kind: TransformKind, label: string, key: string): Action {
  return {
    id: `transform-${kind}`,
    label,
    menu: 'Edit',
    keymaps: { blender: [key] },
    run: (app) => void app.transformObjects(kind),
    enabled: hasSelection,
  };
}

/** Duplicates the selected objects and selects the copies; whether it did (a refusal is said). */
function duplicate(app: AppContext): boolean {
  let done = false;
  tryEdit(app, 'Not duplicated', () => {
    const { session } = app;
    const command = new DuplicateObjectsCommand(session.scene, session.selection.all);
    session.execute(command);
    session.select(command.objectIds);
    done = true;
  });
  return done;
}

/** Runs an edit; a refusal (a loop of parents, no ids left) is said on the notices and changes nothing. */
export function tryEdit(app: AppContext, title: string, edit: () => void): void {
  try {
    edit();
  } catch (error) {
    if (!(error instanceof SceneError)) throw error;
    app.session.notices.sayError(title, sentence(error.message));
  }
}

/**
 * How far a baked place may stray from the path between frames, and a path from motion from the motion: a
 * thousandth of a scene unit, unseen at any zoom a shot uses.
 */
const BAKE_TOLERANCE = 1e-3;

const canParent = (app: AppContext) => app.session.selection.all.length >= 2;
const hasParented = (app: AppContext) => app.session.selectedObjects().some((o) => o.parent !== null);

/** Ctrl+P's entries: the selected objects become children of the active one, as Blender's Set Parent To. */
function parentTo(mode: ParentMode, label: string, extra: Partial<Action> = {}): Action {
  return {
    id: `parent-${mode}`,
    label: `Parent: ${label}`,
    menu: 'Edit',
    run: (app) => {
      const { session } = app;
      tryEdit(app, 'Not parented', () => session.parent(session.selection.all, session.selection.active!, mode));
    },
    enabled: canParent,
    ...extra,
  };
}

/** Alt+P's entries. */
function clearParent(mode: ClearParentMode, label: string, extra: Partial<Action> = {}): Action {
  return {
    id: `clear-parent${mode === 'clear' ? '' : `-${mode}`}`,
    label,
    menu: 'Edit',
    run: (app) => tryEdit(app, 'Parent not cleared', () => app.session.clearParent(app.session.selection.all, mode)),
    enabled: hasParented,
    ...extra,
  };
}

/** Selects objects related to the selected ones (Blender's Select Grouped), the active one staying active. */
function selectRelated(id: string, label: string, related: (app: AppContext) => number[]): Action {
  return {
    id,
    label,
    menu: 'Edit',
    run: (app) => {
      const found = related(app);
      const { session } = app;
      const active = session.selection.active;
      session.select([...session.selection.all.filter((i) => i !== active), ...found.filter((i) => i !== active), ...(active === null ? [] : [active])]);
    },
    enabled: hasSelection,
  };
}

/** Shows or hides objects as one undo step. */
function setVisible(session: EditorSession, ids: readonly number[], visible: boolean): void {
  const commands = ids.map((id) => new SetObjectPropertiesCommand(id, { visible }, visible ? 'Unhide' : 'Hide'));
  session.execute(new CompositeCommand(visible ? 'Unhide' : 'Hide', commands));
}

/** All keys of the selected objects (or of all objects), sorted and unique. */
function keyFrames(app: AppContext): number[] {
  const objects = app.session.selectedObjects();
  const source = objects.length > 0 ? objects : app.session.scene.objects;
  const frames = new Set<number>();
  for (const o of source) for (const c of o.channels) for (let i = 0; i < c.keyCount; i++) frames.add(c.frame(i));
  return [...frames].sort((a, b) => a - b);
}

/** Blender's I menu, with the properties beyond the transform after it; it lists those the selection has. */
const INSERT_KEY_MENU = ['insert-key-location', 'insert-key-rotation', 'insert-key-scale', 'key-selected', ...PROPERTY_KEY_ACTIONS.map((a) => a.id)];

/** The menus the right button opens, by what is under the pointer; their entries are actions of the list. */
export const CONTEXT_MENUS = {
  /** On an object, in the viewport or the outliner (it is selected first). */
  object: ['insert-key-menu', 'delete', 'duplicate', 'rename', 'hide-selected', 'unhide-all', 'frame-selected'],
  /** On empty space in the viewport: what the Create menu adds, as Blender's Shift+A. */
  empty: CREATABLE_TYPES.map((type) => `create-${type.toLowerCase()}`),
  /** On keys in the graph editor. */
  keys: ['keys-interpolation', 'keys-handle', 'keys-delete', 'keys-copy', 'keys-paste'],
} satisfies Record<string, readonly string[]>;

export const ACTIONS: Action[] = [
  { id: 'new', label: 'New', menu: 'File', run: ({ files }) => files.newScene() },
  { id: 'open', label: 'Open…', menu: 'File', shortcuts: ['Ctrl+O'], run: ({ files }) => void files.open() },
  { id: 'save', label: 'Save', menu: 'File', shortcuts: ['Ctrl+S'], run: ({ files }) => void files.save() },
  { id: 'save-as', label: 'Save As…', menu: 'File', shortcuts: ['Ctrl+Shift+S'], run: ({ files }) => void files.saveAs() },
  { id: 'export-gltf', label: 'Export glTF Binary (.glb)…', menu: 'File', run: ({ files }) => void files.exportGltf() },

  {
    id: 'undo',
    areas: EVERYWHERE,
    label: 'Undo',
    menu: 'Edit',
    shortcuts: ['Ctrl+Z'],
    run: ({ session }) => session.history.undo(),
    enabled: ({ session }) => session.history.canUndo,
  },
  {
    id: 'redo',
    areas: EVERYWHERE,
    label: 'Redo',
    menu: 'Edit',
    shortcuts: ['Ctrl+Shift+Z', 'Ctrl+Y'],
    run: ({ session }) => session.history.redo(),
    enabled: ({ session }) => session.history.canRedo,
  },
  {
    id: 'delete',
    separator: true,
    label: 'Delete',
    menu: 'Edit',
    shortcuts: ['Delete', 'Backspace'],
    keymaps: { blender: [] },
    // In a path's edit mode, the selected points.
    run: ({ session }) => (session.pathEditing.path !== null ? session.pathEditing.deleteSelected() : session.execute(new DeleteObjectsCommand(session.selection.all, session.pose()))),
    enabled: hasSelection,
  },
  {
    id: 'delete-confirm',
    label: 'Delete…',
    menu: 'Edit',
    keymaps: { blender: ['X', 'Delete'] },
    run: (app) => (app.session.pathEditing.path !== null ? app.session.pathEditing.deleteSelected() : app.showPopup('Delete the selected objects?', ['delete'])),
    enabled: hasSelection,
  },
  {
    id: 'edit-path',
    label: 'Edit Path Points',
    menu: 'Edit',
    shortcuts: ['Tab'],
    run: ({ session }) => session.pathEditing.toggle(),
    enabled: ({ session }) => session.pathEditing.path !== null || session.selectedObjects().at(-1)?.spline != null,
    checked: ({ session }) => session.pathEditing.path !== null,
  },
  {
    id: 'path-handle',
    label: 'Path Handle Type…',
    menu: 'Edit',
    shortcuts: ['V'],
    run: (app) => app.showPopup('Handle type', PATH_HANDLE_ACTIONS.map((a) => a.id)),
    enabled: ({ session }) => session.pathEditing.selected.length > 0,
  },
  ...PATH_HANDLE_ACTIONS,
  {
    id: 'duplicate',
    label: 'Duplicate',
    menu: 'Edit',
    shortcuts: ['Shift+D', 'Ctrl+D'],
    // Blender's Shift+D duplicates and moves (below); a duplicate in place is on the menu there.
    keymaps: { blender: [] },
    run: (app) => duplicate(app),
    enabled: hasSelection,
  },
  {
    id: 'duplicate-move',
    label: 'Duplicate and Move',
    menu: 'Edit',
    keymaps: { blender: ['Shift+D'] },
    // As Blender's duplicate-move: the copies follow the pointer until a click puts them down, one undo step with
    // the duplicate; a cancel leaves them where the originals are.
    run: async (app) => {
      if (!duplicate(app)) return;
      const depth = app.session.history.savePoint().depth;
      if ((await app.transformObjects('move')) && app.session.history.savePoint().depth === depth + 1) app.session.history.join(2, 'Duplicate and move');
    },
    enabled: hasSelection,
  },
  {
    id: 'select-all',
    label: 'Select All',
    menu: 'Edit',
    shortcuts: ['Ctrl+A'],
    keymaps: { blender: ['A'] },
    run: ({ session }) => session.select(session.scene.objects.map((o) => o.id)),
  },
  {
    id: 'rename',
    label: 'Rename…',
    menu: 'Edit',
    shortcuts: ['F2'],
    run: (app) => app.renameActive(),
    enabled: ({ session }) => session.selection.active !== null,
  },
  {
    id: 'hide-selected',
    label: 'Hide Selected',
    menu: 'Edit',
    keymaps: { blender: ['H'] },
    run: ({ session }) => {
      setVisible(session, session.selection.all, false);
      session.select([]);
    },
    enabled: hasSelection,
  },
  {
    id: 'unhide-all',
    label: 'Unhide All',
    menu: 'Edit',
    keymaps: { blender: ['Alt+H'] },
    run: ({ session }) => {
      const hidden = session.scene.objects.filter((o) => !o.visible).map((o) => o.id);
      setVisible(session, hidden, true);
      session.select(hidden);
    },
    enabled: ({ session }) => session.scene.objects.some((o) => !o.visible),
  },
  transform('move', 'Move with Mouse', 'G'),
  transform('rotate', 'Rotate with Mouse', 'R'),
  transform('scale', 'Scale with Mouse', 'S'),
  tool('select', 'Select', 'Q', 'Select'),
  tool('translate', 'Move', 'W', 'Move'),
  tool('rotate', 'Rotate', 'E', 'Rotate'),
  tool('scale', 'Scale', 'R', 'Scale'),
  tool('pivot', 'Move Pivot', 'D', 'Pivot'),
  {
    id: 'orientation-local',
    label: 'Local Axes (Transform Orientation)',
    menu: 'Edit',
    toolbar: 'Local',
    run: ({ session }) => session.setOrientation(session.orientation === 'local' ? 'global' : 'local'),
    checked: ({ session }) => session.orientation === 'local',
  },
  {
    id: 'insert-key-menu',
    separator: true,
    label: 'Insert Keyframe…',
    menu: 'Edit',
    keymaps: { blender: ['I'] },
    run: (app) => app.showPopup('Insert Keyframe', INSERT_KEY_MENU.filter((id) => ACTIONS.find((a) => a.id === id)!.enabled!(app))),
    enabled: hasSelection,
  },
  insertKey('insert-key-location', 'Location', () => ['translation']),
  insertKey('insert-key-rotation', 'Rotation', ROTATION),
  insertKey('insert-key-scale', 'Scale', () => ['scale']),
  insertKey('key-selected', 'LocRotScale', LOC_ROT_SCALE, { shortcuts: ['K'] }),
  ...PROPERTY_KEY_ACTIONS,
  {
    id: 'delete-keys-at-frame',
    label: 'Delete Keys at Current Frame',
    menu: 'Edit',
    keymaps: { blender: ['Alt+I'] },
    run: ({ session }) => {
      for (const o of session.selectedObjects()) session.unkeyChannels(o.id, o.slots.map((slot) => slot.index));
    },
    enabled: hasSelection,
  },
  {
    id: 'auto-key',
    areas: EVERYWHERE,
    label: 'Auto Key',
    menu: 'Edit',
    shortcuts: ['Shift+K'],
    toolbar: '● Auto key',
    run: ({ session }) => session.setAutoKey(!session.autoKey),
    checked: ({ session }) => session.autoKey,
  },
  {
    id: 'parent-menu',
    separator: true,
    label: 'Parent…',
    menu: 'Edit',
    shortcuts: ['Ctrl+P'],
    run: (app) => app.showPopup('Set Parent To', ['parent-keep-transform', 'parent-without-inverse']),
    enabled: canParent,
  },
  parentTo('keep-transform', 'Object (Keep Transform)', { keymaps: { maya: ['P'] } }),
  parentTo('without-inverse', 'Object (Without Inverse)'),
  {
    id: 'clear-parent-menu',
    label: 'Clear Parent…',
    menu: 'Edit',
    shortcuts: ['Alt+P'],
    run: (app) => app.showPopup('Clear Parent', ['clear-parent', 'clear-parent-keep-transform', 'clear-parent-clear-inverse']),
    enabled: hasParented,
  },
  clearParent('clear', 'Clear Parent'),
  clearParent('keep-transform', 'Clear and Keep Transformation', { keymaps: { maya: ['Shift+P'] } }),
  clearParent('clear-inverse', 'Clear Parent Inverse'),
  {
    id: 'select-grouped',
    label: 'Select Grouped…',
    menu: 'Edit',
    keymaps: { blender: ['Shift+G'] },
    run: (app) => app.showPopup('Select Grouped', ['select-children', 'select-immediate-children', 'select-parent']),
    enabled: hasSelection,
  },
  selectRelated('select-children', 'Select Children', ({ session }) => descendants(session.scene.objects, session.selection.all)),
  selectRelated('select-immediate-children', 'Select Immediate Children', ({ session }) =>
    session.scene.objects.filter((o) => o.parent !== null && session.selection.has(o.parent)).map((o) => o.id),
  ),
  selectRelated('select-parent', 'Select Parent', ({ session }) =>
    session.selectedObjects().flatMap((o) => (o.parent === null ? [] : [o.parent])),
  ),
  {
    id: 'bake-path',
    separator: true,
    label: 'Bake Path to Keys',
    menu: 'Edit',
    run: (app) => {
      const { session } = app;
      const followers = session.selectedObjects().filter((o) => o.follow !== null).map((o) => o.id);
      const { frameStart: start, frameEnd: end } = session.scene.time;
      tryEdit(app, 'Not baked', () => session.execute(new BakePathCommand(followers, { start, end, tolerance: BAKE_TOLERANCE })));
    },
    enabled: (app) => app.session.selectedObjects().some((o) => o.follow !== null),
  },
  {
    id: 'path-from-motion',
    label: 'Path from Motion',
    menu: 'Edit',
    run: (app) => {
      const { session } = app;
      const id = session.selection.active;
      if (id === null) return;
      tryEdit(app, 'No path made', () => {
        const command = new PathFromMotionCommand(session.scene, id, BAKE_TOLERANCE);
        session.execute(command);
      });
    },
    enabled: (app) => {
      const object = app.session.selection.active === null ? undefined : app.session.scene.object(app.session.selection.active);
      return object !== undefined && object.follow === null && propertyChannels(object, PROPERTIES.translation).some((c) => object.channels[c]!.keyCount > 0);
    },
  },
  { id: 'preferences', separator: true, label: 'Preferences…', menu: 'Edit', areas: EVERYWHERE, run: (app) => app.showPreferences() },

  ...CREATABLE_TYPES.map((type, i) => create(type, i)),
  {
    id: 'add-menu',
    separator: true,
    label: 'Add Menu at the Pointer…',
    menu: 'Create',
    keymaps: { blender: ['Shift+A'] },
    run: (app) => app.showPopup('Add', CONTEXT_MENUS.empty),
  },

  {
    id: 'graph-editor',
    areas: EVERYWHERE,
    label: 'Graph Editor',
    menu: 'View',
    shortcuts: ['G'],
    keymaps: { blender: ['Shift+F6'] },
    toolbar: 'Graph',
    run: (app) => app.toggleGraphEditor(),
    checked: (app) => app.graphEditorOpen,
  },
  {
    id: 'dope-sheet',
    areas: EVERYWHERE,
    label: 'Dope Sheet',
    menu: 'View',
    shortcuts: ['Shift+G'],
    keymaps: { blender: ['Shift+F12'] },
    toolbar: 'Dope sheet',
    run: (app) => app.toggleDopeSheet(),
    checked: (app) => app.dopeSheetOpen,
  },
  {
    id: 'motion-paths',
    separator: true,
    label: 'Motion Paths',
    menu: 'View',
    run: ({ session }) => session.motionPaths.setShown(!session.motionPaths.shown),
    checked: ({ session }) => session.motionPaths.shown,
  },
  {
    id: 'motion-paths-scene-range',
    label: 'Motion Paths Over the Scene Range',
    menu: 'View',
    run: ({ session }) => {
      const paths = session.motionPaths;
      paths.setRange(paths.range.kind === 'scene' ? { kind: 'around', before: 24, after: 24 } : { kind: 'scene' });
    },
    checked: ({ session }) => session.motionPaths.range.kind === 'scene',
  },
  {
    id: 'motion-path-pin',
    label: 'Keep Motion Path of Selected',
    menu: 'View',
    enabled: hasSelection,
    run: ({ session }) => session.motionPaths.togglePinned(session.selection.all),
    checked: ({ session }) => session.selection.all.length > 0 && session.selection.all.every((id) => session.motionPaths.isPinned(id)),
  },
  { id: 'frame-selected', separator: true, label: 'Frame Selected', menu: 'View', shortcuts: ['F'], run: ({ viewport }) => viewport?.frameObjects(false) },
  {
    id: 'frame-all',
    label: 'Frame All',
    menu: 'View',
    shortcuts: ['A', 'Home'],
    keymaps: { blender: ['Home'] },
    run: ({ viewport }) => viewport?.frameObjects(true),
  },
  { id: 'view-perspective', separator: true, label: 'Perspective', menu: 'View', shortcuts: ['5'], run: ({ viewport }) => viewport?.setView('perspective') },
  { id: 'view-front', label: 'Front', menu: 'View', shortcuts: ['1'], run: ({ viewport }) => viewport?.setView('front') },
  { id: 'view-side', label: 'Right', menu: 'View', shortcuts: ['3'], run: ({ viewport }) => viewport?.setView('side') },
  { id: 'view-top', label: 'Top', menu: 'View', shortcuts: ['7'], run: ({ viewport }) => viewport?.setView('top') },
  {
    id: 'look-through',
    separator: true,
    label: 'Look Through Camera',
    menu: 'View',
    shortcuts: ['0'],
    run: ({ session, viewport }) => {
      if (!viewport) return;
      if (viewport.lookThrough !== null) {
        viewport.setLookThrough(null);
      } else {
        const cameras = sceneCameras(session.scene);
        const camera = session.selectedObjects().find((o) => cameras.includes(o)) ?? cameras[0];
        if (camera) viewport.setLookThrough(camera.id);
      }
      session.changed();
    },
    checked: ({ viewport }) => viewport?.lookThrough != null,
    enabled: ({ session }) => sceneCameras(session.scene).length > 0,
  },
  {
    id: 'maximise',
    areas: EVERYWHERE,
    separator: true,
    label: 'Maximise Area Under the Pointer',
    menu: 'View',
    shortcuts: ['Ctrl+Space'],
    run: (app) => app.toggleMaximised(),
    checked: (app) => app.maximised,
  },

  keys('frame-all', 'Frame All Curves', (g) => g.frameAll(), { shortcuts: ['Home', 'A'], keymaps: { blender: ['Home'] }, enabled: graphOpen }),
  keys('frame-selected', 'Frame Selected Keys', (g) => g.frameSelected(), { shortcuts: ['F'], enabled: graphOpen }),
  keys('normalise', 'Normalised View', (g) => g.set('normalised', !g.normalised), {
    shortcuts: ['N'],
    enabled: graphOpen,
    checked: (app) => app.graph.normalised,
  }),
  keys('speed', 'Speed View', (g) => g.set('speed', !g.speed), { enabled: graphOpen, checked: (app) => app.graph.speed }),
  keys('select-all', 'Select All Keys', (g) => g.selectAll(), { shortcuts: ['Ctrl+A'], keymaps: { blender: ['A', 'Ctrl+A'] }, enabled: graphOpen }),
  keys('move', 'Move Keys', (_, app) => app.transformKeys('graph', 'move'), { shortcuts: ['G'], separator: true }),
  keys('scale', 'Scale Keys', (_, app) => app.transformKeys('graph', 'scale'), { shortcuts: ['S'] }),
  keys('rotate', 'Rotate Keys', (_, app) => app.transformKeys('graph', 'rotate'), { shortcuts: ['R'] }),
  keys('extend', 'Extend (Keys on the Pointer’s Side)', (_, app) => app.transformKeys('graph', 'extend'), { shortcuts: ['E'] }),
  keys('duplicate', 'Duplicate Keys', (_, app) => app.transformKeys('graph', 'duplicate'), { shortcuts: ['Shift+D'] }),
  keys('delete', 'Delete Keys', (g) => g.deleteSelected(), { shortcuts: ['Delete', 'Backspace', 'X'], separator: true }),
  keys('copy', 'Copy Keys', (g) => g.copy(), { shortcuts: ['Ctrl+C'] }),
  keys('paste', 'Paste Keys at Current Frame', (g) => g.paste(), { shortcuts: ['Ctrl+V'], enabled: (app) => app.graphEditorOpen && app.graph.canPaste }),
  keys('interpolation', 'Interpolation…', (_, app) => app.showPopup('Interpolation', INTERPOLATION_ACTIONS.map((a) => a.id)), { shortcuts: ['T'], separator: true }),
  ...INTERPOLATION_ACTIONS,
  keys('easing', 'Easing Mode…', (_, app) => app.showPopup('Easing mode', EASING_ACTIONS.map((a) => a.id)), { shortcuts: ['Ctrl+E'] }),
  ...EASING_ACTIONS,
  keys('handle', 'Handle Type…', (_, app) => app.showPopup('Handle type', HANDLE_ACTIONS.map((a) => a.id)), { shortcuts: ['V'] }),
  ...HANDLE_ACTIONS,
  keys('flatten', 'Flatten Tangents', (g) => g.flatten(), { separator: true }),
  keys('snap', 'Snap Keys to Frames', (g) => g.snapSelected(), { shortcuts: ['Shift+S'] }),
  keys('constant-speed', 'Constant Speed (Rove Across Time)', (g) => g.constantSpeed()),
  keys('euler-filter', 'Euler Filter', (g) => g.eulerFilter(), {
    enabled: (app) => app.graphEditorOpen && app.graph.curves().some(isEulerCurve),
  }),
  keys('extrapolation', 'Extrapolation…', (_, app) => app.showPopup('Extrapolation', EXTRAPOLATION_ACTIONS.map((a) => a.id)), {
    shortcuts: ['Shift+E'],
    enabled: EXTRAPOLATION_ACTIONS[0]!.enabled!,
    separator: true,
  }),
  ...EXTRAPOLATION_ACTIONS,
  {
    id: 'channel-cycles',
    label: 'Cycles (Make Cyclic)',
    menu: 'Channel',
    areas: ['graph'],
    shortcuts: ['Shift+C'],
    run: ({ graph }) => graph.toggleCycles(),
    enabled: (app) => app.graphEditorOpen && app.graph.curves().length > 0,
    checked: (app) => app.graphEditorOpen && app.graph.curves().length > 0 && app.graph.curves().every((c) => c.object.channels[c.channel]!.cycles !== null),
  },

  dopeSheet('select-all', 'Select All Keys', (d) => d.selectAll(), { shortcuts: ['Ctrl+A'], keymaps: { blender: ['A', 'Ctrl+A'] }, enabled: dopeSheetOpen }),
  dopeSheet('select-before', 'Select Keys Before the Current Frame', (d) => d.selectSide('before'), { shortcuts: ['['], enabled: dopeSheetOpen }),
  dopeSheet('select-after', 'Select Keys After the Current Frame', (d) => d.selectSide('after'), { shortcuts: [']'], enabled: dopeSheetOpen }),
  dopeSheet('frame-all', 'Frame All Keys', (d) => d.frameAll(), { shortcuts: ['Home', 'A'], keymaps: { blender: ['Home'] }, enabled: dopeSheetOpen }),
  dopeSheet('move', 'Move Keys', (_, app) => app.transformKeys('dopesheet', 'move'), { shortcuts: ['G'], separator: true }),
  dopeSheet('scale', 'Scale Keys in Time', (_, app) => app.transformKeys('dopesheet', 'scale'), { shortcuts: ['S'] }),
  dopeSheet('extend', 'Extend (Keys on the Pointer’s Side)', (_, app) => app.transformKeys('dopesheet', 'extend'), { shortcuts: ['E'] }),
  dopeSheet('duplicate', 'Duplicate Keys', (_, app) => app.transformKeys('dopesheet', 'duplicate'), { shortcuts: ['Shift+D'] }),
  dopeSheet('delete', 'Delete Keys', (d) => d.deleteSelected(), { shortcuts: ['X', 'Delete', 'Backspace'] }),
  dopeSheet('copy', 'Copy Keys', (d) => d.copy(), { shortcuts: ['Ctrl+C'], separator: true }),
  dopeSheet('paste', 'Paste Keys onto Selected Objects', (d) => d.paste(), {
    shortcuts: ['Ctrl+V'],
    enabled: (app) => app.dopeSheetOpen && app.dopeSheet.canPaste,
  }),
  dopeSheet('insert-time', 'Insert Time…', (_, app) => void insertTime(app), { enabled: dopeSheetOpen, separator: true }),
  { id: 'dopesheet-expand-all', label: 'Expand All Channels', menu: 'Channel', areas: ['dopesheet'], run: ({ dopeSheet }) => dopeSheet.setAllExpanded(true), enabled: dopeSheetOpen },
  { id: 'dopesheet-collapse-all', label: 'Collapse All Channels', menu: 'Channel', areas: ['dopesheet'], run: ({ dopeSheet }) => dopeSheet.setAllExpanded(false), enabled: dopeSheetOpen },

  { id: 'play', label: 'Play / Pause', menu: 'Playback', shortcuts: ['Space'], toolbar: '▶', run: ({ playback }) => playback.toggle() },
  { id: 'stop', label: 'Stop and Return to Start', menu: 'Playback', shortcuts: ['Shift+Space'], run: ({ playback }) => playback.stop() },
  {
    id: 'step-back',
    separator: true,
    label: 'Previous Frame',
    menu: 'Playback',
    shortcuts: ['ArrowLeft', ','],
    run: ({ session }) => session.stepFrame(-1),
  },
  {
    id: 'step-forward',
    label: 'Next Frame',
    menu: 'Playback',
    shortcuts: ['ArrowRight', '.'],
    run: ({ session }) => session.stepFrame(1),
  },
  {
    id: 'previous-key',
    label: 'Previous Key',
    menu: 'Playback',
    shortcuts: ['ArrowDown'],
    run: (app) => {
      const before = keyFrames(app).filter((f) => f < app.session.frame);
      if (before.length > 0) app.session.setFrame(before.at(-1)!);
    },
  },
  {
    id: 'next-key',
    label: 'Next Key',
    menu: 'Playback',
    shortcuts: ['ArrowUp'],
    run: (app) => {
      const after = keyFrames(app).find((f) => f > app.session.frame);
      if (after !== undefined) app.session.setFrame(after);
    },
  },
  {
    id: 'loop',
    separator: true,
    label: 'Loop',
    menu: 'Playback',
    shortcuts: ['L'],
    run: ({ session }) => session.setLoop(!session.loop),
    checked: ({ session }) => session.loop,
  },

  { id: 'render-settings', label: 'Render Settings…', menu: 'Render', run: ({ showRenderSettings }) => showRenderSettings() },
  { id: 'export-frames', label: 'Export Frames…', menu: 'Render', shortcuts: ['Ctrl+Shift+E'], run: ({ showExport }) => showExport() },
  { id: 'export-video', label: 'Export Video…', menu: 'Render', run: ({ showExportVideo }) => showExportVideo() },
  { id: 'help', label: 'Keyboard Shortcuts', menu: 'Help', shortcuts: ['?'], run: ({ showHelp }) => showHelp() },
];

/** An action's shortcuts in a keymap; the first is the one shown. */
export function shortcutsOf(action: Action, keymap: Keymap): readonly string[] {
  return action.keymaps?.[keymap] ?? action.shortcuts ?? [];
}

/** Whether a key event is one of an action's shortcuts. */
export function matchesShortcut(shortcut: string, event: KeyStroke): boolean {
  const parts = shortcut.split('+');
  const key = parts.pop()!;
  const ctrl = parts.includes('Ctrl');
  const shift = parts.includes('Shift');
  const alt = parts.includes('Alt');
  if (ctrl !== (event.ctrlKey || event.metaKey) || alt !== event.altKey) return false;
  if (key === '?') return event.key === '?';
  if (shift !== event.shiftKey) return false;
  if (key === 'Space') return event.code === 'Space';
  return key.length === 1 ? event.key.toLowerCase() === key.toLowerCase() : event.key === key;
}

/**
 * The action a key event triggers in an area, in a keymap, if any: of the actions that answer there, one of that key
 * editor's own wins (F frames keys in the graph editor, objects in the viewport).
 */
export function actionForKey(event: KeyStroke, area: Area = 'scene', keymap: Keymap = 'maya'): Action | undefined {
  const matching = ACTIONS.filter((a) => areasOf(a).includes(area) && shortcutsOf(a, keymap).some((s) => matchesShortcut(s, event)));
  return matching.find((a) => keyEditorOf(a) !== null) ?? matching[0];
}

/** Whether the menus list an action: those of a key editor while it is the one in the dock (the graph editor's while none is). */
export function inMenu(action: Action, app: AppContext): boolean {
  const editor = keyEditorOf(action);
  if (editor === 'dopesheet') return app.dopeSheetOpen;
  if (editor === 'graph') return !app.dopeSheetOpen;
  return true;
}
