// Wheel zoom toward the cursor: the ground point under the cursor stays under the cursor while
// the range changes, from street level (~30 m) out to the whole globe (~25,000 km).

import { carryUntilUnder, toCameraLocal } from './carry.js';
import { type OrbitState, heightOf, withRange } from './orbit-state.js';
import { type Ray, intersectEllipsoid } from './ray.js';

/** Range limits of the zoom, metres. */
export const MIN_RANGE = 30;
export const MAX_RANGE = 2.5e7;

export interface ZoomOptions {
  minRange?: number;
  maxRange?: number;
}

export const clampRange = (range: number, opts: ZoomOptions = {}): number =>
  Math.min(Math.max(range, opts.minRange ?? MIN_RANGE), opts.maxRange ?? MAX_RANGE);

/**
 * Multiplies the range by `factor` (< 1 zooms in), clamped to [minRange, maxRange], and keeps
 * the ellipsoid point under `cursorRay` (cast with the camera of `s`, from the eye) under the
 * cursor, both zooming in and out. Done as: change range about the centre (heading and tilt
 * kept, the view stays level), then carry the rig about the Earth's centre until that point is
 * back on the cursor ray. With no cursor ray, or a cursor over empty space past the limb, it
 * zooms toward the centre of the view.
 */
export function zoomTowardCursor(s: OrbitState, factor: number, cursorRay?: Ray | null, opts: ZoomOptions = {}): OrbitState {
  const range = clampRange(s.range * factor, opts);
  if (range === s.range || !Number.isFinite(range)) return s;
  const zoomed = withRange(s, range);
  const hit = cursorRay ? intersectEllipsoid(cursorRay, heightOf(s.center)) : null;
  if (!hit || !cursorRay) return zoomed;
  return carryUntilUnder(zoomed, hit.point, toCameraLocal(s, cursorRay.direction));
}
