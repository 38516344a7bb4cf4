import type { Pose } from './geometry.js';
import type { Time } from './time.js';

export interface PoseWithCovariance {
  pose: Pose;
  /** 6x6 row-major over (x, y, z, rotX, rotY, rotZ). */
  covariance: number[];
}

/** geometry_msgs/PoseStamped, PoseWithCovarianceStamped and foxglove.PoseInFrame. */
export interface PoseStamped {
  kind: 'pose';
  stamp: Time;
  frameId: string;
  pose: Pose;
  /** Present for the *WithCovariance* inputs. */
  covariance?: number[];
}

/** geometry_msgs/PoseArray and foxglove.PosesInFrame. */
export interface PosesInFrame {
  kind: 'poses';
  stamp: Time;
  frameId: string;
  poses: Pose[];
}
