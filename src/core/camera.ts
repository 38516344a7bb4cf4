// Camera models, GPU-free. A camera resolves to f64 matrices in ECEF; the engine folds each
// drawable's centre into them on the CPU, so only small numbers ever reach the GPU.

import { enuToEcefMatrix } from './enu.js';
import * as mat4 from './mat4.js';
import { adaptiveNearFar } from './projection.js';
import { perspectiveReversedZ } from './projection.js';
import { ecefToGeodetic, geodeticToEcef } from './wgs84.js';

const DEG = Math.PI / 180;

/** A globe orbit view: a point on the globe, the distance to it, and where the camera looks from. */
export interface GlobeView {
  lat: number;
  lng: number;
  /** Height of the looked-at point above the ellipsoid, metres. */
  altitude: number;
  /** Distance from the eye to that point, metres. */
  range: number;
  /** Compass direction the camera faces, degrees clockwise from north. */
  heading: number;
  /** 0 looks straight down, 90 looks at the horizon. */
  tilt: number;
}

/** An explicit eye in ECEF looking at a target, with an up hint. */
export interface LookAtView {
  eye: readonly [number, number, number];
  target: readonly [number, number, number];
  up?: readonly [number, number, number];
}

export interface CameraMatrices {
  width: number;
  height: number;
  fovY: number;
  near: number;
  far: number;
  /** Eye position, ECEF metres (f64). */
  eye: Float64Array;
  view: Float64Array;
  proj: Float64Array;
  viewProj: Float64Array;
}

export function createCameraMatrices(): CameraMatrices {
  return {
    width: 1, height: 1, fovY: 45 * DEG, near: 1, far: 2,
    eye: new Float64Array(3), view: new Float64Array(16), proj: new Float64Array(16), viewProj: new Float64Array(16),
  };
}

/** Eye position and camera axes (ECEF) of a globe view. */
export function globeViewPose(v: GlobeView): { eye: Float64Array; forward: Float64Array; up: Float64Array; target: Float64Array } {
  const enu = enuToEcefMatrix(v.lat, v.lng, v.altitude);
  const h = v.heading * DEG;
  const t = Math.min(Math.max(v.tilt, 0), 90) * DEG;
  // In the target's ENU frame: forward points from the eye to the target, up is its tilt partner.
  const fLocal = [Math.sin(h) * Math.sin(t), Math.cos(h) * Math.sin(t), -Math.cos(t)];
  const uLocal = [Math.sin(h) * Math.cos(t), Math.cos(h) * Math.cos(t), Math.sin(t)];
  const forward = mat4.transformDirection(new Float64Array(3), enu, fLocal) as Float64Array;
  const up = mat4.transformDirection(new Float64Array(3), enu, uLocal) as Float64Array;
  const target = new Float64Array([enu[12], enu[13], enu[14]]);
  const eye = new Float64Array([target[0] - v.range * forward[0], target[1] - v.range * forward[1], target[2] - v.range * forward[2]]);
  return { eye, forward, up, target };
}

function finish(
  out: CameraMatrices, width: number, height: number, fovYDeg: number, nearFar: { near: number; far: number } | undefined,
  target: ArrayLike<number>,
): CameraMatrices {
  let nf = nearFar;
  if (!nf) {
    const h = ecefToGeodetic(out.eye[0], out.eye[1], out.eye[2]).height;
    // adaptiveNearFar assumes the ground is at the ellipsoid; the looked-at point may stand on
    // terrain well above it, so near must also stay below the eye's height above that point.
    const aboveTarget = h - ecefToGeodetic(target[0], target[1], target[2]).height;
    const a = adaptiveNearFar(h);
    nf = { near: Math.min(a.near, adaptiveNearFar(aboveTarget).near), far: a.far };
  }
  out.width = width;
  out.height = height;
  out.fovY = fovYDeg * DEG;
  out.near = nf.near;
  out.far = nf.far;
  perspectiveReversedZ(out.fovY, width / height, nf.near, nf.far, out.proj);
  mat4.multiply(out.viewProj, out.proj, out.view);
  return out;
}

export function cameraFromGlobeView(
  v: GlobeView, width: number, height: number, fovYDeg = 45, out = createCameraMatrices(),
  nearFar?: { near: number; far: number },
): CameraMatrices {
  const p = globeViewPose(v);
  out.eye.set(p.eye);
  mat4.lookAt(out.view, p.eye, p.target, p.up);
  return finish(out, width, height, fovYDeg, nearFar, p.target);
}

export function cameraFromLookAt(
  v: LookAtView, width: number, height: number, fovYDeg = 45, out = createCameraMatrices(),
  nearFar?: { near: number; far: number },
): CameraMatrices {
  out.eye.set(v.eye);
  let up = v.up;
  if (!up) {
    // Default up: the geodetic up under the eye, so the horizon is level.
    const g = ecefToGeodetic(v.eye[0], v.eye[1], v.eye[2]);
    const e = enuToEcefMatrix(g.lat, g.lon, 0);
    up = [e[8], e[9], e[10]];
  }
  mat4.lookAt(out.view, v.eye, v.target, up);
  return finish(out, width, height, fovYDeg, nearFar, v.target);
}

/** Height of the eye above the ellipsoid, metres. */
export function eyeAltitude(c: CameraMatrices): number {
  return ecefToGeodetic(c.eye[0], c.eye[1], c.eye[2]).height;
}

/** Geodetic point → ECEF as a plain tuple (convenience for scene set-up). */
export function ecefOf(lat: number, lng: number, height = 0): [number, number, number] {
  const p = geodeticToEcef(lat, lng, height);
  return [p[0], p[1], p[2]];
}
