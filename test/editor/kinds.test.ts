import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createChannel } from '../../src/core/Channel.js';
import { createKeyframe } from '../../src/core/Keyframe.js';
import { CREATABLE_TYPES, type ObjectType, findChannel, kind, kindChannels } from '../../src/core/kinds.js';
import { convertRotation } from '../../src/core/rotationModes.js';
import { Scene } from '../../src/core/Scene.js';
import { SceneObject } from '../../src/core/SceneObject.js';
import { ROTATION_MODES, type ChannelType, type RotationMode } from '../../src/core/types.js';
import { worldMatrices } from '../../src/core/worldPose.js';
import { eulerRotation, quaternionRotation } from '../../src/core/matrix.js';
import { ACTIONS, CONTEXT_MENUS, DopeSheetSession, EditorSession, KeyEditing, shownProperties } from '../../src/editor/index.js';
import { headlessApp } from '../support/headlessApp.js';

/** A scene of the objects given, with keys [frame, value] on the channels given; the objects' ids are 1, 2, … */
function sceneOf(objects: { type: ObjectType; name: string; keys?: Partial<Record<ChannelType, [number, number][]>>; mode?: RotationMode }[]): EditorSession {
  const scene = new Scene();
  const ids = objects.map(() => scene.allocateId());
  for (const [n, o] of objects.entries()) {
    const id = ids[n]!;
    const channels = kindChannels(o.type).map(({ type }) =>
      createChannel(type, (o.keys?.[type] ?? []).map(([frame, value]) => createKeyframe(scene.allocateId(), frame, value)), 'CONSTANT'),
    );
    scene.insertObject(new SceneObject(id, o.type, { name: o.name, rotationMode: o.mode ?? 'XYZ' }, channels));
  }
  return new EditorSession(scene, 'kinds');
}

const action = (id: string) => ACTIONS.find((a) => a.id === id)!;
const keyFrames = (session: EditorSession, id: number, channel: ChannelType) => session.scene.requireObject(id).channel(channel).keys.map((k) => k.frame);

/** The world matrix of object `id` at the current frame, as the viewport poses it (unkeyed changes included). */
function worldMatrix(session: EditorSession, id: number): number[] {
  const { evaluator } = session;
  const values = new Float64Array(evaluator.outputLength);
  evaluator.evaluate(session.frame, values);
  session.applyOverrides(values);
  const objects = evaluator.objectIds.map((i) => session.scene.requireObject(i));
  const matrices = worldMatrices(objects, values, evaluator.objectOffsets, new Float64Array(objects.length * 16));
  const at = evaluator.objectIds.indexOf(id) * 16;
  return [...matrices.subarray(at, at + 16)];
}

function expectClose(actual: readonly number[], expected: readonly number[], digits = 9): void {
  expect(actual).toHaveLength(expected.length);
  actual.forEach((v, i) => expect(v, `element ${i}`).toBeCloseTo(expected[i]!, digits));
}

describe('keying the properties of each kind', () => {
  it('the I menu keys a colour where the kind has one, and the focal length of a camera', () => {
    const app = headlessApp();
    const session = sceneOf([
      { type: 'Cube', name: 'Box' },
      { type: 'Camera', name: 'Cam' },
    ]);
    app.session = session;
    session.setFrame(4);
    session.select([1]);
    expect(action('insert-key-color').enabled!(app)).toBe(true);
    expect(action('insert-key-lens').enabled!(app)).toBe(false);
    action('insert-key-color').run(app);
    expect(['COLOR_R', 'COLOR_G', 'COLOR_B'].map((c) => keyFrames(session, 1, c as ChannelType))).toEqual([[4], [4], [4]]);
    // The keys hold the colour the cube has.
    expect(session.scene.requireObject(1).channel('COLOR_G').keys[0]!.value).toBeCloseTo(kind('Cube').color.g);
    expect(keyFrames(session, 1, 'TRANSLATE_X')).toEqual([]);

    session.select([2]);
    expect(action('insert-key-color').enabled!(app)).toBe(false);
    const menus: (readonly string[])[] = [];
    action('insert-key-menu').run({ ...app, showPopup: (_, ids) => menus.push(ids) });
    expect(menus).toEqual([['insert-key-location', 'insert-key-rotation', 'key-selected', 'insert-key-lens']]);
    session.edit([{ id: 2, channel: findChannel('Camera', 'LENS')!, value: 85 }]);
    action('insert-key-lens').run(app);
    expect(keyFrames(session, 2, 'LENS')).toEqual([4]);
    expect(session.evaluator.evaluateChannel(2, 'LENS', 40)).toBe(85);
    session.history.undo();
    expect(keyFrames(session, 2, 'LENS')).toEqual([]);
  });

  it('Rotation keys the channels of the rotation mode, Euler or quaternion', () => {
    const app = headlessApp();
    const session = sceneOf([{ type: 'Sphere', name: 'Ball', mode: 'QUATERNION' }]);
    app.session = session;
    session.select([1]);
    action('insert-key-rotation').run(app);
    const keyed = session.scene.requireObject(1).slots.filter((s) => session.scene.requireObject(1).channels[s.index]!.keyCount > 0).map((s) => s.type);
    expect(keyed).toEqual(['QUATERNION_W', 'QUATERNION_X', 'QUATERNION_Y', 'QUATERNION_Z']);
    action('key-selected').run(app);
    const all = session.scene.requireObject(1).slots.filter((s) => session.scene.requireObject(1).channels[s.index]!.keyCount > 0).map((s) => s.property.name);
    expect(new Set(all)).toEqual(new Set(['translation', 'quaternion', 'scale']));
  });

  it('a static edit of one colour component keeps the others', () => {
    const session = sceneOf([{ type: 'PointLight', name: 'Lamp' }]);
    const g = findChannel('PointLight', 'COLOR_G')!;
    session.edit([{ id: 1, channel: g, value: 0.25 }]);
    expect(session.scene.requireObject(1).color).toEqual({ r: 1, g: 0.25, b: 1 });
    session.edit([{ id: 1, channel: findChannel('PointLight', 'INTENSITY')!, value: 7 }]);
    expect(session.scene.requireObject(1).intensity).toBe(7);
  });

  it('an unkeyed change of any channel of a kind shows in the pose values', () => {
    const session = sceneOf([
      { type: 'Locator', name: 'Target' },
      { type: 'SpotLight', name: 'Spot', keys: { SPOT_BLEND: [[0, 0.1], [10, 0.5]] } },
    ]);
    const blend = findChannel('SpotLight', 'SPOT_BLEND')!;
    session.edit([{ id: 2, channel: blend, value: 0.9 }]);
    expect(session.channelState(2, blend)).toBe('changed');
    const values = new Float64Array(session.evaluator.outputLength);
    session.evaluator.evaluate(session.frame, values);
    session.applyOverrides(values);
    expect(values[session.evaluator.offsetOf(2) + blend]).toBe(0.9);
    expect(values[session.evaluator.offsetOf(1)]).toBe(0);
  });
});

describe('the Create menu', () => {
  it('offers every creatable kind by its label, the three lights among them; Shift+A the same', () => {
    const create = ACTIONS.filter((a) => a.menu === 'Create' && a.id.startsWith('create-'));
    expect(create.map((a) => a.id)).toEqual(CONTEXT_MENUS.empty);
    expect(create.map((a) => a.label)).toEqual(expect.arrayContaining(['Cube', 'Point Light', 'Spot Light', 'Sun Light', 'Camera (with locator)']));
    expect(create).toHaveLength(CREATABLE_TYPES.length);
  });

  it('creates a light, selected, as one undo step', () => {
    const app = headlessApp();
    const before = app.session.scene.objects.length;
    action('create-spotlight').run(app);
    const [id] = app.session.selection.all;
    const light = app.session.scene.requireObject(id!);
    expect(light.type).toBe('SpotLight');
    expect(app.session.scene.objects).toHaveLength(before + 1);
    expect(light.channel('SPOT_SIZE').keyCount).toBe(0);
    expect(light.spotSize).toBe(45);
    app.session.history.undo();
    expect(app.session.scene.objects).toHaveLength(before);
  });
});

describe('switching the rotation mode', () => {
  it('keeps the world matrix at the current frame, through every mode, each switch one undo step', () => {
    const session = sceneOf([
      {
        type: 'Cube',
        name: 'Box',
        keys: { ROTATE_X: [[0, 10], [20, 80]], ROTATE_Y: [[0, -30], [20, 140]], ROTATE_Z: [[0, 5], [20, 200]] },
      },
    ]);
    session.setFrame(13);
    const pose = worldMatrix(session, 1);
    const rotateX = findChannel('Cube', 'ROTATE_X')!;
    for (const mode of ['QUATERNION', 'ZYX', 'YXZ', 'XZY', 'QUATERNION', 'XYZ'] as const) {
      session.setRotationMode(1, mode);
      expect(session.scene.requireObject(1).rotationMode).toBe(mode);
      expectClose(worldMatrix(session, 1), pose);
    }
    // The Euler channels have keys: an Euler mode shows the converted angles until the frame changes, as an edit does.
    expect(session.channelState(1, rotateX)).toBe('changed');
    session.history.undo();
    expect(session.scene.requireObject(1).rotationMode).toBe('QUATERNION');
    expectClose(worldMatrix(session, 1), pose);
    for (let i = 0; i < 5; i++) session.history.undo();
    expect(session.scene.requireObject(1).rotationMode).toBe('XYZ');
    expect(session.history.canUndo).toBe(false);
  });

  it('with auto-key, keys the new mode’s channels at the current frame, in the same undo step', () => {
    const session = sceneOf([{ type: 'SunLight', name: 'Sun' }]);
    session.edit([{ id: 1, channel: findChannel('SunLight', 'ROTATE_X')!, value: -60 }]);
    session.setAutoKey(true);
    session.setFrame(8);
    const pose = worldMatrix(session, 1);
    session.setRotationMode(1, 'QUATERNION');
    expect(keyFrames(session, 1, 'QUATERNION_W')).toEqual([8]);
    expectClose(worldMatrix(session, 1), pose);
    session.history.undo();
    expect(session.scene.requireObject(1).rotationMode).toBe('XYZ');
    expect(keyFrames(session, 1, 'QUATERNION_W')).toEqual([]);
  });

  it('converts any rotation between any two modes to the same rotation', () => {
    const angle = fc.double({ min: -360, max: 360, noNaN: true });
    const mode = fc.constantFrom(...ROTATION_MODES);
    const matrix = (m: RotationMode, v: readonly number[]) =>
      [...(m === 'QUATERNION' ? quaternionRotation(v[0]!, v[1]!, v[2]!, v[3]!, new Float64Array(9)) : eulerRotation(v[0]!, v[1]!, v[2]!, m, new Float64Array(9)))];
    fc.assert(
      fc.property(fc.tuple(angle, angle, angle), mode, mode, (xyz, from, to) => {
        const source = from === 'QUATERNION' ? convertRotation('XYZ', xyz, 'QUATERNION', [1, 0, 0, 0]) : xyz;
        const reference = to === 'QUATERNION' ? [1, 0, 0, 0] : [0, 0, 0];
        const converted = convertRotation(from, source, to, reference);
        expectClose(matrix(to, converted), matrix(from, source), 9);
      }),
    );
    // Gimbal lock: Y at 90° in XYZ, where X and Z turn about one axis.
    expectClose(matrix('XYZ', convertRotation('QUATERNION', convertRotation('XYZ', [30, 90, 10], 'QUATERNION', [1, 0, 0, 0]), 'XYZ', [0, 0, 0])), matrix('XYZ', [30, 90, 10]));
  });

  it('takes the Euler angles nearest the ones before, not a turn away', () => {
    expectClose(convertRotation('XYZ', [370, 0, 0], 'XYZ', [365, 0, 0]), [370, 0, 0]);
    expectClose(convertRotation('QUATERNION', [Math.cos(Math.PI / 4), 0, 0, Math.sin(Math.PI / 4)], 'ZYX', [0, 0, 450]), [0, 0, 450]);
  });

  it('the panel and the graph editor list the rotation of the mode in use, and the other while it has keys', () => {
    const session = sceneOf([{ type: 'Cube', name: 'Box' }]);
    const names = () => shownProperties(session.scene.requireObject(1)).map((p) => p.name);
    expect(names()).toEqual(['translation', 'rotation', 'scale', 'color']);
    session.setRotationMode(1, 'QUATERNION');
    expect(names()).toEqual(['translation', 'quaternion', 'scale', 'color']);
    session.edit([{ id: 1, channel: findChannel('Cube', 'ROTATE_Z')!, value: 1 }]);
    session.keyChannels(1, [findChannel('Cube', 'ROTATE_Z')!]);
    expect(names()).toEqual(['translation', 'rotation', 'quaternion', 'scale', 'color']);
  });
});

describe('the dope sheet of each kind', () => {
  it('groups a cube’s colour channels under Colour, and shows a camera’s focal length as one row', () => {
    const session = sceneOf([
      { type: 'Cube', name: 'Box', keys: { COLOR_R: [[0, 0.1], [10, 0.9]], COLOR_B: [[5, 0.5]], TRANSLATE_X: [[0, 0]] } },
      { type: 'Camera', name: 'Cam', keys: { LENS: [[0, 35], [24, 85]] } },
    ]);
    session.select([1, 2]);
    const d = new DopeSheetSession(new KeyEditing(session));
    d.setAllExpanded(true);
    expect(d.rows().map((r) => r.label)).toEqual([
      'Summary',
      'Box',
      'Box Translate',
      'Box Translate X',
      'Box Colour',
      'Box Colour R',
      'Box Colour B',
      'Cam',
      'Cam Focal Length',
    ]);
    const lens = d.rows().find((r) => r.label === 'Cam Focal Length')!;
    expect(lens.kind).toBe('channel');
    expect(d.columns(lens).frames()).toEqual([0, 24]);
    expect(d.columns(d.rows().find((r) => r.label === 'Box Colour')!).frames()).toEqual([0, 5, 10]);
  });

  it('pastes colour keys onto a light, and not onto a camera, which has no colour', () => {
    const session = sceneOf([
      { type: 'Cube', name: 'Box', keys: { COLOR_R: [[0, 0.1], [10, 0.9]] } },
      { type: 'PointLight', name: 'Lamp' },
      { type: 'Camera', name: 'Cam' },
    ]);
    session.select([1]);
    const d = new DopeSheetSession(new KeyEditing(session));
    d.selectAll();
    d.copy();
    session.select([2, 3]);
    session.setFrame(20);
    d.paste();
    expect(keyFrames(session, 2, 'COLOR_R')).toEqual([20, 30]);
    expect(session.scene.requireObject(3).channels.every((c) => c.keyCount === 0)).toBe(true);
  });
});
