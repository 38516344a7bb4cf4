// Pan by grabbing the surface: the ground point under the cursor where the drag starts follows
// the cursor. The whole rig turns about the Earth's centre (a great-circle move), so the same
// gesture is a street-level slide up close and a globe spin from orbit, and it runs straight
// over the poles — there is no latitude/longitude in the maths to hit a singularity.

import { carry, carryUntilUnder, toCameraLocal } from './carry.js';
import { type OrbitState, heightOf } from './orbit-state.js';
import { type Ray, intersectEllipsoid, limbPoint, sphereOrLimb } from './ray.js';
import { length } from './vec3.js';

/**
 * Moves the camera so that the surface point under `rayFromA` (cast with the camera of `s`)
 * ends up under the cursor of `rayToB` (also cast with the camera of `s`: the cursor's new
 * position). Range and tilt are kept, the view stays level, and the orientation is carried
 * along the great circle. Both rays must start at the eye (perspective rays from rayFromPixel).
 *
 * Near the limb the ground under the cursor moves ever faster per pixel (foreshortening) — the
 * honest behaviour of a grab. Past the limb there is no ground to hold: the drag then turns the
 * globe by the rotation between the two rays' limb points (their closest approach pushed onto
 * the sphere through the centre), which continues the grab smoothly across the silhouette and
 * spins the globe about the view axis when the cursor circles it in space.
 */
export function panBySurfaceGrab(s: OrbitState, rayFromA: Ray, rayToB: Ray): OrbitState {
  const hit = intersectEllipsoid(rayFromA, heightOf(s.center));
  if (hit) return carryUntilUnder(s, hit.point, toCameraLocal(s, rayToB.direction));
  const a = limbPoint(rayFromA, length(s.center));
  return carry(s, sphereOrLimb(rayToB, length(a)), a);
}
