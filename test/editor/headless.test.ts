import { describe, expect, it } from 'vitest';
import { writeScene } from '../../src/io/writeScene.js';
import {
  ACTIONS,
  type AppContext,
  actionForKey,
} from '../../src/editor/index.js';
import { headlessApp } from '../support/headlessApp.js';

const BALL = 2;

/** The actions' context without a UI, with the graph editor open and `answer` to every question. */
const headless = (answer: number | null = null): AppContext => headlessApp({ graphEditorOpen: true, askNumber: async () => answer });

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
    expect(actionForKey(key('Delete'), 'graph')!.id).toBe('keys-delete');
    actionForKey(key('Delete'), 'graph')!.run(app);
    expect(height().keys.length).toBe(count - 1);
    app.session.history.undo();
    expect(height().keys.length).toBe(count);
  });

  it('edits keys through the dope sheet and its actions, which answer in the dope sheet only', async () => {
    const app = { ...headless(12), graphEditorOpen: false, dopeSheetOpen: true };
    app.session.select([BALL]);
    const height = () => app.session.scene.requireObject(BALL).channel('TRANSLATE_Y').keys.map((k) => k.frame);
    // X deletes keys in the dope sheet; elsewhere it means nothing, and Delete deletes objects.
    expect(actionForKey(key('x'))).toBeUndefined();
    expect(actionForKey(key('Delete'))!.id).toBe('delete');
    expect(actionForKey(key('x'), 'dopesheet')!.id).toBe('dopesheet-delete');
    app.session.setFrame(24);
    run(app, 'dopesheet-select-after');
    expect(ACTIONS.find((a) => a.id === 'dopesheet-delete')!.enabled!(app)).toBe(true);
    actionForKey(key('x'), 'dopesheet')!.run(app);
    expect(height()).toEqual([0, 12]);
    app.session.history.undo();
    // Insert Time asks how many frames (the stub answers 12) and moves the keys from the current frame on.
    run(app, 'dopesheet-insert-time');
    await Promise.resolve();
    expect(height()).toEqual([0, 12, 36, 48, 60]);
  });

  it('keeps its state behind setters that tell the views, each of them', async () => {
    const app = headless();
    let session = 0;
    let graph = 0;
    app.session.subscribe(() => session++);
    app.graph.subscribe(() => graph++);
    /** What the views heard of one change, once the task it ran in is over (the session tells them then). */
    const heard = async (change: () => void) => {
      const before = [session, graph];
      change();
      await Promise.resolve();
      return [session - before[0]!, graph - before[1]!];
    };
    expect(await heard(() => app.session.setViewRange(10, 20))).toEqual([1, 0]);
    expect(await heard(() => run(app, 'loop'))).toEqual([1, 0]);
    expect(await heard(() => app.graph.setActive('2:1'))).toEqual([0, 1]);
    // The same value again tells nobody.
    expect(await heard(() => app.graph.setActive('2:1'))).toEqual([0, 0]);
    expect(app.session.viewRange).toEqual({ start: 10, end: 20 });
    expect(app.session.loop).toBe(false);
    expect(app.graph.active).toBe('2:1');
  });
});
