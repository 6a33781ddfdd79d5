import { BufferGeometry, Float32BufferAttribute, Group, Line, LineBasicMaterial, Points, PointsMaterial } from 'three';
import type { MotionPath } from '../editor/MotionPaths.js';

const LINE = new LineBasicMaterial({ color: 0x8fb3d9 });
const FRAME_DOTS = new PointsMaterial({ color: 0xe8ecf2, size: 3, sizeAttenuation: false });
const KEY_DOTS = new PointsMaterial({ color: 0xffb347, size: 7, sizeAttenuation: false });
const CURRENT = new PointsMaterial({ color: 0x6be675, size: 9, sizeAttenuation: false });

/**
 * Draws motion paths: a line through the pivot's positions, a small dot at every frame (their spacing shows the
 * easing), a larger one at each key and the current frame marked. Rebuilt only when the paths change; the marker
 * moves with the frame.
 */
export class MotionPathView {
  readonly group = new Group();
  private shown: readonly MotionPath[] = [];
  private readonly markers: { path: MotionPath; geometry: BufferGeometry }[] = [];

  constructor() {
    this.group.name = 'Motion paths';
  }

  /** Shows these paths at the current frame; cheap when they are the ones already shown. */
  update(paths: readonly MotionPath[], frame: number): void {
    if (paths !== this.shown) this.rebuild(paths);
    for (const { path, geometry } of this.markers) {
      const i = Math.round(frame) - path.start;
      const inside = i >= 0 && i <= path.end - path.start;
      geometry.setDrawRange(0, inside ? 1 : 0);
      if (inside) {
        geometry.attributes.position!.setXYZ(0, path.points[i * 3]!, path.points[i * 3 + 1]!, path.points[i * 3 + 2]!);
        geometry.attributes.position!.needsUpdate = true;
      }
    }
  }

  private rebuild(paths: readonly MotionPath[]): void {
    this.clear();
    this.shown = paths;
    for (const path of paths) {
      const positions = new Float32BufferAttribute(Float32Array.from(path.points), 3);
      const line = new BufferGeometry().setAttribute('position', positions);
      const keys = new BufferGeometry().setAttribute(
        'position',
        new Float32BufferAttribute(path.keyFrames.flatMap((f) => Array.from(path.points.subarray((f - path.start) * 3, (f - path.start) * 3 + 3))), 3),
      );
      const marker = new BufferGeometry().setAttribute('position', new Float32BufferAttribute(new Float32Array(3), 3));
      this.group.add(new Line(line, LINE), new Points(line, FRAME_DOTS), new Points(keys, KEY_DOTS), new Points(marker, CURRENT));
      this.markers.push({ path, geometry: marker });
    }
    // The paths sit where the objects move, never culled for being outside a stale bounding sphere.
    this.group.traverse((o) => (o.frustumCulled = false));
  }

  private clear(): void {
    const geometries = new Set<BufferGeometry>();
    for (const child of this.group.children) geometries.add((child as Line | Points).geometry);
    for (const geometry of geometries) geometry.dispose();
    this.group.clear();
    this.markers.length = 0;
  }

  dispose(): void {
    this.clear();
  }
}
