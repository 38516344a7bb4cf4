// Adaptive near/far planes for the robotics camera models.
//
// Perspective models (orbit, XY-orbit, fly): near comes from the working distance only, so close
// inspection never clips what is looked at; far reaches both a few working distances and the
// farthest corner of the scene bounds (and, when the fixed frame sits on the globe, the globe's
// horizon via projection.ts); then a ratio floor, near >= far / maxDepthRatio, bounds the f32
// clip maths. Reversed-Z depth32float keeps near-uniform relative precision, so the ratio can be
// far larger than a GL depth buffer would take.
//
// Top-down orthographic: depth is linear, so the planes are fitted to the vertical extent of the
// scene (and the focal) under the eye, with a pad: a zoomed-in costmap never clips the ground.
// Its near may be negative (content above the eye is still drawn; nothing divides by depth).

import { adaptiveNearFar } from '../projection.js';
import { type RobotCameraState, eyeDistance, eyeOf, type Vec3 } from './state.js';

/** An axis-aligned box in the fixed frame, metres. */
export interface SceneBounds {
  readonly min: Vec3;
  readonly max: Vec3;
}

export interface RobotNearFarOptions {
  /** Union of the layers' bounds; missing or invalid: working distance only. */
  bounds?: SceneBounds | null;
  /** Smallest near plane, metres (default 1 mm). */
  minNear?: number;
  /** Largest far / near (default 1e6). */
  maxDepthRatio?: number;
  /**
   * Height of the eye above the ellipsoid when the fixed frame is anchored on the globe: far then
   * also reaches the horizon (projection.ts adaptiveNearFar), so tiles behind the robot draw.
   */
  eyeAltitude?: number | null;
}

export interface NearFar {
  near: number;
  far: number;
}

/** near = max(NEAR_FACTOR · d, minNear); far = max(FAR_FACTOR · d, reach) · FAR_MARGIN. */
const NEAR_FACTOR = 0.01;
const FAR_FACTOR = 4;
const FAR_MARGIN = 1.5;
const DEFAULT_MIN_NEAR = 1e-3;
const DEFAULT_MAX_RATIO = 1e6;
/** Top-down: pad each side by this share of the depth range. */
const ORTHO_PAD = 0.01;

export function validBounds(b: SceneBounds | null | undefined): b is SceneBounds {
  if (!b) return false;
  for (let i = 0; i < 3; i++) {
    if (!Number.isFinite(b.min[i]) || !Number.isFinite(b.max[i]) || b.min[i] > b.max[i]) return false;
  }
  return true;
}

/** Distance from p to the farthest corner of the box. */
export function farthestCorner(p: Vec3, b: SceneBounds): number {
  let s = 0;
  for (let i = 0; i < 3; i++) {
    const d = Math.max(Math.abs(p[i] - b.min[i]), Math.abs(p[i] - b.max[i]));
    s += d * d;
  }
  return Math.sqrt(s);
}

export function robotNearFar(s: RobotCameraState, opts: RobotNearFarOptions = {}): NearFar {
  const minNear = opts.minNear ?? DEFAULT_MIN_NEAR;
  const bounds = validBounds(opts.bounds) ? opts.bounds : null;
  return s.model === 'top-down' ? orthoNearFar(s, bounds, minNear) : perspectiveNearFar(s, bounds, minNear, opts);
}

function perspectiveNearFar(s: RobotCameraState, bounds: SceneBounds | null, minNear: number, opts: RobotNearFarOptions): NearFar {
  const d = s.distance;
  const eye = eyeOf(s);
  let far = Math.max(FAR_FACTOR * d, bounds ? farthestCorner(eye, bounds) : 0) * FAR_MARGIN;
  if (opts.eyeAltitude != null && Number.isFinite(opts.eyeAltitude)) far = Math.max(far, adaptiveNearFar(opts.eyeAltitude).far);
  let near = Math.max(NEAR_FACTOR * d, minNear, far / (opts.maxDepthRatio ?? DEFAULT_MAX_RATIO));
  // The ratio floor must never hide the focal itself.
  near = Math.min(near, d / 2);
  return { near, far };
}

function orthoNearFar(s: RobotCameraState, bounds: SceneBounds | null, minNear: number): NearFar {
  const h = eyeDistance(s);
  const eyeZ = s.focal[2] + h;
  const zLo = Math.min(s.focal[2], bounds ? bounds.min[2] : Infinity);
  const zHi = Math.max(s.focal[2], bounds ? bounds.max[2] : -Infinity);
  const pad = Math.max(ORTHO_PAD * (h + zHi - zLo), minNear);
  return { near: eyeZ - zHi - pad, far: eyeZ - zLo + pad };
}
