import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { readScene } from '../../src/io/readScene.js';
import { writeScene } from '../../src/io/writeScene.js';
import { DeleteObjectsCommand } from '../../src/core/commands/ObjectCommands.js';
import { EditorSession } from '../../src/editor/EditorSession.js';
import { Playback } from '../../src/editor/Playback.js';
import { GraphSession, channelName } from '../../src/editor/GraphSession.js';
import { KeyEditing } from '../../src/editor/KeyEditing.js';

const BALL = 2;
const ball = () => new EditorSession(readScene(readFileSync('examples/bouncing-ball.apg.xml', 'utf8')), 'ball');

describe('EditorSession edits', () => {
  it('opens a scene for every view even when one view fails on it, and raises that failure afterwards', async () => {
    const session = ball();
    const seen: string[] = [];
    session.subscribe(() => seen.push(`title ${session.fileName}`));
    session.subscribe(() => {
      throw new RangeError('Invalid string length');
    });
    session.subscribe(() => seen.push(`outliner ${session.scene.objects.length}`));
    const raised = new Promise<unknown>((resolve) => process.once('uncaughtException', resolve));
    session.open(readScene(readFileSync('examples/teapot-turntable.apg.xml', 'utf8')), 'teapot');
    expect(((await raised) as Error).message).toBe('Invalid string length');
    expect(seen).toEqual(['title teapot', `outliner ${session.scene.objects.length}`]);
  });

  it('a static channel changes its property; an animated one shows the change until the frame changes', () => {
    const session = ball();
    session.setFrame(5);
    session.edit([{ id: BALL, channel: 2, value: 3 }]);
    expect(session.scene.requireObject(BALL).translation.z).toBe(3);
    expect(session.history.canUndo).toBe(true);
    session.edit([{ id: BALL, channel: 1, value: 9 }]);
    expect(session.channelValue(BALL, 1)).toBe(9);
    expect(session.channelState(BALL, 1)).toBe('changed');
    session.setFrame(6);
    expect(session.channelState(BALL, 1)).toBe('animated');
    expect(session.channelValue(BALL, 1)).toBe(session.evaluator.evaluateChannel(BALL, 'TRANSLATE_Y', 6));
  });

  it('with auto-key, edits key the channel at the current frame', () => {
    const session = ball();
    session.setAutoKey(true);
    session.setFrame(30);
    session.edit([{ id: BALL, channel: 2, value: -1 }]);
    expect(session.channelState(BALL, 2)).toBe('keyed');
    expect(session.scene.requireObject(BALL).translation.z).toBe(0);
    session.history.undo();
    expect(session.channelState(BALL, 2)).toBe('static');
  });

  it('a drag edit is one undo step, and cancel leaves the scene as it was', () => {
    const session = ball();
    const start = writeScene(session.scene);
    const drag = session.beginEdit('Move');
    for (let z = 1; z <= 5; z++) drag.update([{ id: BALL, channel: 2, value: z }]);
    drag.commit();
    expect(session.scene.requireObject(BALL).translation.z).toBe(5);
    session.history.undo();
    expect(writeScene(session.scene)).toBe(start);
    const cancelled = session.beginEdit('Move');
    cancelled.update([{ id: BALL, channel: 1, value: 7 }]);
    expect(session.channelValue(BALL, 1)).toBe(7);
    cancelled.cancel();
    expect(session.channelState(BALL, 1)).not.toBe('changed');
    expect(writeScene(session.scene)).toBe(start);
  });

  it('key buttons key the value shown, and remove the key again', () => {
    const session = ball();
    session.setFrame(5);
    session.edit([{ id: BALL, channel: 1, value: 9 }]);
    session.keyChannels(BALL, [1]);
    expect(session.channelState(BALL, 1)).toBe('keyed');
    expect(session.evaluator.evaluateChannel(BALL, 'TRANSLATE_Y', 5)).toBe(9);
    session.unkeyChannels(BALL, [1]);
    expect(session.channelState(BALL, 1)).toBe('animated');
  });

  it('deleting a selected object drops it from the selection', () => {
    const session = ball();
    session.select([BALL, 1]);
    session.execute(new DeleteObjectsCommand([BALL]));
    expect(session.selection.all).toEqual([1]);
  });
});

describe('Playback', () => {
  /** A clock whose frames are drawn only when the test advances it. */
  class TestClock {
    t = 0;
    private ticks: (() => void)[] = [];
    now = () => this.t;
    request = (tick: () => void) => this.ticks.push(tick);
    cancel = () => {
      this.ticks = [];
    };
    advance(ms: number): void {
      this.t += ms;
      const due = this.ticks;
      this.ticks = [];
      for (const tick of due) tick();
    }
  }
  it('shows the frame of the time since play: slow ticks drop frames, time never drifts', () => {
    const session = ball();
    const clock = new TestClock();
    const playback = new Playback(session, clock);
    playback.play();
    clock.advance(1000 / 24 + 0.01);
    expect(session.frame).toBe(1);
    // A 250 ms stall: six frames pass at 24 fps, and playback jumps to frame 7 rather than to 2.
    clock.advance(250);
    expect(session.frame).toBe(7);
    for (let i = 0; i < 24; i++) clock.advance(1000 / 24);
    expect(session.frame).toBe(31);
  });

  it('plays Start to End whatever the timeline shows, looping or stopping at End', () => {
    const session = ball();
    session.scene.setTime({ ...session.scene.time, frameStart: 10, frameEnd: 20 });
    // The visible range frames the timeline only: playing it would loop over 0–12 here.
    session.setViewRange(0, 12);
    const clock = new TestClock();
    const playback = new Playback(session, clock);
    playback.play();
    expect(session.frame).toBe(10);
    clock.advance((6 * 1000) / 24 + 0.01);
    expect(session.frame).toBe(16);
    // Past End it starts again at Start: frame 21 is 10, 22 is 11.
    clock.advance((6 * 1000) / 24);
    expect(session.frame).toBe(11);
    session.setLoop(false);
    clock.advance(1000);
    expect(session.frame).toBe(20);
    expect(session.playing).toBe(false);
    playback.stop();
    expect(session.frame).toBe(10);
  });
});

describe('a new document', () => {
  it('takes nothing of the one before: hidden and locked curves, selected keys and pinned paths start empty', () => {
    const session = ball();
    session.select([BALL]);
    const graph = new GraphSession(new KeyEditing(session));
    graph.toggleShown(channelName(BALL, 0), false);
    graph.toggleLocked(channelName(BALL, 1));
    graph.select([session.scene.requireObject(BALL).channel('TRANSLATE_Y').keys[0]!.id], 'replace');
    session.motionPaths.togglePinned([BALL]);
    expect([graph.hidden.size, graph.locked.size, graph.selection.size, session.motionPaths.isPinned(BALL)]).toEqual([1, 1, 1, true]);
    // The teapot file has an object 2 too, and key ids of its own: none of it may carry over.
    session.open(readScene(readFileSync('examples/teapot-turntable.apg.xml', 'utf8')), 'teapot');
    expect([graph.hidden.size, graph.locked.size, graph.selection.size, session.motionPaths.isPinned(BALL)]).toEqual([0, 0, 0, false]);
  });
});

describe('renaming', () => {
  it('to a name another object has gives the next free number, as Blender does, in one undo step', () => {
    const session = ball();
    const other = session.scene.objects.find((o) => o.id !== BALL)!;
    session.rename(BALL, other.name);
    expect(session.scene.requireObject(BALL).name).toBe(`${other.name}.001`);
    // Its own name again changes nothing: one undo takes it back to its first name.
    session.rename(BALL, `${other.name}.001`);
    expect(session.history.undoLabel).toBe('Rename');
    session.history.undo();
    expect(session.history.canUndo).toBe(false);
    expect(session.scene.requireObject(BALL).name).not.toBe(`${other.name}.001`);
  });
});
