// Following a TF frame, position only: each update shifts the camera by the target's motion since
// the previous update, so the user's own orbit, zoom and pan are kept on top of it. The first
// update (after enabling, a fixed-frame change or a lookup gap) only takes the baseline, so
// turning follow on never jumps. Rotation-following is not done here.

import { type RobotCameraState, type Vec3 } from './state.js';

/**
 * Shifts focal and eye by `delta` (fixed frame) without touching angles or zoom. XY-orbit drops
 * the vertical part: its pivot stays on the ground.
 */
export function followShift(s: RobotCameraState, delta: Vec3): RobotCameraState {
  const dz = s.model === 'xy-orbit' ? 0 : delta[2];
  if (!delta.every(Number.isFinite) || (delta[0] === 0 && delta[1] === 0 && dz === 0)) return s;
  const f = s.focal;
  return { ...s, focal: [f[0] + delta[0], f[1] + delta[1], f[2] + dz] };
}

/** Puts the focal on the target (on the ground below it for XY-orbit); the view keeps its angles and zoom. */
export function recenterOn(s: RobotCameraState, target: Vec3): RobotCameraState {
  if (!target.every(Number.isFinite)) return s;
  return { ...s, focal: [target[0], target[1], s.model === 'xy-orbit' ? 0 : target[2]] };
}

export interface FollowUpdate {
  readonly state: RobotCameraState;
  /** The target position this update saw: pass it back as `previous` next time. */
  readonly previous: Vec3 | null;
}

/**
 * One follow tick. `target` is the followed frame's origin in the fixed frame now, or null when
 * it could not be looked up (the camera then holds, and the next hit re-seeds the baseline).
 */
export function followUpdate(s: RobotCameraState, previous: Vec3 | null, target: Vec3 | null): FollowUpdate {
  if (!target || !target.every(Number.isFinite)) return { state: s, previous: null };
  if (!previous) return { state: s, previous: target };
  const delta: Vec3 = [target[0] - previous[0], target[1] - previous[1], target[2] - previous[2]];
  return { state: followShift(s, delta), previous: target };
}
