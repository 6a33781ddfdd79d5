import { propertyOffset } from '../core/kinds.js';
import { transformPoint } from '../core/matrix.js';
import { objectPoses } from '../core/scenePose.js';
import { withDependencies } from '../core/worldPose.js';
import type { EditorSession } from './EditorSession.js';

/** Whether two lists of what paths are computed from hold the same things. */
function sameSources(a: readonly unknown[], b: readonly unknown[]): boolean {
  return a.length === b.length && a.every((x, i) => x === b[i]);
}

/** The path of one object's pivot through the world, frame by frame. */
export interface MotionPath {
  readonly objectId: number;
  /** The first and last frame of the path (whole frames). */
  readonly start: number;
  readonly end: number;
  /** x, y, z of the pivot at every frame from start to end. */
  readonly points: Float64Array;
  /** The frames in start..end where the object has a translation key: drawn larger. */
  readonly keyFrames: readonly number[];
}

/** Which frames a path covers: a window around the current frame, or the scene's range. */
export type MotionPathRange = { readonly kind: 'around'; readonly before: number; readonly after: number } | { readonly kind: 'scene' };

/** More frames than a path would ever be drawn with: a bound on the work one update can cost. */
export const MAX_PATH_FRAMES = 100_000;

/**
 * The most points all paths shown hold together (24 MB of numbers): with many objects selected over a long range,
 * each path covers fewer frames around the current one, so that no selection costs minutes and gigabytes.
 */
export const MAX_TOTAL_POINTS = 1_000_000;

/**
 * Motion paths: where the pivots of the selected objects (and of objects whose path is pinned) go over a range of
 * frames, as the world pose (worldPose.ts) places them, so that spacing and arcs can be judged in the viewport.
 * Paths are computed when asked for, each kept until what it is computed from changes (its frames, the object's
 * curves and values, and those of its parents and target), so a view may ask every frame and an edit of one object
 * computes its path alone; a drag of a key changes the document, and the path follows it live. All paths together
 * hold at most MAX_TOTAL_POINTS points.
 */
export class MotionPaths {
  private shownState = false;
  private rangeState: MotionPathRange = { kind: 'around', before: 24, after: 24 };
  private readonly pinnedIds = new Set<number>();
  private cache: { version: number; frame: number; paths: readonly MotionPath[] } | null = null;
  /** Each object's path with what it was computed from: only a path whose sources changed is computed again. */
  private readonly byObject = new Map<number, { path: MotionPath; sources: unknown[] }>();
  /** Paths computed since construction: what an update costs, for tests and benchmarks. */
  computed = 0;

  constructor(private readonly session: EditorSession) {
    // Pinned ids name objects of the document they were pinned in.
    session.subscribeDocument(() => this.pinnedIds.clear());
  }

  /** Whether the selected objects show their paths (View → Motion Paths). */
  get shown(): boolean {
    return this.shownState;
  }

  setShown(shown: boolean): void {
    this.shownState = shown;
    this.invalidate();
  }

  get range(): MotionPathRange {
    return this.rangeState;
  }

  setRange(range: MotionPathRange): void {
    if (range.kind === 'around' && !(range.before >= 0 && range.after >= 0 && range.before + range.after < MAX_PATH_FRAMES)) {
      throw new RangeError(`a motion path window takes 0 to ${MAX_PATH_FRAMES} frames before and after, not ${range.before} and ${range.after}`);
    }
    this.rangeState = range;
    this.invalidate();
  }

  /** Whether an object shows its path even when it is not selected. */
  isPinned(id: number): boolean {
    return this.pinnedIds.has(id);
  }

  /** Pins or unpins the path of each object given: pinned if any of them was not. */
  togglePinned(ids: readonly number[]): void {
    const pin = ids.some((id) => !this.pinnedIds.has(id));
    for (const id of ids) {
      if (pin) this.pinnedIds.add(id);
      else this.pinnedIds.delete(id);
    }
    this.invalidate();
  }

  /** The paths to draw now. The same array until something they depend on changes. */
  paths(): readonly MotionPath[] {
    const { session } = this;
    const frame = this.rangeState.kind === 'around' ? session.frame : 0;
    if (this.cache && this.cache.version === session.version && this.cache.frame === frame) return this.cache.paths;
    const scene = session.scene;
    const ids = [...new Set([...(this.shownState ? session.selection.all : []), ...this.pinnedIds])].filter((id) => scene.object(id) !== undefined);
    const frames = this.frames(ids.length);
    const paths: MotionPath[] = [];
    for (const id of ids) {
      const sources = this.sources(id, frames);
      const kept = this.byObject.get(id);
      if (kept && sameSources(kept.sources, sources)) {
        paths.push(kept.path);
        continue;
      }
      const path = this.compute(id, frames);
      this.byObject.set(id, { path, sources });
      paths.push(path);
    }
    for (const id of this.byObject.keys()) if (!ids.includes(id)) this.byObject.delete(id);
    this.cache = { version: session.version, frame, paths };
    return paths;
  }

  /**
   * What a path is computed from: its frames, and of the object and all it is posed from, the object, its channels
   * and its properties. Channels and property values are replaced, never changed, when edited: the same ones are
   * the same curves and values.
   */
  private sources(id: number, [start, end]: [number, number]): unknown[] {
    const { scene, evaluator } = this.session;
    const out: unknown[] = [scene, evaluator, start, end];
    for (const o of withDependencies([scene.requireObject(id)], (i) => scene.object(i))) {
      out.push(o, o.rotationMode, o.pivot, o.translation, o.rotation, o.quaternion, o.scale, o.parent, o.parentInverse, o.target);
      out.push(o.follow, o.spline, o.pathDistance, o.pathBank, ...o.channels);
    }
    return out;
  }

  /**
   * The path of one object over the current range: its channels (and those of its parents, target and path, which
   * move and aim it) from the Evaluator, placed by the world pose, frame by frame.
   */
  compute(id: number, [start, end]: [number, number] = this.frames(1)): MotionPath {
    const { scene, evaluator } = this.session;
    const object = scene.requireObject(id);
    const frames = Float64Array.from({ length: end - start + 1 }, (_, i) => start + i);
    const { worlds } = objectPoses(scene, evaluator, object, frames);
    const at = new Float64Array(3);
    const points = new Float64Array(frames.length * 3);
    const { x, y, z } = object.pivot;
    for (let i = 0; i < frames.length; i++) points.set(transformPoint(worlds, i * 16, x, y, z, at), i * 3);
    const keyFrames = new Set<number>();
    const translation = propertyOffset(object.type, 'translation')!;
    for (const channel of object.channels.slice(translation, translation + 3)) {
      for (let k = 0; k < channel.keyCount; k++) {
        const f = channel.frame(k);
        if (f >= start && f <= end) keyFrames.add(f);
      }
    }
    this.computed++;
    return { objectId: id, start, end, points, keyFrames: [...keyFrames].sort((a, b) => a - b) };
  }

  /**
   * The whole frames each of `count` paths covers now: the range asked for, or, when `count` paths of it would hold
   * more than MAX_TOTAL_POINTS, as many frames around the current one as their share.
   */
  private frames(count: number): [number, number] {
    const range = this.rangeState;
    let start: number, end: number;
    if (range.kind === 'scene') {
      const { frameStart, frameEnd } = this.session.scene.time;
      start = Math.ceil(frameStart);
      end = Math.max(start, Math.min(Math.floor(frameEnd), start + MAX_PATH_FRAMES - 1));
    } else {
      const frame = Math.round(this.session.frame);
      [start, end] = [frame - Math.round(range.before), frame + Math.round(range.after)];
    }
    const share = Math.max(1, Math.floor(MAX_TOTAL_POINTS / Math.max(1, count)));
    if (end - start + 1 <= share) return [start, end];
    // The share's frames about the current frame, kept within the range.
    const frame = Math.min(end, Math.max(start, Math.round(this.session.frame)));
    const from = Math.min(Math.max(start, frame - Math.floor((share - 1) / 2)), end - share + 1);
    return [from, from + share - 1];
  }

  private invalidate(): void {
    this.cache = null;
    this.session.changed();
  }
}
