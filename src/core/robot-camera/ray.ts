// Picking rays of the robot camera and their plane hits, in the fixed frame (f64).
//
// Rays come straight from the camera basis and the field of view, not from inverting a
// view-projection: at 5e6 m an inverse would mix metre-scale translations with centimetre near
// planes and lose digits, while this is exact to rounding.

import type { Ray } from '../globe-camera/ray.js';
import type { Viewport } from './matrices.js';
import { type RobotCameraState, basisOf, eyeOf, type Vec3 } from './state.js';

export type { Ray } from '../globe-camera/ray.js';

/** A point of the viewport: origin top-left, y down, same units as the viewport (CSS pixels). */
export interface PixelPoint {
  readonly x: number;
  readonly y: number;
}

/**
 * The ray through a viewport point. Perspective rays start at the eye; top-down (orthographic)
 * rays start in the eye's plane above the point and all point straight down.
 */
export function robotRayFromPixel(s: RobotCameraState, viewport: Viewport, px: PixelPoint): Ray {
  const w = Math.max(viewport.width, 1), h = Math.max(viewport.height, 1);
  const nx = (2 * px.x) / w - 1, ny = 1 - (2 * px.y) / h;
  const { right: r, up: u, back: b } = basisOf(s);
  const eye = eyeOf(s);
  if (s.model === 'top-down') {
    const sx = (nx * s.orthoHeight * w) / (2 * h), sy = (ny * s.orthoHeight) / 2;
    const origin: Vec3 = [eye[0] + sx * r[0] + sy * u[0], eye[1] + sx * r[1] + sy * u[1], eye[2] + sx * r[2] + sy * u[2]];
    return { origin, direction: [-b[0], -b[1], -b[2]] };
  }
  const t = Math.tan((s.fov * Math.PI) / 360);
  const cx = nx * t * (w / h), cy = ny * t;
  const d: Vec3 = [cx * r[0] + cy * u[0] - b[0], cx * r[1] + cy * u[1] - b[1], cx * r[2] + cy * u[2] - b[2]];
  const l = Math.hypot(d[0], d[1], d[2]);
  return { origin: eye, direction: [d[0] / l, d[1] / l, d[2] / l] };
}

/**
 * Where the ray meets the plane through `point` with `normal`, if in front of its origin
 * (t > 0) and no farther than `maxT` along it; else null.
 */
export function intersectPlane(ray: Ray, point: Vec3, normal: Vec3, maxT = Infinity): Vec3 | null {
  const o = ray.origin, d = ray.direction;
  const denom = d[0] * normal[0] + d[1] * normal[1] + d[2] * normal[2];
  if (denom === 0) return null;
  // Offsets first: the plane and the origin may both sit at 5e6 m.
  const t = ((point[0] - o[0]) * normal[0] + (point[1] - o[1]) * normal[1] + (point[2] - o[2]) * normal[2]) / denom;
  if (!(t > 0 && t <= maxT)) return null;
  return [o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]];
}

/** Where the ray meets the horizontal plane z = `z` (exactly on it), or null. */
export function intersectGround(ray: Ray, z = 0, maxT = Infinity): Vec3 | null {
  const p = intersectPlane(ray, [ray.origin[0], ray.origin[1], z], [0, 0, 1], maxT);
  return p ? [p[0], p[1], z] : null;
}

/** The point `depth` metres in front of the camera (view-space depth, e.g. from a depth read-back) on the ray. */
export function pointAtDepth(s: RobotCameraState, ray: Ray, depth: number): Vec3 | null {
  const b = basisOf(s).back;
  const along = -(ray.direction[0] * b[0] + ray.direction[1] * b[1] + ray.direction[2] * b[2]);
  if (!(along > 0) || !(depth > 0) || !Number.isFinite(depth)) return null;
  const t = depth / along;
  const o = ray.origin;
  return [o[0] + t * ray.direction[0], o[1] + t * ray.direction[1], o[2] + t * ray.direction[2]];
}
