// f64 4x4 matrix helpers, column-major (element [col * 4 + row]) as WebGPU
// and gl-matrix expect. Hand-written loops with `out` params so per-frame code
// allocates nothing. Camera-relative helpers live at the bottom: they are why
// this module is f64 — the big ECEF translations must cancel before f32.

export type Mat4 = Float64Array;
export type Vec3Like = ArrayLike<number>;
type Vec3Out = Float64Array | number[];

export function create(): Mat4 {
  return identity(new Float64Array(16));
}

export function identity(out: Mat4): Mat4 {
  out.fill(0);
  out[0] = out[5] = out[10] = out[15] = 1;
  return out;
}

/** out = a · b (apply b first). `out` may alias a or b. */
export function multiply(out: Mat4, a: ArrayLike<number>, b: ArrayLike<number>): Mat4 {
  const a00 = a[0], a01 = a[1], a02 = a[2], a03 = a[3];
  const a10 = a[4], a11 = a[5], a12 = a[6], a13 = a[7];
  const a20 = a[8], a21 = a[9], a22 = a[10], a23 = a[11];
  const a30 = a[12], a31 = a[13], a32 = a[14], a33 = a[15];
  for (let c = 0; c < 4; c++) {
    const b0 = b[c * 4], b1 = b[c * 4 + 1], b2 = b[c * 4 + 2], b3 = b[c * 4 + 3];
    out[c * 4] = a00 * b0 + a10 * b1 + a20 * b2 + a30 * b3;
    out[c * 4 + 1] = a01 * b0 + a11 * b1 + a21 * b2 + a31 * b3;
    out[c * 4 + 2] = a02 * b0 + a12 * b1 + a22 * b2 + a32 * b3;
    out[c * 4 + 3] = a03 * b0 + a13 * b1 + a23 * b2 + a33 * b3;
  }
  return out;
}

/** General inverse via cofactors; returns null if singular. `out` may alias m. */
export function invert(out: Mat4, m: ArrayLike<number>): Mat4 | null {
  const a00 = m[0], a01 = m[1], a02 = m[2], a03 = m[3];
  const a10 = m[4], a11 = m[5], a12 = m[6], a13 = m[7];
  const a20 = m[8], a21 = m[9], a22 = m[10], a23 = m[11];
  const a30 = m[12], a31 = m[13], a32 = m[14], a33 = m[15];
  const b00 = a00 * a11 - a01 * a10, b01 = a00 * a12 - a02 * a10;
  const b02 = a00 * a13 - a03 * a10, b03 = a01 * a12 - a02 * a11;
  const b04 = a01 * a13 - a03 * a11, b05 = a02 * a13 - a03 * a12;
  const b06 = a20 * a31 - a21 * a30, b07 = a20 * a32 - a22 * a30;
  const b08 = a20 * a33 - a23 * a30, b09 = a21 * a32 - a22 * a31;
  const b10 = a21 * a33 - a23 * a31, b11 = a22 * a33 - a23 * a32;
  const det = b00 * b11 - b01 * b10 + b02 * b09 + b03 * b08 - b04 * b07 + b05 * b06;
  if (!det || !Number.isFinite(det)) return null;
  const id = 1 / det;
  out[0] = (a11 * b11 - a12 * b10 + a13 * b09) * id;
  out[1] = (a02 * b10 - a01 * b11 - a03 * b09) * id;
  out[2] = (a31 * b05 - a32 * b04 + a33 * b03) * id;
  out[3] = (a22 * b04 - a21 * b05 - a23 * b03) * id;
  out[4] = (a12 * b08 - a10 * b11 - a13 * b07) * id;
  out[5] = (a00 * b11 - a02 * b08 + a03 * b07) * id;
  out[6] = (a32 * b02 - a30 * b05 - a33 * b01) * id;
  out[7] = (a20 * b05 - a22 * b02 + a23 * b01) * id;
  out[8] = (a10 * b10 - a11 * b08 + a13 * b06) * id;
  out[9] = (a01 * b08 - a00 * b10 - a03 * b06) * id;
  out[10] = (a30 * b04 - a31 * b02 + a33 * b00) * id;
  out[11] = (a21 * b02 - a20 * b04 - a23 * b00) * id;
  out[12] = (a11 * b07 - a10 * b09 - a12 * b06) * id;
  out[13] = (a00 * b09 - a01 * b07 + a02 * b06) * id;
  out[14] = (a31 * b01 - a30 * b03 - a32 * b00) * id;
  out[15] = (a20 * b03 - a21 * b01 + a22 * b00) * id;
  return out;
}

/**
 * Inverse of a rotation + translation (no scale): [R t]^-1 = [R^T, -R^T t].
 * Exact up to rounding, unlike the cofactor path. `out` may alias m.
 */
export function rigidInvert(out: Mat4, m: ArrayLike<number>): Mat4 {
  const r00 = m[0], r01 = m[1], r02 = m[2];
  const r10 = m[4], r11 = m[5], r12 = m[6];
  const r20 = m[8], r21 = m[9], r22 = m[10];
  const tx = m[12], ty = m[13], tz = m[14];
  out[0] = r00; out[1] = r10; out[2] = r20; out[3] = 0;
  out[4] = r01; out[5] = r11; out[6] = r21; out[7] = 0;
  out[8] = r02; out[9] = r12; out[10] = r22; out[11] = 0;
  out[12] = -(r00 * tx + r01 * ty + r02 * tz);
  out[13] = -(r10 * tx + r11 * ty + r12 * tz);
  out[14] = -(r20 * tx + r21 * ty + r22 * tz);
  out[15] = 1;
  return out;
}

export function translation(out: Mat4, x: number, y: number, z: number): Mat4 {
  identity(out);
  out[12] = x; out[13] = y; out[14] = z;
  return out;
}

/**
 * Right-handed view matrix: camera at `eye` looking at `target`, looking down
 * its own -Z with +Y up. Returns identity if eye == target.
 */
export function lookAt(out: Mat4, eye: Vec3Like, target: Vec3Like, up: Vec3Like): Mat4 {
  let zx = eye[0] - target[0], zy = eye[1] - target[1], zz = eye[2] - target[2];
  let l = Math.hypot(zx, zy, zz);
  if (l === 0) return identity(out);
  zx /= l; zy /= l; zz /= l;
  let xx = up[1] * zz - up[2] * zy, xy = up[2] * zx - up[0] * zz, xz = up[0] * zy - up[1] * zx;
  l = Math.hypot(xx, xy, xz);
  // Nearly parallel counts as parallel: the cross product's rounding error (~1e-16 |up|) would
  // otherwise leave x visibly off perpendicular to z (a skewed, non-rigid view).
  if (l <= 1e-6 * Math.hypot(up[0], up[1], up[2])) {
    // up parallel to the view direction: pick any perpendicular axis.
    if (Math.abs(zx) < 0.9) { xx = 0; xy = zz; xz = -zy; } else { xx = -zz; xy = 0; xz = zx; }
    l = Math.hypot(xx, xy, xz);
  }
  xx /= l; xy /= l; xz /= l;
  const yx = zy * xz - zz * xy, yy = zz * xx - zx * xz, yz = zx * xy - zy * xx;
  out[0] = xx; out[1] = yx; out[2] = zx; out[3] = 0;
  out[4] = xy; out[5] = yy; out[6] = zy; out[7] = 0;
  out[8] = xz; out[9] = yz; out[10] = zz; out[11] = 0;
  out[12] = -(xx * eye[0] + xy * eye[1] + xz * eye[2]);
  out[13] = -(yx * eye[0] + yy * eye[1] + yz * eye[2]);
  out[14] = -(zx * eye[0] + zy * eye[1] + zz * eye[2]);
  out[15] = 1;
  return out;
}

/** out = m · (x, y, z, w) — the full homogeneous product (e.g. clip coords). */
export function transformVec4(out: Vec3Out, m: ArrayLike<number>, x: number, y: number, z: number, w: number): Vec3Out {
  out[0] = m[0] * x + m[4] * y + m[8] * z + m[12] * w;
  out[1] = m[1] * x + m[5] * y + m[9] * z + m[13] * w;
  out[2] = m[2] * x + m[6] * y + m[10] * z + m[14] * w;
  out[3] = m[3] * x + m[7] * y + m[11] * z + m[15] * w;
  return out;
}

/** Transform a point (w = 1) with the perspective divide. */
export function transformPoint(out: Vec3Out, m: ArrayLike<number>, p: Vec3Like): Vec3Out {
  const x = p[0], y = p[1], z = p[2];
  const w = m[3] * x + m[7] * y + m[11] * z + m[15];
  const iw = w === 1 ? 1 : 1 / w;
  out[0] = (m[0] * x + m[4] * y + m[8] * z + m[12]) * iw;
  out[1] = (m[1] * x + m[5] * y + m[9] * z + m[13]) * iw;
  out[2] = (m[2] * x + m[6] * y + m[10] * z + m[14]) * iw;
  return out;
}

/** Transform a direction (w = 0): upper 3x3 only, no translation. */
export function transformDirection(out: Vec3Out, m: ArrayLike<number>, d: Vec3Like): Vec3Out {
  const x = d[0], y = d[1], z = d[2];
  out[0] = m[0] * x + m[4] * y + m[8] * z;
  out[1] = m[1] * x + m[5] * y + m[9] * z;
  out[2] = m[2] * x + m[6] * y + m[10] * z;
  return out;
}

/** Round to f32 for upload. Do this last: after all large terms cancelled. */
export function toFloat32(m: ArrayLike<number>, out?: Float32Array): Float32Array {
  const o = out ?? new Float32Array(16);
  for (let i = 0; i < 16; i++) o[i] = m[i];
  return o;
}

// ---- Camera-relative rendering -------------------------------------------
// ECEF coordinates (~6.4e6 m) have a 0.5 m f32 ulp. Doing the subtraction of
// big numbers here in f64 leaves only small numbers for the GPU.

/**
 * viewProj · translate(centre), composed in f64. A drawable whose vertices
 * are stored relative to `centre` (small f32 offsets) uses this as its clip
 * matrix: column 3 becomes the clip position of `centre`, a modest number.
 */
export function relativeToCentre(viewProj: ArrayLike<number>, centre: Vec3Like, out?: Mat4): Mat4 {
  const o = out ?? new Float64Array(16);
  const cx = centre[0], cy = centre[1], cz = centre[2];
  for (let i = 0; i < 12; i++) o[i] = viewProj[i];
  for (let r = 0; r < 4; r++) {
    o[12 + r] = viewProj[r] * cx + viewProj[4 + r] * cy + viewProj[8 + r] * cz + viewProj[12 + r];
  }
  return o;
}

/**
 * The view with its translation removed (rotation only), for drawing
 * positions already expressed relative to the eye. Valid for rigid views.
 */
export function viewMatrixRelativeToEye(view: ArrayLike<number>, out?: Mat4): Mat4 {
  const o = out ?? new Float64Array(16);
  for (let i = 0; i < 12; i++) o[i] = view[i];
  o[12] = 0; o[13] = 0; o[14] = 0; o[15] = 1;
  return o;
}

/** World-space eye position of a rigid view matrix: -R^T t. */
export function eyeFromView(view: ArrayLike<number>, out?: Vec3Out): Float64Array {
  const o = (out ?? new Float64Array(3)) as Float64Array;
  const tx = view[12], ty = view[13], tz = view[14];
  o[0] = -(view[0] * tx + view[1] * ty + view[2] * tz);
  o[1] = -(view[4] * tx + view[5] * ty + view[6] * tz);
  o[2] = -(view[8] * tx + view[9] * ty + view[10] * tz);
  return o;
}

/** centre - eye in f64, written to `out` (pass a Float32Array for upload). */
export function relativeToEye<T extends Vec3Out | Float32Array>(centre: Vec3Like, eye: Vec3Like, out: T): T {
  out[0] = centre[0] - eye[0];
  out[1] = centre[1] - eye[1];
  out[2] = centre[2] - eye[2];
  return out;
}
