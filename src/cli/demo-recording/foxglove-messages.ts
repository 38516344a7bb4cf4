// The recording as Foxglove protobuf messages (@foxglove/schemas): one encoder per topic of
// streams.ts, the same topics as the ROS file. The robot description has no Foxglove type; it
// travels as std_msgs/String translated to protobuf (std_msgs.String), which our decoder reads
// on a robot_description topic.

import { POINT_STRIDE, SCAN_ANGLE_MIN, SCAN_INCREMENT, sweepBytes } from './lidar.js';
import { calibrationMatrices, depthBytes } from './depth-camera.js';
import type { TransformMsg } from './frames.js';
import type { MarkerItem } from './waypoints.js';
import {
  COVARIANCE_APPROXIMATED, GNSS_COVARIANCE, ODOM_POSE_COVARIANCE, ODOM_TWIST_COVARIANCE, rosTime, type Encoders,
} from './streams.js';

const FOXGLOVE_INT8 = 2, FOXGLOVE_FLOAT32 = 7;
const IDENTITY = { position: { x: 0, y: 0, z: 0 }, orientation: { x: 0, y: 0, z: 0, w: 1 } };

function frameTransforms(transforms: TransformMsg[], ns: bigint): object {
  return {
    transforms: transforms.map((t) => ({
      timestamp: rosTime(ns), parent_frame_id: t.parent, child_frame_id: t.child, translation: t.translation, rotation: t.rotation,
    })),
  };
}

/** One entity per marker, with the id our decoder gives a ROS marker ('<ns>:<id>'). */
function entity(ns: bigint, m: MarkerItem): object {
  return {
    timestamp: rosTime(ns), frame_id: 'map', id: `${m.ns}:${m.id}`, lifetime: rosTime(m.lifetimeNs), frame_locked: false, metadata: [],
    cubes: m.kind === 'cube' ? [{ pose: m.pose, size: m.scale, color: m.color }] : [],
    texts: m.kind === 'text' ? [{ pose: m.pose, billboard: true, font_size: m.scale.z, scale_invariant: false, color: m.color, text: m.text }] : [],
  };
}

export const foxgloveEncoders: Encoders = {
  tfStatic: { schema: 'foxglove.FrameTransforms', build: frameTransforms },
  description: { schema: 'std_msgs/String', build: (data) => ({ data }) },
  map: {
    schema: 'foxglove.Grid',
    build: (g, ns) => ({
      timestamp: rosTime(ns), frame_id: 'map',
      pose: { position: { x: g.originX, y: g.originY, z: 0 }, orientation: { x: 0, y: 0, z: 0, w: 1 } },
      column_count: g.width, cell_size: { x: g.resolution, y: g.resolution }, row_stride: g.width, cell_stride: 1,
      fields: [{ name: 'occupancy', offset: 0, type: FOXGLOVE_INT8 }],
      data: new Uint8Array(g.data.buffer, g.data.byteOffset, g.data.byteLength),
    }),
  },
  tf: { schema: 'foxglove.FrameTransforms', build: frameTransforms },
  odom: {
    schema: 'foxglove.Odometry',
    build: (o, ns) => ({
      timestamp: rosTime(ns), frame_id: 'odom', body_frame_id: 'base_link', pose: o.pose,
      linear_velocity: o.linear, angular_velocity: o.angular, pose_covariance: ODOM_POSE_COVARIANCE, velocity_covariance: ODOM_TWIST_COVARIANCE,
    }),
  },
  lidar: {
    schema: 'foxglove.PointCloud',
    build: (s, ns) => ({
      timestamp: rosTime(ns), frame_id: 'lidar_link', pose: IDENTITY, point_stride: POINT_STRIDE,
      fields: ['x', 'y', 'z', 'intensity'].map((name, i) => ({ name, offset: 4 * i, type: FOXGLOVE_FLOAT32 })),
      data: sweepBytes(s),
    }),
  },
  scan: {
    schema: 'foxglove.LaserScan',
    build: (s, ns) => ({
      timestamp: rosTime(ns), frame_id: 'lidar_link', pose: IDENTITY,
      start_angle: SCAN_ANGLE_MIN, end_angle: SCAN_ANGLE_MIN + SCAN_INCREMENT * (s.ranges.length - 1),
      ranges: Array.from(s.ranges), intensities: Array.from(s.intensities),
    }),
  },
  depth: {
    schema: 'foxglove.RawImage',
    build: ({ mm, k }, ns) => ({
      timestamp: rosTime(ns), frame_id: 'camera_optical', width: k.width, height: k.height, encoding: '16UC1', step: 2 * k.width, data: depthBytes(mm),
    }),
  },
  cameraInfo: {
    schema: 'foxglove.CameraCalibration',
    build: (k, ns) => ({ timestamp: rosTime(ns), frame_id: 'camera_optical', width: k.width, height: k.height, distortion_model: 'plumb_bob', ...calibrationMatrices(k) }),
  },
  gnss: {
    schema: 'foxglove.LocationFix',
    build: (g, ns) => ({
      timestamp: rosTime(ns), frame_id: 'gnss_link', latitude: g.latitude, longitude: g.longitude, altitude: g.altitude,
      position_covariance: GNSS_COVARIANCE, position_covariance_type: COVARIANCE_APPROXIMATED,
    }),
  },
  path: { schema: 'foxglove.PosesInFrame', build: (poses, ns) => ({ timestamp: rosTime(ns), frame_id: 'map', poses: poses.map((p) => p.value) }) },
  markers: { schema: 'foxglove.SceneUpdate', build: (items, ns) => ({ deletions: [], entities: items.map((m) => entity(ns, m)) }) },
};
