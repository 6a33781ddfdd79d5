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
