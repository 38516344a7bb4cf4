// Rigid transforms as translation [x, y, z] + unit quaternion [x, y, z, w], in f64.
//
// A Transform named `aFromB` maps coordinates expressed in frame B into frame A:
// p_A = R · p_B + t. That is the ROS "parent_from_child" reading of a TF message
// (header.frame_id = parent, child_frame_id = child).
//
// Every helper writes into an `out` argument and may alias its inputs, so the
// TF lookup path can run on preallocated scratch with no garbage per call.

import { identity as mat4Identity, type Mat4 } from '../mat4.js';

export type Vec3 = Float64Array;
export type Quat = Float64Array;
type Vec3Out = Float64Array | number[];
type QuatOut = Float64Array | number[];

export interface Transform {
  readonly translation: Float64Array;
  /** Unit quaternion, [x, y, z, w] order (ROS / Foxglove order, not w-first). */
  readonly rotation: Float64Array;
}

/** Read-only input shape: plain arrays or typed arrays are both fine. */
export interface TransformLike {
  readonly translation: ArrayLike<number>;
  readonly rotation: ArrayLike<number>;
}

export function createTransform(translation?: ArrayLike<number>, rotation?: ArrayLike<number>): Transform {
  const t = new Float64Array(3);
  const q = new Float64Array([0, 0, 0, 1]);
  if (translation) { t[0] = translation[0]; t[1] = translation[1]; t[2] = translation[2]; }
  if (rotation) { q[0] = rotation[0]; q[1] = rotation[1]; q[2] = rotation[2]; q[3] = rotation[3]; }
  return { translation: t, rotation: q };
}

export function setIdentityTransform(out: Transform): Transform {
  out.translation[0] = out.translation[1] = out.translation[2] = 0;
  out.rotation[0] = out.rotation[1] = out.rotation[2] = 0;
  out.rotation[3] = 1;
  return out;
}

export function copyTransform(out: Transform, a: TransformLike): Transform {
  const t = out.translation, q = out.rotation;
  t[0] = a.translation[0]; t[1] = a.translation[1]; t[2] = a.translation[2];
  q[0] = a.rotation[0]; q[1] = a.rotation[1]; q[2] = a.rotation[2]; q[3] = a.rotation[3];
  return out;
}

// ---- Quaternions -----------------------------------------------------------

/** Hamilton product out = a · b (rotate by b first, then a). */
export function quatMultiply(out: QuatOut, a: ArrayLike<number>, b: ArrayLike<number>): QuatOut {
  const ax = a[0], ay = a[1], az = a[2], aw = a[3];
  const bx = b[0], by = b[1], bz = b[2], bw = b[3];
  out[0] = aw * bx + ax * bw + ay * bz - az * by;
  out[1] = aw * by - ax * bz + ay * bw + az * bx;
  out[2] = aw * bz + ax * by - ay * bx + az * bw;
  out[3] = aw * bw - ax * bx - ay * by - az * bz;
  return out;
}

/** Conjugate = inverse for a unit quaternion. */
export function quatConjugate(out: QuatOut, q: ArrayLike<number>): QuatOut {
  out[0] = -q[0]; out[1] = -q[1]; out[2] = -q[2]; out[3] = q[3];
  return out;
}

/**
 * Normalise in place into `out`. Returns false (leaving `out` untouched) for a
 * zero, NaN or infinite quaternion, which has no rotation meaning.
 */
export function quatNormalize(out: QuatOut, q: ArrayLike<number>): boolean {
  const x = q[0], y = q[1], z = q[2], w = q[3];
  const n = Math.sqrt(x * x + y * y + z * z + w * w);
  if (!(n > 0) || !Number.isFinite(n)) return false;
  out[0] = x / n; out[1] = y / n; out[2] = z / n; out[3] = w / n;
  return true;
}

/** Unit quaternion for a right-handed rotation of `angleRad` about `axis`. */
export function quatFromAxisAngle(out: QuatOut, axis: ArrayLike<number>, angleRad: number): QuatOut {
  const l = Math.hypot(axis[0], axis[1], axis[2]);
  const s = l > 0 ? Math.sin(angleRad / 2) / l : 0;
  out[0] = axis[0] * s; out[1] = axis[1] * s; out[2] = axis[2] * s; out[3] = Math.cos(angleRad / 2);
  return out;
}

/** out = q · v · q⁻¹, via the cheap t = 2 (q.xyz × v) form. */
export function quatRotateVec3(out: Vec3Out, q: ArrayLike<number>, v: ArrayLike<number>): Vec3Out {
  const qx = q[0], qy = q[1], qz = q[2], qw = q[3];
  const vx = v[0], vy = v[1], vz = v[2];
  const tx = 2 * (qy * vz - qz * vy);
  const ty = 2 * (qz * vx - qx * vz);
  const tz = 2 * (qx * vy - qy * vx);
  out[0] = vx + qw * tx + (qy * tz - qz * ty);
  out[1] = vy + qw * ty + (qz * tx - qx * tz);
  out[2] = vz + qw * tz + (qx * ty - qy * tx);
  return out;
}

/**
 * Spherical interpolation along the shorter arc (q and -q are the same
 * rotation, so the sign of the dot product picks the short way round).
 * Falls back to normalised lerp when the two are nearly equal, where the
 * sin(θ) denominator would lose all precision.
 */
export function quatSlerp(out: QuatOut, a: ArrayLike<number>, b: ArrayLike<number>, t: number): QuatOut {
  const ax = a[0], ay = a[1], az = a[2], aw = a[3];
  let bx = b[0], by = b[1], bz = b[2], bw = b[3];
  let cos = ax * bx + ay * by + az * bz + aw * bw;
  if (cos < 0) { cos = -cos; bx = -bx; by = -by; bz = -bz; bw = -bw; }
  let s0: number, s1: number;
  if (cos > 1 - 1e-9) {
    s0 = 1 - t; s1 = t;
  } else {
    const theta = Math.acos(cos);
    const sin = Math.sin(theta);
    s0 = Math.sin((1 - t) * theta) / sin;
    s1 = Math.sin(t * theta) / sin;
  }
  const x = s0 * ax + s1 * bx, y = s0 * ay + s1 * by, z = s0 * az + s1 * bz, w = s0 * aw + s1 * bw;
  const n = Math.sqrt(x * x + y * y + z * z + w * w);
  out[0] = x / n; out[1] = y / n; out[2] = z / n; out[3] = w / n;
  return out;
}

// ---- Transforms ------------------------------------------------------------

// Module scratch: the helpers below are synchronous, so one set is enough and
// the hot path stays allocation-free even when `out` aliases an input.
const scratchV = new Float64Array(3);
const scratchQ = new Float64Array(4);

/**
 * out = aFromB ∘ bFromC = aFromC: R = Ra·Rb, t = ta + Ra·tb.
 * `out` may alias either input.
 */
export function composeTransforms(out: Transform, aFromB: TransformLike, bFromC: TransformLike): Transform {
  const ra = aFromB.rotation, ta = aFromB.translation;
  const tb = bFromC.translation;
  // Rotate tb before the rotation slot is overwritten (aliasing).
  const tax = ta[0], tay = ta[1], taz = ta[2];
  quatRotateVec3(scratchV, ra, tb);
  quatMultiply(out.rotation, ra, bFromC.rotation);
  out.translation[0] = scratchV[0] + tax;
  out.translation[1] = scratchV[1] + tay;
  out.translation[2] = scratchV[2] + taz;
  return out;
}

/** out = bFromA for aFromB: R' = R⁻¹, t' = -(R⁻¹ t). `out` may alias `aFromB`. */
export function invertTransform(out: Transform, aFromB: TransformLike): Transform {
  const q = aFromB.rotation, t = aFromB.translation;
  quatConjugate(scratchQ, q);
  quatRotateVec3(scratchV, scratchQ, t);
  out.rotation[0] = scratchQ[0]; out.rotation[1] = scratchQ[1];
  out.rotation[2] = scratchQ[2]; out.rotation[3] = scratchQ[3];
  out.translation[0] = -scratchV[0];
  out.translation[1] = -scratchV[1];
  out.translation[2] = -scratchV[2];
  return out;
}

/** Translation lerped, rotation slerped; t = 0 gives a, t = 1 gives b. */
export function interpolateTransforms(out: Transform, a: TransformLike, b: TransformLike, t: number): Transform {
  const ta = a.translation, tb = b.translation, o = out.translation;
  const x = ta[0] + (tb[0] - ta[0]) * t;
  const y = ta[1] + (tb[1] - ta[1]) * t;
  const z = ta[2] + (tb[2] - ta[2]) * t;
  quatSlerp(out.rotation, a.rotation, b.rotation, t);
  o[0] = x; o[1] = y; o[2] = z;
  return out;
}

/** p_A for p_B under aFromB. `out` may alias `p`. */
export function applyTransform(out: Vec3Out, aFromB: TransformLike, p: ArrayLike<number>): Vec3Out {
  quatRotateVec3(out, aFromB.rotation, p);
  out[0] += aFromB.translation[0];
  out[1] += aFromB.translation[1];
  out[2] += aFromB.translation[2];
  return out;
}

/**
 * Column-major 4×4 (element [col * 4 + row]) in the layout of core/mat4.ts,
 * so TF results fold straight into mat4.multiply with camera/ECEF matrices.
 * Assumes a unit quaternion.
 */
export function transformToMat4(out: Mat4, a: TransformLike): Mat4 {
  const q = a.rotation, t = a.translation;
  const x = q[0], y = q[1], z = q[2], w = q[3];
  const x2 = x + x, y2 = y + y, z2 = z + z;
  const xx = x * x2, yy = y * y2, zz = z * z2;
  const xy = x * y2, xz = x * z2, yz = y * z2;
  const wx = w * x2, wy = w * y2, wz = w * z2;
  mat4Identity(out);
  out[0] = 1 - yy - zz; out[1] = xy + wz; out[2] = xz - wy;
  out[4] = xy - wz; out[5] = 1 - xx - zz; out[6] = yz + wx;
  out[8] = xz + wy; out[9] = yz - wx; out[10] = 1 - xx - yy;
  out[12] = t[0]; out[13] = t[1]; out[14] = t[2];
  return out;
}
