import { describe, expect, it } from 'vitest';
import {
  ACTIONS,
  AREAS,
  type AppContext,
  CONTEXT_MENUS,
  KEYMAPS,
  type KeyStroke,
  TransformInput,
  actionForKey,
  areasOf,
  keyEditorOf,
  matchesShortcut,
  shortcutsOf,
} from '../../src/editor/index.js';
import { MAX_NAME_LENGTH } from '../../src/core/limits.js';
import { SceneError } from '../../src/core/Scene.js';
import type { ChannelType } from '../../src/core/types.js';
import { headlessApp } from '../support/headlessApp.js';

const BALL = 2;
const FLOOR = 1;

/** A key press: `Alt+h`, `Shift+A`, `Ctrl+Space`, `x`, `Delete`. */
function stroke(text: string): KeyStroke {
  const parts = text.split('+');
  const key = parts.pop()!;
  return {
    key: key === 'Space' ? ' ' : key,
    code: key === 'Space' ? 'Space' : key.length === 1 ? `Key${key.toUpperCase()}` : key,
    ctrlKey: parts.includes('Ctrl'),
    metaKey: false,
    shiftKey: parts.includes('Shift'),
    altKey: parts.includes('Alt'),
  };
}

/** The actions' context without a UI; `popups` records the menus the actions open, `transforms` the G/R/S started. */
function headless() {
  const popups: { title: string; ids: readonly string[] }[] = [];
  const transforms: string[] = [];
  const app = headlessApp({
    showPopup: (title, ids) => popups.push({ title, ids }),
    transformObjects: async (kind) => {
      transforms.push(kind);
      return false;
    },
  });
  return { app, session: app.session, popups, transforms };
}

const press = (app: AppContext, text: string, scope?: 'graph' | 'dopesheet') => {
  const action = actionForKey(stroke(text), scope, app.session.keymap);
  if (action && action.enabled?.(app) !== false) action.run(app);
  return action?.id;
};

describe('keymaps', () => {
  it('no key means two things in one keymap in one area: of a key editor’s own actions, or of those that answer there too', () => {
    for (const { id: keymap } of KEYMAPS) {
      for (const area of AREAS) {
        const answering = ACTIONS.filter((a) => areasOf(a).includes(area));
        for (const own of [true, false]) {
          const actions = answering.filter((a) => (keyEditorOf(a) === area) === own);
          for (const a of actions) {
            for (const key of shortcutsOf(a, keymap)) {
              const others = actions.filter((b) => b !== a && shortcutsOf(b, keymap).some((k) => matchesShortcut(k, stroke(key))));
              expect(others.map((b) => b.id), `${keymap} ${area} ${key} of ${a.id}`).toEqual([]);
            }
          }
        }
      }
    }
  });

  it('Maya keeps the keys the editor had; Blender gives G, R, S, I, H, X and Shift+A their Blender meaning', () => {
    const maya = (text: string, scope?: 'graph' | 'dopesheet') => actionForKey(stroke(text), scope, 'maya')?.id;
    const blender = (text: string, scope?: 'graph' | 'dopesheet') => actionForKey(stroke(text), scope, 'blender')?.id;
    expect([maya('w'), maya('e'), maya('r'), maya('g'), maya('Shift+G'), maya('a'), maya('Delete')]).toEqual([
      'tool-translate',
      'tool-rotate',
      'tool-scale',
      'graph-editor',
      'dope-sheet',
      'frame-all',
      'delete',
    ]);
    expect([maya('x'), maya('i'), maya('h'), maya('Shift+A')]).toEqual([undefined, undefined, undefined, undefined]);
    expect([blender('g'), blender('r'), blender('s'), blender('i'), blender('Alt+i'), blender('h'), blender('Alt+h')]).toEqual([
      'transform-move',
      'transform-rotate',
      'transform-scale',
      'insert-key-menu',
      'delete-keys-at-frame',
      'hide-selected',
      'unhide-all',
    ]);
    expect([blender('x'), blender('Delete'), blender('Shift+A'), blender('a'), blender('w')]).toEqual(['delete-confirm', 'delete-confirm', 'add-menu', 'select-all', undefined]);
    // Both: Ctrl+Space maximises, F2 renames; over the docked editors their own keys still win.
    for (const keymap of ['maya', 'blender'] as const) {
      expect(actionForKey(stroke('Ctrl+Space'), undefined, keymap)?.id).toBe('maximise');
      expect(actionForKey(stroke('F2'), undefined, keymap)?.id).toBe('rename');
      expect(actionForKey(stroke('Space'), undefined, keymap)?.id).toBe('play');
    }
    expect(blender('x', 'graph')).toBe('keys-delete');
    expect(blender('g', 'dopesheet')).toBe('dopesheet-move');
  });

  it('the area under the pointer owns the keys: over a key editor the letters edit keys, never the objects', () => {
    for (const keymap of ['maya', 'blender'] as const) {
      const over = (text: string, area: 'graph' | 'dopesheet') => actionForKey(stroke(text), area, keymap)?.id;
      expect([over('g', 'graph'), over('s', 'graph'), over('r', 'graph'), over('e', 'graph'), over('Shift+D', 'graph')]).toEqual([
        'keys-move',
        'keys-scale',
        'keys-rotate',
        'keys-extend',
        'keys-duplicate',
      ]);
      expect([over('g', 'dopesheet'), over('s', 'dopesheet'), over('e', 'dopesheet'), over('Shift+D', 'dopesheet')]).toEqual([
        'dopesheet-move',
        'dopesheet-scale',
        'dopesheet-extend',
        'dopesheet-duplicate',
      ]);
      // What acts on objects does not answer there: no hiding, keying, parenting or deleting objects over keys.
      for (const area of ['graph', 'dopesheet'] as const) {
        for (const text of ['h', 'Alt+h', 'i', 'k', 'Ctrl+p', 'Shift+A', 'Delete', 'x', 'Ctrl+d', '1', 'f']) {
          const id = over(text, area);
          if (id !== undefined) expect(keyEditorOf(ACTIONS.find((a) => a.id === id)!), `${keymap} ${area} ${text}: ${id}`).toBe(area);
        }
        // What does not edit the scene answers everywhere.
        expect([over('Ctrl+z', area), over('Space', area), over('Ctrl+s', area), over('Ctrl+Space', area)]).toEqual(['undo', 'play', 'save', 'maximise']);
      }
    }
    // Blender's A selects every key over a key editor, and every object elsewhere.
    expect(actionForKey(stroke('a'), 'dopesheet', 'blender')?.id).toBe('dopesheet-select-all');
    expect(actionForKey(stroke('a'), 'graph', 'blender')?.id).toBe('keys-select-all');
    expect(actionForKey(stroke('a'), 'scene', 'blender')?.id).toBe('select-all');
    // Maya's A frames all there.
    expect(actionForKey(stroke('a'), 'dopesheet', 'maya')?.id).toBe('dopesheet-frame-all');
  });

  it('the keys run what the menus run: G starts a transform, I and X open their menus, H and Alt+H hide and unhide', () => {
    const { app, session, popups, transforms } = headless();
    session.setKeymap('blender');
    expect(press(app, 'g')).toBe('transform-move');
    expect(transforms).toEqual([]); // nothing selected: the action is disabled
    session.select([BALL]);
    press(app, 'g');
    press(app, 'r');
    expect(transforms).toEqual(['move', 'rotate']);
    press(app, 'i');
    press(app, 'x');
    press(app, 'Shift+A');
    expect(popups.map((p) => p.ids)).toEqual([
      // The ball is a sphere: it has a colour, no focal length or intensity.
      ['insert-key-location', 'insert-key-rotation', 'insert-key-scale', 'key-selected', 'insert-key-color'],
      ['delete'],
      CONTEXT_MENUS.empty,
    ]);
    expect(session.scene.object(BALL)).toBeDefined();

    session.select([BALL, FLOOR]);
    press(app, 'h');
    expect([session.scene.requireObject(BALL).visible, session.scene.requireObject(FLOOR).visible]).toEqual([false, false]);
    expect(session.selection.all).toEqual([]);
    press(app, 'Alt+h');
    expect([session.scene.requireObject(BALL).visible, session.scene.requireObject(FLOOR).visible]).toEqual([true, true]);
    expect([...session.selection.all].sort()).toEqual([FLOOR, BALL].sort());
    // Hiding was one step, unhiding another.
    session.history.undo();
    session.history.undo();
    expect(session.scene.requireObject(BALL).visible).toBe(true);
    expect(session.history.canUndo).toBe(false);
  });

  it('Insert Key: Location keys only the location; Alt+I removes the keys on the current frame', () => {
    const { app, session } = headless();
    session.setKeymap('blender');
    const ball = () => session.scene.requireObject(BALL);
    session.setFrame(7);
    session.select([BALL]);
    ACTIONS.find((a) => a.id === 'insert-key-location')!.run(app);
    const keyed = (c: ChannelType) => ball().channel(c).keys.some((k) => k.frame === 7);
    const keyedNames = () => ball().slots.map((s) => s.type).filter(keyed);
    expect(keyedNames()).toEqual(['TRANSLATE_X', 'TRANSLATE_Y', 'TRANSLATE_Z']);
    ACTIONS.find((a) => a.id === 'insert-key-scale')!.run(app);
    expect(keyed('SCALE_X') && keyed('SCALE_Z') && !keyed('ROTATE_X')).toBe(true);
    press(app, 'Alt+i');
    expect(keyedNames()).toEqual([]);
  });

  it('every context menu entry is an action of the list', () => {
    for (const ids of Object.values(CONTEXT_MENUS)) for (const id of ids) expect(ACTIONS.some((a) => a.id === id), id).toBe(true);
  });
});

describe('TransformInput: what keys mean during G, R, S', () => {
  it('an axis constrains, the same one again frees; digits, ".", "-" and Backspace type the amount', () => {
    const input = new TransformInput();
    expect([input.axis, input.value]).toEqual([null, null]);
    for (const k of ['x', '2']) expect(input.key(stroke(k))).toBe(true);
    expect([input.axis, input.value]).toEqual(['X', 2]);
    input.key(stroke('y'));
    input.key(stroke('y'));
    expect(input.axis).toBe(null);
    input.key(stroke('z'));
    for (const k of ['.', '5', '-']) input.key(stroke(k));
    expect([input.axis, input.typed, input.value]).toEqual(['Z', '-2.5', -2.5]);
    input.key(stroke('.'));
    expect(input.typed).toBe('-2.5');
    for (let i = 0; i < 3; i++) input.key(stroke('Backspace'));
    expect([input.typed, input.value]).toEqual(['-', null]);
    input.key(stroke('Backspace'));
    expect([input.typed, input.value]).toEqual(['', null]);
    // Keys that mean nothing here, and Ctrl or Alt with any key, change nothing.
    expect([input.key(stroke('q')), input.key(stroke('Ctrl+z')), input.key(stroke('Backspace'))]).toEqual([false, false, false]);
    expect(input.axis).toBe('Z');
    expect(input.describe('rotate')).toBe('Rotate about Z');
    input.key(stroke('3'));
    expect([input.describe('move'), new TransformInput().describe('scale')]).toEqual(['Move along Z: 3', 'Scale']);
  });
});

describe('renaming', () => {
  it('renames as one undo step; an empty name or one over the limit is refused with the reason and changes nothing', () => {
    const { session } = headless();
    session.rename(BALL, 'Bouncer');
    expect(session.scene.requireObject(BALL).name).toBe('Bouncer');
    const depth = session.history.savePoint().depth;
    expect(() => session.rename(BALL, '   ')).toThrow(new SceneError('a name may not be empty'));
    expect(() => session.rename(BALL, 'x'.repeat(MAX_NAME_LENGTH + 1))).toThrow(`at most ${MAX_NAME_LENGTH} characters`);
    expect(session.scene.requireObject(BALL).name).toBe('Bouncer');
    expect(session.history.savePoint().depth).toBe(depth);
    session.history.undo();
    expect(session.scene.requireObject(BALL).name).toBe('Ball');
  });

  it('steps frames inside the timeline range, to whole frames', () => {
    const { session } = headless();
    session.setViewRange(0, 10);
    session.setFrame(9.5);
    session.stepFrame(1);
    expect(session.frame).toBe(10);
    session.stepFrame(1);
    expect(session.frame).toBe(10);
    session.setFrame(0.5);
    session.stepFrame(-1);
    session.stepFrame(-1);
    expect(session.frame).toBe(0);
  });
});
