import type { Vector3, Quaternion } from './geometry.js';
import type { Time } from './time.js';

/**
 * parent_from_child at `stamp`: maps points expressed in the child frame into the parent
 * frame (translation then rotation, the ROS/Foxglove convention).
 */
export interface FrameTransform {
  stamp: Time;
  parentFrameId: string;
  childFrameId: string;
  translation: Vector3;
  rotation: Quaternion;
}

/** One message worth of transforms (tf2_msgs/TFMessage, foxglove.FrameTransforms, ...). */
export interface FrameTransforms {
  kind: 'frame-transforms';
  /** True when read from a static topic (/tf_static): a transform that holds for all time. */
  isStatic: boolean;
  transforms: FrameTransform[];
}
