import { describe, expect, it } from 'vitest';
import { ACTIONS, Notices } from '../../src/editor/index.js';
import { sentence } from '../../src/editor/Notices.js';
import { headlessApp } from '../support/headlessApp.js';

describe('the notices: one channel for every error and refusal', () => {
  it('keeps errors until each is acknowledged, oldest first, and one refusal per source until it is cleared', () => {
    const notices = new Notices();
    let heard = 0;
    notices.subscribe(() => heard++);
    const first = notices.sayError('shot.apg.xml could not be opened', 'line 3: not a scene');
    notices.sayError('Not parented', 'A loop.');
    notices.refuse('keys', 'TRANSLATE_Y: two keys on frame 24');
    notices.refuse('keys', 'TRANSLATE_Y: two keys on frame 36');
    notices.refuse('rename', 'Not renamed: a name may not be empty.');
    expect(notices.error?.title).toBe('shot.apg.xml could not be opened');
    expect(notices.refusal('keys')).toBe('TRANSLATE_Y: two keys on frame 36');
    expect(notices.all.filter((n) => n.kind === 'refusal')).toHaveLength(2);
    notices.dismiss(first.id);
    expect(notices.error?.title).toBe('Not parented');
    notices.clear('keys');
    expect(notices.refusal('keys')).toBeNull();
    expect(notices.refusal('rename')).toBe('Not renamed: a name may not be empty.');
    // Each change was heard; a refusal said again, or a clear of nothing, is no news.
    const before = heard;
    notices.refuse('rename', 'Not renamed: a name may not be empty.');
    notices.clear('keys');
    expect(heard).toBe(before);
    expect(sentence('a name may not be empty')).toBe('A name may not be empty.');
    expect(sentence('Done.')).toBe('Done.');
  });

  it('an action the scene refuses (a loop of parents) says why on the notices and changes nothing', () => {
    const app = headlessApp();
    const { session } = app;
    const [floor, ball] = [session.scene.objects[0]!.id, 2];
    session.select([ball, floor]);
    ACTIONS.find((a) => a.id === 'parent-keep-transform')!.run(app);
    expect(session.scene.requireObject(ball).parent).toBe(floor);
    const depth = session.history.savePoint().depth;
    session.select([floor, ball]);
    ACTIONS.find((a) => a.id === 'parent-keep-transform')!.run(app);
    expect(session.notices.error).toMatchObject({ kind: 'error', title: 'Not parented' });
    expect(session.notices.error!.message).toMatch(/makes a loop/);
    expect(session.history.savePoint().depth).toBe(depth);
  });
});
