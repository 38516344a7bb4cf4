import type { Pose } from './geometry.js';
import type { Time } from './time.js';

export type NumericType = 'int8' | 'uint8' | 'int16' | 'uint16' | 'int32' | 'uint32' | 'float32' | 'float64';

const SIZES: Record<NumericType, number> = {
  int8: 1, uint8: 1, int16: 2, uint16: 2, int32: 4, uint32: 4, float32: 4, float64: 8,
};

export function numericTypeSize(type: NumericType): number {
  return SIZES[type];
}

/** One named field of a packed point (or grid cell) record. */
export interface PackedField {
  name: string;
  /** Byte offset from the start of the point record. */
  offset: number;
  type: NumericType;
  /** Elements in the field (PointCloud2 `count`; 1 for Foxglove fields). */
  count: number;
}

/**
 * A packed point cloud. `data` is a view of the original message bytes where the decoder
 * allows it (no copy); points are `pointStride` bytes apart and rows `rowStride` apart.
 */
export interface PointCloud {
  kind: 'point-cloud';
  stamp: Time;
  frameId: string;
  /** Origin of the points in `frameId` (identity for sensor_msgs/PointCloud2). */
  pose: Pose;
  fields: PackedField[];
  pointStride: number;
  rowStride: number;
  width: number;
  height: number;
  isBigEndian: boolean;
  /** False when the cloud may hold invalid (NaN) points. */
  isDense: boolean;
  data: Uint8Array;
}

export function pointCount(cloud: PointCloud): number {
  return cloud.width * cloud.height;
}

export function findField(fields: readonly PackedField[], name: string): PackedField | undefined {
  return fields.find((f) => f.name === name);
}
