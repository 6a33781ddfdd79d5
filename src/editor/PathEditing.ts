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

  constructor(private readonly session: EditorSession) {
    // Another document has other ids: nothing of it is being edited.
    session.subscribeDocument(() => this.exit());
  }

  /** The path being edited, or null outside edit mode (or when it is gone: deleted, or undone away). */
  get path(): SceneObject | null {
    const object = this.editedId === null ? undefined : this.session.scene.object(this.editedId);
    return object !== undefined && kind(object.type).isPath ? object : null;
  }

  get selected(): readonly PathPart[] {
    const path = this.path;
    // Parts of points an undo took away are not selected any more.
    return path === null ? [] : this.selectedParts.filter((p) => p.point < path.spline!.pointCount);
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
    this.selectedParts = [];
    this.session.changed();
  }

  exit(): void {
    if (this.editedId === null) return;
    this.editedId = null;
    this.selectedParts = [];
    this.session.changed();
  }

  isSelected(part: PathPart): boolean {
    return this.selected.some((p) => p.point === part.point && p.part === part.part);
  }

  /** Selects parts: instead of the selection, or added to it and taken from it (Shift). */
  select(parts: readonly PathPart[], mode: 'replace' | 'toggle'): void {
    if (mode === 'replace') this.selectedParts = [...parts];
    else {
      for (const part of parts) {
        if (this.isSelected(part)) this.selectedParts = this.selectedParts.filter((p) => p.point !== part.point || p.part !== part.part);
        else this.selectedParts.push(part);
      }
    }
    this.session.changed();
  }

  /**
   * Starts moving, turning or scaling the selected parts: `update` with a map of the path's own frame applied to
   * where they were at the start; `commit` makes it one undo step. Null outside edit mode or with nothing selected.
   */
  beginMove(): PathMove | null {
    const path = this.path;
    if (path === null || this.selected.length === 0 || this.session.history.dragging) return null;
    return new PathMove(path.id, path.spline!, this.selected, this.session.history.beginDrag());
  }

  /** X: deletes the selected points (a handle selected stands for its point). */
  deleteSelected(): void {
    const indices = new Set(this.selected.map((p) => p.point));
    if (indices.size === 0) return;
    if (this.edit('Delete path points', (spline) => deletePoints(spline, indices))) this.select([], 'replace');
  }

  /** V: the handle type of the selected points (a handle selected stands for its point). */
  setHandleType(handle: PathHandleType): void {
    const indices = new Set(this.selected.map((p) => p.point));
    if (indices.size > 0) this.edit('Set path handle type', (spline) => setHandleTypes(spline, indices, handle));
  }

  /** Ctrl+click: a new point after the last at `position` (the path's own frame), selected. */
  append(position: Vec3): void {
    const path = this.path;
    if (path === null) return;
    if (this.edit('Add path point', (spline) => appendPoint(spline, position))) this.select([{ point: path.spline!.pointCount - 1, part: 'position' }], 'replace');
  }

  /** A click on the curve: a new point there that keeps the path's shape, selected. */
  insert(segment: number, t: number): void {
    if (this.edit('Insert path point', (spline) => insertPoint(spline, segment, t))) this.select([{ point: segment + 1, part: 'position' }], 'replace');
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

/** A drag of a path's points and handles (PathEditing.beginMove). */
export class PathMove {
  constructor(
    private readonly pathId: number,
    private readonly start: PathSpline,
    /** The parts moved, as they were selected at the start. */
    readonly parts: readonly PathPart[],
    private readonly drag: Drag,
  ) {}

  /** The spline as it was at the start. */
  get startSpline(): PathSpline {
    return this.start;
  }

  /** Moves the parts by `delta` from where they were at the start, in the path's own frame. */
  update(delta: Vec3): void {
    this.drag.update(new SetObjectPropertiesCommand(this.pathId, { spline: moveParts(this.start, this.parts, delta) }, 'Move path points'));
  }

  /** Maps the parts from where they were at the start (a turn, a scale), in the path's own frame; `label` names the step. */
  map(map: (v: Vec3) => Vec3, label: string): void {
    this.drag.update(new SetObjectPropertiesCommand(this.pathId, { spline: transformParts(this.start, this.parts, map) }, label));
  }

  commit(): void {
    this.drag.commit();
  }

  cancel(): void {
    this.drag.cancel();
  }
}
