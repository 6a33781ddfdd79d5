import { describe, expect, it } from 'vitest';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import { DeleteObjectsCommand } from '../../src/core/commands/ObjectCommands.js';
import { EditorSession } from '../../src/editor/EditorSession.js';

/** A path's edit mode without the DOM: what is selected across edits, undo and redo, and when it ends. */
function editPath() {
  const scene = new Scene();
  scene.insertObject(new SceneObject(1, 'Path', { name: 'Rail' }));
  const session = new EditorSession(scene);
  session.select([1]);
  session.pathEditing.toggle();
  return { session, editing: session.pathEditing };
}

describe('a path’s edit mode', () => {
  it('Shift adds a part to the selection and takes it away again; a plain pick replaces it', () => {
    const { editing } = editPath();
    editing.select([{ point: 0, part: 'position' }], 'replace');
    editing.select([{ point: 1, part: 'handleIn' }], 'toggle');
    expect(editing.selected).toEqual([{ point: 0, part: 'position' }, { point: 1, part: 'handleIn' }]);
    editing.select([{ point: 0, part: 'position' }], 'toggle');
    expect(editing.selected).toEqual([{ point: 1, part: 'handleIn' }]);
    editing.select([{ point: 0, part: 'handleOut' }], 'replace');
    expect(editing.selected).toEqual([{ point: 0, part: 'handleOut' }]);
  });

  it('an undo that brings back another spline leaves nothing selected, its redo brings the selection back', () => {
    const { session, editing } = editPath();
    editing.insert(0, 0.5);
    expect(editing.selected).toEqual([{ point: 1, part: 'position' }]);
    session.history.undo();
    // Point 1 is another point now: not selected.
    expect(editing.selected).toEqual([]);
    session.history.redo();
    expect(editing.selected).toEqual([{ point: 1, part: 'position' }]);
  });

  it('a drag of points follows with its selection, an undo in the middle of it puts everything back and ends it', () => {
    const { session, editing } = editPath();
    editing.select([{ point: 1, part: 'position' }], 'replace');
    const before = editing.path!.spline!;
    const move = editing.beginMove()!;
    move.update({ x: 1, y: 0, z: 0 });
    expect(editing.path!.spline!.points()[1]!.position.x).toBe(before.points()[1]!.position.x + 1);
    expect(editing.selected).toEqual([{ point: 1, part: 'position' }]);
    session.history.undo();
    expect(move.ended).toBe(true);
    expect(editing.path!.spline).toBe(before);
    expect(editing.selected).toEqual([{ point: 1, part: 'position' }]);
    // The rest of the drag changes nothing and leaves no step.
    move.update({ x: 5, y: 0, z: 0 });
    move.commit();
    expect(editing.path!.spline).toBe(before);
    expect(session.history.canUndo).toBe(false);
  });

  it('a step that would take a point beyond the model’s bounds is not taken, and the drag goes on', () => {
    const { editing } = editPath();
    editing.select([{ point: 0, part: 'position' }], 'replace');
    const move = editing.beginMove()!;
    move.update({ x: 1, y: 0, z: 0 });
    const shown = editing.path!.spline;
    move.update({ x: 1e300, y: 0, z: 0 });
    expect(editing.path!.spline).toBe(shown);
    move.commit();
  });

  it('ends when its path is deleted, and an undo of the delete does not reopen it', async () => {
    const { session, editing } = editPath();
    session.execute(new DeleteObjectsCommand([1]));
    await Promise.resolve();
    expect(editing.path).toBeNull();
    session.history.undo();
    await Promise.resolve();
    expect(editing.path).toBeNull();
  });
});
