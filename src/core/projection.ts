// Reversed-Z projections for WebGPU clip space (z_ndc in [0, 1]): near -> 1,
// far -> 0, depth compare 'greater', clear depth to 0. Reversed-Z puts f32's
// dense values near 0 where perspective crowds distant depths, which gives a
// near-uniform relative depth precision out to the horizon.
// View space is right-handed, camera looking down -Z.

import type { Mat4 } from './mat4.js';
import { WGS84 } from './wgs84.js';

/** Finite reversed-Z perspective: z_ndc = n (f + z) / ((f - n) (-z)). */
export function perspectiveReversedZ(fovYRad: number, aspect: number, near: number, far: number, out?: Mat4): Mat4 {
  const o = (out ?? new Float64Array(16)).fill(0);
  const f = 1 / Math.tan(fovYRad / 2);
  const nf = near / (far - near);
  o[0] = f / aspect;
  o[5] = f;
  o[10] = nf;
  o[11] = -1;
  o[14] = far * nf;
  return o;
}

/** Infinite-far reversed-Z perspective: z_ndc = near / -z_view (-> 0 at infinity). */
export function perspectiveReversedZInfinite(fovYRad: number, aspect: number, near: number, out?: Mat4): Mat4 {
  const o = (out ?? new Float64Array(16)).fill(0);
  const f = 1 / Math.tan(fovYRad / 2);
  o[0] = f / aspect;
  o[5] = f;
  o[11] = -1;
  o[14] = near;
  return o;
}

/** Reversed-Z orthographic: z_view = -near -> 1, z_view = -far -> 0. */
export function orthographicReversedZ(
  left: number, right: number, bottom: number, top: number, near: number, far: number, out?: Mat4,
): Mat4 {
  const o = (out ?? new Float64Array(16)).fill(0);
  const rl = 1 / (right - left), tb = 1 / (top - bottom), fn = 1 / (far - near);
  o[0] = 2 * rl;
  o[5] = 2 * tb;
  o[10] = fn;
  o[12] = -(right + left) * rl;
  o[13] = -(top + bottom) * tb;
  o[14] = far * fn;
  o[15] = 1;
  return o;
}

export interface NearFarOptions {
  /** Sphere radius used for horizon distances (default WGS84.a). */
  radius?: number;
  /** Tallest thing that may poke above the horizon: terrain, atmosphere (default 9000 m). */
  maxFeatureHeight?: number;
  /** near = max(minNear, nearFactor * altitude) (defaults 0.05 m, 0.1). */
  minNear?: number;
  nearFactor?: number;
  /** Lower bound for far, e.g. the radius of a local scene (default 0). */
  minFar?: number;
}

/**
 * Near/far planes for a globe camera at `eyeAltitudeM` above the ellipsoid:
 *   h = max(alt, 0), H = maxFeatureHeight, R = radius
 *   far  = 1.01 * (sqrt(h (2R + h)) + sqrt(H (2R + H)))   // eye horizon + how far
 *          beyond it a feature of height H is still visible, 1 % slack
 *   near = max(minNear, nearFactor * h), which stays below the distance to the
 *          ground (>= alt), then capped at far / 2.
 * Reversed-Z makes a tiny near cheap, so near mainly guards the f32 clip math.
 */
export function adaptiveNearFar(eyeAltitudeM: number, opts: NearFarOptions = {}): { near: number; far: number } {
  const R = opts.radius ?? WGS84.a;
  const H = Math.max(opts.maxFeatureHeight ?? 9000, 0);
  const minNear = opts.minNear ?? 0.05;
  const h = Math.max(Number.isFinite(eyeAltitudeM) ? eyeAltitudeM : 0, 0);
  let far = 1.01 * (Math.sqrt(h * (2 * R + h)) + Math.sqrt(H * (2 * R + H)));
  far = Math.max(far, opts.minFar ?? 0, 2 * minNear);
  const near = Math.min(Math.max(minNear, (opts.nearFactor ?? 0.1) * h), far / 2);
  return { near, far };
}
