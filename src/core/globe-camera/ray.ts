// Picking rays and ray–ellipsoid / ray–sphere intersection, all in f64.

import type { CameraMatrices } from '../camera.js';
import * as mat4 from '../mat4.js';
import { WGS84 } from '../wgs84.js';
import { type Vec3, addScaled, dot, length, normalize, scale, sub } from './vec3.js';

export interface Ray {
  /** ECEF metres. */
  readonly origin: Vec3;
  /** Unit direction. */
  readonly direction: Vec3;
}

export interface RayHit {
  /** Distance along the ray, metres (the direction is a unit vector). */
  t: number;
  point: Vec3;
}

const scratchM = new Float64Array(16);
const scratchInv = new Float64Array(16);
const p4 = [0, 0, 0, 0];

/**
 * The ray from the eye through a point of the viewport, (x, y) in the same units as
 * width × height (CSS pixels for pointer events), origin top-left, y down; x = 0 is the left
 * edge of the leftmost pixel, not its centre.
 *
 * Unprojected with the inverse of the *eye-relative* view-projection (viewProj · translate(eye),
 * folded in f64): inverting the full ECEF viewProj would mix 6e6 m translations with a near
 * plane of centimetres and lose most of the digits. Reversed-Z: the near plane is at depth 1;
 * the second point is taken at depth 0.5 (≈ 2 · near), never at depth 0, which for an infinite
 * projection is at infinity. For a perspective camera the ray starts at the eye itself; for an
 * orthographic one (proj[15] = 1) at the near plane.
 */
export function rayFromPixel(cam: Readonly<CameraMatrices>, x: number, y: number, width = cam.width, height = cam.height): Ray {
  const nx = (2 * x) / width - 1;
  const ny = 1 - (2 * y) / height;
  mat4.relativeToCentre(cam.viewProj, cam.eye, scratchM);
  if (!mat4.invert(scratchInv, scratchM)) throw new Error('rayFromPixel: singular view-projection');
  const near = unproject(scratchInv, nx, ny, 1);
  const mid = unproject(scratchInv, nx, ny, 0.5);
  const direction = normalize(sub(mid, near));
  const eye: Vec3 = [cam.eye[0], cam.eye[1], cam.eye[2]];
  const perspective = cam.proj[15] === 0;
  return { origin: perspective ? eye : addScaled(eye, near, 1), direction };
}

function unproject(inv: Float64Array, x: number, y: number, z: number): Vec3 {
  mat4.transformVec4(p4, inv, x, y, z, 1);
  return [p4[0] / p4[3], p4[1] / p4[3], p4[2] / p4[3]];
}

/**
 * Smallest t ≥ 0 with |o + t d|² = 1 for a ray already scaled into unit-sphere space (d need not
 * be unit); null if the line misses or both roots are behind. Uses the cancellation-free
 * quadratic (q = -(b + sign(b)·√disc), roots q/a and c/q) so that a grazing or a street-level
 * ray keeps its digits.
 */
function unitSphereT(o: Vec3, d: Vec3): number | null {
  const a = dot(d, d);
  const b = dot(o, d);
  const lo = length(o);
  const c = (lo - 1) * (lo + 1);
  const disc = b * b - a * c;
  if (!(disc >= 0) || a === 0) return null;
  const q = -(b + (b >= 0 ? 1 : -1) * Math.sqrt(disc));
  const t1 = q / a;
  const t2 = q !== 0 ? c / q : t1;
  const lo_ = Math.min(t1, t2), hi = Math.max(t1, t2);
  if (lo_ >= 0) return lo_;
  if (hi >= 0) return hi; // origin inside: the exit point
  return null;
}

/**
 * Nearest intersection of a ray with the WGS84 ellipsoid raised by `height` metres (modelled as
 * the ellipsoid with semi-axes a + h, b + h, which is within centimetres of the true offset
 * surface at building heights), or null. Works in the ellipsoid's scaled space, where it is a
 * unit sphere; scaling is linear, so the ray parameter t is the same in both spaces.
 * From inside the surface it returns the exit point.
 */
export function intersectEllipsoid(ray: Ray, height = 0): RayHit | null {
  const ia = 1 / (WGS84.a + height), ib = 1 / (WGS84.b + height);
  const o: Vec3 = [ray.origin[0] * ia, ray.origin[1] * ia, ray.origin[2] * ib];
  const d: Vec3 = [ray.direction[0] * ia, ray.direction[1] * ia, ray.direction[2] * ib];
  const t = unitSphereT(o, d);
  if (t === null) return null;
  return { t, point: addScaled(ray.origin, ray.direction, t) };
}

/** Nearest intersection with the sphere of `radius` about the Earth's centre, or null. */
export function intersectSphere(ray: Ray, radius: number): RayHit | null {
  const t = unitSphereT(scale(ray.origin, 1 / radius), scale(ray.direction, 1 / radius));
  if (t === null) return null;
  return { t, point: addScaled(ray.origin, ray.direction, t) };
}

/**
 * Where a ray that misses a sphere of `radius` comes closest to it, pushed out onto the sphere:
 * the "limb point" under a cursor past the edge of the globe. Continuous with the real hit as
 * the cursor crosses the limb (there the two coincide), so drags never jump.
 */
export function limbPoint(ray: Ray, radius: number): Vec3 {
  const t = Math.max(0, -dot(ray.origin, ray.direction));
  const p = addScaled(ray.origin, ray.direction, t);
  const l = length(p);
  return l > 0 ? scale(p, radius / l) : scale(ray.direction, -radius);
}

/** The sphere hit if there is one, else the limb point. */
export function sphereOrLimb(ray: Ray, radius: number): Vec3 {
  return intersectSphere(ray, radius)?.point ?? limbPoint(ray, radius);
}
