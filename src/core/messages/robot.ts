import type { Time } from './time.js';

/** A URDF document as text (std_msgs/String on a robot_description topic). */
export interface RobotDescription {
  kind: 'robot-description';
  urdf: string;
}

export interface JointValue {
  name: string;
  /** Radians (revolute) or metres (prismatic); NaN when not reported. */
  position: number;
  velocity: number;
  effort: number;
}

/** sensor_msgs/JointState and foxglove.JointStates. */
export interface JointStates {
  kind: 'joint-states';
  stamp: Time;
  joints: JointValue[];
}
