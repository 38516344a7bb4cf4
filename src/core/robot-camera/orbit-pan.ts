// Orbit drags and pans, as pure functions of pointer deltas (CSS pixels).

import { applyFlyLook, DEG_PER_VIEWPORT_HEIGHT } from './fly.js';
import type { Viewport } from './matrices.js';
import { type RobotCameraState, basisOf, clamp, elevationRange, headingOf, viewElevation, wrapAzimuth } from './state.js';

/** XY-orbit pans divide by sin(elevation) (ground foreshortening); this keeps a grazing view sane. */
const MIN_PAN_SIN = 0.1;

/**
 * Orbit about the focal: dragging right turns the eye clockwise seen from above (the scene turns
 * with the cursor), dragging down raises it. Fly looks around its eye instead; top-down turns
 * its heading only (it always looks straight down).
 */
export function applyOrbitDrag(s: RobotCameraState, dxPx: number, dyPx: number, viewport: Viewport): RobotCameraState {
  if (s.model === 'fly') return applyFlyLook(s, dxPx, dyPx, viewport);
  const rate = DEG_PER_VIEWPORT_HEIGHT / Math.max(viewport.height, 1);
  const azimuth = wrapAzimuth(s.azimuth - dxPx * rate);
  const [lo, hi] = elevationRange(s.model);
  const elevation = s.model === 'top-down' ? s.elevation : clamp(s.elevation + dyPx * rate, lo, hi);
  if (!Number.isFinite(azimuth) || !Number.isFinite(elevation)) return s;
  return { ...s, azimuth, elevation };
}

/** Metres per pixel at the focal: the focal follows the cursor exactly. */
export function metresPerPixel(s: RobotCameraState, viewport: Viewport): number {
  const h = Math.max(viewport.height, 1);
  return s.model === 'top-down' ? s.orthoHeight / h : (2 * s.distance * Math.tan((s.fov * Math.PI) / 360)) / h;
}

/**
 * Pan: the scene follows the cursor. Orbit, fly and top-down slide in the view plane, so the
 * point at the focal's depth stays under the cursor. XY-orbit slides along the ground (its pivot
 * stays on z = 0): screen-up maps to the ground heading, stretched by 1 / sin(elevation).
 */
export function applyPan(s: RobotCameraState, dxPx: number, dyPx: number, viewport: Viewport): RobotCameraState {
  const mpp = metresPerPixel(s, viewport);
  const { right, up } = basisOf(s);
  let v = up;
  let stretch = 1;
  if (s.model === 'xy-orbit') {
    v = headingOf(s);
    stretch = 1 / Math.max(Math.sin((viewElevation(s) * Math.PI) / 180), MIN_PAN_SIN);
  }
  const a = -dxPx * mpp, c = dyPx * mpp * stretch;
  if (!Number.isFinite(a) || !Number.isFinite(c) || (a === 0 && c === 0)) return s;
  const f = s.focal;
  return { ...s, focal: [f[0] + a * right[0] + c * v[0], f[1] + a * right[1] + c * v[1], f[2] + a * right[2] + c * v[2]] };
}
