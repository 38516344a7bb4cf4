// View-frustum planes from a WebGPU (z in [0, 1]) clip matrix and culling
// tests for spheres, axis-aligned and oriented boxes.
//
// Clip volume: -w <= x <= w, -w <= y <= w, 0 <= z <= w. Each inequality is a
// plane row-combination of the matrix (Gribb/Hartmann). The z planes are the
// same rows for standard and reversed-Z; only which one is "near" differs.

export type Planes = Float64Array; // 6 planes x (a, b, c, d), inside: ax+by+cz+d >= 0
export type Cull = 'outside' | 'inside' | 'intersect';

export const PLANE_LEFT = 0, PLANE_RIGHT = 1, PLANE_BOTTOM = 2, PLANE_TOP = 3, PLANE_NEAR = 4, PLANE_FAR = 5;

/**
 * Extract normalised planes in the space the matrix maps from (world, if it
 * is viewProj). Order: left, right, bottom, top, near, far. With reversedZ
 * (the default, as the engine uses) near is z <= w and far is z >= 0.
 * A degenerate plane — the far plane of an infinite reversed-Z projection,
 * whose row is (0, 0, 0, d) — becomes (0, 0, 0, ±1): always inside for d > 0.
 */
export function frustumPlanes(viewProj: ArrayLike<number>, out?: Planes, reversedZ = true): Planes {
  const o = out ?? new Float64Array(24);
  const m = viewProj;
  // row(i) = (m[i], m[4+i], m[8+i], m[12+i]) in column-major storage.
  setPlane(o, PLANE_LEFT, m[3] + m[0], m[7] + m[4], m[11] + m[8], m[15] + m[12]); // x >= -w
  setPlane(o, PLANE_RIGHT, m[3] - m[0], m[7] - m[4], m[11] - m[8], m[15] - m[12]); // x <= w
  setPlane(o, PLANE_BOTTOM, m[3] + m[1], m[7] + m[5], m[11] + m[9], m[15] + m[13]); // y >= -w
  setPlane(o, PLANE_TOP, m[3] - m[1], m[7] - m[5], m[11] - m[9], m[15] - m[13]); // y <= w
  const zw = reversedZ ? PLANE_NEAR : PLANE_FAR; // z <= w
  const z0 = reversedZ ? PLANE_FAR : PLANE_NEAR; // z >= 0
  setPlane(o, zw, m[3] - m[2], m[7] - m[6], m[11] - m[10], m[15] - m[14]);
  setPlane(o, z0, m[2], m[6], m[10], m[14]);
  return o;
}

function setPlane(o: Planes, i: number, a: number, b: number, c: number, d: number): void {
  const l = Math.hypot(a, b, c);
  // Relative threshold: a plane at infinity still has a tiny rounding normal.
  if (l <= 1e-12 * Math.abs(d) || l === 0) {
    o[i * 4] = 0; o[i * 4 + 1] = 0; o[i * 4 + 2] = 0; o[i * 4 + 3] = d >= 0 ? 1 : -1;
    return;
  }
  o[i * 4] = a / l; o[i * 4 + 1] = b / l; o[i * 4 + 2] = c / l; o[i * 4 + 3] = d / l;
}

export function sphereInFrustum(planes: ArrayLike<number>, cx: number, cy: number, cz: number, r: number): Cull {
  let result: Cull = 'inside';
  for (let i = 0; i < 24; i += 4) {
    const dist = planes[i] * cx + planes[i + 1] * cy + planes[i + 2] * cz + planes[i + 3];
    if (dist < -r) return 'outside';
    if (dist < r) result = 'intersect';
  }
  return result;
}

/** AABB test: the vertex furthest along each normal decides "outside". */
export function boxInFrustum(planes: ArrayLike<number>, min: ArrayLike<number>, max: ArrayLike<number>): Cull {
  let result: Cull = 'inside';
  for (let i = 0; i < 24; i += 4) {
    const a = planes[i], b = planes[i + 1], c = planes[i + 2], d = planes[i + 3];
    const pos = a * (a >= 0 ? max[0] : min[0]) + b * (b >= 0 ? max[1] : min[1]) + c * (c >= 0 ? max[2] : min[2]) + d;
    if (pos < 0) return 'outside';
    const neg = a * (a >= 0 ? min[0] : max[0]) + b * (b >= 0 ? min[1] : max[1]) + c * (c >= 0 ? min[2] : max[2]) + d;
    if (neg < 0) result = 'intersect';
  }
  return result;
}

/**
 * Oriented box (3D Tiles `box`): centre plus three half-axis column vectors
 * [ux, uy, uz, vx, vy, vz, wx, wy, wz]. Its extent along a normal n is
 * |n·u| + |n·v| + |n·w|, which turns it into a sphere-like test per plane.
 */
export function obbInFrustum(planes: ArrayLike<number>, centre: ArrayLike<number>, halfAxes: ArrayLike<number>): Cull {
  let result: Cull = 'inside';
  const cx = centre[0], cy = centre[1], cz = centre[2];
  for (let i = 0; i < 24; i += 4) {
    const a = planes[i], b = planes[i + 1], c = planes[i + 2];
    const dist = a * cx + b * cy + c * cz + planes[i + 3];
    const ext =
      Math.abs(a * halfAxes[0] + b * halfAxes[1] + c * halfAxes[2]) +
      Math.abs(a * halfAxes[3] + b * halfAxes[4] + c * halfAxes[5]) +
      Math.abs(a * halfAxes[6] + b * halfAxes[7] + c * halfAxes[8]);
    if (dist < -ext) return 'outside';
    if (dist < ext) result = 'intersect';
  }
  return result;
}
