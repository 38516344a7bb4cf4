// Poses as rigid transforms (core/tf's Transform: translation + quaternion x, y, z, w), and the
// message shapes (position/orientation, translation/rotation) both encodings share.

import { composeTransforms, createTransform, invertTransform, quatFromAxisAngle, type Transform } from '../../core/tf/transform.js';
import type { Mount } from './robot.js';

export interface XYZ { x: number; y: number; z: number }
export interface XYZW extends XYZ { w: number }
export interface PoseMsg { position: XYZ; orientation: XYZW }
export interface TransformMsg { parent: string; child: string; translation: XYZ; rotation: XYZW }

/** A planar pose: (x, y, z) and a heading about +z. */
export function planar(x: number, y: number, z: number, yaw: number): Transform {
  return createTransform([x, y, z], quatFromAxisAngle([0, 0, 0, 0], [0, 0, 1], yaw));
}

export function mountTransform(m: Mount): Transform {
  return createTransform(m.xyz, m.rotation);
}

export function compose(...chain: Transform[]): Transform {
  const out = createTransform();
  for (const t of chain) composeTransforms(out, out, t);
  return out;
}

export function inverse(t: Transform): Transform {
  return invertTransform(createTransform(), t);
}

export function poseMsg(t: Transform): PoseMsg {
  const [x, y, z] = t.translation, q = t.rotation;
  return { position: { x, y, z }, orientation: { x: q[0], y: q[1], z: q[2], w: q[3] } };
}

export function transformMsg(parent: string, child: string, t: Transform): TransformMsg {
  const p = poseMsg(t);
  return { parent, child, translation: p.position, rotation: p.orientation };
}
