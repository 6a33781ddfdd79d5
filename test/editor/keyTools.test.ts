import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import type { ChannelType } from '../../src/core/types.js';
import { readScene } from '../../src/io/readScene.js';
import { writeScene } from '../../src/io/writeScene.js';
import {
  DopeSheetSession,
  DopeSheetTool,
  EditorSession,
  GraphSession,
  GraphTool,
  KeyEditing,
  KeyTransformTool,
  type KeyStroke,
  type ToolPointer,
} from '../../src/editor/index.js';

const BALL = 2;
const TARGET = 37;

/** The bouncing ball with the ball selected, its graph editor showing the height alone and its dope sheet, both 800 × 300. */
function ball() {
  const session = new EditorSession(readScene(readFileSync('examples/bouncing-ball.apg.xml', 'utf8')), 'ball');
  session.select([BALL]);
  const keys = new KeyEditing(session);
  const graph = new GraphSession(keys);
  graph.view.width = 800;
  graph.view.height = 300;
  graph.toggleShown(`${BALL}:1`, true);
  graph.frameAll();
  const dopeSheet = new DopeSheetSession(keys);
  Object.assign(dopeSheet.view, { width: 800, height: 300 });
  dopeSheet.view.fit(0, 48);
  return { session, keys, graph, dopeSheet, start: writeScene(session.scene) };
}

const channel = (session: EditorSession, type: ChannelType, id = BALL) => session.scene.requireObject(id).channel(type);
const frames = (session: EditorSession, type: ChannelType, id = BALL) => channel(session, type, id).keys.map((k) => k.frame);
const values = (session: EditorSession, type: ChannelType) => channel(session, type).keys.map((k) => k.value);

const NONE = { shiftKey: false, ctrlKey: false, metaKey: false, altKey: false };
const at = (x: number, y: number, extra: Partial<ToolPointer> = {}): ToolPointer => ({ x, y, button: 0, ...NONE, ...extra });
const key = (text: string): KeyStroke => ({ key: text, code: '', ...NONE });

describe('the graph editor’s pointer tool', () => {
  it('a press on a key points; past the slop it drags the selected keys, one undo step; a cancel leaves them', () => {
    const { session, graph, start } = ball();
    const tool = new GraphTool(graph, { changed: () => {}, contextMenu: () => {} });
    const k = channel(session, 'TRANSLATE_Y').keys[1]!;
    const p = { x: graph.view.x(k.frame), y: graph.view.y(k.value) };
    tool.down(at(p.x, p.y));
    expect(tool.state).toBe('pointing');
    expect([...graph.selection]).toEqual([k.id]);
    tool.move(at(p.x + 1, p.y + 1));
    expect(tool.state).toBe('pointing');
    expect(session.history.dragging).toBe(false);
    const dx = 4 / graph.view.scale.frames;
    tool.move(at(p.x + dx, p.y));
    expect(tool.state).toBe('dragging');
    expect(frames(session, 'TRANSLATE_Y')[1]).toBe(k.frame + 4);
    tool.up(at(p.x + dx, p.y));
    expect(tool.state).toBe('idle');
    expect(session.history.undoLabel).toBe('Move keys');
    session.history.undo();
    expect(writeScene(session.scene)).toBe(start);

    tool.down(at(p.x, p.y));
    tool.move(at(p.x + dx, p.y));
    tool.cancel();
    expect(tool.state).toBe('idle');
    expect(writeScene(session.scene)).toBe(start);
    expect(session.history.canUndo).toBe(false);
  });

  it('an undo in the middle of a drag leaves the tool idle, and the next press starts afresh', () => {
    const { session, graph, start } = ball();
    const tool = new GraphTool(graph, { changed: () => {}, contextMenu: () => {} });
    const k = channel(session, 'TRANSLATE_Y').keys[2]!;
    const p = { x: graph.view.x(k.frame), y: graph.view.y(k.value) };
    tool.down(at(p.x, p.y));
    tool.move(at(p.x + 20, p.y));
    session.history.undo();
    expect(tool.state).toBe('idle');
    expect(writeScene(session.scene)).toBe(start);
    tool.move(at(p.x + 40, p.y));
    expect(writeScene(session.scene)).toBe(start);
  });

  it('a press in empty space boxes; the release selects the keys inside, Shift adding', () => {
    const { session, graph } = ball();
    const overlays: string[] = [];
    const tool = new GraphTool(graph, { changed: (what) => overlays.push(what), contextMenu: () => {} });
    const keys = channel(session, 'TRANSLATE_Y').keys;
    // A box around the keys at frames 12 and 24, from above them (no key lies there).
    const [x0, x1] = [graph.view.x(10), graph.view.x(26)];
    tool.down(at(x0, 2));
    expect(tool.state).toBe('boxing');
    tool.move(at(x1, 298));
    expect(tool.box).toEqual({ x0, y0: 2, x1, y1: 298 });
    tool.up(at(x1, 298));
    expect(tool.box).toBeNull();
    expect([...graph.selection].sort()).toEqual([keys[1]!.id, keys[2]!.id].sort());
    expect(overlays.every((w) => w === 'overlay')).toBe(true);
    const x48 = graph.view.x(48);
    tool.down(at(x48 - 10, 2, { shiftKey: true }));
    tool.move(at(x48 + 10, 298, { shiftKey: true }));
    tool.up(at(x48 + 10, 298));
    expect(graph.selection.size).toBe(3);
  });

  it('the right button selects the key under it and opens the menu where it is released; Ctrl+click inserts; the middle button pans', () => {
    const { session, graph } = ball();
    const menus: { x: number; y: number }[] = [];
    const tool = new GraphTool(graph, { changed: () => {}, contextMenu: (p) => menus.push({ x: p.x, y: p.y }) });
    const k = channel(session, 'TRANSLATE_Y').keys[3]!;
    const p = { x: graph.view.x(k.frame), y: graph.view.y(k.value) };
    tool.down(at(p.x, p.y, { button: 2 }));
    expect([...graph.selection]).toEqual([k.id]);
    expect(menus).toEqual([]);
    tool.up(at(p.x + 2, p.y, { button: 2 }));
    expect(menus).toEqual([{ x: p.x + 2, y: p.y }]);

    graph.setActive(`${BALL}:1`);
    tool.down(at(graph.view.x(30), 5, { ctrlKey: true }));
    expect(tool.state).toBe('idle');
    expect(frames(session, 'TRANSLATE_Y')).toContain(30);

    const before = graph.view.frameStart;
    tool.down(at(100, 100, { button: 1 }));
    tool.move(at(150, 100, { button: 1 }));
    tool.up(at(150, 100, { button: 1 }));
    expect(graph.view.frameStart).toBeCloseTo(before - 50 * graph.view.scale.frames, 9);
  });
});

describe('the dope sheet’s pointer tool', () => {
  const layout = { diamond: 5.5, reach: 7.5, disclosureEnd: () => 30 };

  it('a click on a diamond selects its keys alone; a drag moves the selected keys by whole frames, one undo step', () => {
    const { session, dopeSheet, keys, start } = ball();
    const tool = new DopeSheetTool(dopeSheet, layout, () => {});
    const v = dopeSheet.view;
    const rowY = (label: string) => v.rowTop(dopeSheet.rows().findIndex((r) => r.label === label)) + v.rowHeight / 2;
    dopeSheet.selectAll();
    tool.down(at(v.x(12), rowY('Ball Translate')));
    expect(tool.state).toBe('pointing');
    // On a selected diamond the selection stays until the release shows it was a click.
    expect(keys.selection.size).toBeGreaterThan(1);
    tool.up();
    expect([...keys.selection]).toEqual(dopeSheet.keysOn(dopeSheet.rows().find((r) => r.label === 'Ball Translate')!, 12));

    tool.down(at(v.x(12), rowY('Ball Translate')));
    tool.move(at(v.x(15.2), rowY('Ball Translate')));
    expect(tool.state).toBe('dragging');
    expect(frames(session, 'TRANSLATE_Y')).toEqual([0, 15, 24, 36, 48]);
    tool.up();
    session.history.undo();
    expect(writeScene(session.scene)).toBe(start);
  });

  it('Alt+click selects a column; a box selects what it touches; the ruler scrubs', () => {
    const { session, dopeSheet, keys } = ball();
    const tool = new DopeSheetTool(dopeSheet, layout, () => {});
    const v = dopeSheet.view;
    tool.down(at(v.x(24), v.rowTop(1) + 2, { altKey: true }));
    expect(tool.state).toBe('idle');
    expect(keys.selection.size).toBe(dopeSheet.keysOnFrame(24).length);
    tool.down(at(v.x(30), v.rowTop(0) + 1));
    expect(tool.state).toBe('boxing');
    tool.move(at(v.x(37), v.rowTop(1) + 3));
    tool.up();
    expect([...keys.selection].sort()).toEqual(dopeSheet.keysInBox(v.frameAt(v.x(30) - 5.5), v.frameAt(v.x(37) + 5.5), 0, v.rowAt(v.rowTop(1) + 3 + 5.5)).sort());
    expect(keys.selection.size).toBeGreaterThan(0);
    tool.down(at(v.x(20.4), 5));
    expect(tool.state).toBe('scrubbing');
    tool.move(at(v.x(31.3), 5));
    tool.up();
    expect(session.frame).toBe(31);
  });
});

describe('the key editors’ modal transforms', () => {
  it('in the dope sheet, S 2 Enter scales the selected keys twice as long about the current frame, and the readout says so', () => {
    const { session, dopeSheet, keys } = ball();
    session.setFrame(12);
    keys.select(channel(session, 'TRANSLATE_Y').keys.map((k) => k.id), 'replace');
    const start = { x: dopeSheet.view.x(30), y: 100 };
    const tool = new KeyTransformTool(dopeSheet.beginTransform('scale', start)!, start);
    tool.move({ x: dopeSheet.view.x(21), y: 100 }, false);
    // The pointer: half as far from frame 12 as where it started.
    expect(tool.readout).toBe('Scale: 0.5');
    expect(frames(session, 'TRANSLATE_Y')).toEqual([6, 12, 18, 24, 30]);
    tool.key(key('2'));
    expect(tool.readout).toBe('Scale: 2');
    expect(frames(session, 'TRANSLATE_Y')).toEqual([-12, 12, 36, 60, 84]);
    // Y means nothing in time alone.
    expect(tool.key(key('y'))).toBe(false);
    tool.commit();
    expect(frames(session, 'TRANSLATE_Y')).toEqual([-12, 12, 36, 60, 84]);
    expect(session.history.undoLabel).toBe('Scale keys in time');
  });

  it('in the dope sheet, G -3.5 moves exactly, not snapped; E moves the pointer’s side; Shift+D moves copies', () => {
    const { session, dopeSheet, keys, start: scene } = ball();
    keys.select(channel(session, 'TRANSLATE_Y').keys.map((k) => k.id), 'replace');
    const start = { x: dopeSheet.view.x(20), y: 100 };
    const move = new KeyTransformTool(dopeSheet.beginTransform('move', start)!, start);
    for (const c of ['3', '.', '5', '-']) move.key(key(c));
    expect(move.readout).toBe('Move: -3.5 frames');
    expect(frames(session, 'TRANSLATE_Y')).toEqual([-3.5, 8.5, 20.5, 32.5, 44.5]);
    move.key(key('Backspace'));
    move.key(key('Backspace'));
    expect(frames(session, 'TRANSLATE_Y')).toEqual([-3, 9, 21, 33, 45]);
    move.cancel();
    expect(writeScene(session.scene)).toBe(scene);

    session.setFrame(24);
    const after = { x: dopeSheet.view.x(30), y: 100 };
    const extend = new KeyTransformTool(dopeSheet.beginTransform('extend', after)!, after);
    extend.key(key('6'));
    extend.commit();
    expect(frames(session, 'TRANSLATE_Y')).toEqual([0, 12, 30, 42, 54]);

    keys.select([channel(session, 'TRANSLATE_Y').keys[1]!.id], 'replace');
    const duplicate = new KeyTransformTool(dopeSheet.beginTransform('duplicate', after)!, after);
    duplicate.key(key('2'));
    duplicate.commit();
    expect(frames(session, 'TRANSLATE_Y')).toEqual([0, 12, 14, 30, 42, 54]);
    expect(dopeSheet.beginTransform('rotate', after)).toBeNull();
  });

  it('in the graph editor, G moves in time and value, X and Y keep it to one, and typed amounts are exact', () => {
    const { session, graph, keys, start: scene } = ball();
    const [k0, k1] = channel(session, 'TRANSLATE_Y').keys;
    keys.select([k1!.id], 'replace');
    const v = graph.view;
    const start = { x: v.x(k1!.frame), y: v.y(k1!.value) };
    const tool = new KeyTransformTool(graph.beginTransform('move', start)!, start);
    tool.move({ x: start.x + 3 / v.scale.frames, y: start.y - 0.5 / v.scale.values }, true);
    expect(frames(session, 'TRANSLATE_Y')[1]).toBeCloseTo(k1!.frame + 3, 9);
    expect(values(session, 'TRANSLATE_Y')[1]).toBeCloseTo(k1!.value + 0.5, 9);
    tool.key(key('y'));
    expect(frames(session, 'TRANSLATE_Y')[1]).toBe(k1!.frame);
    expect(values(session, 'TRANSLATE_Y')[1]).toBeCloseTo(k1!.value + 0.5, 9);
    tool.key(key('1'));
    tool.key(key('.'));
    tool.key(key('5'));
    expect(tool.readout).toBe('Move in value: 1.5');
    expect(values(session, 'TRANSLATE_Y')[1]).toBe(k1!.value + 1.5);
    tool.key(key('x'));
    expect(tool.readout).toBe('Move in time: 1.5 frames');
    expect(frames(session, 'TRANSLATE_Y')[1]).toBe(k1!.frame + 1.5);
    expect(values(session, 'TRANSLATE_Y')[1]).toBe(k1!.value);
    tool.commit();
    expect(channel(session, 'TRANSLATE_Y').keys[0]).toMatchObject({ frame: k0!.frame, value: k0!.value });
    session.history.undo();
    expect(writeScene(session.scene)).toBe(scene);
  });

  it('in the graph editor, S scales about the current frame and the keys’ middle value; R turns them on screen', () => {
    const { session, graph, keys } = ball();
    session.setFrame(12);
    const [, k1, k2] = channel(session, 'TRANSLATE_Y').keys;
    keys.select([k1!.id, k2!.id], 'replace');
    const middle = (k1!.value + k2!.value) / 2;
    const scale = new KeyTransformTool(graph.beginTransform('scale', { x: 400, y: 100 })!, { x: 400, y: 100 });
    scale.key(key('1'));
    scale.key(key('.'));
    scale.key(key('5'));
    const scaled = channel(session, 'TRANSLATE_Y').keys;
    expect([scaled[1]!.frame, scaled[2]!.frame]).toEqual([12, 30]);
    expect(scaled[1]!.value).toBeCloseTo(middle + 1.5 * (k1!.value - middle), 9);
    expect(scaled[2]!.value).toBeCloseTo(middle + 1.5 * (k2!.value - middle), 9);
    // In value alone (Y): the frames stay.
    scale.key(key('y'));
    expect(frames(session, 'TRANSLATE_Y').slice(1, 3)).toEqual([12, 24]);
    expect(scale.readout).toBe('Scale in value: 1.5');
    scale.cancel();

    // A half turn on screen about the middle of the two keys swaps their places.
    const v = graph.view;
    const rotate = new KeyTransformTool(graph.beginTransform('rotate', { x: 400, y: 100 })!, { x: 400, y: 100 });
    for (const c of ['1', '8', '0']) rotate.key(key(c));
    expect(rotate.readout).toBe('Rotate: 180°');
    const turned = (id: number) => channel(session, 'TRANSLATE_Y').keys.find((k) => k.id === id)!;
    expect(turned(k1!.id).frame).toBeCloseTo(k2!.frame, 6);
    expect(turned(k1!.id).value).toBeCloseTo(k2!.value, 6);
    expect(turned(k2!.id).frame).toBeCloseTo(k1!.frame, 6);
    expect(turned(k2!.id).value).toBeCloseTo(k1!.value, 6);
    // A quarter turn keeps lengths on screen: the key 12 frames left of the middle goes below it by as many pixels.
    for (let i = 0; i < 3; i++) rotate.key(key('Backspace'));
    rotate.key(key('9'));
    rotate.key(key('0'));
    const quarter = channel(session, 'TRANSLATE_Y').keys.find((k) => k.id === k1!.id)!;
    const [pivotX, pivotY] = [v.x((k1!.frame + k2!.frame) / 2), v.y(middle)];
    const [dx, dy] = [v.x(k1!.frame) - pivotX, v.y(k1!.value) - pivotY];
    expect(v.x(quarter.frame) - pivotX).toBeCloseTo(dy, 6);
    expect(v.y(quarter.value) - pivotY).toBeCloseTo(-dx, 6);
    rotate.commit();
    expect(session.history.undoLabel).toBe('Rotate keys');
  });

  it('in the graph editor, E moves the keys on the pointer’s side in time, and Shift+D copies that follow', () => {
    const { session, graph, keys } = ball();
    session.setFrame(24);
    keys.select(channel(session, 'TRANSLATE_Y').keys.map((k) => k.id), 'replace');
    const left = { x: graph.view.x(5), y: 100 };
    const extend = new KeyTransformTool(graph.beginTransform('extend', left)!, left);
    extend.move({ x: graph.view.x(2), y: 140 }, false);
    expect(frames(session, 'TRANSLATE_Y')).toEqual([-3, 9, 21, 36, 48]);
    extend.commit();

    const k = channel(session, 'TRANSLATE_Y').keys[3]!;
    keys.select([k.id], 'replace');
    const duplicate = new KeyTransformTool(graph.beginTransform('duplicate', left)!, left);
    duplicate.key(key('4'));
    duplicate.commit();
    const after = channel(session, 'TRANSLATE_Y').keys;
    expect(after.map((x) => x.frame)).toEqual([-3, 9, 21, 36, 40, 48]);
    expect(after[4]!.value).toBe(k.value);
    expect([...keys.selection]).toEqual([after[4]!.id]);
  });
});

describe('the key editors share one clipboard and one message', () => {
  it('keys copied in the graph editor paste in the dope sheet, and the other way round', () => {
    const { session, graph, dopeSheet, keys } = ball();
    const height = channel(session, 'TRANSLATE_Y').keys;
    keys.select([height[1]!.id, height[2]!.id], 'replace');
    graph.copy();
    session.select([TARGET]);
    session.setFrame(30);
    expect(dopeSheet.canPaste).toBe(true);
    dopeSheet.paste();
    expect(frames(session, 'TRANSLATE_Y', TARGET)).toEqual([30, 42]);

    session.select([BALL]);
    keys.select([height[0]!.id], 'replace');
    dopeSheet.copy();
    session.setFrame(6);
    graph.paste();
    expect(frames(session, 'TRANSLATE_Y')).toEqual([0, 6, 12, 24, 36, 48]);
  });

  it('a refusal in one editor shows in both until an edit goes through, and a new document forgets it', () => {
    const { session, graph, dopeSheet, keys } = ball();
    const height = channel(session, 'TRANSLATE_Y').keys;
    keys.select([height[1]!.id], 'replace');
    const drag = dopeSheet.beginMove();
    drag.update(12, false);
    drag.cancel();
    expect(keys.message).toMatch(/two keys on frame 24/);
    expect(session.notices.refusal('keys')).toBe(keys.message);
    graph.snapSelected();
    expect(keys.message).toBeNull();
    graph.setFields({ frame: 24 });
    expect(keys.message).toMatch(/two keys on frame 24/);
    session.open(readScene(readFileSync('examples/bouncing-ball.apg.xml', 'utf8')), 'again');
    expect(keys.message).toBeNull();
    expect(keys.canPaste).toBe(false);
  });
});
