import type { RotationOrder } from './types.js';

/**
 * 4×4 matrices as 16 numbers in column-major order (three.js's Matrix4.elements, glTF's and Blender's layout when
 * read by columns), written into a Float64Array at an offset so that a scene's matrices live in one array.
 */

const DEG = Math.PI / 180;

/** Writes T(t)·R·S·T(−p) into `out` at `o`, R given as a 3×3 column-major rotation `r`. */
export function composeMatrix(
  out: Float64Array,
  o: number,
  tx: number, ty: number, tz: number,
  r: ArrayLike<number>,
  sx: number, sy: number, sz: number,
  px: number, py: number, pz: number,
): void {
  // Columns of R·S.
  const a0 = r[0]! * sx, a1 = r[1]! * sx, a2 = r[2]! * sx;
  const b0 = r[3]! * sy, b1 = r[4]! * sy, b2 = r[5]! * sy;
  const c0 = r[6]! * sz, c1 = r[7]! * sz, c2 = r[8]! * sz;
  out[o] = a0; out[o + 1] = a1; out[o + 2] = a2; out[o + 3] = 0;
  out[o + 4] = b0; out[o + 5] = b1; out[o + 6] = b2; out[o + 7] = 0;
  out[o + 8] = c0; out[o + 9] = c1; out[o + 10] = c2; out[o + 11] = 0;
  out[o + 12] = tx - (a0 * px + b0 * py + c0 * pz);
  out[o + 13] = ty - (a1 * px + b1 * py + c1 * pz);
  out[o + 14] = tz - (a2 * px + b2 * py + c2 * pz);
  out[o + 15] = 1;
}

/**
 * The rotation of Euler angles in degrees applied in `order` ('XYZ': about X first, the matrix Rz·Ry·Rx, as
 * Blender and Maya name it), as a 3×3 column-major matrix in `out`.
 */
export function eulerRotation(x: number, y: number, z: number, order: RotationOrder, out: Float64Array): Float64Array {
  const cx = Math.cos(x * DEG), sx = Math.sin(x * DEG);
  const cy = Math.cos(y * DEG), sy = Math.sin(y * DEG);
  const cz = Math.cos(z * DEG), sz = Math.sin(z * DEG);
  // Each axis's matrix, column-major; the product applies the order's first axis first (rightmost).
  const rx = [1, 0, 0, 0, cx, sx, 0, -sx, cx];
  const ry = [cy, 0, -sy, 0, 1, 0, sy, 0, cy];
  const rz = [cz, sz, 0, -sz, cz, 0, 0, 0, 1];
  const axes = { X: rx, Y: ry, Z: rz };
  const first = axes[order[0] as 'X' | 'Y' | 'Z'];
  const second = axes[order[1] as 'X' | 'Y' | 'Z'];
  const third = axes[order[2] as 'X' | 'Y' | 'Z'];
  multiply3(third, multiply3(second, first, SCRATCH), out);
  return out;
}

/** The rotation of the quaternion (w, x, y, z), normalised first as Blender normalises it; a zero one is no rotation. */
export function quaternionRotation(w: number, x: number, y: number, z: number, out: Float64Array): Float64Array {
  const length = Math.hypot(w, x, y, z);
  if (!(length > 0)) {
    out.set(IDENTITY3);
    return out;
  }
  w /= length; x /= length; y /= length; z /= length;
  out[0] = 1 - 2 * (y * y + z * z); out[1] = 2 * (x * y + w * z); out[2] = 2 * (x * z - w * y);
  out[3] = 2 * (x * y - w * z); out[4] = 1 - 2 * (x * x + z * z); out[5] = 2 * (y * z + w * x);
  out[6] = 2 * (x * z + w * y); out[7] = 2 * (y * z - w * x); out[8] = 1 - 2 * (x * x + y * y);
  return out;
}

/**
 * The rotation that points −Z from `eye` at `at` with +Y up, as three.js's Matrix4.lookAt turns cameras (with its
 * nudges when the two points meet or the view is straight up or down).
 */
export function aimRotation(ex: number, ey: number, ez: number, ax: number, ay: number, az: number, out: Float64Array): Float64Array {
  let zx = ex - ax, zy = ey - ay, zz = ez - az;
  if (zx * zx + zy * zy + zz * zz === 0) zz = 1;
  let l = Math.hypot(zx, zy, zz);
  zx /= l; zy /= l; zz /= l;
  // x = up × z with up = (0, 1, 0).
  let xx = zz, xz = -zx;
  if (xx * xx + xz * xz === 0) {
    zz += 0.0001;
    l = Math.hypot(zx, zy, zz);
    zx /= l; zy /= l; zz /= l;
    xx = zz; xz = -zx;
  }
  l = Math.hypot(xx, xz);
  xx /= l; xz /= l;
  // y = z × x, with x = (xx, 0, xz).
  const yx = zy * xz, yy = zz * xx - zx * xz, yz = -zy * xx;
  out[0] = xx; out[1] = 0; out[2] = xz;
  out[3] = yx; out[4] = yy; out[5] = yz;
  out[6] = zx; out[7] = zy; out[8] = zz;
  return out;
}

/** a·b of 3×3 column-major matrices into `out` (which may not be a or b). */
function multiply3(a: ArrayLike<number>, b: ArrayLike<number>, out: Float64Array): Float64Array {
  for (let col = 0; col < 3; col++) {
    for (let row = 0; row < 3; row++) {
      out[col * 3 + row] = a[row]! * b[col * 3]! + a[3 + row]! * b[col * 3 + 1]! + a[6 + row]! * b[col * 3 + 2]!;
    }
  }
  return out;
}

const IDENTITY3 = [1, 0, 0, 0, 1, 0, 0, 0, 1];
const SCRATCH = new Float64Array(9);

/** The point (x, y, z) moved by the matrix at `o` of `m`, into `out`. */
export function transformPoint(m: Float64Array, o: number, x: number, y: number, z: number, out: Float64Array): Float64Array {
  out[0] = m[o]! * x + m[o + 4]! * y + m[o + 8]! * z + m[o + 12]!;
  out[1] = m[o + 1]! * x + m[o + 5]! * y + m[o + 9]! * z + m[o + 13]!;
  out[2] = m[o + 2]! * x + m[o + 6]! * y + m[o + 10]! * z + m[o + 14]!;
  return out;
}

/** The 4×4 identity, into `out` (a new matrix by default). */
export function identityMatrix(out = new Float64Array(16)): Float64Array {
  out.fill(0);
  out[0] = out[5] = out[10] = out[15] = 1;
  return out;
}

/** a·b of affine 4×4 matrices (column-major, bottom rows 0 0 0 1) at offsets `ao`, `bo`, into `out` at `o`; out may be a or b. */
export function multiplyAffine(a: ArrayLike<number>, ao: number, b: ArrayLike<number>, bo: number, out: Float64Array, o: number): Float64Array {
  const a0 = a[ao]!, a1 = a[ao + 1]!, a2 = a[ao + 2]!;
  const a4 = a[ao + 4]!, a5 = a[ao + 5]!, a6 = a[ao + 6]!;
  const a8 = a[ao + 8]!, a9 = a[ao + 9]!, a10 = a[ao + 10]!;
  const a12 = a[ao + 12]!, a13 = a[ao + 13]!, a14 = a[ao + 14]!;
  for (let col = 0; col < 4; col++) {
    const x = b[bo + col * 4]!, y = b[bo + col * 4 + 1]!, z = b[bo + col * 4 + 2]!;
    const w = col === 3 ? 1 : 0;
    out[o + col * 4] = a0 * x + a4 * y + a8 * z + a12 * w;
    out[o + col * 4 + 1] = a1 * x + a5 * y + a9 * z + a13 * w;
    out[o + col * 4 + 2] = a2 * x + a6 * y + a10 * z + a14 * w;
    out[o + col * 4 + 3] = w;
  }
  return out;
}

/** The inverse of the affine matrix at `mo` of `m`, into `out` at `o`; null when it has none (an axis scaled to nothing). */
export function invertAffine(m: ArrayLike<number>, mo: number, out: Float64Array, o = 0): Float64Array | null {
  const a = m[mo]!, b = m[mo + 1]!, c = m[mo + 2]!;
  const d = m[mo + 4]!, e = m[mo + 5]!, f = m[mo + 6]!;
  const g = m[mo + 8]!, h = m[mo + 9]!, i = m[mo + 10]!;
  const tx = m[mo + 12]!, ty = m[mo + 13]!, tz = m[mo + 14]!;
  // The inverse of the 3×3 part is its adjugate over its determinant.
  const A = e * i - f * h, B = c * h - b * i, C = b * f - c * e;
  const determinant = a * A + d * B + g * C;
  const size = Math.max(Math.abs(a), Math.abs(b), Math.abs(c), Math.abs(d), Math.abs(e), Math.abs(f), Math.abs(g), Math.abs(h), Math.abs(i));
  if (!(Math.abs(determinant) > 1e-14 * size * size * size)) return null;
  const r = 1 / determinant;
  const i0 = A * r, i1 = B * r, i2 = C * r;
  const i4 = (f * g - d * i) * r, i5 = (a * i - c * g) * r, i6 = (c * d - a * f) * r;
  const i8 = (d * h - e * g) * r, i9 = (b * g - a * h) * r, i10 = (a * e - b * d) * r;
  out[o] = i0; out[o + 1] = i1; out[o + 2] = i2; out[o + 3] = 0;
  out[o + 4] = i4; out[o + 5] = i5; out[o + 6] = i6; out[o + 7] = 0;
  out[o + 8] = i8; out[o + 9] = i9; out[o + 10] = i10; out[o + 11] = 0;
  out[o + 12] = -(i0 * tx + i4 * ty + i8 * tz);
  out[o + 13] = -(i1 * tx + i5 * ty + i9 * tz);
  out[o + 14] = -(i2 * tx + i6 * ty + i10 * tz);
  out[o + 15] = 1;
  return out;
}
