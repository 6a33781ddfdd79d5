import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { readScene } from '../../src/io/readScene.js';
import { writeScene } from '../../src/io/writeScene.js';
import { DeleteObjectsCommand } from '../../src/core/commands/ObjectCommands.js';
import { EditorSession } from '../../src/editor/EditorSession.js';
import { Playback } from '../../src/editor/Playback.js';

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

  it('loops over the visible range, or stops at its end', () => {
    const session = ball();
    session.setViewRange(10, 20);
    const clock = new TestClock();
    const playback = new Playback(session, clock);
    playback.play();
    expect(session.frame).toBe(10);
    clock.advance((12 * 1000) / 24);
    expect(session.frame).toBe(11);
    session.setLoop(false);
    clock.advance(1000);
    expect(session.frame).toBe(20);
    expect(session.playing).toBe(false);
  });
});
