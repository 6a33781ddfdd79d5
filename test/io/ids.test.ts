import { describe, expect, it } from 'vitest';
import { DuplicateObjectsCommand } from '../../src/core/commands/ObjectCommands.js';
import { History } from '../../src/core/History.js';
import { SceneError } from '../../src/core/Scene.js';
import { readScene } from '../../src/io/readScene.js';
import { writeScene } from '../../src/io/writeScene.js';

/**
 * Ids stay safe integers (issue 27, finding 3): the scene hands out no id past 2^53 − 1, where doubles stop telling
 * whole numbers apart, so ids never collide and every save reads back; once they are used up, a command that needs
 * one is refused and nothing changes.
 */
const withId = (id: number) =>
  '<?xml version="1.0" encoding="UTF-8"?>\n<AnimationPlaygroundFile Version="6"><Scene><Time FrameStart="0" FrameEnd="48" FrameCurrent="0" FramesPerSecond="24"/><ObjectIndex>\n' +
  `<Object Type="Cube" Id="${id}" Name="Box" Visible="1" RotationMode="XYZ"><Color r="1" g="1" b="1"/><CurrentTransformation><Vector3D x="0" y="0" z="0"/></CurrentTransformation>` +
  '<CurrentRotation><Vector3D x="0" y="0" z="0"/></CurrentRotation><CurrentScale><Vector3D x="1" y="1" z="1"/></CurrentScale><Pivot><Vector3D x="0" y="0" z="0"/></Pivot>' +
  '<KeyframeIndex><Channel Type="TRANSLATE_X" Extrapolation="CONSTANT"><Keyframe Id="3" Frame="0" Value="0"/><Keyframe Id="4" Frame="10" Value="1"/></Channel></KeyframeIndex></Object>\n' +
  '</ObjectIndex></Scene></AnimationPlaygroundFile>';

describe('ids', () => {
  it('from near the largest id, duplicates get ids of their own and the save reads back; past it, duplicating is refused', () => {
    const scene = readScene(withId(Number.MAX_SAFE_INTEGER - 10));
    const file = writeScene(scene);
    const history = new History(scene);
    // A box and its two keys take three ids: three duplicates fit below 2^53 − 1, the fourth does not.
    for (let i = 0; i < 3; i++) history.execute(new DuplicateObjectsCommand(scene, [scene.objects.at(-1)!.id]));
    const ids = scene.objects.flatMap((o) => [o.id, ...o.channels.flatMap((c) => c.keys.map((k) => k.id))]);
    expect(new Set(ids).size).toBe(ids.length);
    expect(Math.max(...ids)).toBe(Number.MAX_SAFE_INTEGER - 1);
    const saved = writeScene(scene);
    expect(writeScene(readScene(saved))).toBe(saved);
    expect(() => history.execute(new DuplicateObjectsCommand(scene, [scene.objects.at(-1)!.id]))).toThrow(new SceneError('the scene has used every id there is'));
    expect(writeScene(scene)).toBe(saved);
    for (let i = 0; i < 3; i++) history.undo();
    expect(writeScene(scene)).toBe(file);
  });
});
