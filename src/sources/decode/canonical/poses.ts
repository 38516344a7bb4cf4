// Poses, pose arrays, paths and odometry.

import type { Odometry, Path, PoseStamped, PosesInFrame } from '../../../core/messages/index.js';
import { frameId, frameOf, list, numbers, obj, pose, stampOf, vec3, type Obj } from './values.js';

function fromPoseStamped(m: Obj): PoseStamped {
  return { kind: 'pose', stamp: stampOf(m), frameId: frameOf(m), pose: pose(m.pose) };
}

function fromPoseWithCovarianceStamped(m: Obj): PoseStamped {
  const p = obj(m.pose);
  return { kind: 'pose', stamp: stampOf(m), frameId: frameOf(m), pose: pose(p.pose), covariance: numbers(p.covariance) };
}

function fromPoses(m: Obj): PosesInFrame {
  return { kind: 'poses', stamp: stampOf(m), frameId: frameOf(m), poses: list(m.poses).map(pose) };
}

function fromPath(m: Obj): Path {
  return { kind: 'path', stamp: stampOf(m), frameId: frameOf(m), poses: list(m.poses).map((p) => fromPoseStamped(obj(p))) };
}

function fromRosOdometry(m: Obj): Odometry {
  const p = obj(m.pose), t = obj(m.twist), tw = obj(t.twist);
  return {
    kind: 'odometry', stamp: stampOf(m), frameId: frameOf(m), childFrameId: frameId(m.child_frame_id),
    pose: pose(p.pose), poseCovariance: numbers(p.covariance),
    linearVelocity: vec3(tw.linear), angularVelocity: vec3(tw.angular), velocityCovariance: numbers(t.covariance),
  };
}

function fromFoxgloveOdometry(m: Obj): Odometry {
  return {
    kind: 'odometry', stamp: stampOf(m), frameId: frameOf(m), childFrameId: frameId(m.body_frame_id),
    pose: pose(m.pose), poseCovariance: numbers(m.pose_covariance),
    linearVelocity: vec3(m.linear_velocity), angularVelocity: vec3(m.angular_velocity), velocityCovariance: numbers(m.velocity_covariance),
  };
}

export const poseMappers = {
  'geometry_msgs/PoseStamped': fromPoseStamped,
  'foxglove.PoseInFrame': fromPoseStamped,
  'geometry_msgs/PoseWithCovarianceStamped': fromPoseWithCovarianceStamped,
  'geometry_msgs/PoseArray': fromPoses,
  'foxglove.PosesInFrame': fromPoses,
  'nav_msgs/Path': fromPath,
  'nav_msgs/Odometry': fromRosOdometry,
  'foxglove.Odometry': fromFoxgloveOdometry,
};
