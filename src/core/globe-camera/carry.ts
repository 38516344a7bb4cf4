// Moving the whole orbit rig about the Earth's centre: the one primitive behind pan and the
// recentring step of zoom-to-cursor.

import { type OrbitState, eyeOf, heightOf, placeAtHeight, rightOf, stateAt, surfaceUp, tiltOf } from './orbit-state.js';
import { sphereOrLimb } from './ray.js';
import { type Vec3, angleBetween, cross, dot, length, normalize, rotateAbout, rotateBetween, sub } from './vec3.js';

/**
 * Rotates the camera about the Earth's centre by the rotation taking direction `from` onto
 * direction `to` (a great-circle move of the centre), then
 *  - puts the centre back at its height above the ellipsoid, radially, so it stays in the
 *    great circle's plane (the rotation alone would leave it up to 21 km off an ellipsoid), and
 *  - re-levels the view at the new centre with the same tilt and the carried right vector
 *    (the carried frame is level against the *rotated* old normal, which on an ellipsoid is up
 *    to 0.2° off the new geodetic normal).
 * Range is kept. Antipodal `from`/`to` rotate about the camera's right vector.
 */
export function carry(s: OrbitState, from: Vec3, to: Vec3): OrbitState {
  const a = normalize(from), b = normalize(to);
  const c = dot(a, b);
  if (a[0] === b[0] && a[1] === b[1] && a[2] === b[2]) return s; // no move: keep the state bit for bit
  const n0 = surfaceUp(s.center);
  const tilt = Math.min(tiltOf(s, n0), Math.PI / 2);
  const height = heightOf(s.center);
  let rot: (v: Vec3) => Vec3;
  if (c > -1 + 1e-12) {
    rot = (v) => rotateBetween(v, a, b);
  } else {
    let axis = normalize(sub(rightOf(s), scaleOnto(rightOf(s), a)));
    if (length(axis) === 0) axis = normalize(cross(a, Math.abs(a[2]) < 0.9 ? [0, 0, 1] : [1, 0, 0]));
    const ang = angleBetween(a, b);
    rot = (v) => rotateAbout(v, axis, ang);
  }
  const center = placeAtHeight(rot(s.center), height);
  return stateAt(center, s.range, rot(rightOf(s)), tilt);
}

const scaleOnto = (v: Vec3, u: Vec3): Vec3 => {
  const k = dot(v, u);
  return [u[0] * k, u[1] * k, u[2] * k];
};

/** Direction of a world vector in the camera's (right, up, forward) basis. */
export function toCameraLocal(s: OrbitState, dir: Vec3): Vec3 {
  return [dot(dir, rightOf(s)), dot(dir, s.up), dot(dir, s.forward)];
}

/** A camera-local direction back in world space for (another) state. */
export function fromCameraLocal(s: OrbitState, local: Vec3): Vec3 {
  const r = rightOf(s), u = s.up, f = s.forward;
  return normalize([
    local[0] * r[0] + local[1] * u[0] + local[2] * f[0],
    local[0] * r[1] + local[1] * u[1] + local[2] * f[1],
    local[0] * r[2] + local[1] * u[2] + local[2] * f[2],
  ]);
}

/**
 * Carries the rig until the fixed world point `anchor` lies on the camera ray with camera-local
 * direction `local` (the ray under a cursor that does not move on screen), i.e. until the
 * anchor is back under the cursor. One carry is exact on a sphere; the re-placement and
 * re-levelling that an ellipsoid needs perturb it by ~0.3 % of the move, so a few more rounds
 * converge to rounding. The cursor ray is intersected with the sphere through the anchor (the
 * limb point when it misses, so that nothing jumps past the edge of the globe). The first
 * round is the move itself and always taken; refinement rounds are kept only while they bring
 * the anchor closer to the ray, so a round that does not help (a grazing ray, a cursor in
 * space) cannot make things worse.
 */
export function carryUntilUnder(s: OrbitState, anchor: Vec3, local: Vec3, rounds = 6): OrbitState {
  const radius = length(anchor);
  const step = (cur: OrbitState) =>
    carry(cur, sphereOrLimb({ origin: eyeOf(cur), direction: fromCameraLocal(cur, local) }, radius), anchor);
  let best = step(s);
  let bestMiss = missAngle(best, anchor, local);
  for (let i = 1; i < rounds && bestMiss > 1e-13; i++) {
    const next = step(best);
    const miss = missAngle(next, anchor, local);
    if (!(miss < bestMiss)) break;
    best = next;
    bestMiss = miss;
  }
  return best;
}

/** Angle between the cursor ray of `s` and the direction from its eye to the anchor, radians. */
export function missAngle(s: OrbitState, anchor: Vec3, local: Vec3): number {
  return angleBetween(fromCameraLocal(s, local), sub(anchor, eyeOf(s)));
}
