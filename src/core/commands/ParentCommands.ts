import { relationProblem } from '../hierarchy.js';
import { transformValues } from '../localTransform.js';
import { invertAffine, multiplyAffine } from '../matrix.js';
import { type Scene, SceneError } from '../Scene.js';
import type { ObjectProperties } from '../SceneObject.js';
import type { ScenePose } from '../scenePose.js';
import type { Matrix4 } from '../types.js';
import { CompositeCommand, type Command } from './Command.js';
import { SetObjectPropertiesCommand } from './ObjectCommands.js';

/**
 * Blender's parenting operators (Ctrl+P and Alt+P), each one undo step. Each decides everything from the pose at the
 * current frame when it is made, so that a redo repeats it exactly; keys are never touched.
 */

/** Ctrl+P's choices: Object (Keep Transform) and Object (Without Inverse). */
export type ParentMode = 'keep-transform' | 'without-inverse';

/** Alt+P's choices: Clear Parent, Clear and Keep Transformation, Clear Parent Inverse. */
export type ClearParentMode = 'clear' | 'keep-transform' | 'clear-inverse';

/**
 * Parents the objects `ids` to `parentId` (the parent itself, if among them, is passed over).
 * - keep-transform: the parent inverse becomes what keeps each child where it is now, the new parent's world
 *   inverted times the frame the child was in (its old parent's world and parent inverse), so nothing moves;
 * - without-inverse: the parent inverse is the identity and the translation is cleared, as Blender does: the child
 *   moves to its parent's origin, turned and scaled as the parent is.
 * A loop (parenting an object to its own child, or a camera's target to the camera) is refused with the names on it.
 */
export function parentCommand(scene: Scene, pose: ScenePose, ids: readonly number[], parentId: number, mode: ParentMode): Command {
  const parent = scene.requireObject(parentId);
  const children = ids.filter((id) => id !== parentId).map((id) => scene.requireObject(id));
  if (children.length === 0) throw new SceneError(`select the objects to parent to ${parent.name} besides it`);
  const inverseOfParent = new Float64Array(16);
  if (mode === 'keep-transform' && invertAffine(pose.world(parentId), 0, inverseOfParent) === null) {
    throw new SceneError(`${parent.name} is scaled to nothing: nothing can be parented to it keeping its place`);
  }
  const lookup = (id: number) => scene.object(id);
  const commands = children.map((child) => {
    const problem = relationProblem(lookup, child, parentId, child.target);
    if (problem !== null) throw new SceneError(problem);
    const properties: Partial<ObjectProperties> = { parent: parentId };
    if (mode === 'without-inverse') {
      properties.parentInverse = null;
      properties.translation = { x: 0, y: 0, z: 0 };
    } else {
      properties.parentInverse = matrix(multiplyAffine(inverseOfParent, 0, pose.frame(child), 0, new Float64Array(16), 0));
    }
    return new SetObjectPropertiesCommand(child.id, properties, 'Parent');
  });
  return new CompositeCommand(`Parent to ${parent.name}`, commands);
}

/**
 * Clears the parents of `ids` (those without one are passed over):
 * - clear: the parent and its inverse go, and the object stands in the world by its own transform;
 * - keep-transform: the same, with the object's translation, rotation and scale set to where it was (shear, which
 *   no object's own transform holds, is lost, as in Blender);
 * - clear-inverse: the parent stays, its inverse becomes the identity.
 */
export function clearParentCommand(scene: Scene, pose: ScenePose, ids: readonly number[], mode: ClearParentMode): Command {
  const objects = ids.map((id) => scene.requireObject(id)).filter((o) => o.parent !== null);
  if (objects.length === 0) throw new SceneError('none of the selected objects has a parent');
  const label = { clear: 'Clear Parent', 'keep-transform': 'Clear Parent and Keep Transformation', 'clear-inverse': 'Clear Parent Inverse' }[mode];
  const commands = objects.map((object) => {
    if (mode === 'clear-inverse') return new SetObjectPropertiesCommand(object.id, { parentInverse: null }, label);
    const properties: Partial<ObjectProperties> = { parent: null, parentInverse: null };
    if (mode === 'keep-transform') Object.assign(properties, transformValues(object, pose.world(object.id), 0));
    return new SetObjectPropertiesCommand(object.id, properties, label);
  });
  return new CompositeCommand(label, commands);
}

/**
 * A matrix as an object holds it: the identity as null, and numbers a rounding away from 0 or 1 as those (the
 * product of a matrix and its inverse leaves 1e-17s where there is nothing), so files say what is meant.
 */
export function matrix(m: Float64Array): Matrix4 | null {
  const clean = Array.from(m, (v, i) => {
    const ideal = i % 5 === 0 ? 1 : 0;
    return Math.abs(v - ideal) < 1e-12 ? ideal : v;
  });
  return clean.every((v, i) => v === (i % 5 === 0 ? 1 : 0)) ? null : clean;
}
