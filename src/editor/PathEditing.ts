import type { Drag } from '../core/History.js';
import { SetObjectPropertiesCommand } from '../core/commands/ObjectCommands.js';
import { kind } from '../core/kinds.js';
import { type PathPart, appendPoint, deletePoints, insertPoint, moveParts, setHandleTypes, transformParts } from '../core/path/pathEdits.js';
import { PathError, type PathHandleType, type PathSpline } from '../core/path/PathSpline.js';
import { SceneError } from '../core/Scene.js';
import type { SceneObject } from '../core/SceneObject.js';
import type { Vec3 } from '../core/types.js';
import type { EditorSession } from './EditorSession.js';
import { sentence } from './Notices.js';

/**
 * A path's edit mode, as Blender's Tab on a curve: which path is edited and which of its points and handles are
 * selected, and the edits of them, each one undo step (a drag too). No DOM here: the viewport draws the points and
 * handles and feeds picks and drags in; what is refused is said through the session's notices.
 */
export class PathEditing {
  private editedId: number | null = null;
  private selectedParts: PathPart[] = [];
  /**
   * The spline the selection names points of: an undo or a redo that brings another one makes the indices mean
   * other points, and the selection is then empty (until the spline it was made on comes back).
   */
  private selectionSpline: PathSpline | null = null;
  /** Increases with every change of what is selected, for views to tell when to draw again. */
  selectionVersion = 0;

  constructor(private readonly session: EditorSession) {
    // Another document has other ids: nothing of it is being edited.
    session.subscribeDocument(() => this.exit());
    // A path deleted (or undone away) ends its edit mode: undoing the delete does not bring it back unasked.
    session.subscribe(() => {
      if (this.editedId !== null && this.path === null) this.exit();
    });
  }

  /** The path being edited, or null outside edit mode (or when it is gone: deleted, or undone away). */
  get path(): SceneObject | null {
    const object = this.editedId === null ? undefined : this.session.scene.object(this.editedId);
    return object !== undefined && kind(object.type).isPath ? object : null;
  }

  get selected(): readonly PathPart[] {
    const path = this.path;
    return path === null || path.spline !== this.selectionSpline ? NONE : this.selectedParts;
  }

  /** Tab: edits the active object when it is a path, or leaves edit mode. */
  toggle(): void {
    if (this.path !== null) {
      this.exit();
      return;
    }
    const active = this.session.selection.active;
    const object = active === null ? undefined : this.session.scene.object(active);
    if (object === undefined || !kind(object.type).isPath) return;
    this.editedId = object.id;
    this.setSelection([], object.spline);
    this.session.changed();
  }

  exit(): void {
    if (this.editedId === null) return;
    this.editedId = null;
    this.setSelection([], null);
    this.session.changed();
  }

  isSelected(part: PathPart): boolean {
    return this.selected.some((p) => p.point === part.point && p.part === part.part);
  }

  /** Selects parts: instead of the selection, or added to it and taken from it (Shift). */
  select(parts: readonly PathPart[], mode: 'replace' | 'toggle'): void {
    let next = mode === 'replace' ? [...parts] : [...this.selected];
    if (mode === 'toggle') {
      for (const part of parts) {
        const has = next.some((p) => p.point === part.point && p.part === part.part);
        next = has ? next.filter((p) => p.point !== part.point || p.part !== part.part) : [...next, part];
      }
    }
    this.setSelection(next, this.path?.spline ?? null);
    this.session.changed();
  }

  private setSelection(parts: readonly PathPart[], spline: PathSpline | null): void {
    this.selectedParts = [...parts];
    this.selectionSpline = spline;
    this.selectionVersion++;
  }

  /**
   * Starts moving, turning or scaling the selected parts: `update` with a map of the path's own frame applied to
   * where they were at the start; `commit` makes it one undo step. Null outside edit mode or with nothing selected.
   */
  beginMove(): PathMove | null {
    const path = this.path;
    if (path === null || this.selected.length === 0 || this.session.history.dragging) return null;
    // The selection follows the spline as the drag changes it, and goes back with it when the drag is cancelled.
    const parts = this.selected;
    return new PathMove(path.id, path.spline!, parts, this.session.history.beginDrag(), (spline) => this.setSelection(parts, spline));
  }

  /** X: deletes the selected points (a handle selected stands for its point). */
  deleteSelected(): void {
    const indices = new Set(this.selected.map((p) => p.point));
    if (indices.size === 0) return;
    if (this.edit('Delete path points', (spline) => deletePoints(spline, indices))) this.setSelection([], this.path!.spline);
  }

  /** V: the handle type of the selected points (a handle selected stands for its point). */
  setHandleType(handle: PathHandleType): void {
    const parts = this.selected;
    const indices = new Set(parts.map((p) => p.point));
    if (indices.size > 0 && this.edit('Set path handle type', (spline) => setHandleTypes(spline, indices, handle))) this.setSelection(parts, this.path!.spline);
  }

  /** Ctrl+click: a new point after the last at `position` (the path's own frame), selected. */
  append(position: Vec3): void {
    const path = this.path;
    if (path === null) return;
    if (this.edit('Add path point', (spline) => appendPoint(spline, position))) this.setSelection([{ point: path.spline!.pointCount - 1, part: 'position' }], path.spline);
  }

  /** A click on the curve: a new point there that keeps the path's shape, selected. */
  insert(segment: number, t: number): void {
    if (this.edit('Insert path point', (spline) => insertPoint(spline, segment, t))) this.setSelection([{ point: segment + 1, part: 'position' }], this.path!.spline);
  }

  /** Replaces the edited path's spline by `change` of it, one undo step; false when it was refused (and said). */
  private edit(label: string, change: (spline: PathSpline) => PathSpline): boolean {
    const path = this.path;
    if (path === null) return false;
    try {
      this.session.execute(new SetObjectPropertiesCommand(path.id, { spline: change(path.spline!) }, label));
      return true;
    } catch (error) {
      if (!(error instanceof PathError || error instanceof SceneError)) throw error;
      this.session.notices.sayError('Path not changed', sentence(error.message));
      return false;
    }
  }
}

const NONE: readonly PathPart[] = [];

/**
 * A drag of a path's points and handles (PathEditing.beginMove). A step that would take a point beyond the model's
 * bounds is not taken: the drag stays where it was.
 */
export class PathMove {
  private cancelled = false;

  constructor(
    private readonly pathId: number,
    private readonly start: PathSpline,
    /** The parts moved, as they were selected at the start. */
    readonly parts: readonly PathPart[],
    private readonly drag: Drag,
    /** Hears the spline the drag shows, and the start's again when it is cancelled. */
    private readonly shown: (spline: PathSpline) => void,
  ) {
    drag.onCancel(() => {
      this.cancelled = true;
      shown(start);
    });
  }

  /** Whether it was cancelled, by its owner or by an undo in the middle of it: it then takes no more updates. */
  get ended(): boolean {
    return this.cancelled;
  }

  /** The spline as it was at the start. */
  get startSpline(): PathSpline {
    return this.start;
  }

  /** Moves the parts by `delta` from where they were at the start, in the path's own frame. */
  update(delta: Vec3): void {
    this.show(() => moveParts(this.start, this.parts, delta), 'Move path points');
  }

  /** Maps the parts from where they were at the start (a turn, a scale), in the path's own frame; `label` names the step. */
  map(map: (v: Vec3) => Vec3, label: string): void {
    this.show(() => transformParts(this.start, this.parts, map), label);
  }

  private show(make: () => PathSpline, label: string): void {
    if (this.cancelled) return;
    let spline: PathSpline;
    try {
      spline = make();
    } catch (error) {
      if (error instanceof PathError) return;
      throw error;
    }
    this.drag.update(new SetObjectPropertiesCommand(this.pathId, { spline }, label));
    this.shown(spline);
  }

  commit(): void {
    if (!this.cancelled) this.drag.commit();
  }

  cancel(): void {
    if (!this.cancelled) this.drag.cancel();
  }
}
