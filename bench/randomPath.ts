import { type PathPoint, PathSpline } from '../src/core/path/PathSpline.js';

/**
 * The benchmarks' path: a smooth random walk of `count` points going on along +X, with aligned handles (the seed's
 * locked tangents) of different lengths on either side, from `rand` (stats.ts's seeded generator).
 */
export function randomPath(count: number, rand: () => number): PathSpline {
  const points: PathPoint[] = [];
  let x = 0, y = 0, z = 0;
  for (let i = 0; i < count; i++) {
    x += 1 + 4 * rand();
    y += 4 * rand() - 2;
    z += 4 * rand() - 2;
    const dx = 2 * rand() - 1, dy = 2 * rand() - 1, dz = 2 * rand() - 1;
    const before = 0.3 + rand(), after = 0.3 + rand();
    points.push({
      position: { x, y, z },
      handleIn: { x: x - dx * before, y: y - dy * before, z: z - dz * before },
      handleOut: { x: x + dx * after, y: y + dy * after, z: z + dz * after },
    });
  }
  return new PathSpline(points);
}
