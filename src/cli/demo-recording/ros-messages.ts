// The recording as ROS 2 messages (CDR, ros2msg schemas): one encoder per topic of streams.ts.

import { LIDAR_MAX_RANGE, POINT_STRIDE, SCAN_ANGLE_MIN, SCAN_INCREMENT, SCAN_MIN_RANGE, sweepBytes } from './lidar.js';
import { calibrationMatrices, depthBytes } from './depth-camera.js';
import { PERIOD_MS } from './simulate.js';
import type { TransformMsg } from './frames.js';
import type { MarkerItem } from './waypoints.js';
import {
  COVARIANCE_APPROXIMATED, GNSS_COVARIANCE, ODOM_POSE_COVARIANCE, ODOM_TWIST_COVARIANCE, rosTime, type Encoders,
} from './streams.js';

const header = (ns: bigint, frame: string) => ({ stamp: rosTime(ns), frame_id: frame });
const ROS_FLOAT32 = 7;
const CUBE = 1, TEXT_VIEW_FACING = 9, ADD = 0;
const NAV_SAT_STATUS_FIX = 0, NAV_SAT_SERVICE_GPS = 1;

function tfMessage(transforms: TransformMsg[], ns: bigint): object {
  return {
    transforms: transforms.map((t) => ({
      header: header(ns, t.parent), child_frame_id: t.child, transform: { translation: t.translation, rotation: t.rotation },
    })),
  };
}

function marker(ns: bigint, m: MarkerItem): object {
  return {
    header: header(ns, 'map'), ns: m.ns, id: m.id, type: m.kind === 'cube' ? CUBE : TEXT_VIEW_FACING, action: ADD,
    pose: m.pose, scale: m.scale, color: m.color, lifetime: rosTime(m.lifetimeNs), frame_locked: false, text: m.text,
  };
}

export const rosEncoders: Encoders = {
  tfStatic: { schema: 'tf2_msgs/msg/TFMessage', build: tfMessage },
  description: { schema: 'std_msgs/msg/String', build: (data) => ({ data }) },
  map: {
    schema: 'nav_msgs/msg/OccupancyGrid',
    build: (g, ns) => ({
      header: header(ns, 'map'),
      info: {
        map_load_time: rosTime(ns), resolution: g.resolution, width: g.width, height: g.height,
        origin: { position: { x: g.originX, y: g.originY, z: 0 }, orientation: { x: 0, y: 0, z: 0, w: 1 } },
      },
      data: g.data,
    }),
  },
  tf: { schema: 'tf2_msgs/msg/TFMessage', build: tfMessage },
  odom: {
    schema: 'nav_msgs/msg/Odometry',
    build: (o, ns) => ({
      header: header(ns, 'odom'), child_frame_id: 'base_link',
      pose: { pose: o.pose, covariance: ODOM_POSE_COVARIANCE },
      twist: { twist: { linear: o.linear, angular: o.angular }, covariance: ODOM_TWIST_COVARIANCE },
    }),
  },
  lidar: {
    schema: 'sensor_msgs/msg/PointCloud2',
    build: (s, ns) => ({
      header: header(ns, 'lidar_link'), height: 1, width: s.count,
      fields: ['x', 'y', 'z', 'intensity'].map((name, i) => ({ name, offset: 4 * i, datatype: ROS_FLOAT32, count: 1 })),
      is_bigendian: false, point_step: POINT_STRIDE, row_step: POINT_STRIDE * s.count, data: sweepBytes(s), is_dense: true,
    }),
  },
  scan: {
    schema: 'sensor_msgs/msg/LaserScan',
    build: (s, ns) => ({
      header: header(ns, 'lidar_link'), angle_min: SCAN_ANGLE_MIN, angle_max: SCAN_ANGLE_MIN + SCAN_INCREMENT * (s.ranges.length - 1),
      angle_increment: SCAN_INCREMENT, time_increment: 0, scan_time: PERIOD_MS.lidar / 1000,
      range_min: SCAN_MIN_RANGE, range_max: LIDAR_MAX_RANGE, ranges: s.ranges, intensities: s.intensities,
    }),
  },
  depth: {
    schema: 'sensor_msgs/msg/Image',
    build: ({ mm, k }, ns) => ({
      header: header(ns, 'camera_optical'), height: k.height, width: k.width, encoding: '16UC1', is_bigendian: 0, step: 2 * k.width, data: depthBytes(mm),
    }),
  },
  cameraInfo: {
    schema: 'sensor_msgs/msg/CameraInfo',
    build: (k, ns) => {
      const { D, K, R, P } = calibrationMatrices(k);
      return { header: header(ns, 'camera_optical'), height: k.height, width: k.width, distortion_model: 'plumb_bob', d: D, k: K, r: R, p: P };
    },
  },
  gnss: {
    schema: 'sensor_msgs/msg/NavSatFix',
    build: (g, ns) => ({
      header: header(ns, 'gnss_link'), status: { status: NAV_SAT_STATUS_FIX, service: NAV_SAT_SERVICE_GPS },
      latitude: g.latitude, longitude: g.longitude, altitude: g.altitude,
      position_covariance: GNSS_COVARIANCE, position_covariance_type: COVARIANCE_APPROXIMATED,
    }),
  },
  path: {
    schema: 'nav_msgs/msg/Path',
    build: (poses, ns) => ({ header: header(ns, 'map'), poses: poses.map((p) => ({ header: header(p.ns, 'map'), pose: p.value })) }),
  },
  markers: { schema: 'visualization_msgs/msg/MarkerArray', build: (items, ns) => ({ markers: items.map((m) => marker(ns, m)) }) },
};
