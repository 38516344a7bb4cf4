// Occupancy grids, their update patches, and Foxglove grids / voxel grids.

import type { Grid, OccupancyGrid, OccupancyGridUpdate, VoxelGrid } from '../../../core/messages/index.js';
import { fromFoxgloveFields } from './packed.js';
import { bytes, frameOf, int8s, invalid, num, obj, pose, stampOf, vec2, vec3, type Obj } from './values.js';

function fromOccupancyGrid(m: Obj): OccupancyGrid {
  const info = obj(m.info);
  const width = num(info.width), height = num(info.height);
  const data = int8s(m.data);
  if (data.length < width * height) invalid(`occupancy data holds ${data.length} cells, fewer than ${width} × ${height}`);
  return {
    kind: 'occupancy-grid', stamp: stampOf(m), frameId: frameOf(m), origin: pose(info.origin),
    resolution: num(info.resolution), width, height, data,
  };
}

function fromGridUpdate(m: Obj): OccupancyGridUpdate {
  const width = num(m.width), height = num(m.height);
  const data = int8s(m.data);
  if (data.length < width * height) invalid(`update data holds ${data.length} cells, fewer than ${width} × ${height}`);
  return { kind: 'occupancy-grid-update', stamp: stampOf(m), frameId: frameOf(m), x: num(m.x), y: num(m.y), width, height, data };
}

function fromGrid(m: Obj): Grid {
  const data = bytes(m.data);
  const rowStride = num(m.row_stride), cellStride = num(m.cell_stride), columnCount = num(m.column_count);
  if (cellStride <= 0 || rowStride < columnCount * cellStride) invalid(`row_stride ${rowStride} cannot hold ${columnCount} cells of ${cellStride} bytes`);
  return {
    kind: 'grid', stamp: stampOf(m), frameId: frameOf(m), pose: pose(m.pose), columnCount,
    rowCount: Math.floor(data.byteLength / rowStride), cellSize: vec2(m.cell_size), rowStride, cellStride,
    fields: fromFoxgloveFields(m.fields, cellStride), data,
  };
}

function fromVoxelGrid(m: Obj): VoxelGrid {
  const data = bytes(m.data);
  const rowCount = num(m.row_count), columnCount = num(m.column_count);
  const sliceStride = num(m.slice_stride), rowStride = num(m.row_stride), cellStride = num(m.cell_stride);
  if (cellStride <= 0 || rowStride < columnCount * cellStride || sliceStride < rowCount * rowStride) {
    invalid('voxel grid strides do not nest (cell ≤ row / columns ≤ slice / rows)');
  }
  return {
    kind: 'voxel-grid', stamp: stampOf(m), frameId: frameOf(m), pose: pose(m.pose), rowCount, columnCount,
    sliceCount: Math.floor(data.byteLength / sliceStride), cellSize: vec3(m.cell_size), sliceStride, rowStride, cellStride,
    fields: fromFoxgloveFields(m.fields, cellStride), data,
  };
}

export const gridMappers = {
  'nav_msgs/OccupancyGrid': fromOccupancyGrid,
  'map_msgs/OccupancyGridUpdate': fromGridUpdate,
  'foxglove.Grid': fromGrid,
  'foxglove.VoxelGrid': fromVoxelGrid,
};
