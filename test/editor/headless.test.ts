import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { readScene } from '../../src/io/readScene.js';
import { writeScene } from '../../src/io/writeScene.js';
import {
  ACTIONS,
  type AppContext,
  EditorSession,
  type FrameClock,
  GraphSession,
  Playback,
  actionForKey,
} from '../../src/editor/index.js';

const BALL = 2;

/** A context for the actions with no viewport, no files and no dialogs: the editor driven as a tool would. */
function headless(): AppContext {
  const session = new EditorSession(readScene(readFileSync('examples/bouncing-ball.apg.xml', 'utf8')), 'ball');
  const ticks: (() => void)[] = [];
  const clock: FrameClock = { now: () => 0, request: (tick) => ticks.push(tick), cancel: () => {} };
  const noFiles = async () => {};
  return {
    session,
    viewport: null,
    files: { newScene: () => {}, open: noFiles, save: noFiles, saveAs: noFiles, exportGltf: noFiles },
    playback: new Playback(session, clock),
    graph: new GraphSession(session),
    graphEditorOpen: true,
    toggleGraphEditor: () => {},
    showHelp: () => {},
    showExport: () => {},
    showPopup: () => {},
  };
}

const run = (app: AppContext, id: string) => ACTIONS.find((a) => a.id === id)!.run(app);
const key = (k: string, modifiers: { ctrl?: boolean; shift?: boolean } = {}) => ({
  key: k,
  code: k === ' ' ? 'Space' : `Key${k.toUpperCase()}`,
  ctrlKey: modifiers.ctrl ?? false,
  metaKey: false,
  shiftKey: modifiers.shift ?? false,
  altKey: false,
});

describe('the editor engine without a UI', () => {
  it('creates, keys and undoes through the action list, as the menus do', () => {
    const app = headless();
    const { session } = app;
    const before = writeScene(session.scene);
    run(app, 'create-cube');
    const cube = session.selection.active!;
    expect(session.scene.requireObject(cube).type).toBe('Cube');
    session.setFrame(10);
    session.edit([{ id: cube, channel: 1, value: 3 }]);
    actionForKey(key('k'))!.run(app);
    expect(session.channelState(cube, 1)).toBe('keyed');
    expect(session.evaluator.evaluateChannel(cube, 'TRANSLATE_Y', 10)).toBe(3);
    actionForKey(key('z', { ctrl: true }))!.run(app);
    actionForKey(key('z', { ctrl: true }))!.run(app);
    actionForKey(key('z', { ctrl: true }))!.run(app);
    expect(session.history.canUndo).toBe(false);
    session.setFrame(0);
    expect(writeScene(session.scene)).toBe(before);
  });

  it('edits keys through the graph session and its Keys actions', () => {
    const app = headless();
    app.session.select([BALL]);
    const height = () => app.session.scene.requireObject(BALL).channel('TRANSLATE_Y');
    const count = height().keys.length;
    app.graph.select([height().keys[1]!.id], 'replace');
    expect(actionForKey(key('Delete'), true)!.id).toBe('keys-delete');
    actionForKey(key('Delete'), true)!.run(app);
    expect(height().keys.length).toBe(count - 1);
    app.session.history.undo();
    expect(height().keys.length).toBe(count);
  });

  it('keeps its state behind setters that tell the views', () => {
    const app = headless();
    let heard = 0;
    app.session.subscribe(() => heard++);
    app.session.setViewRange(10, 20);
    run(app, 'loop');
    app.graph.setActive('2:1');
    expect(app.session.viewRange).toEqual({ start: 10, end: 20 });
    expect(app.session.loop).toBe(false);
    expect(app.graph.active).toBe('2:1');
    return Promise.resolve().then(() => expect(heard).toBeGreaterThan(0));
  });
});
