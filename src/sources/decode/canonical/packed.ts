// Point clouds and packed fields. ROS and Foxglove number their field types differently:
// ROS PointField INT8=1, UINT8=2, INT16=3, ...; Foxglove NumericType UINT8=1, INT8=2, ...

import { identityPose, numericTypeSize } from '../../../core/messages/index.js';
import type { NumericType, PackedField, PointCloud } from '../../../core/messages/index.js';
import { bool, bytes, frameOf, invalid, list, num, obj, pose, stampOf, str, type Obj } from './values.js';

const ROS_TYPES: (NumericType | undefined)[] = [undefined, 'int8', 'uint8', 'int16', 'uint16', 'int32', 'uint32', 'float32', 'float64'];
const FOXGLOVE_TYPES: (NumericType | undefined)[] = [undefined, 'uint8', 'int8', 'uint16', 'int16', 'uint32', 'int32', 'float32', 'float64'];

function fieldsOf(v: unknown, table: (NumericType | undefined)[], typeKey: string, stride: number): PackedField[] {
  return list(v).map((f) => {
    const o = obj(f);
    const name = str(o.name);
    const type = table[num(o[typeKey])] ?? invalid(`field '${name}' has unknown numeric type ${num(o[typeKey])}`);
    const field: PackedField = { name, offset: num(o.offset), type, count: o.count === undefined ? 1 : num(o.count) };
    if (field.offset + numericTypeSize(type) * field.count > stride) {
      invalid(`field '${name}' (offset ${field.offset}) does not fit in the ${stride}-byte point`);
    }
    return field;
  });
}

export function fromRosFields(v: unknown, stride: number): PackedField[] {
  return fieldsOf(v, ROS_TYPES, 'datatype', stride);
}

export function fromFoxgloveFields(v: unknown, stride: number): PackedField[] {
  return fieldsOf(v, FOXGLOVE_TYPES, 'type', stride);
}

function fromPointCloud2(m: Obj): PointCloud {
  const data = bytes(m.data);
  const width = num(m.width), height = num(m.height), pointStride = num(m.point_step), rowStride = num(m.row_step);
  if (pointStride <= 0 && width * height > 0) invalid('point_step is 0');
  if (rowStride < width * pointStride) invalid(`row_step ${rowStride} is less than width × point_step (${width * pointStride})`);
  if (data.byteLength < rowStride * height) invalid(`data holds ${data.byteLength} bytes, fewer than row_step × height (${rowStride * height})`);
  return {
    kind: 'point-cloud', stamp: stampOf(m), frameId: frameOf(m), pose: identityPose(),
    fields: fromRosFields(m.fields, pointStride), pointStride, rowStride, width, height,
    isBigEndian: bool(m.is_bigendian), isDense: bool(m.is_dense), data,
  };
}

/** foxglove.PointCloud has no rows: one row of data.length / point_stride points. */
function fromFoxglovePointCloud(m: Obj): PointCloud {
  const data = bytes(m.data);
  const pointStride = num(m.point_stride);
  if (pointStride <= 0) invalid('point_stride is 0');
  const width = Math.floor(data.byteLength / pointStride);
  return {
    kind: 'point-cloud', stamp: stampOf(m), frameId: frameOf(m), pose: pose(m.pose),
    fields: fromFoxgloveFields(m.fields, pointStride), pointStride, rowStride: width * pointStride, width, height: 1,
    // Foxglove clouds make no promise that every point is valid.
    isBigEndian: false, isDense: false, data,
  };
}

export const pointCloudMappers = {
  'sensor_msgs/PointCloud2': fromPointCloud2,
  'foxglove.PointCloud': fromFoxglovePointCloud,
};
