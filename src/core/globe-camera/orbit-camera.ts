// Orbit state → the engine's CameraMatrices (f64 view, reversed-Z projection, adaptive near/far).

import { type CameraMatrices, cameraFromLookAt, createCameraMatrices } from '../camera.js';
import { adaptiveNearFar, type NearFarOptions } from '../projection.js';
import { type OrbitState, eyeOf, heightOf } from './orbit-state.js';

export interface OrbitCameraOptions {
  /** Fixed near/far (tests, benchmarks); otherwise adaptive. */
  nearFar?: { near: number; far: number };
  /**
   * Ground height (above the ellipsoid, metres) directly under the eye, e.g. from the camera
   * height probe. Missing, null or NaN: ground is assumed no higher than the looked-at point.
   */
  groundHeight?: number | null;
  /** Passed through to adaptiveNearFar. */
  nearFarOptions?: NearFarOptions;
}

/**
 * Near/far for an eye at `eyeHeight`: far from the eye's horizon (adaptiveNearFar), near from
 * the *smallest* clearance we know of — over the ellipsoid, over the looked-at point (which may
 * stand on terrain far above the ellipsoid) and over the probed ground under the eye (a rooftop
 * under a street-level camera) — so the near plane never cuts into the ground in front of us.
 */
export function orbitNearFar(
  eyeHeight: number, centerHeight: number, groundHeight?: number | null, opts: NearFarOptions = {},
): { near: number; far: number } {
  const a = adaptiveNearFar(eyeHeight, opts);
  let near = Math.min(a.near, adaptiveNearFar(eyeHeight - centerHeight, opts).near);
  if (groundHeight != null && Number.isFinite(groundHeight)) near = Math.min(near, adaptiveNearFar(eyeHeight - groundHeight, opts).near);
  return { near, far: a.far };
}

/** The camera matrices of an orbit state for a `width` × `height` viewport. */
export function cameraFromOrbit(
  s: OrbitState, width: number, height: number, fovYDeg = 45, out: CameraMatrices = createCameraMatrices(),
  opts: OrbitCameraOptions = {},
): CameraMatrices {
  const eye = eyeOf(s);
  const nf = opts.nearFar ?? orbitNearFar(heightOf(eye), heightOf(s.center), opts.groundHeight, opts.nearFarOptions);
  return cameraFromLookAt({ eye, target: s.center, up: s.up }, width, height, fovYDeg, out, nf);
}
