import { withKeys } from '../Channel.js';
import { Evaluator } from '../Evaluator.js';
import { depth, descendants, topmost } from '../hierarchy.js';
import { kind } from '../kinds.js';
import { transformValues } from '../localTransform.js';
import type { FollowPath } from '../path/FollowPath.js';
import { identityMatrix, multiplyAffine } from '../matrix.js';
import type { Scene } from '../Scene.js';
import { type ObjectProperties, SceneObject } from '../SceneObject.js';
import { type ScenePose, scenePose } from '../scenePose.js';
import type { ObjectType } from '../types.js';
import { uniqueName } from '../uniqueNames.js';
import type { Command } from './Command.js';
import { matrix } from './ParentCommands.js';

/** Creates one object at the end of the list. Its id is taken when the command is made, so callers can select it. */
export class CreateObjectCommand implements Command {
  readonly label: string;
  readonly objectId: number;
  private readonly object: SceneObject;

  /** Without a name, the object is named as Blender names it: "Cube", then "Cube.001", "Cube.002"… */
  constructor(scene: Scene, type: ObjectType, properties: Partial<ObjectProperties> = {}) {
    this.objectId = scene.allocateId();
    const name = properties.name ?? uniqueName(type, new Set(scene.objects.map((o) => o.name)));
    this.object = new SceneObject(this.objectId, type, { ...properties, name });
    this.label = `Create ${type}`;
  }

  apply(scene: Scene): void {
    scene.insertObject(this.object);
  }

  revert(scene: Scene): void {
    scene.removeObject(this.objectId);
  }
}

/**
 * Deletes objects. A camera that looked at a deleted locator keeps its place and loses its target, as a Blender
 * constraint loses its target; so does an object that followed a deleted path, which then stands where its own
 * transform puts it. A child of a deleted object keeps its place at the current frame and its animation:
 * it goes to the nearest parent above that stays, with a parent inverse that carries what stood between them, or,
 * with none left, to the top of the scene with its transform set to where it was. Undo gives everything back.
 * `pose` is the scene's pose at the current frame as shown (the editor's); without it the scene's current frame is
 * evaluated.
 */
export class DeleteObjectsCommand implements Command {
  readonly label: string;
  private removed: { object: SceneObject; index: number }[] = [];
  private retargeted: { id: number; target: number }[] = [];
  /** The objects that followed a deleted path, deleted themselves or not, and how. */
  private unfollowed: { id: number; follow: FollowPath }[] = [];
  /** Decided at the first apply, so a redo repeats it: each orphan's new parent and properties, and the old ones. */
  private adopted: { id: number; after: Partial<ObjectProperties>; before: Partial<ObjectProperties> }[] | null = null;

  constructor(
    private readonly ids: readonly number[],
    private readonly pose?: ScenePose,
  ) {
    this.label = ids.length === 1 ? 'Delete object' : `Delete ${ids.length} objects`;
  }

  apply(scene: Scene): void {
    const doomed = new Set(this.ids);
    for (const id of doomed) scene.requireObject(id);
    this.adopted ??= adoptions(scene, doomed, this.pose);
    this.retargeted = scene.objects
      .filter((o) => o.target !== null && doomed.has(o.target) && !doomed.has(o.id))
      .map((o) => ({ id: o.id, target: o.target! }));
    for (const { id } of this.retargeted) scene.setObjectProperties(id, { target: null });
    this.unfollowed = scene.objects.filter((o) => o.follow !== null && doomed.has(o.follow.path)).map((o) => ({ id: o.id, follow: o.follow! }));
    for (const { id } of this.unfollowed) scene.setObjectProperties(id, { follow: null });
    for (const { id, after } of this.adopted) scene.setObjectProperties(id, after);
    // Aiming objects (cameras) first, so no removed target is still a removed camera's target; children before
    // their parents, so none is removed while it has children.
    const lookup = (id: number) => scene.object(id);
    const order = [...doomed].sort((a, b) => {
      const aims = Number(kind(scene.object(b)!.type).aims) - Number(kind(scene.object(a)!.type).aims);
      return aims !== 0 ? aims : depth(lookup, scene.object(b)!) - depth(lookup, scene.object(a)!);
    });
    this.removed = order.map((id) => ({ object: scene.object(id)!, index: scene.removeObject(id) }));
  }

  revert(scene: Scene): void {
    for (let i = this.removed.length - 1; i >= 0; i--) {
      const { object, index } = this.removed[i]!;
      scene.insertObject(object, index);
    }
    for (const { id, before } of this.adopted ?? []) scene.setObjectProperties(id, before);
    for (const { id, target } of this.retargeted) scene.setObjectProperties(id, { target });
    for (const { id, follow } of this.unfollowed) scene.setObjectProperties(id, { follow });
  }
}

/** The new parents and properties of the children of deleted objects that stay (DeleteObjectsCommand). */
function adoptions(scene: Scene, doomed: ReadonlySet<number>, given: ScenePose | undefined): { id: number; after: Partial<ObjectProperties>; before: Partial<ObjectProperties> }[] {
  const orphans = scene.objects.filter((o) => o.parent !== null && doomed.has(o.parent) && !doomed.has(o.id));
  if (orphans.length === 0) return [];
  let pose = given;
  if (pose === undefined) {
    const evaluator = new Evaluator(scene);
    pose = scenePose(scene, evaluator, scene.frameCurrent);
    evaluator.dispose();
  }
  return orphans.map((orphan) => {
    const before = { parent: orphan.parent, parentInverse: orphan.parentInverse, translation: orphan.translation, rotation: orphan.rotation, quaternion: orphan.quaternion, scale: orphan.scale };
    // What stood between the orphan's own transform and the parent that stays: each deleted parent's inverse and
    // own matrix, the orphan's inverse innermost.
    let frame = orphan.parentInverse === null ? identityMatrix() : Float64Array.from(orphan.parentInverse);
    let parent = scene.requireObject(orphan.parent!);
    for (;;) {
      frame = multiplyAffine(pose.local(parent.id), 0, frame, 0, new Float64Array(16), 0);
      if (parent.parentInverse !== null) frame = multiplyAffine(parent.parentInverse, 0, frame, 0, new Float64Array(16), 0);
      if (parent.parent === null || !doomed.has(parent.parent)) break;
      parent = scene.requireObject(parent.parent);
    }
    if (parent.parent !== null) return { id: orphan.id, before, after: { parent: parent.parent, parentInverse: matrix(frame) } };
    // At the top of the scene there is no inverse to carry it: the orphan's transform takes its place.
    return { id: orphan.id, before, after: { parent: null, parentInverse: null, ...transformValues(orphan, pose.world(orphan.id), 0) } };
  });
}

/**
 * Copies objects with their keys and everything below them in the hierarchy, with new ids, as Blender duplicates a
 * selected hierarchy: a copied child's parent is the copy of its parent, and a copied camera looks at the copy of its
 * target, and a copied follower follows the copy of its path, when both are copied. Each group of copies goes right after the last object it copies; copies are named as
 * Blender names them ("Cube.001").
 */
export class DuplicateObjectsCommand implements Command {
  readonly label: string;
  /** The copies of the objects given, in their order (what is selected afterwards). */
  readonly objectIds: readonly number[];
  private readonly copies: { copy: SceneObject; after: number }[] = [];
  /** Each copy's parent, target and path, kept while it is inserted without them. */
  private readonly relations = new Map<number, Relations>();

  constructor(scene: Scene, ids: readonly number[]) {
    const lookup = (id: number) => scene.object(id);
    const roots = topmost(lookup, ids);
    const newIds = new Map<number, number>();
    const taken = new Set(scene.objects.map((o) => o.name));
    const groups = roots.map((root) => {
      const members = new Set([root, ...descendants(scene.objects, [root])]);
      return scene.objects.filter((o) => members.has(o.id));
    });
    for (const group of groups) for (const source of group) newIds.set(source.id, scene.allocateId());
    for (const group of groups) {
      let after = group.at(-1)!.id;
      for (const source of group) {
        const channels = source.channels.map((channel) => withKeys(channel, channel.keys.map((key) => ({ ...key, id: scene.allocateId() }))));
        const name = uniqueName(source.name, taken);
        taken.add(name);
        const parent = source.parent === null ? null : (newIds.get(source.parent) ?? source.parent);
        const target = source.target === null ? null : (newIds.get(source.target) ?? source.target);
        const follow = source.follow === null ? null : { ...source.follow, path: newIds.get(source.follow.path) ?? source.follow.path };
        const copy = new SceneObject(newIds.get(source.id)!, source.type, { ...source.properties(), name, parent, target, follow }, channels);
        this.copies.push({ copy, after });
        after = copy.id;
      }
    }
    this.objectIds = ids.map((id) => newIds.get(id)).filter((id): id is number => id !== undefined);
    this.label = this.copies.length === 1 ? 'Duplicate object' : `Duplicate ${this.copies.length} objects`;
  }

  apply(scene: Scene): void {
    // Inserted without relations, then related: a copied child may come before its copied parent in the list, a
    // camera before its target, a follower before its path.
    const inserted: SceneObject[] = [];
    try {
      for (const { copy, after } of this.copies) {
        const related = { parent: copy.parent, target: copy.target, follow: copy.follow };
        Object.assign(copy, UNRELATED);
        scene.insertObject(copy, scene.indexOf(after) + 1);
        inserted.push(copy);
        this.relations.set(copy.id, related);
      }
      for (const { copy } of this.copies) scene.setObjectProperties(copy.id, this.relations.get(copy.id)!);
    } catch (error) {
      this.remove(scene, inserted);
      throw error;
    }
  }

  revert(scene: Scene): void {
    this.remove(scene, this.copies.map((c) => c.copy));
  }

  /** Takes the copies out, their relations first (none may be removed while it is a parent, a target or a path). */
  private remove(scene: Scene, copies: readonly SceneObject[]): void {
    for (const copy of copies) if (copy.parent !== null || copy.target !== null || copy.follow !== null) scene.setObjectProperties(copy.id, UNRELATED);
    for (const copy of [...copies].reverse()) {
      scene.removeObject(copy.id);
      // Out of the scene, the copy keeps its relations for a redo.
      Object.assign(copy, this.relations.get(copy.id));
    }
  }
}

/** What relates an object to others. */
type Relations = Pick<ObjectProperties, 'parent' | 'target' | 'follow'>;
const UNRELATED: Relations = { parent: null, target: null, follow: null };

/** Sets any of an object's static properties (name, colour, visibility, pivot, transform, rotation order, target). */
export class SetObjectPropertiesCommand implements Command {
  readonly label: string;
  private before: Partial<ObjectProperties> | null = null;

  constructor(
    private readonly objectId: number,
    private readonly properties: Partial<ObjectProperties>,
    label?: string,
  ) {
    this.label = label ?? `Set ${Object.keys(properties).join(', ')}`;
  }

  apply(scene: Scene): void {
    const object = scene.requireObject(this.objectId);
    const current = object.properties();
    const before: Partial<ObjectProperties> = {};
    for (const key of Object.keys(this.properties) as (keyof ObjectProperties)[]) {
      (before as Record<string, unknown>)[key] = current[key];
    }
    // The scene refuses properties out of bounds (a SceneError) before it changes anything.
    scene.setObjectProperties(this.objectId, this.properties);
    this.before = before;
  }

  revert(scene: Scene): void {
    scene.setObjectProperties(this.objectId, this.before!);
  }
}

