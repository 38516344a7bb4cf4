// The forward depth camera: an ideal pinhole (no distortion) in camera_optical (z forward, x
// right, y down), ray-cast like the lidar. Pixels hold the depth along the optical axis (not the
// range along the ray), in millimetres (16UC1, the ROS depth convention); 0 means no return.

import { applyTransform, quatRotateVec3, type Transform } from '../../core/tf/transform.js';
import { RayCaster, Surface, type Hit } from './raycast.js';

export const DEPTH_WIDTH = 160;
export const DEPTH_HEIGHT = 120;
export const DEPTH_HFOV_DEG = 70;
export const DEPTH_MAX_RANGE = 60;
/** 16UC1 tops out at 65.535 m. */
const MAX_MM = 65535;

export interface Intrinsics { width: number; height: number; fx: number; fy: number; cx: number; cy: number }

export function depthIntrinsics(): Intrinsics {
  const fx = DEPTH_WIDTH / 2 / Math.tan((DEPTH_HFOV_DEG * Math.PI) / 360);
  // Pixel centres at integer coordinates (the ROS/OpenCV convention).
  return { width: DEPTH_WIDTH, height: DEPTH_HEIGHT, fx, fy: fx, cx: (DEPTH_WIDTH - 1) / 2, cy: (DEPTH_HEIGHT - 1) / 2 };
}

/** sensor_msgs/CameraInfo matrices (plumb_bob with zero distortion). */
export function calibrationMatrices(k: Intrinsics): { D: number[]; K: number[]; R: number[]; P: number[] } {
  return {
    D: [0, 0, 0, 0, 0],
    K: [k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1],
    R: [1, 0, 0, 0, 1, 0, 0, 0, 1],
    P: [k.fx, 0, k.cx, 0, 0, k.fy, k.cy, 0, 0, 0, 1, 0],
  };
}

const dir = new Float64Array(3), world = new Float64Array(3), origin = new Float64Array(3);
const hit: Hit = { surface: Surface.Miss, t: 0, cosine: 0 };

/** One depth frame from the map -> camera_optical pose: row-major millimetres. */
export function depthFrame(caster: RayCaster, mapFromOptical: Transform, k: Intrinsics): Uint16Array {
  const out = new Uint16Array(k.width * k.height);
  applyTransform(origin, mapFromOptical, [0, 0, 0]);
  for (let v = 0; v < k.height; v++) {
    for (let u = 0; u < k.width; u++) {
      const x = (u - k.cx) / k.fx, y = (v - k.cy) / k.fy, n = Math.hypot(x, y, 1);
      dir[0] = x / n; dir[1] = y / n; dir[2] = 1 / n;
      quatRotateVec3(world, mapFromOptical.rotation, dir);
      const h = caster.cast(origin[0], origin[1], origin[2], world[0], world[1], world[2], DEPTH_MAX_RANGE, hit);
      if (h.surface === Surface.Miss) continue;
      out[v * k.width + u] = Math.min(MAX_MM, Math.round(h.t * dir[2] * 1000));
    }
  }
  return out;
}

/** Little-endian bytes of a 16UC1 image (step = 2 · width). */
export function depthBytes(mm: Uint16Array): Uint8Array {
  const out = new Uint8Array(mm.length * 2);
  const v = new DataView(out.buffer);
  for (let i = 0; i < mm.length; i++) v.setUint16(2 * i, mm[i], true);
  return out;
}
