import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { readScene } from '../../src/io/readScene.js';
import { writeScene } from '../../src/io/writeScene.js';
import { DopeSheetSession } from '../../src/editor/DopeSheetSession.js';
import { EditorSession } from '../../src/editor/EditorSession.js';
import { GraphSession } from '../../src/editor/GraphSession.js';
import { KeyEditing } from '../../src/editor/KeyEditing.js';
import { ACTIONS, type AppContext } from '../../src/editor/actions.js';

const BALL = 2;

function ball(): EditorSession {
  const session = new EditorSession(readScene(readFileSync('examples/bouncing-ball.apg.xml', 'utf8')), 'ball');
  session.select([BALL]);
  return session;
}

/** The Undo action as the keyboard and the Edit menu run it. */
function pressUndo(session: EditorSession): void {
  const undo = ACTIONS.find((a) => a.id === 'undo')!;
  const app = { session } as AppContext;
  expect(undo.enabled!(app)).toBe(true);
  undo.run(app);
}

const heightKeys = (session: EditorSession) => session.scene.requireObject(BALL).channel('TRANSLATE_Y').keys;

describe('an undo during a drag cancels the drag, as Escape does', () => {
  it('a manipulator or field drag: the values it showed go, nothing is undone or left to redo, its owner hears of it', () => {
    const session = ball();
    session.setFrame(5);
    const start = writeScene(session.scene);
    const shown = session.channelValue(BALL, 1);
    const edit = session.beginEdit('Move');
    let cancelled = 0;
    edit.onCancel(() => cancelled++);
    // The ball's height is animated, auto-key is off: the drag shows the value without keying it.
    edit.update([{ id: BALL, channel: 1, value: 9 }, { id: BALL, channel: 2, value: 4 }]);
    expect(session.channelValue(BALL, 1)).toBe(9);
    expect(session.scene.requireObject(BALL).translation.z).toBe(4);
    pressUndo(session);
    expect(cancelled).toBe(1);
    expect(session.channelValue(BALL, 1)).toBe(shown);
    expect(session.channelState(BALL, 1)).toBe('animated');
    expect(writeScene(session.scene)).toBe(start);
    expect(session.history.canUndo).toBe(false);
    expect(session.history.canRedo).toBe(false);
    // A new drag can begin at once.
    session.beginEdit('Move').commit();
  });

  it('a graph editor key drag: the keys go back and the drag state goes', () => {
    const session = ball();
    const graph = new GraphSession(new KeyEditing(session));
    graph.view.width = 800;
    graph.view.height = 300;
    const before = heightKeys(session);
    graph.select([before[2]!.id], 'replace');
    const drag = graph.beginKeyDrag(before[2]!);
    let cancelled = 0;
    drag.onCancel(() => cancelled++);
    drag.update(3, 1.5);
    expect(graph.moving).not.toBeNull();
    expect(heightKeys(session)[2]!.frame).toBe(before[2]!.frame + 3);
    pressUndo(session);
    expect(cancelled).toBe(1);
    expect(graph.moving).toBeNull();
    expect(heightKeys(session)).toEqual(before);
    expect(session.history.canRedo).toBe(false);
  });

  it('a dope sheet duplicate: the copies and their selection go', () => {
    const session = ball();
    const dopeSheet = new DopeSheetSession(new KeyEditing(session));
    const start = writeScene(session.scene);
    const key = heightKeys(session)[1]!;
    dopeSheet.select([key.id], 'replace');
    const drag = dopeSheet.beginDuplicate();
    drag.update(2, false);
    expect(heightKeys(session).length).toBe(6);
    pressUndo(session);
    expect(writeScene(session.scene)).toBe(start);
    expect([...dopeSheet.keys.selection]).toEqual([key.id]);
    expect(session.history.canRedo).toBe(false);
  });
});
