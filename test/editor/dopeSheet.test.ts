import { readFileSync } from 'node:fs';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createChannel } from '../../src/core/Channel.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import { kindChannels } from '../../src/core/kinds.js';
import type { ChannelType, Interpolation } from '../../src/core/types.js';
import { readScene } from '../../src/io/readScene.js';
import { writeScene } from '../../src/io/writeScene.js';
import { DopeSheetSession, type DopeSheetRow } from '../../src/editor/DopeSheetSession.js';
import { EditorSession } from '../../src/editor/EditorSession.js';
import { GraphSession } from '../../src/editor/GraphSession.js';
import { KeyEditing } from '../../src/editor/KeyEditing.js';
import { KeyColumns, SelectedColumns } from '../../src/editor/KeyColumns.js';

const BALL = 2;
const TARGET = 37;
const CAMERA = 40;
/** The ball's frames with a key in some channel. */
const BALL_FRAMES = [0, 9, 12, 15, 19, 24, 33, 36, 39, 43, 48];

function ballSheet(): DopeSheetSession {
  const session = new EditorSession(readScene(readFileSync('examples/bouncing-ball.apg.xml', 'utf8')), 'ball');
  session.select([BALL]);
  return new DopeSheetSession(new KeyEditing(session));
}

const scene = (d: DopeSheetSession) => d.session.scene;
const frames = (d: DopeSheetSession, id: number, channel: ChannelType) => scene(d).requireObject(id).channel(channel).keys.map((k) => k.frame);
const ids = (d: DopeSheetSession, id: number, channel: ChannelType) => scene(d).requireObject(id).channel(channel).keys.map((k) => k.id);
const row = (d: DopeSheetSession, label: string): DopeSheetRow => d.rows().find((r) => r.label === label)!;
const rowIndex = (d: DopeSheetSession, label: string) => d.rows().findIndex((r) => r.label === label);
const columnFrames = (d: DopeSheetSession, label: string) => d.columns(row(d, label)).frames();

/** A scene of one cube whose channels have the given keys: [frame, value, interpolation of the segment after]. */
function cubeSheet(channels: Partial<Record<ChannelType, [number, number, Interpolation?][]>>): DopeSheetSession {
  const s = new Scene();
  const id = s.allocateId();
  const built = kindChannels('Cube').map(({ type }) =>
    createChannel(
      type,
      (channels[type] ?? []).map(([frame, value, interpolation]) => createKeyframe(s.allocateId(), frame, value, { interpolation: interpolation ?? 'BEZIER' })),
      'CONSTANT',
    ),
  );
  s.insertObject(new SceneObject(id, 'Cube', { name: 'Cube' }, built));
  const session = new EditorSession(s, 'cube');
  session.select([id]);
  return new DopeSheetSession(new KeyEditing(session));
}

describe('dope sheet rows', () => {
  it('a summary, the selected objects with keys, their groups expanded to channels on demand', () => {
    const d = ballSheet();
    // Groups start collapsed: Translate (X and Y are keyed) and Scale; no Rotate, the ball has no rotation keys.
    expect(d.rows().map((r) => r.label)).toEqual(['Summary', 'Ball', 'Ball Translate', 'Ball Scale']);
    d.toggleExpanded(row(d, 'Ball Scale'));
    expect(d.rows().map((r) => r.label)).toEqual(['Summary', 'Ball', 'Ball Translate', 'Ball Scale', 'Ball Scale X', 'Ball Scale Y', 'Ball Scale Z']);
    d.toggleExpanded(row(d, 'Ball'));
    expect(d.rows().map((r) => r.label)).toEqual(['Summary', 'Ball']);

    // All objects with keys: the floor has none and is left out.
    d.setOnlySelected(false);
    d.setAllExpanded(true);
    expect(d.rows().filter((r) => r.kind === 'object').map((r) => r.label)).toEqual(['Ball', 'Camera target', 'Camera']);
    expect(d.rows()).toHaveLength(1 + 1 + 2 + 5 + (1 + 1 + 1) * 2);
    d.setAllExpanded(false);
    expect(d.rows().map((r) => r.label)).toEqual(['Summary', 'Ball', 'Camera target', 'Camera']);
  });

  it('follows the object selection, and a channel gaining its first key or losing its last', () => {
    const d = ballSheet();
    d.session.select([TARGET]);
    expect(d.rows().map((r) => r.label)).toEqual(['Summary', 'Camera target', 'Camera target Translate']);
    d.setAllExpanded(true);
    d.session.setFrame(10);
    d.session.keyChannels(TARGET, [1]);
    expect(d.rows().map((r) => r.label)).toContain('Camera target Translate Y');
    d.session.history.undo();
    expect(d.rows().map((r) => r.label)).not.toContain('Camera target Translate Y');
  });

  it('a row above channels merges their keys on one frame into one diamond', () => {
    const d = ballSheet();
    expect(columnFrames(d, 'Summary')).toEqual(BALL_FRAMES);
    expect(columnFrames(d, 'Ball')).toEqual(BALL_FRAMES);
    expect(columnFrames(d, 'Ball Translate')).toEqual([0, 12, 24, 36, 48]);
    const summary = d.columns(row(d, 'Summary'));
    // Frame 0: Translate X and Y, Scale X, Y and Z.
    expect(summary.keys(0)).toBe(5);
    expect(summary.keys(BALL_FRAMES.indexOf(9))).toBe(3);
    // Clicking the merged diamond at 12 stands for Translate Y's key and the three scale keys there.
    const hit = d.diamondAt(rowIndex(d, 'Summary') + 0.5, 12.3, 0.5)!;
    expect(hit.frame).toBe(12);
    expect([...hit.ids].sort((a, b) => a - b)).toEqual([6, 12, 21, 30]);
    expect(d.diamondAt(rowIndex(d, 'Summary'), 13, 0.5)).toBeNull();
    expect(d.diamondAt(rowIndex(d, 'Ball Translate'), 9, 0.5)).toBeNull();
  });

  it('draws a hold where every segment spanning the gap holds its value: CONSTANT, or equal values on a flat curve', () => {
    const d = cubeSheet({
      TRANSLATE_X: [[0, 1, 'CONSTANT'], [10, 2, 'LINEAR'], [20, 2], [30, 5]],
      TRANSLATE_Y: [[0, 0, 'LINEAR'], [20, 1, 'CONSTANT'], [30, 1]],
      SCALE_X: [[0, 1, 'CONSTANT'], [10, 2]],
      SCALE_Y: [[0, 1, 'CONSTANT'], [5, 1, 'CONSTANT'], [10, 3]],
    });
    d.setAllExpanded(true);
    const x = d.columns(row(d, 'Cube Translate X'));
    expect([0, 1, 2, 3].map((i) => x.holdsAfter(i))).toEqual([true, true, false, false]);
    expect([0, 1, 2, 3].map((i) => x.nonBezierAfter(i))).toEqual([true, true, false, false]);
    expect(d.columns(row(d, 'Cube Translate Y')).holdsAfter(1)).toBe(true);
    // In the group, Y's linear ramp spans 0–20 and X rises from 20 to 30: no gap holds in every channel.
    const translate = d.columns(row(d, 'Cube Translate'));
    expect(translate.frames()).toEqual([0, 10, 20, 30]);
    expect([0, 1, 2].map((i) => translate.holdsAfter(i))).toEqual([false, false, false]);
    expect(translate.spans(0)).toBe(2);
    // Both scale channels hold from 0 to 10, Y's hold split at 5: the group holds across both gaps.
    const scale = d.columns(row(d, 'Cube Scale'));
    expect(scale.frames()).toEqual([0, 5, 10]);
    expect([scale.holdsAfter(0), scale.holdsAfter(1)]).toEqual([true, true]);
  });

  it('merging keeps every key, spans each gap with the segments across it and holds only where all of them hold', () => {
    const channel = fc.uniqueArray(fc.integer({ min: -30, max: 30 }), { minLength: 1, maxLength: 8 }).chain((fs) =>
      fc.tuple(
        fc.constant(fs.sort((a, b) => a - b)),
        fc.array(fc.constantFrom<Interpolation>('BEZIER', 'LINEAR', 'CONSTANT'), { minLength: fs.length, maxLength: fs.length }),
        fc.array(fc.integer({ min: 0, max: 2 }), { minLength: fs.length, maxLength: fs.length }),
      ),
    );
    fc.assert(
      fc.property(fc.array(channel, { minLength: 1, maxLength: 5 }), fc.integer({ min: 1, max: 4 }), (specs, split) => {
        let id = 1;
        const channels = specs.map(([fs, interpolations, values]) =>
          createChannel('TRANSLATE_X', fs.map((f, i) => createKeyframe(id++, f, values[i]!, { interpolation: interpolations[i]!, handle: 'VECTOR' })), 'CONSTANT'),
        );
        const selection = new Set([1, 3, 4, 8]);
        const parts = channels.map((c) => KeyColumns.ofChannel(c));
        const merged = KeyColumns.merge(parts);
        // Merging in two steps (groups, then the object) gives the same as at once.
        expect(KeyColumns.merge([KeyColumns.merge(parts.slice(0, split)), KeyColumns.merge(parts.slice(split))])).toEqual(merged);
        const selected = SelectedColumns.count(merged, channels, selection);
        const union = [...new Set(channels.flatMap((c) => c.keys.map((k) => k.frame)))].sort((a, b) => a - b);
        expect(merged.frames()).toEqual(union);
        union.forEach((f, j) => {
          const on = channels.flatMap((c) => c.keys.filter((k) => k.frame === f));
          expect(merged.keys(j)).toBe(on.length);
          expect(selected.selected(j)).toBe(on.filter((k) => selection.has(k.id)).length);
          if (j === union.length - 1) return;
          // The segments across the gap from f to the next frame: whether each holds, is not Bezier, has both keys selected.
          const across = channels.flatMap((c) => {
            const i = c.keys.findIndex((k, n) => k.frame <= f && (c.keys[n + 1]?.frame ?? -Infinity) >= union[j + 1]!);
            if (i < 0) return [];
            const [a, b] = [c.keys[i]!, c.keys[i + 1]!];
            const holds = a.interpolation === 'CONSTANT' || (a.value === b.value && (a.interpolation !== 'BEZIER' || (a.outTangent.y === 0 && b.inTangent.y === 0)));
            return [{ holds, nonBezier: a.interpolation !== 'BEZIER', selected: selection.has(a.id) && selection.has(b.id) }];
          });
          expect(merged.spans(j)).toBe(across.length);
          const all = (test: (s: (typeof across)[number]) => boolean) => across.length > 0 && across.every(test);
          expect(merged.holdsAfter(j)).toBe(all((s) => s.holds));
          expect(merged.nonBezierAfter(j)).toBe(all((s) => s.nonBezier));
          expect(selected.allSelectedAfter(merged, j)).toBe(across.every((s) => s.selected));
        });
      }),
    );
  });
});

describe('dope sheet selection', () => {
  it('is the graph editor’s key selection: a key selected in one is selected in the other', () => {
    const d = ballSheet();
    const hit = d.diamondAt(rowIndex(d, 'Ball Translate'), 24, 0.5)!;
    d.select(hit.ids, 'replace');
    expect(new GraphSession(d.keys).selectedKeys().map((s) => [s.curve.name, [...s.ids]])).toEqual([['2:1', [7]]]);
    d.keys.select([20], 'add');
    const ball = scene(d).requireObject(BALL);
    expect(d.selectedKeys().map((s) => [ball.slots[s.channel as number]!.type, [...s.keyIds]])).toEqual([
      ['TRANSLATE_Y', [7]],
      ['SCALE_X', [20]],
    ]);
    expect(d.selected(row(d, 'Summary')).selected(BALL_FRAMES.indexOf(9))).toBe(1);
  });

  it('Shift+click adds a merged diamond’s keys, or removes them when all are selected', () => {
    const d = ballSheet();
    const twelve = d.diamondAt(rowIndex(d, 'Ball'), 12, 0.5)!.ids;
    d.select([6], 'replace');
    d.toggle(twelve);
    expect(d.keys.selection.size).toBe(4);
    d.toggle(twelve);
    expect(d.keys.selection.size).toBe(0);
  });

  it('selects by box, by column, all, and before or after the current frame', () => {
    const d = ballSheet();
    d.setAllExpanded(true);
    // A box over the Translate Y and Scale X rows, frames 10 to 20.
    const y = rowIndex(d, 'Ball Translate Y');
    const sx = rowIndex(d, 'Ball Scale X');
    expect(sx).toBe(y + 2);
    d.select(d.keysInBox(10, 20, y + 0.3, sx + 0.7), 'replace');
    // The Scale group's row lies between them: its keys count, those of its three channels.
    expect([...d.keys.selection].sort((a, b) => a - b)).toEqual([6, 12, 13, 14, 21, 22, 23, 30, 31, 32]);
    // Rows whose middle the box misses are left out.
    expect(d.keysInBox(10, 20, y + 0.6, y + 0.9)).toEqual([]);

    d.setOnlySelected(false);
    expect(d.keysOnFrame(48).sort((a, b) => a - b)).toEqual([4, 9, 39, 42]);
    d.selectAll();
    expect(d.keys.selection.size).toBe(2 + 5 + 27 + 2 + 2);
    d.session.setFrame(24);
    d.selectSide('before');
    const before = [...d.keys.selection].map((id) => keyFrame(d, id));
    expect(Math.max(...before)).toBe(24);
    expect(before).toHaveLength(1 + 3 + 5 * 3 + 1 + 1);
    d.selectSide('after');
    expect(Math.min(...[...d.keys.selection].map((id) => keyFrame(d, id)))).toBe(24);
  });
});

/** The frame of the key with this id, wherever it is. */
function keyFrame(d: DopeSheetSession, id: number): number {
  for (const o of scene(d).objects) for (const c of o.channels) for (const k of c.keys) if (k.id === id) return k.frame;
  throw new Error(`no key ${id}`);
}

describe('dope sheet edits', () => {
  it('moves the selected keys by whole frames while snapping, one undo step, live while dragging', () => {
    const d = ballSheet();
    const start = writeScene(scene(d));
    d.select(d.keysInBox(9, 15, 0.2, 0.8), 'replace');
    const drag = d.beginMove();
    drag.update(2.4, false);
    expect(frames(d, BALL, 'SCALE_X')).toEqual([0, 11, 14, 17, 19, 33, 36, 39, 43]);
    drag.update(5.3, false);
    expect(frames(d, BALL, 'SCALE_X')).toEqual([0, 14, 17, 20, 19, 33, 36, 39, 43].sort((a, b) => a - b));
    expect(frames(d, BALL, 'TRANSLATE_Y')).toEqual([0, 17, 24, 36, 48]);
    drag.commit();
    // Fine (Shift): where the pointer puts them.
    const fine = d.beginMove();
    fine.update(0.25, true);
    fine.commit();
    expect(frames(d, BALL, 'TRANSLATE_Y')).toEqual([0, 17.25, 24, 36, 48]);
    d.session.history.undo();
    d.session.history.undo();
    expect(writeScene(scene(d))).toBe(start);
    expect(d.session.history.canUndo).toBe(false);
  });

  it('refuses keys that would land on one frame, with the reason, keeping the last position', () => {
    const d = ballSheet();
    const start = writeScene(scene(d));
    d.select([6], 'replace');
    const drag = d.beginMove();
    drag.update(12, false);
    expect(d.keys.message).toMatch(/Ball.*TRANSLATE_Y: two keys on frame 24/);
    expect(writeScene(scene(d))).toBe(start);
    drag.update(8, false);
    expect(d.keys.message).toBeNull();
    drag.update(12, false);
    expect(frames(d, BALL, 'TRANSLATE_Y')).toEqual([0, 20, 24, 36, 48]);
    drag.commit();
    d.session.history.undo();
    expect(writeScene(scene(d))).toBe(start);

    // Refused from the start: nothing to undo.
    const refused = d.beginMove();
    refused.update(12, false);
    refused.commit();
    expect(d.session.history.canUndo).toBe(false);
  });

  it('a cancelled drag, or one that ends where it began, leaves the scene as it was and nothing to undo', () => {
    const d = ballSheet();
    const start = writeScene(scene(d));
    d.selectAll();
    const drag = d.beginMove();
    drag.update(7, false);
    expect(frames(d, BALL, 'TRANSLATE_Y')[0]).toBe(7);
    drag.cancel();
    expect(writeScene(scene(d))).toBe(start);
    const back = d.beginMove();
    back.update(7, false);
    back.update(0.2, false);
    back.commit();
    expect(writeScene(scene(d))).toBe(start);
    expect(d.session.history.canUndo).toBe(false);
  });

  it('scales in time about the current frame, handles with their keys, landing on whole frames while snapping', () => {
    const d = ballSheet();
    d.session.setFrame(12);
    d.select(ids(d, BALL, 'TRANSLATE_Y'), 'replace');
    const [, k12] = scene(d).requireObject(BALL).channel('TRANSLATE_Y').keys;
    const drag = d.beginScale();
    drag.update(2, false);
    expect(frames(d, BALL, 'TRANSLATE_Y')).toEqual([-12, 12, 36, 60, 84]);
    // The free key at 12 keeps its shape in the new timing: tangents twice as long in time, as high.
    const scaled = scene(d).requireObject(BALL).channel('TRANSLATE_Y').keys[1]!;
    expect(scaled.inTangent).toEqual({ x: k12!.inTangent.x * 2, y: k12!.inTangent.y });
    drag.update(1.5, false);
    // 1.5 times: 0 → -6, 24 → 30, 36 → 48, 48 → 66.
    expect(frames(d, BALL, 'TRANSLATE_Y')).toEqual([-6, 12, 30, 48, 66]);
    drag.commit();
    d.session.history.undo();

    d.select(ids(d, BALL, 'SCALE_Y'), 'replace');
    const snapped = d.beginScale();
    snapped.update(1.25, false);
    // 1.25 times about 12: 9 → 8.25, 15 → 15.75, 19 → 20.75, … each on its nearest frame.
    expect(frames(d, BALL, 'SCALE_Y')).toEqual([-3, 8, 12, 16, 21, 38, 42, 46, 51]);
    snapped.update(1.25, true);
    expect(frames(d, BALL, 'SCALE_Y')).toEqual([-3, 8.25, 12, 15.75, 20.75, 38.25, 42, 45.75, 50.75]);
    snapped.commit();
    expect(d.session.history.undoLabel).toBe('Scale keys in time');
  });

  it('a scale through the current frame is refused: the keys stay where the last scale put them', () => {
    const d = ballSheet();
    d.session.setFrame(24);
    d.select(ids(d, BALL, 'TRANSLATE_Y'), 'replace');
    const drag = d.beginScale();
    drag.update(0.5, false);
    expect(frames(d, BALL, 'TRANSLATE_Y')).toEqual([12, 18, 24, 30, 36]);
    drag.update(-1 / 3, false);
    expect(d.keys.message).toMatch(/time scale must be a positive/);
    expect(frames(d, BALL, 'TRANSLATE_Y')).toEqual([12, 18, 24, 30, 36]);
    drag.cancel();
  });

  it('extends: moves the selected keys on the pointer’s side of the current frame only', () => {
    const d = ballSheet();
    d.session.setFrame(24);
    d.select(ids(d, BALL, 'TRANSLATE_Y'), 'replace');
    const after = d.beginExtend('after');
    after.update(4, false);
    expect(frames(d, BALL, 'TRANSLATE_Y')).toEqual([0, 12, 28, 40, 52]);
    after.commit();
    const before = d.beginExtend('before');
    before.update(-3, false);
    expect(frames(d, BALL, 'TRANSLATE_Y')).toEqual([-3, 9, 28, 40, 52]);
    before.commit();
  });

  it('duplicates the selected keys, the copies following the pointer and selected; one undo step', () => {
    const d = ballSheet();
    const start = writeScene(scene(d));
    d.select([6, 7], 'replace');
    const drag = d.beginDuplicate();
    drag.update(0.3, false);
    expect(frames(d, BALL, 'TRANSLATE_Y')).toEqual([0, 12, 24, 36, 48]);
    drag.update(2, false);
    expect(frames(d, BALL, 'TRANSLATE_Y')).toEqual([0, 12, 14, 24, 26, 36, 48]);
    const copies = ids(d, BALL, 'TRANSLATE_Y').filter((id) => id !== 6 && id !== 7 && ![5, 8, 9].includes(id));
    expect([...d.keys.selection].sort()).toEqual(copies.sort());
    // Copies landing on keys are refused.
    drag.update(12, false);
    expect(d.keys.message).toMatch(/two keys on frame (24|36)/);
    drag.commit();
    expect(frames(d, BALL, 'TRANSLATE_Y')).toEqual([0, 12, 14, 24, 26, 36, 48]);
    d.session.history.undo();
    expect(writeScene(scene(d))).toBe(start);

    // Cancelled: no copies, and the originals are selected again.
    d.select([6, 7], 'replace');
    const cancelled = d.beginDuplicate();
    cancelled.update(3, false);
    cancelled.cancel();
    expect(writeScene(scene(d))).toBe(start);
    expect([...d.keys.selection]).toEqual([6, 7]);
  });

  it('deletes the selected keys, one undo step', () => {
    const d = ballSheet();
    d.select(d.diamondAt(rowIndex(d, 'Ball'), 12, 0.5)!.ids, 'replace');
    d.deleteSelected();
    expect(frames(d, BALL, 'TRANSLATE_Y')).toEqual([0, 24, 36, 48]);
    expect(frames(d, BALL, 'SCALE_Z')).not.toContain(12);
    expect(d.keys.selection.size).toBe(0);
    d.session.history.undo();
    expect(frames(d, BALL, 'SCALE_Z')).toContain(12);
  });

  it('pastes onto the selected objects at the current frame, each key onto its kind of channel', () => {
    const d = ballSheet();
    d.select([6, 7, 21], 'replace');
    d.copy();
    d.session.select([TARGET, CAMERA]);
    d.session.setFrame(30);
    d.paste();
    // One step; a locator and a camera have no scale, so only the height is pasted, onto both.
    expect(frames(d, TARGET, 'TRANSLATE_Y')).toEqual([30, 42]);
    expect(frames(d, CAMERA, 'TRANSLATE_Y')).toEqual([30, 42]);
    expect(d.keys.selection.size).toBe(4);
    d.session.history.undo();
    expect(frames(d, TARGET, 'TRANSLATE_Y')).toEqual([]);

    // Keys of several objects go back onto those of them that are selected.
    d.setOnlySelected(false);
    d.select([6, 38], 'replace');
    d.copy();
    d.session.select([TARGET]);
    d.session.setFrame(6);
    d.paste();
    expect(frames(d, TARGET, 'TRANSLATE_X')).toEqual([0, 6, 48]);
    expect(frames(d, BALL, 'TRANSLATE_Y')).toEqual([0, 12, 24, 36, 48]);
    d.session.select([]);
    d.paste();
    expect(d.keys.message).toBe('Select the objects the keys were copied from');
  });

  it('inserts time at the current frame in the objects shown; removing too much is refused', () => {
    const d = ballSheet();
    d.session.setFrame(24);
    d.insertTime(10);
    expect(frames(d, BALL, 'TRANSLATE_Y')).toEqual([0, 12, 34, 46, 58]);
    expect(frames(d, BALL, 'SCALE_X')).toEqual([0, 9, 12, 15, 19, 43, 46, 49, 53]);
    // Only the ball is shown: the camera's keys stay.
    expect(frames(d, CAMERA, 'TRANSLATE_X')).toEqual([0, 48]);
    d.session.history.undo();
    d.insertTime(-15);
    expect(d.keys.message).toMatch(/removing 15 frames at frame 24/);
    expect(frames(d, BALL, 'TRANSLATE_Y')).toEqual([0, 12, 24, 36, 48]);
  });

  it('forgets its rows and clipboard when another document opens', () => {
    const d = ballSheet();
    d.select([6], 'replace');
    d.copy();
    d.session.open(readScene(readFileSync('examples/bouncing-ball.apg.xml', 'utf8')), 'again');
    expect(d.canPaste).toBe(false);
    expect(d.keys.selection.size).toBe(0);
    expect(d.rows().map((r) => r.label)).toEqual(['Summary']);
  });
});
