// Fly: a free first-person eye. WASD moves, Q/E go down/up, Shift is fast; mouse look turns the
// view about the eye. The focal stays `distance` ahead of the eye, so switching to an orbit
// model orbits the point you were flying toward.

import { dropOnGround, repivotOnGround } from './ground-lock.js';
import type { Viewport } from './matrices.js';
import { type RobotCameraState, basisFromAngles, basisOf, clamp, elevationRange, eyeDistance, eyeOf, headingOf, type Vec3, wrapAzimuth } from './state.js';

/** Degrees of turn per viewport height of drag (orbit drags and fly look alike). */
export const DEG_PER_VIEWPORT_HEIGHT = 180;

export interface FlyKeyOptions {
  /** Metres per second; default: the eye's distance to the focal per second, so speed scales with the view. */
  speed?: number;
  /** Multiplier while Shift is held (default 4). */
  fastFactor?: number;
  /** W/S move along the ground heading instead of the full 3D look direction (walking). */
  horizontal?: boolean;
}

/** KeyboardEvent.code values read by applyFlyKeys. */
export const FLY_KEYS = {
  forward: 'KeyW', back: 'KeyS', left: 'KeyA', right: 'KeyD', down: 'KeyQ', up: 'KeyE',
  fast: ['ShiftLeft', 'ShiftRight'],
} as const;

/**
 * Moves eye and focal together for `dtMs` with the keys held (KeyboardEvent.code values):
 * forward along the look direction (or its ground heading), sideways along the camera's right
 * (always horizontal: the camera never rolls), vertically along +z. In XY-orbit the vertical
 * part is dropped (its pivot stays on the ground); in top-down W is screen-up.
 */
export function applyFlyKeys(s: RobotCameraState, keysDown: Iterable<string>, dtMs: number, opts: FlyKeyOptions = {}): RobotCameraState {
  const keys = new Set(keysDown);
  const has = (k: string) => keys.has(k);
  const f = (has(FLY_KEYS.forward) ? 1 : 0) - (has(FLY_KEYS.back) ? 1 : 0);
  const r = (has(FLY_KEYS.right) ? 1 : 0) - (has(FLY_KEYS.left) ? 1 : 0);
  const u = (has(FLY_KEYS.up) ? 1 : 0) - (has(FLY_KEYS.down) ? 1 : 0);
  const fast = FLY_KEYS.fast.some(has) ? (opts.fastFactor ?? 4) : 1;
  const step = (opts.speed ?? eyeDistance(s)) * fast * (dtMs / 1000);
  if ((f === 0 && r === 0 && u === 0) || !(step > 0) || !Number.isFinite(step)) return s;
  const b = basisOf(s);
  const ahead = opts.horizontal || s.model === 'top-down' || s.model === 'xy-orbit' ? headingOf(s) : ([-b.back[0], -b.back[1], -b.back[2]] as Vec3);
  const up = s.model === 'xy-orbit' ? 0 : u;
  const m: Vec3 = [
    step * (f * ahead[0] + r * b.right[0]),
    step * (f * ahead[1] + r * b.right[1]),
    step * (f * ahead[2] + up),
  ];
  const p = s.focal;
  return { ...s, focal: [p[0] + m[0], p[1] + m[1], p[2] + m[2]] };
}

/**
 * Mouse look: turns the view about the eye (the eye stays put, the focal swings round it).
 * Moving right looks right, moving up looks up; the look is clamped at straight up/down.
 */
export function applyFlyLook(s: RobotCameraState, dxPx: number, dyPx: number, viewport: Viewport): RobotCameraState {
  const rate = DEG_PER_VIEWPORT_HEIGHT / Math.max(viewport.height, 1);
  const [lo, hi] = elevationRange(s.model);
  const azimuth = wrapAzimuth(s.azimuth - dxPx * rate);
  // Looking up lowers the eye relative to the focal ahead, i.e. lowers the elevation.
  const elevation = clamp(s.elevation + dyPx * rate, lo, hi);
  if (!Number.isFinite(azimuth) || !Number.isFinite(elevation)) return s;
  // Top-down's eye is straight above its focal: looking about it can only turn the heading.
  if (s.model === 'top-down') return { ...s, azimuth };
  const eye = eyeOf(s);
  const b = basisFromAngles(azimuth, elevation).back;
  const d = s.distance;
  const turned: RobotCameraState = { ...s, azimuth, elevation, focal: [eye[0] - d * b[0], eye[1] - d * b[1], eye[2] - d * b[2]] };
  return s.model === 'xy-orbit' ? (repivotOnGround(turned) ?? dropOnGround(turned)) : turned;
}
