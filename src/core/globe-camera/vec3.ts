// Small f64 vector helpers for the globe camera. States are immutable tuples so that motions are
// pure functions and two states compare with deep equality (flyTo's exact landing relies on it).

export type Vec3 = readonly [number, number, number];

export const vec3 = (x: number, y: number, z: number): Vec3 => [x, y, z];
export const fromArray = (p: ArrayLike<number>): Vec3 => [p[0], p[1], p[2]];

export const add = (a: Vec3, b: Vec3): Vec3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
export const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
export const scale = (a: Vec3, s: number): Vec3 => [a[0] * s, a[1] * s, a[2] * s];
/** a + s·b */
export const addScaled = (a: Vec3, b: Vec3, s: number): Vec3 => [a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]];
export const dot = (a: Vec3, b: Vec3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
export const cross = (a: Vec3, b: Vec3): Vec3 => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
export const length = (a: Vec3): number => Math.hypot(a[0], a[1], a[2]);

/** Unit vector along a; the zero vector stays zero (callers test for degeneracy themselves). */
export function normalize(a: Vec3): Vec3 {
  const l = length(a);
  return l > 0 ? [a[0] / l, a[1] / l, a[2] / l] : [0, 0, 0];
}

/** Angle between two vectors, radians; atan2 keeps full precision near 0 and π (acos does not). */
export const angleBetween = (a: Vec3, b: Vec3): number => Math.atan2(length(cross(a, b)), dot(a, b));

/** Rodrigues rotation of v about the unit axis k by `angle` radians (right-handed). */
export function rotateAbout(v: Vec3, k: Vec3, angle: number): Vec3 {
  const c = Math.cos(angle), s = Math.sin(angle);
  const kv = cross(k, v);
  const kd = dot(k, v) * (1 - c);
  return [v[0] * c + kv[0] * s + k[0] * kd, v[1] * c + kv[1] * s + k[1] * kd, v[2] * c + kv[2] * s + k[2] * kd];
}

/**
 * The rotation that takes unit vector a onto unit vector b, applied to v. Written with the
 * un-normalised axis w = a × b (|w| = sin θ) so that it stays exact as a → b, where a
 * normalised axis would be 0/0. Undefined for a = -b (callers pick the axis themselves there).
 */
export function rotateBetween(v: Vec3, a: Vec3, b: Vec3): Vec3 {
  const w = cross(a, b);
  const c = dot(a, b);
  const wv = cross(w, v);
  const k = dot(w, v) / (1 + c);
  return [v[0] * c + wv[0] + w[0] * k, v[1] * c + wv[1] + w[1] * k, v[2] * c + wv[2] + w[2] * k];
}
