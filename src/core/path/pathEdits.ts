import type { Vec3 } from '../types.js';
import { userHandle } from '../handles.js';
import { type PathHandleType, type PathPoint, PathError, PathSpline } from './PathSpline.js';

/**
 * The edits of a path's points, as Blender's curve edit mode makes them: each returns a new spline (splines never
 * change) or throws a PathError and changes nothing.
 */

/** A part of a path that can be picked and moved: a point, or one of its handles. */
export interface PathPart {
  readonly point: number;
  readonly part: 'position' | 'handleIn' | 'handleOut';
}

/**
 * Moves parts by `delta` (in the path's own frame): transformParts with a translation.
 */
export function moveParts(spline: PathSpline, parts: readonly PathPart[], delta: Vec3): PathSpline {
  return transformParts(spline, parts, (v) => add(v, delta));
}

/**
 * Maps parts by `map` (in the path's own frame: a move, a turn or a scale about a centre). A point carries its
 * handles along (derived ones are derived again where it lands). A handle mapped alone, as in Blender: of an
 * ALIGNED point turns the other handle to stay in line with it, keeping that one's length, so that the path stays
 * smooth through the point; of an AUTO point makes it ALIGNED so; of a VECTOR point makes it FREE; of a FREE point
 * moves alone. Both handles of a point mapped together go as they are.
 */
export function transformParts(spline: PathSpline, parts: readonly PathPart[], map: (v: Vec3) => Vec3): PathSpline {
  const points = spline.points();
  const moved = new Map<number, Set<PathPart['part']>>();
  for (const { point, part } of parts) {
    checkPoint(points, point);
    const set = moved.get(point) ?? new Set();
    set.add(part);
    moved.set(point, set);
  }
  const next = points.map((p, i) => {
    const set = moved.get(i);
    if (set === undefined) return p;
    if (set.has('position') || (set.has('handleIn') && set.has('handleOut'))) {
      return { ...p, position: map(p.position), handleIn: map(p.handleIn), handleOut: map(p.handleOut) };
    }
    const side = set.has('handleIn') ? 'handleIn' : 'handleOut';
    const other = side === 'handleIn' ? 'handleOut' : 'handleIn';
    const handle = map(p[side]);
    const type = userHandle(p.handle);
    return { ...p, handle: type, [side]: handle, [other]: type === 'ALIGNED' ? alignedOpposite(p.position, handle, p[other]) : p[other] };
  });
  return new PathSpline(next, spline.closed);
}

/**
 * Adds a point after the last (Blender's extrude of an end point): at `position`, with the last point's handle
 * type, its handles a third of the way back to the last point and as far beyond, so the path arrives smoothly.
 */
export function appendPoint(spline: PathSpline, position: Vec3): PathSpline {
  const points = spline.points();
  const last = points[points.length - 1]!;
  const back = scale(sub(last.position, position), 1 / 3);
  const point: PathPoint = { position, handleIn: add(position, back), handleOut: sub(position, back), handle: last.handle };
  return new PathSpline([...points, point], spline.closed);
}

/**
 * Sets the handle type of points (Blender's V): VECTOR and AUTO handles are derived from then on; ALIGNED turns the
 * in handle in line with the out one, keeping its length; FREE keeps the handles where they are.
 */
export function setHandleTypes(spline: PathSpline, indices: ReadonlySet<number>, handle: PathHandleType): PathSpline {
  const points = spline.points();
  for (const i of indices) checkPoint(points, i);
  return new PathSpline(
    points.map((p, i) => {
      if (!indices.has(i)) return p;
      return handle === 'ALIGNED' ? { ...p, handle, handleIn: alignedOpposite(p.position, p.handleOut, p.handleIn) } : { ...p, handle };
    }),
    spline.closed,
  );
}

/** Removes points; a path keeps at least two. */
export function deletePoints(spline: PathSpline, indices: ReadonlySet<number>): PathSpline {
  const points = spline.points();
  for (const i of indices) checkPoint(points, i);
  const kept = points.filter((_, i) => !indices.has(i));
  if (kept.length < 2) throw new PathError(`a path keeps at least 2 points: deleting ${indices.size} of its ${points.length} leaves ${kept.length}`);
  return new PathSpline(kept, spline.closed);
}

/**
 * A new point at curve parameter `t` of `segment` that leaves the path as it was: de Casteljau's split of the
 * segment, the neighbours' handles shortened to the halves' and the new point's handles the inner ones.
 */
export function insertPoint(spline: PathSpline, segment: number, t: number): PathSpline {
  if (!(t > 0 && t < 1)) throw new PathError(`a point is inserted inside a segment, at a parameter between 0 and 1, not ${t}`);
  const c = spline.controlPoints(segment);
  const at = (k: number): Vec3 => ({ x: c[k * 3]!, y: c[k * 3 + 1]!, z: c[k * 3 + 2]! });
  const [p0, p1, p2, p3] = [at(0), at(1), at(2), at(3)];
  const a = lerp(p0, p1, t), b = lerp(p1, p2, t), d = lerp(p2, p3, t);
  const e = lerp(a, b, t), f = lerp(b, d, t);
  const middle = lerp(e, f, t);
  const points = spline.points();
  const start = segment;
  const end = (segment + 1) % points.length;
  // The neighbours' handles are the split's now, no longer derived.
  points[start] = { ...points[start]!, handleOut: a, handle: userHandle(points[start]!.handle) };
  points[end] = { ...points[end]!, handleIn: d, handle: userHandle(points[end]!.handle) };
  points.splice(segment + 1, 0, { position: middle, handleIn: e, handleOut: f, handle: 'ALIGNED' });
  return new PathSpline(points, spline.closed);
}

function checkPoint(points: readonly PathPoint[], i: number): void {
  if (!Number.isInteger(i) || i < 0 || i >= points.length) throw new PathError(`the path has no point ${i} (it has 0 to ${points.length - 1})`);
}

/** The handle opposite `handle` about `position`, in line with it, as long as `current` is. */
function alignedOpposite(position: Vec3, handle: Vec3, current: Vec3): Vec3 {
  const away = sub(position, handle);
  const length = Math.hypot(away.x, away.y, away.z);
  if (length === 0) return current;
  const keep = Math.hypot(current.x - position.x, current.y - position.y, current.z - position.z);
  return add(position, scale(away, keep / length));
}

const add = (a: Vec3, b: Vec3): Vec3 => ({ x: a.x + b.x, y: a.y + b.y, z: a.z + b.z });
const sub = (a: Vec3, b: Vec3): Vec3 => ({ x: a.x - b.x, y: a.y - b.y, z: a.z - b.z });
const scale = (a: Vec3, k: number): Vec3 => ({ x: a.x * k, y: a.y * k, z: a.z * k });
const lerp = (a: Vec3, b: Vec3, t: number): Vec3 => ({ x: a.x + (b.x - a.x) * t, y: a.y + (b.y - a.y) * t, z: a.z + (b.z - a.z) * t });
