// Wheel zoom toward the cursor, as a homothety.
//
// Scaling the eye and the focal by the same factor k about the point P under the cursor keeps
// every direction from the eye (so P stays under the cursor) and scales eye − focal by k: the
// distance becomes k·d and the angles are simply *kept*. Nothing here ever reads the angles back
// from eye − focal, so at 5e6 m they stay bit-identical however long the user scrolls.
//
// Per model: orbit zooms about the cursor's point on the focal plane (or a given point);
// XY-orbit about the cursor's ground hit, then re-pivots to z = 0 along the unchanged view ray;
// top-down scales the ortho height about P; fly dollies forward.

import { repivotOnGround } from './ground-lock.js';
import type { Viewport } from './matrices.js';
import { type PixelPoint, intersectGround, intersectPlane, pointAtDepth, robotRayFromPixel } from './ray.js';
import { type RobotCameraState, LIMITS, basisOf, clamp, type Vec3 } from './state.js';

/** The range multiplies by exp(wheelDelta · this) per pixel of wheel delta (deltaY > 0 zooms out). */
export const ZOOM_PER_WHEEL_PX = 0.0015;
/** Zoom never pivots about a point farther than this many working distances (a grazing ground hit). */
export const MAX_ZOOM_LEVER = 100;

/** What lies under the cursor: a point (fixed frame), or a view-space depth along the cursor ray. */
export type CursorTarget = Vec3 | { readonly depth: number };

export interface ZoomOptions {
  minDistance?: number;
  maxDistance?: number;
}

const limitsOf = (o: ZoomOptions): [number, number] => [o.minDistance ?? LIMITS.minDistance, o.maxDistance ?? LIMITS.maxDistance];

/**
 * Homothety about `p` (null: about the focal, a centre-of-view zoom) scaling the distance (the
 * ortho height for top-down) by `factor`, clamped; the clamp's effective factor is the one
 * applied to the focal, so the point stays locked even at a limit. Angles are untouched.
 */
export function zoomAbout(s: RobotCameraState, factor: number, p: Vec3 | null, opts: ZoomOptions = {}): RobotCameraState {
  const [lo, hi] = limitsOf(opts);
  const size = s.model === 'top-down' ? s.orthoHeight : s.distance;
  const next = clamp(size * factor, lo, hi);
  if (!Number.isFinite(next) || next === size) return s;
  const k = next / size;
  const f = s.focal;
  let focal: Vec3 = f;
  if (p) {
    // focal' = P + k (focal − P); top-down keeps its focal height (the ortho eye only slides).
    focal = [p[0] + k * (f[0] - p[0]), p[1] + k * (f[1] - p[1]), s.model === 'top-down' ? f[2] : p[2] + k * (f[2] - p[2])];
  }
  if (s.model === 'top-down') return { ...s, focal, orthoHeight: next };
  const zoomed: RobotCameraState = { ...s, focal, distance: next };
  if (s.model !== 'xy-orbit') return zoomed;
  // Zoomed about a point off the ground: re-pivot along the view ray; failing that, zoom about
  // the focal instead (the distance is already clamped).
  return repivotOnGround(zoomed, lo, hi) ?? { ...s, distance: next };
}

/** Fly: move eye and focal forward by (1 − factor) · distance; the distance is kept. */
export function dolly(s: RobotCameraState, factor: number): RobotCameraState {
  const step = (1 - factor) * s.distance;
  if (!Number.isFinite(step) || step === 0) return s;
  const b = basisOf(s).back;
  const f = s.focal;
  return { ...s, focal: [f[0] - step * b[0], f[1] - step * b[1], f[2] - step * b[2]] };
}

/** The pivot of a cursor zoom: the given target, else the model's plane under the cursor. */
export function zoomPivot(s: RobotCameraState, cursorPx: PixelPoint, viewport: Viewport, target?: CursorTarget | null): Vec3 | null {
  const ray = robotRayFromPixel(s, viewport, cursorPx);
  const maxT = MAX_ZOOM_LEVER * Math.max(s.distance, s.orthoHeight);
  let p: Vec3 | null;
  if (target && 'depth' in target) p = pointAtDepth(s, ray, target.depth);
  else if (target) p = target;
  else if (s.model === 'xy-orbit') p = intersectGround(ray, 0);
  else if (s.model === 'top-down') p = intersectGround(ray, s.focal[2]);
  else p = intersectPlane(ray, s.focal, basisOf(s).back);
  if (!p || !p.every(Number.isFinite)) return null;
  // Too far a lever (a grazing hit): pivot about the point on the same line at maxT, which keeps
  // the cursor lock for everything on that line.
  const o = ray.origin;
  const d = Math.hypot(p[0] - o[0], p[1] - o[1], p[2] - o[2]);
  if (d <= maxT) return p;
  const t = maxT / d;
  return [o[0] + t * (p[0] - o[0]), o[1] + t * (p[1] - o[1]), o[2] + t * (p[2] - o[2])];
}

/**
 * Wheel input: `wheelDelta` in pixels (WheelEvent.deltaY, normalised), > 0 zooms out. The point
 * under the cursor stays under the cursor; fly dollies along the view instead.
 */
export function applyZoom(
  s: RobotCameraState, wheelDelta: number, cursorPx: PixelPoint, viewport: Viewport,
  pointUnderCursor?: CursorTarget | null, opts: ZoomOptions = {},
): RobotCameraState {
  const factor = Math.exp(wheelDelta * ZOOM_PER_WHEEL_PX);
  if (!Number.isFinite(factor) || factor === 1) return s;
  if (s.model === 'fly') return dolly(s, factor);
  return zoomAbout(s, factor, zoomPivot(s, cursorPx, viewport, pointUnderCursor), opts);
}
