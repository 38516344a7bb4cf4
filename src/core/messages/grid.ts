import type { Pose, Vector2, Vector3 } from './geometry.js';
import type { PackedField } from './point-cloud.js';
import type { Time } from './time.js';

/**
 * nav_msgs/OccupancyGrid: `width` x `height` cells, row-major from the origin cell; values are
 * occupancy probability 0..100 and -1 for unknown.
 */
export interface OccupancyGrid {
  kind: 'occupancy-grid';
  stamp: Time;
  frameId: string;
  /** Pose of cell (0, 0)'s corner in `frameId`. */
  origin: Pose;
  /** Metres per cell. */
  resolution: number;
  width: number;
  height: number;
  data: Int8Array;
}

/** map_msgs/OccupancyGridUpdate: a rectangle of new cells for the grid on the same topic. */
export interface OccupancyGridUpdate {
  kind: 'occupancy-grid-update';
  stamp: Time;
  frameId: string;
  x: number;
  y: number;
  width: number;
  height: number;
  data: Int8Array;
}

/** foxglove.Grid: a 2D grid of packed cells with named fields. */
export interface Grid {
  kind: 'grid';
  stamp: Time;
  frameId: string;
  /** Pose of the grid's corner; cells extend along its +X (columns) and +Y (rows). */
  pose: Pose;
  columnCount: number;
  /** Derived: data.length / rowStride. */
  rowCount: number;
  cellSize: Vector2;
  rowStride: number;
  cellStride: number;
  fields: PackedField[];
  data: Uint8Array;
}

/** foxglove.VoxelGrid: a 3D grid, slices along +Z, rows along +Y, columns along +X. */
export interface VoxelGrid {
  kind: 'voxel-grid';
  stamp: Time;
  frameId: string;
  pose: Pose;
  rowCount: number;
  columnCount: number;
  /** Derived: data.length / sliceStride. */
  sliceCount: number;
  cellSize: Vector3;
  sliceStride: number;
  rowStride: number;
  cellStride: number;
  fields: PackedField[];
  data: Uint8Array;
}
