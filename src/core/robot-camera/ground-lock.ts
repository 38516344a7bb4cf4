// XY-orbit's invariant: its pivot lies on the ground plane z = 0 of the fixed frame.
//
// When something moves the pivot off the ground (a zoom about a rooftop, switching from a model
// whose focal floats), it is put back by sliding it along the unchanged view ray — eye and
// angles kept, only the distance changes — never by re-deriving angles from eye − focal.

import { type RobotCameraState, LIMITS, basisOf, eyeOf } from './state.js';

/**
 * The state with its pivot moved to where the view ray meets z = 0, or null when the ray does
 * not meet the ground in front of the eye within [minDistance, maxDistance].
 */
export function repivotOnGround(
  s: RobotCameraState, minDistance: number = LIMITS.minDistance, maxDistance: number = LIMITS.maxDistance,
): RobotCameraState | null {
  if (s.focal[2] === 0) return s;
  const b = basisOf(s).back;
  const eye = eyeOf(s);
  const u = b[2] > 0 ? eye[2] / b[2] : NaN;
  if (!(u >= minDistance && u <= maxDistance)) return null;
  return { ...s, focal: [eye[0] - u * b[0], eye[1] - u * b[1], 0], distance: u };
}

/** The pivot dropped straight onto z = 0 (the view moves): the fallback when no re-pivot exists. */
export const dropOnGround = (s: RobotCameraState): RobotCameraState =>
  s.focal[2] === 0 ? s : { ...s, focal: [s.focal[0], s.focal[1], 0] };
