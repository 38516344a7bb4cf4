// Orbit about the looked-at point: heading turns about the geodetic up at the centre, tilt tips
// the view between straight down and (at most) 85° — short of the horizon, where the eye would
// skim the ground and the view would be mostly sky.

import { type OrbitState, rightOf, stateAt, surfaceUp, tiltOf } from './orbit-state.js';
import { rotateAbout } from './vec3.js';

const DEG = Math.PI / 180;

/** Largest tilt an orbit gesture reaches, degrees. */
export const MAX_TILT_DEG = 85;

export interface OrbitOptions {
  /** Upper tilt bound, degrees (default 85). */
  maxTiltDeg?: number;
}

/**
 * Turns the heading by `dHeadingDeg` (clockwise seen from above, like a compass) and the tilt by
 * `dTiltDeg`, about the centre; range and centre are kept. Tilt is clamped to [0°, max]. A view
 * set steeper than max by other means (a GlobeView with tilt 89°) is not snapped back by a
 * heading-only gesture: the bound then is the current tilt, so the gesture never tilts further.
 */
export function orbit(s: OrbitState, dHeadingDeg: number, dTiltDeg: number, opts: OrbitOptions = {}): OrbitState {
  const n = surfaceUp(s.center);
  const tilt = tiltOf(s, n);
  const max = Math.max((opts.maxTiltDeg ?? MAX_TILT_DEG) * DEG, Math.min(tilt, Math.PI / 2));
  const next = Math.min(Math.max(tilt + dTiltDeg * DEG, 0), max);
  // Clockwise from above is a negative turn about the up axis.
  const right = dHeadingDeg === 0 ? rightOf(s) : rotateAbout(rightOf(s), n, -dHeadingDeg * DEG);
  return stateAt(s.center, s.range, right, next, n);
}

/** Sets the tilt (degrees, clamped to [0, 90]) keeping heading, centre and range. */
export function withTilt(s: OrbitState, tiltDeg: number): OrbitState {
  const n = surfaceUp(s.center);
  return stateAt(s.center, s.range, rightOf(s), Math.min(Math.max(tiltDeg, 0), 90) * DEG, n);
}
