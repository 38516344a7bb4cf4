// Robot camera state → f64 matrices (column-major, core/mat4.ts layout) for a viewport.
//
// The view is built from the stored angles (never from lookAt on eye − focal) and is kept split
// as (rotation, eye): a renderer subtracts the eye from its geometry's centres in f64, then
// applies `projRotation`, so nothing of UTM/ECEF size is ever rounded to f32
// (see camera-relative.ts). `view` and `viewProj` are the full fixed-frame matrices for culling,
// picking and anything that wants the usual CameraMatrices.

import type { CameraMatrices } from '../camera.js';
import * as mat4 from '../mat4.js';
import { orthographicReversedZ, perspectiveReversedZ } from '../projection.js';
import { type NearFar, type RobotNearFarOptions, robotNearFar } from './near-far.js';
import { type CameraBasis, type RobotCameraModel, type RobotCameraState, basisOf, eyeOf } from './state.js';

/** Viewport size, CSS pixels (any consistent unit). */
export interface Viewport {
  readonly width: number;
  readonly height: number;
}

export interface RobotCameraMatrices extends CameraMatrices {
  model: RobotCameraModel;
  orthographic: boolean;
  /** The view with its translation removed: fixed-frame directions → view space. */
  rotation: Float64Array;
  /** proj · rotation: the clip transform of eye-relative positions. */
  projRotation: Float64Array;
}

export interface RobotCameraOptions extends RobotNearFarOptions {
  /** Fixed planes (tests, benchmarks); otherwise adaptive. */
  nearFar?: NearFar;
}

export function createRobotCameraMatrices(): RobotCameraMatrices {
  return {
    width: 1, height: 1, fovY: Math.PI / 4, near: 1, far: 2,
    eye: new Float64Array(3), view: new Float64Array(16), proj: new Float64Array(16), viewProj: new Float64Array(16),
    model: 'orbit', orthographic: false, rotation: new Float64Array(16), projRotation: new Float64Array(16),
  };
}

/** Rows are the camera axes: view space looks down its -z with +y up. */
function writeRotation(out: Float64Array, b: CameraBasis): Float64Array {
  const { right: r, up: u, back: k } = b;
  out[0] = r[0]; out[1] = u[0]; out[2] = k[0]; out[3] = 0;
  out[4] = r[1]; out[5] = u[1]; out[6] = k[1]; out[7] = 0;
  out[8] = r[2]; out[9] = u[2]; out[10] = k[2]; out[11] = 0;
  out[12] = 0; out[13] = 0; out[14] = 0; out[15] = 1;
  return out;
}

/** The rotation part of the view, for eye-relative rendering. */
export const viewRotation = (s: RobotCameraState, out: Float64Array = new Float64Array(16)): Float64Array => writeRotation(out, basisOf(s));

/** rotation · translate(-eye): the fixed-frame view matrix. */
export function robotViewMatrix(s: RobotCameraState, out: Float64Array = new Float64Array(16)): Float64Array {
  writeRotation(out, basisOf(s));
  const e = eyeOf(s);
  for (let r = 0; r < 3; r++) out[12 + r] = -(out[r] * e[0] + out[4 + r] * e[1] + out[8 + r] * e[2]);
  return out;
}

/** Reversed-Z projection: perspective, or orthographic `orthoHeight` tall for top-down. */
export function robotProjection(s: RobotCameraState, viewport: Viewport, nf: NearFar, out: Float64Array = new Float64Array(16)): Float64Array {
  const aspect = Math.max(viewport.width, 1) / Math.max(viewport.height, 1);
  if (s.model !== 'top-down') return perspectiveReversedZ((s.fov * Math.PI) / 180, aspect, nf.near, nf.far, out);
  const hh = s.orthoHeight / 2, hw = hh * aspect;
  return orthographicReversedZ(-hw, hw, -hh, hh, nf.near, nf.far, out);
}

/** Everything a renderer needs for one frame of the robot camera. */
export function robotCameraMatrices(
  s: RobotCameraState, viewport: Viewport, opts: RobotCameraOptions = {}, out: RobotCameraMatrices = createRobotCameraMatrices(),
): RobotCameraMatrices {
  const nf = opts.nearFar ?? robotNearFar(s, opts);
  out.model = s.model;
  out.orthographic = s.model === 'top-down';
  out.width = Math.max(viewport.width, 1);
  out.height = Math.max(viewport.height, 1);
  out.fovY = (s.fov * Math.PI) / 180;
  out.near = nf.near;
  out.far = nf.far;
  out.eye.set(eyeOf(s));
  viewRotation(s, out.rotation);
  robotViewMatrix(s, out.view);
  robotProjection(s, viewport, nf, out.proj);
  mat4.multiply(out.viewProj, out.proj, out.view);
  mat4.multiply(out.projRotation, out.proj, out.rotation);
  return out;
}
