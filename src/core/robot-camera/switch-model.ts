// Switching camera model: capture the shared state, adapt it to what the new model allows, keep
// the rest. Between orbit, XY-orbit and fly the eye and look direction carry over unchanged (fly
// orbits the point `distance` ahead, orbit flies from its eye). Top-down keeps the focal and the
// heading and looks straight down; its ortho height is matched to the perspective scale at the
// focal, so the eye stays where it was when you leave it again.

import { dropOnGround, repivotOnGround } from './ground-lock.js';
import {
  type RobotCameraModel, type RobotCameraState, clamp, distanceForOrthoHeight, elevationRange, orthoHeightForDistance,
} from './state.js';

export function switchModel(s: RobotCameraState, model: RobotCameraModel): RobotCameraState {
  if (s.model === model) return s;
  if (model === 'top-down') {
    return { ...s, model, elevation: 90, orthoHeight: orthoHeightForDistance(s.distance, s.fov) };
  }
  // Leaving top-down: the perspective eye with the same scale at the focal, looking straight down.
  const from = s.model === 'top-down' ? { ...s, elevation: 90, distance: distanceForOrthoHeight(s.orthoHeight, s.fov) } : s;
  const [lo, hi] = elevationRange(model);
  const next: RobotCameraState = { ...from, model, elevation: clamp(from.elevation, lo, hi) };
  if (model !== 'xy-orbit') return next;
  // XY-orbit pivots on the ground: slide the focal down the view ray (eye kept); if the ray never
  // reaches the ground (looking level or up), drop the pivot instead.
  return repivotOnGround(next) ?? dropOnGround(next);
}
