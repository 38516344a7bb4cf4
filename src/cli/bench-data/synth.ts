// Synthetic robot sensor data, cheap to make: a 32-beam spinning lidar in a street canyon
// (directions and base ranges computed once, per-scan noise and a passing "car" from a seeded
// PRNG), a JPEG-sized camera frame of incompressible bytes, and TF along a circular drive.
// Messages are plain objects in the ROS or Foxglove shape, as McapBuilder's serializers take.

import { prng } from './stats.js';

export const BEAMS = 32;
export const AZIMUTHS = 1024;
/** x, y, z, intensity float32 (16 bytes) + ring uint16. */
export const POINT_STEP = 18;
const NS = 1_000_000_000n;

export interface Stamp { sec: number; nsec: number }

export function stampOf(ns: bigint): Stamp {
  return { sec: Number(ns / NS), nsec: Number(ns % NS) };
}

export class LidarSynth {
  readonly points = BEAMS * AZIMUTHS;
  /** One scan's packed points; rewritten by every scan() call (serializers copy it). */
  readonly data = new Uint8Array(BEAMS * AZIMUTHS * POINT_STEP);
  private readonly view = new DataView(this.data.buffer);
  private readonly dir = new Float32Array(BEAMS * AZIMUTHS * 3);
  private readonly range = new Float32Array(BEAMS * AZIMUTHS);
  private readonly rand: () => number;

  constructor(seed = 1) {
    this.rand = prng(seed);
    for (let b = 0; b < BEAMS; b++) {
      // HDL-32E: -30.67° to +10.67° in 32 steps; walls 8 m either side, ground 1.8 m below.
      const el = ((-30.67 + (41.34 * b) / (BEAMS - 1)) * Math.PI) / 180;
      for (let a = 0; a < AZIMUTHS; a++) {
        const az = (2 * Math.PI * a) / AZIMUTHS;
        const i = b * AZIMUTHS + a;
        const dx = Math.cos(el) * Math.cos(az), dy = Math.cos(el) * Math.sin(az), dz = Math.sin(el);
        this.dir.set([dx, dy, dz], i * 3);
        const wall = Math.abs(dy) > 1e-6 ? 8 / Math.abs(dy) : Infinity;
        const ground = dz < 0 ? 1.8 / -dz : Infinity;
        this.range[i] = Math.min(wall, ground, 100);
        this.view.setUint16(i * POINT_STEP + 16, b, true);
      }
    }
  }

  /** Fills `data` with the next scan and returns it. */
  scan(): Uint8Array {
    const r = this.rand, v = this.view, dir = this.dir, range = this.range;
    const carFrom = Math.floor(r() * AZIMUTHS), carTo = carFrom + 40;
    for (let i = 0; i < this.points; i++) {
      const a = i % AZIMUTHS;
      const car = (a >= carFrom && a < carTo) || a < carTo - AZIMUTHS;
      const d = (car ? Math.min(range[i], 4) : range[i]) * (1 + 0.004 * (r() - 0.5));
      const o = i * POINT_STEP;
      v.setFloat32(o, d * dir[i * 3], true);
      v.setFloat32(o + 4, d * dir[i * 3 + 1], true);
      v.setFloat32(o + 8, d * dir[i * 3 + 2], true);
      v.setFloat32(o + 12, car ? 200 : 20 + 60 * r(), true);
    }
    return this.data;
  }
}

export function pointCloud2(stampNs: bigint, data: Uint8Array, frameId = 'lidar_top'): object {
  const width = AZIMUTHS * BEAMS;
  return {
    header: { stamp: stampOf(stampNs), frame_id: frameId }, height: 1, width,
    // ROS PointField datatypes: FLOAT32 = 7, UINT16 = 4.
    fields: [['x', 0, 7], ['y', 4, 7], ['z', 8, 7], ['intensity', 12, 7], ['ring', 16, 4]]
      .map(([name, offset, datatype]) => ({ name, offset, datatype, count: 1 })),
    is_bigendian: false, point_step: POINT_STEP, row_step: width * POINT_STEP, data, is_dense: true,
  };
}

export function foxglovePointCloud(stampNs: bigint, data: Uint8Array, frameId = 'lidar_top'): object {
  return {
    timestamp: stampOf(stampNs), frame_id: frameId,
    pose: { position: { x: 0, y: 0, z: 0 }, orientation: { x: 0, y: 0, z: 0, w: 1 } }, point_stride: POINT_STEP,
    // Foxglove NumericType: FLOAT32 = 7, UINT16 = 3.
    fields: [['x', 0, 7], ['y', 4, 7], ['z', 8, 7], ['intensity', 12, 7], ['ring', 16, 3]]
      .map(([name, offset, type]) => ({ name, offset, type })),
    data,
  };
}

/** A sensor_msgs/CompressedImage with `bytes` of incompressible "JPEG" (fresh random per frame). */
export function cameraFrame(rand: () => number, stampNs: bigint, bytes: number): object {
  const words = new Uint32Array(Math.ceil(bytes / 4));
  for (let i = 0; i < words.length; i++) words[i] = (rand() * 4294967296) >>> 0;
  const data = new Uint8Array(words.buffer, 0, bytes);
  data.set([0xff, 0xd8], 0);
  data.set([0xff, 0xd9], bytes - 2);
  return { header: { stamp: stampOf(stampNs), frame_id: 'camera_front' }, format: 'jpeg', data };
}

interface Tf { parent: string; child: string; t: [number, number, number]; yaw: number }

function tfMessage(stampNs: bigint, tfs: Tf[]): object {
  const stamp = stampOf(stampNs);
  return {
    transforms: tfs.map((f) => ({
      header: { stamp, frame_id: f.parent }, child_frame_id: f.child,
      transform: {
        translation: { x: f.t[0], y: f.t[1], z: f.t[2] },
        rotation: { x: 0, y: 0, z: Math.sin(f.yaw / 2), w: Math.cos(f.yaw / 2) },
      },
    })),
  };
}

/** map→odom (slow drift) and odom→base_link on a 50 m circle at 2 m/s, `tSec` into the drive. */
export function driveTf(stampNs: bigint, tSec: number): object {
  const w = 2 / 50, a = w * tSec;
  return tfMessage(stampNs, [
    { parent: 'map', child: 'odom', t: [0.001 * tSec, 0, 0], yaw: 0 },
    { parent: 'odom', child: 'base_link', t: [50 * Math.sin(a), 50 - 50 * Math.cos(a), 0], yaw: a },
  ]);
}

export function staticTf(stampNs: bigint): object {
  return tfMessage(stampNs, [
    { parent: 'base_link', child: 'lidar_top', t: [0, 0, 1.8], yaw: 0 },
    { parent: 'base_link', child: 'camera_front', t: [0.4, 0, 1.4], yaw: 0 },
  ]);
}
