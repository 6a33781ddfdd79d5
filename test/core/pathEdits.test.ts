import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { appendPoint, deletePoints, insertPoint, moveParts, setHandleTypes } from '../../src/core/path/pathEdits.js';
import { type PathPoint, PathSpline } from '../../src/core/path/PathSpline.js';
import { arcLengthOf } from '../../src/core/path/FollowPath.js';

/** The edits of a path's points (edit mode): each gives a new spline and leaves the one it was given as it was. */

const coordinate = fc.double({ min: -20, max: 20, noNaN: true });
const vec = fc.record({ x: coordinate, y: coordinate, z: coordinate });
const point = fc.record({ position: vec, handleIn: vec, handleOut: vec });
const spline = fc.tuple(fc.array(point, { minLength: 2, maxLength: 8 }), fc.boolean()).map(([points, closed]) => new PathSpline(points as PathPoint[], closed));

describe('path point edits', () => {
  it('a point inserted on a segment leaves the curve as it was: same length, same places along it', () => {
    fc.assert(
      fc.property(spline, fc.nat(), fc.double({ min: 0.01, max: 0.99, noNaN: true }), (path, pick, t) => {
        const segment = pick % path.segmentCount;
        const split = insertPoint(path, segment, t);
        expect(split.pointCount).toBe(path.pointCount + 1);
        const before = arcLengthOf(path);
        const after = arcLengthOf(split);
        expect(Math.abs(after.length - before.length)).toBeLessThanOrEqual(1e-9 * Math.max(1, before.length));
        for (const share of [0, 0.2, 0.5, 0.77, 1]) {
          const a = before.pointAt(share * before.length);
          const b = after.pointAt(share * before.length);
          expect(Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!)).toBeLessThanOrEqual(1e-6 * Math.max(1, before.length));
        }
        // The new point lies on the old curve at t.
        const at = path.positionAt(segment, t);
        const p = split.points()[segment + 1]!.position;
        expect(Math.hypot(p.x - at[0]!, p.y - at[1]!, p.z - at[2]!)).toBeLessThanOrEqual(1e-9 * Math.max(1, before.length));
      }),
      { numRuns: 200 },
    );
  });

  it('an aligned point’s handle moved alone turns its opposite in line, keeping that one’s length; a point carries its handles', () => {
    fc.assert(
      fc.property(spline, fc.nat(), vec, fc.constantFrom('handleIn' as const, 'handleOut' as const), (free, pick, delta, side) => {
        const path = new PathSpline(free.points().map((p) => ({ ...p, handle: 'ALIGNED' as const })), free.closed);
        const i = pick % path.pointCount;
        const before = path.points()[i]!;
        const after = moveParts(path, [{ point: i, part: side }], delta).points()[i]!;
        const other = side === 'handleIn' ? 'handleOut' : 'handleIn';
        const length = (p: PathPoint, h: 'handleIn' | 'handleOut') => Math.hypot(p[h].x - p.position.x, p[h].y - p.position.y, p[h].z - p.position.z);
        const moved = { x: after[side].x - after.position.x, y: after[side].y - after.position.y, z: after[side].z - after.position.z };
        const opposite = { x: after[other].x - after.position.x, y: after[other].y - after.position.y, z: after[other].z - after.position.z };
        const m = Math.hypot(moved.x, moved.y, moved.z);
        fc.pre(m > 1e-6);
        expect(length(after, other)).toBeCloseTo(length(before, other), 9);
        if (length(before, other) > 1e-9) {
          // Opposite directions: the unit vectors add to nothing.
          const o = length(after, other);
          expect(Math.hypot(moved.x / m + opposite.x / o, moved.y / m + opposite.y / o, moved.z / m + opposite.z / o)).toBeLessThan(1e-9);
        }
        const carried = moveParts(path, [{ point: i, part: 'position' }], delta).points()[i]!;
        for (const h of ['position', 'handleIn', 'handleOut'] as const) expect(carried[h].x - before[h].x).toBeCloseTo(delta.x, 9);
      }),
    );
  });

  it('a point appended arrives smoothly, along the line from the old end, and deleting keeps two points at least', () => {
    const path = new PathSpline([
      { position: { x: 0, y: 0, z: 0 }, handleIn: { x: -1, y: 0, z: 0 }, handleOut: { x: 1, y: 0, z: 0 } },
      { position: { x: 3, y: 0, z: 0 }, handleIn: { x: 2, y: 0, z: 0 }, handleOut: { x: 4, y: 0, z: 0 } },
    ]);
    const longer = appendPoint(path, { x: 6, y: 3, z: 0 });
    expect(longer.pointCount).toBe(3);
    const added = longer.points()[2]!;
    expect(added.handleIn).toEqual({ x: 5, y: 2, z: 0 });
    expect(added.handleOut).toEqual({ x: 7, y: 4, z: 0 });
    // The old end is as it was.
    expect(longer.points()[1]).toEqual(path.points()[1]);
    expect(path.pointCount).toBe(2);
    expect(deletePoints(longer, new Set([1])).points().map((p) => p.position.x)).toEqual([0, 6]);
    expect(() => deletePoints(longer, new Set([0, 2]))).toThrow('at least 2 points');
    expect(() => deletePoints(longer, new Set([7]))).toThrow('no point 7');
  });

  it('handle types: VECTOR handles a third of the way to the neighbours, AUTO ones along the neighbours’ line as Blender makes them, and a moved derived handle becomes the animator’s', () => {
    const at = (x: number, y: number, z: number) => ({ x, y, z });
    const points: PathPoint[] = [
      { position: at(0, 0, 0), handleIn: at(0, 0, 0), handleOut: at(1, 0, 0), handle: 'FREE' },
      { position: at(3, 0, 0), handleIn: at(9, 9, 9), handleOut: at(9, 9, 9), handle: 'AUTO' },
      { position: at(6, 0, 0), handleIn: at(9, 9, 9), handleOut: at(9, 9, 9), handle: 'VECTOR' },
      { position: at(6, 3, 0), handleIn: at(6, 2, 0), handleOut: at(6, 4, 0), handle: 'ALIGNED' },
    ];
    const path = new PathSpline(points);
    const [, auto, vector] = path.points();
    // Evenly spaced and straight: 2·3 / (2 · 2.5614) of the spacing on each side, Blender's auto length.
    expect(auto!.handleIn.x).toBeCloseTo(3 - 3 / 2.5614, 12);
    expect(auto!.handleOut.x).toBeCloseTo(3 + 3 / 2.5614, 12);
    expect(auto!.handleIn.y).toBe(0);
    expect(vector!.handleIn).toEqual({ x: 5, y: 0, z: 0 });
    expect(vector!.handleOut).toEqual({ x: 6, y: 1, z: 0 });
    // Moved: an auto handle becomes aligned (the other follows), a vector one free (the other stays), a free one moves alone.
    const movedAuto = moveParts(path, [{ point: 1, part: 'handleOut' }], at(0, 1, 0)).points()[1]!;
    expect(movedAuto.handle).toBe('ALIGNED');
    expect(movedAuto.handleIn.y).toBeLessThan(0);
    const movedVector = moveParts(path, [{ point: 2, part: 'handleIn' }], at(0, 1, 0)).points()[2]!;
    expect(movedVector.handle).toBe('FREE');
    expect(movedVector.handleOut).toEqual(vector!.handleOut);
    const movedFree = moveParts(path, [{ point: 0, part: 'handleOut' }], at(0, 1, 0)).points()[0]!;
    expect(movedFree.handleIn).toEqual(points[0]!.handleIn);
    // A point of an auto neighbour moved: the auto handles are derived again from where it went.
    const shifted = moveParts(path, [{ point: 2, part: 'position' }], at(0, 3, 0)).points()[1]!;
    expect(shifted.handleOut.y).toBeGreaterThan(0);
    // V → Aligned puts the in handle in line with the out one, keeping its length.
    const bent = new PathSpline([{ ...points[0]!, handleIn: at(0, 2, 0) }, ...points.slice(1)]);
    const aligned = setHandleTypes(bent, new Set([0]), 'ALIGNED').points()[0]!;
    expect(aligned.handle).toBe('ALIGNED');
    // The out handle points along +X, 1 long: the in handle, 2 long, along −X.
    expect(aligned.handleIn.x).toBeCloseTo(-2, 12);
    expect(aligned.handleIn.y).toBeCloseTo(0, 12);
    // V → Auto derives the end point's handles from its one neighbour, mirrored: along the line to it.
    const freeToAuto = setHandleTypes(path, new Set([3]), 'AUTO').points()[3]!;
    expect(freeToAuto.handle).toBe('AUTO');
    expect(freeToAuto.handleIn.x).toBeCloseTo(6, 12);
    expect(freeToAuto.handleIn.y).toBeCloseTo(3 - 3 / 2.5614, 12);
    expect(freeToAuto.handleOut.y).toBeCloseTo(3 + 3 / 2.5614, 12);
    // An inserted point keeps the curve though its neighbours were derived: they become the animator's.
    const split = insertPoint(path, 1, 0.5);
    expect(split.points().map((p) => p.handle)).toEqual(['FREE', 'ALIGNED', 'ALIGNED', 'FREE', 'ALIGNED']);
    const a = path.positionAt(1, 0.25);
    const b = split.positionAt(1, 0.5);
    expect(Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!)).toBeLessThan(1e-12);
  });
});
