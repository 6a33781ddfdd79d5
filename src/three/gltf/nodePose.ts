import { ROTATION_ORDERS, type RotationOrder, type Vec3 } from '../../core/types.js';

/**
 * An object's glTF node from its own matrix L in its parent's frame (worldPose.ts's local matrices): the node carries
 * T(t + p)·R·S, which is L·T(p), and what the object shows (mesh, camera, light) sits in it, or in a child at T(−p)
 * when the object has a pivot. So the node's translation is where L puts the pivot, and its rotation and scale are
 * L's columns split into lengths and directions. An object's own transform has no shear, so the split is exact;
 * the shear a hierarchy makes lives in the nodes between parent and child (affineNodes).
 *
 * Matrices are 16 numbers column-major at offset `m` of `matrices`; results go into `out` at `o`.
 */

/** The node's translation: W·p. */
export function nodeTranslation(matrices: Float64Array, m: number, pivot: Vec3, out: Writable, o: number): void {
  const { x, y, z } = pivot;
  for (let r = 0; r < 3; r++) out[o + r] = matrices[m + r]! * x + matrices[m + 4 + r]! * y + matrices[m + 8 + r]! * z + matrices[m + 12 + r]!;
}

/**
 * The node's scale: the length of each of W's axes, negative where `signs` says so. A matrix cannot tell which axes
 * were mirrored (−1, −1, 1 is a half turn), so the caller gives the signs of the object's own scale: then the
 * node's scale is the object's, and a scale track written from the keys fits the rotation taken from W.
 */
export function nodeScale(matrices: Float64Array, m: number, signs: ArrayLike<number>, out: Writable, o: number): void {
  for (let axis = 0; axis < 3; axis++) out[o + axis] = axisLength(matrices, m + axis * 4) * signs[axis]!;
}

/**
 * The node's rotation as glTF's quaternion (x, y, z, w): W's axes divided by the node's scale (nodeScale, with the
 * same signs). An axis scaled to nothing is the cross product of the other two; with two or three such axes any
 * rotation gives the same matrix, and the node takes none.
 */
export function nodeRotation(matrices: Float64Array, m: number, signs: ArrayLike<number>, out: Writable, o: number): void {
  let flat = -1;
  let flats = 0;
  for (let axis = 0; axis < 3; axis++) {
    const length = axisLength(matrices, m + axis * 4);
    if (length === 0) {
      flat = axis;
      flats++;
    }
    for (let r = 0; r < 3; r++) AXES[axis * 3 + r] = length === 0 ? 0 : matrices[m + axis * 4 + r]! / (length * signs[axis]!);
  }
  if (flats > 1) {
    out[o] = 0; out[o + 1] = 0; out[o + 2] = 0; out[o + 3] = 1;
    return;
  }
  if (flat >= 0) {
    const a = ((flat + 1) % 3) * 3, b = ((flat + 2) % 3) * 3;
    AXES[flat * 3] = AXES[a + 1]! * AXES[b + 2]! - AXES[a + 2]! * AXES[b + 1]!;
    AXES[flat * 3 + 1] = AXES[a + 2]! * AXES[b]! - AXES[a]! * AXES[b + 2]!;
    AXES[flat * 3 + 2] = AXES[a]! * AXES[b + 1]! - AXES[a + 1]! * AXES[b]!;
  }
  rotationQuaternion(AXES, out, o);
}

function axisLength(matrices: Float64Array, at: number): number {
  return Math.hypot(matrices[at]!, matrices[at + 1]!, matrices[at + 2]!);
}

/** A 3×3 column-major rotation as a unit quaternion (x, y, z, w), by its largest component (Shepperd's method). */
function rotationQuaternion(r: Float64Array, out: Writable, o: number): void {
  const m11 = r[0]!, m21 = r[1]!, m31 = r[2]!;
  const m12 = r[3]!, m22 = r[4]!, m32 = r[5]!;
  const m13 = r[6]!, m23 = r[7]!, m33 = r[8]!;
  const trace = m11 + m22 + m33;
  let x: number, y: number, z: number, w: number;
  if (trace > 0) {
    const s = 0.5 / Math.sqrt(trace + 1);
    w = 0.25 / s; x = (m32 - m23) * s; y = (m13 - m31) * s; z = (m21 - m12) * s;
  } else if (m11 > m22 && m11 > m33) {
    const s = 2 * Math.sqrt(1 + m11 - m22 - m33);
    w = (m32 - m23) / s; x = 0.25 * s; y = (m12 + m21) / s; z = (m13 + m31) / s;
  } else if (m22 > m33) {
    const s = 2 * Math.sqrt(1 + m22 - m11 - m33);
    w = (m13 - m31) / s; x = (m12 + m21) / s; y = 0.25 * s; z = (m23 + m32) / s;
  } else {
    const s = 2 * Math.sqrt(1 + m33 - m11 - m22);
    w = (m21 - m12) / s; x = (m13 + m31) / s; y = (m23 + m32) / s; z = 0.25 * s;
  }
  // Rounding in the matrix leaves the quaternion a little off unit length; glTF asks for unit rotations.
  const length = Math.hypot(x, y, z, w);
  out[o] = x / length; out[o + 1] = y / length; out[o + 2] = z / length; out[o + 3] = w / length;
}

/**
 * The rotation of Euler angles in degrees applied in `order` ('XYZ': about X first, the matrix Rz·Ry·Rx as
 * matrix.ts's eulerRotation makes it) as glTF's quaternion (x, y, z, w), from the half angles, without a matrix:
 * the quaternion of the third axis times the second's times the first's.
 */
export function eulerQuaternion(angles: ArrayLike<number>, a: number, order: RotationOrder, out: Writable, o: number): void {
  // Each axis's quaternion (x, y, z, w) in turn, multiplied onto the product from the left.
  const axes = ORDER_AXES[order];
  let x = 0, y = 0, z = 0, w = 1;
  for (let k = 0; k < 3; k++) {
    const axis = axes[k]!;
    const half = angles[a + axis]! * HALF_DEGREE;
    const s = Math.sin(half);
    const c = Math.cos(half);
    // (c + s·e) · (w + v) with e the unit axis: w' = c·w − s·v[axis], v' = c·v + s·w·e + s·(e × v).
    const ex = axis === 0 ? s : 0, ey = axis === 1 ? s : 0, ez = axis === 2 ? s : 0;
    const nx = c * x + ex * w + (ey * z - ez * y);
    const ny = c * y + ey * w + (ez * x - ex * z);
    const nz = c * z + ez * w + (ex * y - ey * x);
    w = c * w - (ex * x + ey * y + ez * z);
    x = nx; y = ny; z = nz;
  }
  out[o] = x; out[o + 1] = y; out[o + 2] = z; out[o + 3] = w;
}

/** Blender's quaternion (w, x, y, z) normalised as glTF's (x, y, z, w); a zero one is no rotation (matrix.ts). */
export function normalisedQuaternion(q: ArrayLike<number>, a: number, out: Writable, o: number): void {
  const length = Math.sqrt(q[a]! * q[a]! + q[a + 1]! * q[a + 1]! + q[a + 2]! * q[a + 2]! + q[a + 3]! * q[a + 3]!);
  if (!(length > 0)) {
    out[o] = 0; out[o + 1] = 0; out[o + 2] = 0; out[o + 3] = 1;
    return;
  }
  out[o] = q[a + 1]! / length; out[o + 1] = q[a + 2]! / length; out[o + 2] = q[a + 3]! / length; out[o + 3] = q[a]! / length;
}

const HALF_DEGREE = Math.PI / 360;
/** Each Euler order's axes in the order they apply, as indices. */
const ORDER_AXES = Object.fromEntries(ROTATION_ORDERS.map((order) => [order, Int8Array.from(order, (axis) => 'XYZ'.indexOf(axis))])) as Record<RotationOrder, Int8Array>;

/** Where results go: a plain or typed array. */
type Writable = { [i: number]: number };

/** Scratch: the rotation's axes, reused on every call (sampling runs this per object and sample). */
const AXES = new Float64Array(9);

/** A glTF node's transform: T·R·S, rotation as (x, y, z, w). */
export interface NodeTransform {
  translation: number[];
  rotation: number[];
  scale: number[];
}

/**
 * An affine matrix (16 numbers, column-major) as a chain of glTF nodes, outermost first, whose product it is: one
 * node T·R·S when its axes stand at right angles (no shear), else two, T·U·Σ and V^T from the singular value
 * decomposition of its 3×3 part A = U·Σ·V^T. No single TRS node can hold shear (a rotated child of a non-uniformly
 * scaled parent's inverse has it); two can hold any affine matrix, exactly up to rounding.
 */
export function affineNodes(m: ArrayLike<number>): NodeTransform[] {
  const a = [m[0]!, m[1]!, m[2]!, m[4]!, m[5]!, m[6]!, m[8]!, m[9]!, m[10]!];
  const translation = [m[12]!, m[13]!, m[14]!];
  const column = (c: number) => [a[c * 3]!, a[c * 3 + 1]!, a[c * 3 + 2]!];
  const dot = (u: number[], v: number[]) => u[0]! * v[0]! + u[1]! * v[1]! + u[2]! * v[2]!;
  const lengths = [0, 1, 2].map((c) => Math.hypot(...column(c)));
  const size = Math.max(...lengths);
  const orthogonal = [[0, 1], [0, 2], [1, 2]].every(([i, j]) => Math.abs(dot(column(i!), column(j!))) <= 1e-12 * size * size);
  const determinant = det3(a);
  if (orthogonal) {
    // A = R·S: each axis over its length, one mirrored when A mirrors.
    const signs = [determinant < 0 ? -1 : 1, 1, 1];
    const rotation = new Float64Array(9);
    for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) rotation[c * 3 + r] = a[c * 3 + r]! / (lengths[c]! * signs[c]!);
    return [{ translation, rotation: quaternionOf(rotation), scale: lengths.map((l, c) => l * signs[c]!) }];
  }
  const { u, sigma, v } = singularValues(a);
  // V^T as a rotation: the transpose of V's columns.
  const vt = new Float64Array(9);
  for (let c = 0; c < 3; c++) for (let r = 0; r < 3; r++) vt[c * 3 + r] = v[r * 3 + c]!;
  return [
    { translation, rotation: quaternionOf(u), scale: sigma },
    { translation: [0, 0, 0], rotation: quaternionOf(vt), scale: [1, 1, 1] },
  ];
}

/**
 * A = U·Σ·V^T with U and V proper rotations (3×3 column-major) and Σ diagonal, one entry negative when A mirrors:
 * V and Σ² from the eigenvectors and eigenvalues of AᵀA by Jacobi rotations, then U = A·V·Σ⁻¹.
 */
function singularValues(a: number[]): { u: Float64Array; sigma: number[]; v: Float64Array } {
  // S = AᵀA, symmetric: S[i][j] = column i · column j.
  const s = new Float64Array(9);
  for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) s[j * 3 + i] = a[i * 3]! * a[j * 3]! + a[i * 3 + 1]! * a[j * 3 + 1]! + a[i * 3 + 2]! * a[j * 3 + 2]!;
  const v = Float64Array.of(1, 0, 0, 0, 1, 0, 0, 0, 1);
  const at = (m: Float64Array, row: number, col: number) => m[col * 3 + row]!;
  for (let sweep = 0; sweep < 50; sweep++) {
    const off = Math.abs(at(s, 0, 1)) + Math.abs(at(s, 0, 2)) + Math.abs(at(s, 1, 2));
    const scale = Math.abs(at(s, 0, 0)) + Math.abs(at(s, 1, 1)) + Math.abs(at(s, 2, 2));
    if (off <= 1e-17 * scale) break;
    for (const [p, q] of [[0, 1], [0, 2], [1, 2]] as const) {
      const spq = at(s, p, q);
      if (spq === 0) continue;
      // The rotation in the p–q plane that zeroes S[p][q].
      const theta = (at(s, q, q) - at(s, p, p)) / (2 * spq);
      const t = Math.sign(theta || 1) / (Math.abs(theta) + Math.sqrt(theta * theta + 1));
      const c = 1 / Math.sqrt(t * t + 1);
      const sn = t * c;
      rotate(s, v, p, q, c, sn);
    }
  }
  const values = [0, 1, 2].map((i) => Math.sqrt(Math.max(0, at(s, i, i))));
  // Largest first, V's columns with them; V a proper rotation.
  const order = [0, 1, 2].sort((i, j) => values[j]! - values[i]!);
  const vSorted = new Float64Array(9);
  order.forEach((from, to) => {
    for (let r = 0; r < 3; r++) vSorted[to * 3 + r] = v[from * 3 + r]!;
  });
  if (det3(Array.from(vSorted)) < 0) for (let r = 0; r < 3; r++) vSorted[6 + r] = -vSorted[6 + r]!;
  // U's columns: A·v₁ and A·v₂ made orthonormal, the third their cross product, so that a small singular value is
  // not divided by; Σ is what A gives along them (the last one negative when A mirrors).
  const av = [0, 1, 2].map((c) => [0, 1, 2].map((r) => a[r]! * vSorted[c * 3]! + a[3 + r]! * vSorted[c * 3 + 1]! + a[6 + r]! * vSorted[c * 3 + 2]!));
  const dotOf = (x: number[], y: number[]) => x[0]! * y[0]! + x[1]! * y[1]! + x[2]! * y[2]!;
  const first = av[0]!.map((x) => x / Math.hypot(...av[0]!));
  const along = dotOf(first, av[1]!);
  const rest = av[1]!.map((x, r) => x - along * first[r]!);
  const second = rest.map((x) => x / Math.hypot(...rest));
  const third = [first[1]! * second[2]! - first[2]! * second[1]!, first[2]! * second[0]! - first[0]! * second[2]!, first[0]! * second[1]! - first[1]! * second[0]!];
  const sigma = [Math.hypot(...av[0]!), dotOf(second, av[1]!), dotOf(third, av[2]!)];
  const u = Float64Array.from([...first, ...second, ...third]);
  return { u, sigma, v: vSorted };
}

/** S ← JᵀSJ and V ← VJ for the Jacobi rotation J in the p–q plane (cosine c, sine s). */
function rotate(sym: Float64Array, v: Float64Array, p: number, q: number, c: number, s: number): void {
  for (let k = 0; k < 3; k++) {
    // Columns p and q of S, then rows p and q.
    const skp = sym[p * 3 + k]!, skq = sym[q * 3 + k]!;
    sym[p * 3 + k] = c * skp - s * skq;
    sym[q * 3 + k] = s * skp + c * skq;
  }
  for (let k = 0; k < 3; k++) {
    const spk = sym[k * 3 + p]!, sqk = sym[k * 3 + q]!;
    sym[k * 3 + p] = c * spk - s * sqk;
    sym[k * 3 + q] = s * spk + c * sqk;
  }
  for (let k = 0; k < 3; k++) {
    const vkp = v[p * 3 + k]!, vkq = v[q * 3 + k]!;
    v[p * 3 + k] = c * vkp - s * vkq;
    v[q * 3 + k] = s * vkp + c * vkq;
  }
}

function det3(a: ArrayLike<number>): number {
  return a[0]! * (a[4]! * a[8]! - a[5]! * a[7]!) - a[3]! * (a[1]! * a[8]! - a[2]! * a[7]!) + a[6]! * (a[1]! * a[5]! - a[2]! * a[4]!);
}

function quaternionOf(rotation: Float64Array): number[] {
  const out = [0, 0, 0, 1];
  rotationQuaternion(rotation, out, 0);
  return out;
}
