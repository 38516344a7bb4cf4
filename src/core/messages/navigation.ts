import type { Pose, Vector3 } from './geometry.js';
import type { PoseStamped } from './pose.js';
import type { Time } from './time.js';

export type GnssStatus = 'no-fix' | 'fix' | 'sbas-fix' | 'gbas-fix' | 'unknown';
export type CovarianceType = 'unknown' | 'approximated' | 'diagonal-known' | 'known';

/** sensor_msgs/NavSatFix and foxglove.LocationFix: a WGS84 position. */
export interface GnssFix {
  kind: 'gnss-fix';
  stamp: Time;
  frameId: string;
  /** Degrees. */
  latitude: number;
  longitude: number;
  /** Metres above the WGS84 ellipsoid. */
  altitude: number;
  /** 3x3 row-major, m^2, in ENU at the fix. */
  positionCovariance: number[];
  covarianceType: CovarianceType;
  status: GnssStatus;
}

/** nav_msgs/Odometry and foxglove.Odometry. */
export interface Odometry {
  kind: 'odometry';
  stamp: Time;
  frameId: string;
  /** The body whose pose this is (ROS child_frame_id, Foxglove body_frame_id). */
  childFrameId: string;
  pose: Pose;
  /** 6x6 row-major; empty when not sent. */
  poseCovariance: number[];
  /** Velocities are in the child (body) frame. */
  linearVelocity: Vector3;
  angularVelocity: Vector3;
  velocityCovariance: number[];
}

/** nav_msgs/Path. */
export interface Path {
  kind: 'path';
  stamp: Time;
  frameId: string;
  poses: PoseStamped[];
}
