// The robotics camera's one shared state. Four models (orbit, XY-orbit, fly, top-down) read and
// write the same pose, so switching model keeps where you were looking. Everything lives in the
// robot's fixed frame (z up), in f64, angles in degrees.
//
// The orientation is *stored* as azimuth/elevation and never re-derived from eye − focal: at
// UTM/ECEF-scale coordinates that subtraction loses its low bits, and a camera that re-derives
// its angles would creep round on every zoom step. The camera basis is built from the angles
// directly, so it is defined everywhere, straight down (elevation 90°) included.

import { sinCosDeg } from '../wgs84.js';
import type { Vec3 } from '../globe-camera/vec3.js';

export type { Vec3 } from '../globe-camera/vec3.js';

export type RobotCameraModel = 'orbit' | 'xy-orbit' | 'fly' | 'top-down';

/** Stable ids, in the order a picker lists them. */
export const ROBOT_CAMERA_MODELS: readonly RobotCameraModel[] = ['orbit', 'xy-orbit', 'fly', 'top-down'];

export interface RobotCameraState {
  readonly model: RobotCameraModel;
  /**
   * The point looked at, fixed-frame metres: the orbit pivot (on z = 0 for XY-orbit), the
   * centre of the top-down view, and for fly the point `distance` ahead of the eye.
   */
  readonly focal: Vec3;
  /** Eye-to-focal distance, metres (> 0). Top-down derives its eye height from orthoHeight instead. */
  readonly distance: number;
  /** Degrees counter-clockwise about +z from +x: the horizontal direction from the focal to the eye. */
  readonly azimuth: number;
  /** Degrees in [-90, 90]: how far the eye stands above the focal's horizontal plane (90 looks straight down). */
  readonly elevation: number;
  /** Top-down: the height of the viewport in metres (its zoom). */
  readonly orthoHeight: number;
  /** Vertical field of view of the perspective models, degrees. */
  readonly fov: number;
}

/** Limits every state keeps (parsing rejects values outside them; zoom clamps to them). */
export const LIMITS = {
  minDistance: 1e-3,
  maxDistance: 1e8,
  minFov: 1,
  maxFov: 170,
  /** |coordinate| of the focal point, metres: ECEF and UTM fit with a wide margin. */
  maxCoordinate: 1e9,
  maxAbsAzimuth: 360,
  /** XY-orbit keeps its eye above the ground plane its pivot is locked to. */
  minXyElevation: 0,
} as const;

const DEFAULT_DISTANCE = 10;
const DEFAULT_FOV = 45;

/** Behind a robot at the origin facing +x, 30° above it. */
export const DEFAULT_CAMERA_STATE: RobotCameraState = {
  model: 'orbit',
  focal: [0, 0, 0],
  distance: DEFAULT_DISTANCE,
  azimuth: 180,
  elevation: 30,
  orthoHeight: orthoHeightForDistance(DEFAULT_DISTANCE, DEFAULT_FOV),
  fov: DEFAULT_FOV,
};

/** Camera axes in the fixed frame: right, up, and back (camera +z: from the focal toward the eye). */
export interface CameraBasis {
  readonly right: Vec3;
  readonly up: Vec3;
  readonly back: Vec3;
}

const sc = [0, 0];

/** The basis for given angles (degrees). sinCosDeg is exact at multiples of 90°, so straight down is exact. */
export function basisFromAngles(azimuthDeg: number, elevationDeg: number): CameraBasis {
  sinCosDeg(azimuthDeg, sc);
  const sa = sc[0], ca = sc[1];
  sinCosDeg(elevationDeg, sc);
  const se = sc[0], ce = sc[1];
  return {
    right: [-sa, ca, 0],
    up: [-se * ca, -se * sa, ce],
    back: [ce * ca, ce * sa, se],
  };
}

/** The elevation a model actually views with: top-down always looks straight down. */
export const viewElevation = (s: RobotCameraState): number => (s.model === 'top-down' ? 90 : s.elevation);

export const basisOf = (s: RobotCameraState): CameraBasis => basisFromAngles(s.azimuth, viewElevation(s));

/** Unit look direction (from the eye toward the focal). */
export function forwardOf(s: RobotCameraState): Vec3 {
  const b = basisOf(s).back;
  return [-b[0], -b[1], -b[2]];
}

/** Horizontal unit direction the camera faces: screen-up for top-down, the ground heading otherwise. */
export function headingOf(s: RobotCameraState): Vec3 {
  sinCosDeg(s.azimuth, sc);
  return [-sc[1], -sc[0], 0];
}

/** Perspective distance at which the focal plane shows `orthoHeight` metres top to bottom. */
export function distanceForOrthoHeight(orthoHeight: number, fovDeg: number): number {
  return orthoHeight / (2 * Math.tan((fovDeg * Math.PI) / 360));
}

/** Visible height at the focal of a perspective camera `distance` away (the inverse of the above). */
export function orthoHeightForDistance(distance: number, fovDeg: number): number {
  return 2 * distance * Math.tan((fovDeg * Math.PI) / 360);
}

/**
 * How far the eye is from the focal along the view axis. For top-down it is the height of the
 * perspective eye with the same scale at the focal, so switching model keeps the eye in place.
 */
export const eyeDistance = (s: RobotCameraState): number =>
  s.model === 'top-down' ? distanceForOrthoHeight(s.orthoHeight, s.fov) : s.distance;

/** Eye position, fixed-frame metres (f64). */
export function eyeOf(s: RobotCameraState): Vec3 {
  const b = basisOf(s).back;
  const d = eyeDistance(s);
  return [s.focal[0] + d * b[0], s.focal[1] + d * b[1], s.focal[2] + d * b[2]];
}

/** Azimuth wrapped into (-180, 180]. */
export function wrapAzimuth(deg: number): number {
  const r = deg % 360;
  return r > 180 ? r - 360 : r <= -180 ? r + 360 : r;
}

/** The elevation range a model allows. */
export const elevationRange = (model: RobotCameraModel): readonly [number, number] =>
  model === 'xy-orbit' ? [LIMITS.minXyElevation, 90] : [-90, 90];

export const clamp = (v: number, lo: number, hi: number): number => Math.min(Math.max(v, lo), hi);
