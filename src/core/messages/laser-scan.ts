import type { Pose } from './geometry.js';
import type { Time } from './time.js';

/** A planar scan: ranges at evenly spaced angles from startAngle to endAngle (radians). */
export interface LaserScan {
  kind: 'laser-scan';
  stamp: Time;
  frameId: string;
  /** Origin of the scan in `frameId` (identity for sensor_msgs/LaserScan). */
  pose: Pose;
  startAngle: number;
  endAngle: number;
  /** Metres; values outside [rangeMin, rangeMax] are not returns. */
  ranges: Float32Array;
  intensities: Float32Array;
  rangeMin: number;
  rangeMax: number;
}

/** The angle of sample i (the spacing follows from the endpoints and the count). */
export function scanAngle(scan: LaserScan, i: number): number {
  const n = scan.ranges.length;
  return n <= 1 ? scan.startAngle : scan.startAngle + ((scan.endAngle - scan.startAngle) * i) / (n - 1);
}
