import type { Scene } from '../Scene.js';
import { type ObjectProperties, SceneObject, propertiesProblem } from '../SceneObject.js';
import { withKeys } from '../Channel.js';
import { kind } from '../kinds.js';
import type { ObjectType } from '../types.js';
import { uniqueName } from '../uniqueNames.js';
import type { Command } from './Command.js';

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
 * constraint loses its target; undo gives it back.
 */
export class DeleteObjectsCommand implements Command {
  readonly label: string;
  private removed: { object: SceneObject; index: number }[] = [];
  private retargeted: { id: number; target: number }[] = [];

  constructor(private readonly ids: readonly number[]) {
    this.label = ids.length === 1 ? 'Delete object' : `Delete ${ids.length} objects`;
  }

  apply(scene: Scene): void {
    const doomed = new Set(this.ids);
    for (const id of doomed) scene.requireObject(id);
    this.retargeted = scene.objects
      .filter((o) => o.target !== null && doomed.has(o.target) && !doomed.has(o.id))
      .map((o) => ({ id: o.id, target: o.target! }));
    for (const { id } of this.retargeted) scene.setObjectProperties(id, { target: null });
    // Aiming objects (cameras) first, so no removed target is still a removed camera's target.
    const ids = [...doomed];
    const aims = (id: number) => kind(scene.object(id)!.type).aims;
    const order = [...ids.filter(aims), ...ids.filter((id) => !aims(id))];
    this.removed = order.map((id) => ({ object: scene.object(id)!, index: scene.removeObject(id) }));
  }

  revert(scene: Scene): void {
    for (let i = this.removed.length - 1; i >= 0; i--) {
      const { object, index } = this.removed[i]!;
      scene.insertObject(object, index);
    }
    for (const { id, target } of this.retargeted) scene.setObjectProperties(id, { target });
  }
}

/** Copies an object with its keys, with new ids, right after the original; the copy is named as Blender names it. */
export class DuplicateObjectCommand implements Command {
  readonly label = 'Duplicate object';
  readonly objectId: number;
  private readonly copy: SceneObject;

  constructor(
    scene: Scene,
    private readonly sourceId: number,
  ) {
    const source = scene.requireObject(sourceId);
    this.objectId = scene.allocateId();
    const channels = source.channels.map((channel) => withKeys(channel, channel.keys.map((key) => ({ ...key, id: scene.allocateId() }))));
    const name = uniqueName(source.name, new Set(scene.objects.map((o) => o.name)));
    this.copy = new SceneObject(this.objectId, source.type, { ...source.properties(), name }, channels);
  }

  apply(scene: Scene): void {
    scene.insertObject(this.copy, scene.indexOf(this.sourceId) + 1);
  }

  revert(scene: Scene): void {
    scene.removeObject(this.objectId);
  }
}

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
    checkProperties(this.properties);
    scene.setObjectProperties(this.objectId, this.properties);
    this.before = before;
  }

  revert(scene: Scene): void {
    scene.setObjectProperties(this.objectId, this.before!);
  }
}

function checkProperties(p: Partial<ObjectProperties>): void {
  const problem = propertiesProblem(p);
  if (problem !== null) throw new RangeError(problem);
}
