// The topics of the recording, once for both encodings: which samples each topic carries, at
// which stamps. An encoding supplies only how a sample becomes one of its messages (Encoders).
// Messages are built lazily: the writer merges all streams by stamp and asks for each message
// only when it writes it, so serialized bytes never pile up.

import type { Content, GnssSample, OdomSample, Stamped } from './simulate.js';
import type { LidarSweep, PlanarScan } from './lidar.js';
import type { Occupancy } from './occupancy.js';
import type { Intrinsics } from './depth-camera.js';
import type { PoseMsg, TransformMsg } from './frames.js';
import type { MarkerItem } from './waypoints.js';

export interface Stream {
  topic: string;
  schemaName: string;
  stamps: bigint[];
  message(i: number): object;
}

/** A depth image with the camera that took it (16UC1 millimetres, row-major). */
export interface DepthFrame { mm: Uint16Array; k: Intrinsics }

/** One topic's schema name and message builder in one encoding. */
export interface Encoder<T> { schema: string; build: (value: T, ns: bigint) => object }

export interface Encoders {
  tfStatic: Encoder<TransformMsg[]>;
  description: Encoder<string>;
  map: Encoder<Occupancy>;
  tf: Encoder<TransformMsg[]>;
  odom: Encoder<OdomSample>;
  lidar: Encoder<LidarSweep>;
  scan: Encoder<PlanarScan>;
  depth: Encoder<DepthFrame>;
  cameraInfo: Encoder<Intrinsics>;
  gnss: Encoder<GnssSample>;
  path: Encoder<Stamped<PoseMsg>[]>;
  markers: Encoder<MarkerItem[]>;
}

function stream<T>(topic: string, e: Encoder<T>, samples: readonly Stamped<T>[]): Stream {
  return { topic, schemaName: e.schema, stamps: samples.map((s) => s.ns), message: (i) => e.build(samples[i].value, samples[i].ns) };
}

export function streamsOf(c: Content, e: Encoders): Stream[] {
  // Latched topics: one message at the start.
  const once = <T>(value: T): Stamped<T>[] => [{ ns: c.options.startNs, value }];
  return [
    stream('/tf_static', e.tfStatic, once(c.staticTransforms)),
    stream('/robot_description', e.description, once(c.urdf)),
    stream('/map', e.map, once(c.occupancy)),
    stream('/tf', e.tf, c.tf),
    stream('/odom', e.odom, c.odom),
    stream('/lidar/points', e.lidar, c.lidar),
    stream('/scan', e.scan, c.scan),
    stream('/camera/depth/image_raw', e.depth, c.depth.map((d) => ({ ns: d.ns, value: { mm: d.value, k: c.intrinsics } }))),
    stream('/camera/depth/camera_info', e.cameraInfo, c.depth.map((d) => ({ ns: d.ns, value: c.intrinsics }))),
    stream('/gnss', e.gnss, c.gnss),
    stream('/path', e.path, c.path),
    stream('/markers', e.markers, c.markers),
  ];
}

/** {sec, nsec}: the stamp shape the writer takes for every encoding. */
export function rosTime(ns: bigint): { sec: number; nsec: number } {
  return { sec: Number(ns / 1_000_000_000n), nsec: Number(ns % 1_000_000_000n) };
}

/** 6×6 row-major diagonal covariance. */
function diagonal6(values: readonly number[]): number[] {
  const out = new Array<number>(36).fill(0);
  values.forEach((v, i) => { out[i * 7] = v; });
  return out;
}

/** What the simulated estimates claim: odometry to ~1 cm / 0.5°, GNSS to 1 cm (it is exact). */
export const ODOM_POSE_COVARIANCE = diagonal6([1e-4, 1e-4, 1e-6, 1e-6, 1e-6, 7.6e-5]);
export const ODOM_TWIST_COVARIANCE = diagonal6([1e-4, 1e-4, 1e-6, 1e-6, 1e-6, 1e-4]);
export const GNSS_COVARIANCE = [1e-4, 0, 0, 0, 1e-4, 0, 0, 0, 1e-4];
/** position_covariance_type APPROXIMATED in both sensor_msgs/NavSatFix and foxglove.LocationFix. */
export const COVARIANCE_APPROXIMATED = 1;
