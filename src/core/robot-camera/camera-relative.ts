// Camera-relative rendering with the robot camera.
//
// A robot in a UTM- or ECEF-anchored map sits at ~1e5–1e7 m, where f32 keeps only ~0.01–0.5 m.
// Uploading the full view (translation ~5e6) and multiplying on the GPU would quantise every
// position to that step and make the scene swim as the camera moves. Instead, per drawable:
//
//   1. in f64 on the CPU: offset = centre − eye           (both fixed-frame, exact to ~1e-9 m)
//   2. in f64 on the CPU: clip = projRotation · translate(offset)  → round to f32, upload
//   3. on the GPU: clip · vertex, where vertices are small f32 offsets from `centre`
//
// Only differences of big numbers are rounded, never the big numbers themselves.
// When the fixed frame is placed on the globe, `cameraInEcef` gives the same camera in ECEF
// (the engine's world frame), again with the rotation and eye kept separate.

import * as mat4 from '../mat4.js';
import type { RobotCameraMatrices } from './matrices.js';

type Vec3Like = ArrayLike<number>;

/**
 * The clip matrix of a drawable whose vertices are stored relative to `centre` (fixed frame):
 * projRotation · translate(centre − eye), the subtraction done in f64 first.
 */
export function eyeRelativeClip(cam: Readonly<RobotCameraMatrices>, centre: Vec3Like, out: Float64Array = new Float64Array(16)): Float64Array {
  const off = [centre[0] - cam.eye[0], centre[1] - cam.eye[1], centre[2] - cam.eye[2]];
  return mat4.relativeToCentre(cam.projRotation, off, out);
}

/** View-space position of a fixed-frame point: rotation · (p − eye), subtraction in f64 first. */
export function eyeRelativeViewPosition<T extends Float64Array | Float32Array | number[]>(
  cam: Readonly<RobotCameraMatrices>, p: Vec3Like, out: T,
): T {
  const dx = p[0] - cam.eye[0], dy = p[1] - cam.eye[1], dz = p[2] - cam.eye[2];
  const r = cam.rotation;
  for (let i = 0; i < 3; i++) out[i] = r[i] * dx + r[4 + i] * dy + r[8 + i] * dz;
  return out;
}

/**
 * The camera in ECEF, given the rigid `ecefFromFixed` (core/tf/ecef.ts): eye = ecefFromFixed ·
 * eye, rotation = rotation · fixedFromEcef's rotation, and the translation rebuilt as
 * −rotation · eye (as lookAt does), rather than multiplying two big translations together.
 * The result plugs into everything that takes CameraMatrices (rays, frustum culling, the folding
 * of drawable centres in core/mat4.ts).
 */
export function cameraInEcef(
  cam: Readonly<RobotCameraMatrices>, ecefFromFixed: ArrayLike<number>, out: RobotCameraMatrices,
): RobotCameraMatrices {
  const m = ecefFromFixed;
  const e = cam.eye;
  const ex = m[0] * e[0] + m[4] * e[1] + m[8] * e[2] + m[12];
  const ey = m[1] * e[0] + m[5] * e[1] + m[9] * e[2] + m[13];
  const ez = m[2] * e[0] + m[6] * e[1] + m[10] * e[2] + m[14];
  const fixedFromEcefRot = mat4.rigidInvert(new Float64Array(16), m);
  fixedFromEcefRot[12] = fixedFromEcefRot[13] = fixedFromEcefRot[14] = 0;
  out.width = cam.width; out.height = cam.height; out.fovY = cam.fovY; out.near = cam.near; out.far = cam.far;
  out.model = cam.model; out.orthographic = cam.orthographic;
  mat4.multiply(out.rotation, cam.rotation, fixedFromEcefRot);
  out.view.set(out.rotation);
  const r = out.rotation;
  for (let i = 0; i < 3; i++) out.view[12 + i] = -(r[i] * ex + r[4 + i] * ey + r[8 + i] * ez);
  out.eye[0] = ex; out.eye[1] = ey; out.eye[2] = ez;
  out.proj.set(cam.proj);
  mat4.multiply(out.viewProj, out.proj, out.view);
  mat4.multiply(out.projRotation, out.proj, out.rotation);
  return out;
}
