import { kind } from './kinds.js';
import type { SceneObject } from './SceneObject.js';

/**
 * The scene's hierarchy: which objects are whose children. An object is posed from its parent and, when it aims, its
 * target (worldPose.ts); a chain of these that comes back to where it started would be a loop, which the scene
 * refuses with the names on it.
 */

/** Finds an object by id: a Scene's `object`, or a map's `get`. */
export type Lookup = (id: number) => SceneObject | undefined;

/** What an object is posed from: its parent, the target it aims at and the path it follows. */
function dependencies(object: SceneObject): number[] {
  const out: number[] = [];
  if (object.parent !== null) out.push(object.parent);
  if (kind(object.type).aims && object.target !== null) out.push(object.target);
  if (object.follow !== null) out.push(object.follow.path);
  return out;
}

/**
 * Why `object` cannot have `parent`, `target` and follow the path `path` (null for none), or null when it can: a
 * parent that is not in the scene, the object itself, or one posed from the object (its child, a camera aiming
 * through it, a path parented to its follower) would close a loop.
 */
export function relationProblem(
  lookup: Lookup,
  object: SceneObject,
  parent: number | null,
  target: number | null,
  path: number | null = object.follow?.path ?? null,
): string | null {
  if (parent !== null) {
    const found = lookup(parent);
    if (found === undefined) return `${object.name} cannot be parented to ${parent}: there is no object with that id`;
    if (parent === object.id) return `${object.name} cannot be its own parent`;
    const loop = pathTo(lookup, found, object.id);
    if (loop !== null) return `parenting ${object.name} to ${found.name} makes a loop: ${[object, ...loop].map((o) => o.name).join(' → ')}`;
  }
  if (target !== null && kind(object.type).aims) {
    const found = lookup(target);
    const loop = found === undefined ? null : pathTo(lookup, found, object.id);
    if (loop !== null) return `${object.name} cannot look at ${found!.name}, which follows it: ${[object, ...loop].map((o) => o.name).join(' → ')}`;
  }
  if (path !== null) {
    const found = lookup(path);
    const loop = found === undefined ? null : pathTo(lookup, found, object.id);
    if (loop !== null) return `${object.name} cannot follow ${found!.name}, which moves with it: ${[object, ...loop].map((o) => o.name).join(' → ')}`;
  }
  return null;
}

/** The chain of objects from `from` through what each is posed from to the object with id `to`, or null when none leads there. */
function pathTo(lookup: Lookup, from: SceneObject, to: number): SceneObject[] | null {
  const seen = new Set<number>();
  const walk = (object: SceneObject): SceneObject[] | null => {
    if (object.id === to) return [object];
    if (seen.has(object.id)) return null;
    seen.add(object.id);
    for (const id of dependencies(object)) {
      const next = lookup(id);
      const rest = next === undefined ? null : walk(next);
      if (rest !== null) return [object, ...rest];
    }
    return null;
  };
  return walk(from);
}

/** The children of each object that has any, by its id, each list in the scene's order. */
export function childrenByParent(objects: readonly SceneObject[]): Map<number, SceneObject[]> {
  const children = new Map<number, SceneObject[]>();
  for (const object of objects) {
    if (object.parent === null) continue;
    const list = children.get(object.parent);
    if (list) list.push(object);
    else children.set(object.parent, [object]);
  }
  return children;
}

/** The ids of the objects below `ids` in the hierarchy (children, their children…), not those given, in depth-first order. */
export function descendants(objects: readonly SceneObject[], ids: readonly number[]): number[] {
  const children = childrenByParent(objects);
  const given = new Set(ids);
  const out: number[] = [];
  const visit = (id: number) => {
    for (const child of children.get(id) ?? []) {
      if (given.has(child.id)) continue;
      out.push(child.id);
      visit(child.id);
    }
  };
  for (const id of ids) visit(id);
  return [...new Set(out)];
}

/** Of `ids`, those with none of the others above them: what a move of all moves, the rest following their parents. */
export function topmost(lookup: Lookup, ids: readonly number[]): number[] {
  const given = new Set(ids);
  return ids.filter((id) => {
    const seen = new Set<number>();
    for (let o = lookup(id); o !== undefined && o.parent !== null && !seen.has(o.id); o = lookup(o.parent)) {
      seen.add(o.id);
      if (given.has(o.parent)) return false;
    }
    return true;
  });
}

/** How many parents are above an object (0 at the top). */
export function depth(lookup: Lookup, object: SceneObject): number {
  let n = 0;
  const seen = new Set<number>();
  for (let o: SceneObject | undefined = object; o !== undefined && o.parent !== null && !seen.has(o.id); o = lookup(o.parent)) {
    seen.add(o.id);
    n++;
  }
  return n;
}
