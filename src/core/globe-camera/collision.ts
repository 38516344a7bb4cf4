// Camera ↔ ground collision, as a pure clamp over one number: the ground height directly under
// the eye, read back from the engine's top-down height probe (asynchronously, so about a frame
// late and possibly missing).
//
// The constraint is  eyeHeight ≥ groundHeight + clearance,  both heights measured above the
// ellipsoid along the normal through the eye, so their difference is the eye's vertical
// clearance. It is applied per input, on the lever that input moves, never as a per-frame
// correction:
//  - zoom and pan ('range'): the range is raised until the eye clears the ground (dollying out
//    along the view axis lifts the eye by cos(tilt) per metre);
//  - orbit ('tilt'): the tilt is capped at the steepest tilt that still clears, so tilting
//    toward the horizon stops at the ground rather than pushing the camera away. Raising range
//    there instead would allow more tilt next time and tilt and range would creep out together.
// Both are one-sided: a camera that clears the ground is returned unchanged (the same object),
// so far from the ground the clamp does nothing and an idle camera never wobbles.
//
// No data (groundHeight null, undefined or NaN: the probe has not answered yet, sees no ground
// over the ocean or past the limb, or is switched off above kilometre altitudes) means no clamp:
// the state is returned unchanged. A stale height is used as given — it is at most a frame or
// two old, and `clearance` is the margin that absorbs the lag.
//
// Fallbacks keep the guarantee where a lever alone cannot: the tilt lever, if even a straight-
// down view would be too low, sets tilt 0 and then raises the range; the range lever, beyond
// MAX_TILT_DEG (a near-flat view, where pulling back moves the eye sideways rather than up),
// first brings the tilt down to MAX_TILT_DEG. The result always satisfies the constraint unless
// it would need a range beyond maxRange.

import { MAX_TILT_DEG } from './orbit.js';
import { type OrbitState, eyeOf, heightOf, rightOf, stateAt, surfaceUp, tiltOf, withRange } from './orbit-state.js';
import { MAX_RANGE } from './zoom.js';

const DEG = Math.PI / 180;

/** Default minimum clearance of the eye above the ground under it, metres. */
export const DEFAULT_CLEARANCE = 8;

export type CollisionLever = 'range' | 'tilt';

export interface ClampOptions {
  /** Which lever the input that produced `state` moves (default 'range': zoom and pan). */
  lever?: CollisionLever;
  /** Largest range the clamp may set (default 25,000 km). */
  maxRange?: number;
}

const hasData = (g: number | null | undefined): g is number => g != null && Number.isFinite(g);

/** The eye's clearance above the ground under it, metres; null without data. */
export function clearanceOf(s: OrbitState, groundHeight: number | null | undefined): number | null {
  return hasData(groundHeight) ? heightOf(eyeOf(s)) - groundHeight : null;
}

/**
 * Returns `state` with its eye at least `clearance` metres above `groundHeight` (the ellipsoid
 * height of the ground directly under the eye), moving only the lever of the input; see above.
 */
export function clampToGround(
  state: OrbitState, groundHeight: number | null | undefined, clearance = DEFAULT_CLEARANCE, opts: ClampOptions = {},
): OrbitState {
  if (!hasData(groundHeight)) return state;
  const floor = groundHeight + Math.max(clearance, 0);
  const clears = (s: OrbitState) => heightOf(eyeOf(s)) >= floor;
  if (clears(state)) return state;
  const n = surfaceUp(state.center);
  const right = rightOf(state);
  const tilt = tiltOf(state, n);
  const at = (t: number) => stateAt(state.center, state.range, right, t, n);

  if ((opts.lever ?? 'range') === 'tilt') {
    if (clears(at(0))) {
      // Largest tilt in [0, tilt] that clears: eye height falls monotonically with tilt.
      const t = bisect(0, tilt, (x) => clears(at(x)), 'low');
      return at(t);
    }
    return raiseRange(at(0), floor, opts.maxRange);
  }
  const maxTilt = MAX_TILT_DEG * DEG;
  const base = tilt > maxTilt ? at(maxTilt) : state;
  return clears(base) ? base : raiseRange(base, floor, opts.maxRange);
}

/** Smallest range ≥ the current one that clears (eye height rises monotonically with range for tilt < 90°). */
function raiseRange(s: OrbitState, floor: number, maxRange = MAX_RANGE): OrbitState {
  const clears = (x: OrbitState) => heightOf(eyeOf(x)) >= floor;
  if (clears(s)) return s;
  const deficit = floor - heightOf(eyeOf(s));
  const cosT = Math.max(Math.cos(tiltOf(s)), 1e-3);
  // First guess from the flat-ground rate (cos tilt per metre), then widen until it clears.
  let step = Math.max(deficit / cosT, 1e-3 * s.range, 1);
  let lo = s.range;
  let hi = Math.min(s.range + step, maxRange);
  while (!clears(withRange(s, hi))) {
    if (hi >= maxRange) return withRange(s, maxRange);
    lo = hi;
    step *= 2;
    hi = Math.min(hi + step, maxRange);
  }
  return withRange(s, bisect(lo, hi, (r) => clears(withRange(s, r)), 'high'));
}

/**
 * Bisection for the boundary of a monotone predicate: 'low' returns the largest x in [lo, hi]
 * with ok(x) given ok(lo); 'high' the smallest with ok(x) given ok(hi). The returned end always
 * satisfies ok, so the clamp's guarantee does not depend on convergence.
 */
function bisect(lo: number, hi: number, ok: (x: number) => boolean, keep: 'low' | 'high'): number {
  for (let i = 0; i < 80 && hi - lo > 1e-12 * Math.max(1, Math.abs(hi)); i++) {
    const mid = (lo + hi) / 2;
    if (mid <= lo || mid >= hi) break;
    if (ok(mid) === (keep === 'low')) lo = mid;
    else hi = mid;
  }
  return keep === 'low' ? lo : hi;
}
