// The closed set of objects that reach layers. Every source (MCAP of any encoding, live
// WebSocket) ends in one of these; layers switch on `kind` and never see wire bytes.

import type { CameraCalibration, CompressedImage, RawImage } from './image.js';
import type { Grid, OccupancyGrid, OccupancyGridUpdate, VoxelGrid } from './grid.js';
import type { GnssFix, Odometry, Path } from './navigation.js';
import type { LaserScan } from './laser-scan.js';
import type { PointCloud } from './point-cloud.js';
import type { PoseStamped, PosesInFrame } from './pose.js';
import type { JointStates, RobotDescription } from './robot.js';
import type { SceneUpdate } from './scene.js';
import type { FrameTransforms } from './transform.js';

export type CanonicalMessage =
  | FrameTransforms
  | PointCloud
  | LaserScan
  | RawImage
  | CompressedImage
  | CameraCalibration
  | PoseStamped
  | PosesInFrame
  | SceneUpdate
  | OccupancyGrid
  | OccupancyGridUpdate
  | Grid
  | VoxelGrid
  | RobotDescription
  | JointStates
  | GnssFix
  | Odometry
  | Path;

export type CanonicalKind = CanonicalMessage['kind'];

/** Narrowing helper: `asKind(msg, 'point-cloud')` is the cloud or undefined. */
export function asKind<K extends CanonicalKind>(
  msg: CanonicalMessage | undefined,
  kind: K,
): Extract<CanonicalMessage, { kind: K }> | undefined {
  return msg?.kind === kind ? (msg as Extract<CanonicalMessage, { kind: K }>) : undefined;
}
