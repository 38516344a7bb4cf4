// One pass over a decoded cloud's x/y/z: its box, how many points are not finite (so whether
// the cloud is dense) and how many sit exactly at (0, 0, 0), which organised LiDAR scans use
// for "no return". Reads the bytes where they are, so a zero-copy cloud stays zero-copy.

import { findField, type NumericType, type PointCloud } from '../../core/messages/point-cloud.js';
import type { Vec3Tuple } from './point-cloud-file.js';

export interface CloudScan {
  bounds?: { min: Vec3Tuple; max: Vec3Tuple };
  nonFinite: number;
  atOrigin: number;
}

type Getter = (dv: DataView, at: number) => number;

function getter(type: NumericType, le: boolean): Getter {
  switch (type) {
    case 'float32': return (dv, at) => dv.getFloat32(at, le);
    case 'float64': return (dv, at) => dv.getFloat64(at, le);
    case 'int8': return (dv, at) => dv.getInt8(at);
    case 'uint8': return (dv, at) => dv.getUint8(at);
    case 'int16': return (dv, at) => dv.getInt16(at, le);
    case 'uint16': return (dv, at) => dv.getUint16(at, le);
    case 'int32': return (dv, at) => dv.getInt32(at, le);
    default: return (dv, at) => dv.getUint32(at, le);
  }
}

/** Scans x/y/z; a cloud without them scans as empty. */
export function scanCloud(cloud: PointCloud): CloudScan {
  const f = (['x', 'y', 'z'] as const).map((n) => findField(cloud.fields, n));
  if (f.some((x) => !x)) return { nonFinite: 0, atOrigin: 0 };
  const le = !cloud.isBigEndian;
  const get = f.map((x) => getter(x!.type, le));
  const off = f.map((x) => x!.offset);
  const dv = new DataView(cloud.data.buffer, cloud.data.byteOffset, cloud.data.byteLength);
  const min: Vec3Tuple = [Infinity, Infinity, Infinity], max: Vec3Tuple = [-Infinity, -Infinity, -Infinity];
  const p = [0, 0, 0];
  let nonFinite = 0, atOrigin = 0;
  for (let row = 0; row < cloud.height; row++) {
    for (let col = 0, at = row * cloud.rowStride; col < cloud.width; col++, at += cloud.pointStride) {
      p[0] = get[0](dv, at + off[0]); p[1] = get[1](dv, at + off[1]); p[2] = get[2](dv, at + off[2]);
      if (!Number.isFinite(p[0]) || !Number.isFinite(p[1]) || !Number.isFinite(p[2])) { nonFinite++; continue; }
      if (p[0] === 0 && p[1] === 0 && p[2] === 0) atOrigin++;
      for (let c = 0; c < 3; c++) {
        if (p[c] < min[c]) min[c] = p[c];
        if (p[c] > max[c]) max[c] = p[c];
      }
    }
  }
  return { ...(min[0] <= max[0] && { bounds: { min, max } }), nonFinite, atOrigin };
}
