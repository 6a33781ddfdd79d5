import type { Channel } from './Channel.js';
import { relationProblem } from './hierarchy.js';
import { frameProblem } from './limits.js';
import { DEFAULT_RENDER, type RenderSettings, renderSettingsProblem } from './RenderSettings.js';
import {
  type ObjectProperties,
  SceneObject,
  channelIndex,
  followTargetProblem,
  keyingProblem,
  pathPropertiesProblem,
  propertiesProblem,
  targetProblem,
} from './SceneObject.js';

export interface SceneTime {
  readonly frameStart: number;
  readonly frameEnd: number;
  readonly framesPerSecond: number;
}

/** What changed, so views and the Evaluator update only what they must. */
export type SceneChange =
  | { readonly kind: 'objects' }
  | { readonly kind: 'object'; readonly id: number }
  | { readonly kind: 'channel'; readonly id: number; readonly channel: number }
  | { readonly kind: 'time' }
  | { readonly kind: 'render' }
  | { readonly kind: 'frame' };

export type SceneListener = (change: SceneChange) => void;

export class SceneError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'SceneError';
  }
}

export const DEFAULT_TIME: SceneTime = { frameStart: 0, frameEnd: 48, framesPerSecond: 24 };

/**
 * The document: frame range, frames per second, current frame and the objects in their order. Its methods are the
 * only mutations of the model; each checks the scene's rules first and changes nothing when one is broken, then
 * tells its listeners. Commands call them; everything else reads.
 */
export class Scene {
  private readonly objectList: SceneObject[] = [];
  private readonly byId = new Map<number, SceneObject>();
  private readonly listeners = new Set<SceneListener>();
  private timeSettings: SceneTime = DEFAULT_TIME;
  private currentFrame = 0;
  private renderSettings: RenderSettings = DEFAULT_RENDER;
  /** Ids are unique across objects and keyframes (the seed's factories). */
  private nextFreeId = 1;

  get objects(): readonly SceneObject[] {
    return this.objectList;
  }

  get time(): SceneTime {
    return this.timeSettings;
  }

  get render(): RenderSettings {
    return this.renderSettings;
  }

  /** The frame shown; saved with the file but, as in Blender, changing it is not an undoable edit. */
  get frameCurrent(): number {
    return this.currentFrame;
  }

  object(id: number): SceneObject | undefined {
    return this.byId.get(id);
  }

  requireObject(id: number): SceneObject {
    const object = this.byId.get(id);
    if (!object) throw new SceneError(`no object with id ${id}`);
    return object;
  }

  indexOf(id: number): number {
    return this.objectList.indexOf(this.requireObject(id));
  }

  allocateId(): number {
    // Past 2^53 − 1, ids would collide (2^53 + 1 is 2^53 in a double) and files would not read back.
    if (this.nextFreeId > Number.MAX_SAFE_INTEGER) throw new SceneError('the scene has used every id there is');
    return this.nextFreeId++;
  }

  /** Makes sure ids up to `id` are never handed out again (after loading, or when a command restores an id). */
  reserveId(id: number): void {
    if (!Number.isSafeInteger(id) || id < 0) throw new SceneError(`id ${id} is not a whole number from 1 to ${Number.MAX_SAFE_INTEGER}`);
    if (id >= this.nextFreeId) this.nextFreeId = id + 1;
  }

  subscribe(listener: SceneListener): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  insertObject(object: SceneObject, index = this.objectList.length): void {
    if (this.byId.has(object.id)) throw new SceneError(`object id ${object.id} is already used`);
    const misplaced = object.slots.find((slot, i) => object.channels[i]!.type !== slot.type);
    if (misplaced) throw new SceneError(`object ${object.id}'s channel ${misplaced.index} must be ${misplaced.type}, not ${object.channels[misplaced.index]!.type}`);
    this.checkProperties(object.properties());
    this.checkPath(object, object.properties());
    this.checkTarget(object, object.target);
    this.checkRelations(object, object.parent, object.target, object.follow?.path ?? null);
    this.objectList.splice(index, 0, object);
    this.byId.set(object.id, object);
    this.reserveId(object.id);
    for (const channel of object.channels) this.reserveKeyIds(channel);
    this.emit({ kind: 'objects' });
  }

  /**
   * Removes an object and returns its index. Cameras that look at it must have been retargeted first, and its
   * children given another parent.
   */
  removeObject(id: number): number {
    const object = this.requireObject(id);
    const watcher = this.objectList.find((o) => o.target === id);
    if (watcher) throw new SceneError(`object ${id} is the target of camera ${watcher.id}`);
    const follower = this.objectList.find((o) => o.follow?.path === id);
    if (follower) throw new SceneError(`${object.name} is the path ${follower.name} follows`);
    const child = this.objectList.find((o) => o.parent === id);
    if (child) throw new SceneError(`${object.name} is the parent of ${child.name}`);
    const index = this.objectList.indexOf(object);
    this.objectList.splice(index, 1);
    this.byId.delete(id);
    this.emit({ kind: 'objects' });
    return index;
  }

  setObjectProperties(id: number, properties: Partial<ObjectProperties>): void {
    const object = this.requireObject(id);
    this.checkProperties(properties);
    this.checkPath(object, properties);
    if (properties.target !== undefined) this.checkTarget(object, properties.target);
    if (properties.parent !== undefined || properties.target !== undefined || properties.follow !== undefined) {
      const parent = properties.parent === undefined ? object.parent : properties.parent;
      const target = properties.target === undefined ? object.target : properties.target;
      const follow = properties.follow === undefined ? object.follow : properties.follow;
      this.checkRelations(object, parent, target, follow?.path ?? null);
    }
    Object.assign(object, properties);
    this.emit({ kind: 'object', id });
  }

  setChannel(id: number, channel: Channel): void {
    const object = this.requireObject(id);
    const index = channelIndex(object.type, channel.type);
    const problem = channel.keyCount > 0 ? keyingProblem(object.type, channel.type) : null;
    if (problem !== null) throw new SceneError(problem);
    object.channels[index] = channel;
    this.reserveKeyIds(channel);
    this.emit({ kind: 'channel', id, channel: index });
  }

  setTime(time: SceneTime): void {
    checkTime(time);
    this.timeSettings = time;
    this.emit({ kind: 'time' });
  }

  setRender(settings: RenderSettings): void {
    const problem = renderSettingsProblem(settings);
    if (problem !== null) throw new SceneError(problem);
    this.renderSettings = settings;
    this.emit({ kind: 'render' });
  }

  setFrameCurrent(frame: number): void {
    const problem = frameProblem('the current frame', frame);
    if (problem !== null) throw new SceneError(problem);
    if (frame === this.currentFrame) return;
    // Not -0 (which === 0 would leave unchanged, so a file of it would read back as 0).
    this.currentFrame = frame === 0 ? 0 : frame;
    this.emit({ kind: 'frame' });
  }

  private reserveKeyIds(channel: Channel): void {
    for (let i = 0; i < channel.keyCount; i++) this.reserveId(channel.keyId(i));
  }

  private checkProperties(properties: Partial<ObjectProperties>): void {
    const problem = propertiesProblem(properties);
    if (problem !== null) throw new SceneError(problem);
  }

  private checkTarget(object: SceneObject, target: number | null): void {
    const problem = target === null ? null : targetProblem(object, target, this.byId.get(target));
    if (problem !== null) throw new SceneError(problem);
  }

  /** A spline only on a Path, a follow path only on a kind that follows, and of a Path in the scene. */
  private checkPath(object: SceneObject, properties: Partial<ObjectProperties>): void {
    const follow = properties.follow;
    const problem =
      pathPropertiesProblem(object, properties) ?? (follow == null ? null : followTargetProblem(object, follow.path, this.byId.get(follow.path)));
    if (problem !== null) throw new SceneError(problem);
  }

  private checkRelations(object: SceneObject, parent: number | null, target: number | null, path: number | null): void {
    const problem = relationProblem((id) => this.byId.get(id), object, parent, target, path);
    if (problem !== null) throw new SceneError(problem);
  }

  private emit(change: SceneChange): void {
    for (const listener of this.listeners) listener(change);
  }
}

/** Refuses a frame range beyond Blender's, or backwards, or a rate that is not a positive number. */
export function checkTime(time: SceneTime): void {
  const { frameStart, frameEnd, framesPerSecond } = time;
  const problem = frameProblem('the start frame', frameStart) ?? frameProblem('the end frame', frameEnd);
  if (problem !== null) throw new SceneError(problem);
  if (frameEnd < frameStart) throw new SceneError(`the end frame ${frameEnd} lies before the start ${frameStart}`);
  if (!(framesPerSecond > 0) || !Number.isFinite(framesPerSecond)) {
    throw new SceneError(`frames per second must be a positive number, not ${framesPerSecond}`);
  }
}
