import { numericTypeSize, type NumericType, type PackedField, type PointCloud } from '../../src/core/messages/point-cloud';

// Hand-built PointCloud messages for the point-layer tests. Values are written with DataView
// setters in the requested byte order, so what a decoder reads back can be compared with the
// numbers the test wrote. Padding bytes are filled with 0xee so stray reads show up.

export interface FieldSpec { name: string; type: NumericType; offset: number; count?: number }

export interface CloudSpec {
  fields: FieldSpec[];
  pointStride: number;
  /** One record per point (row-major), field name → value (element 0; NaN allowed). */
  points: Record<string, number>[];
  width?: number;
  height?: number;
  rowStride?: number;
  bigEndian?: boolean;
  isDense?: boolean;
  /** Start the cloud this many bytes into its ArrayBuffer (unaligned views). */
  byteOffset?: number;
  /** Bytes to cut from the end of data (truncated messages). */
  truncate?: number;
}

function write(view: DataView, o: number, type: NumericType, v: number, little: boolean): void {
  switch (type) {
    case 'int8': view.setInt8(o, v); break;
    case 'uint8': view.setUint8(o, v); break;
    case 'int16': view.setInt16(o, v, little); break;
    case 'uint16': view.setUint16(o, v, little); break;
    case 'int32': view.setInt32(o, v, little); break;
    case 'uint32': view.setUint32(o, v, little); break;
    case 'float32': view.setFloat32(o, v, little); break;
    case 'float64': view.setFloat64(o, v, little); break;
  }
}

export function buildCloud(spec: CloudSpec): PointCloud {
  const width = spec.width ?? spec.points.length;
  const height = spec.height ?? 1;
  const rowStride = spec.rowStride ?? width * spec.pointStride;
  const size = height * rowStride;
  const pad = spec.byteOffset ?? 0;
  const bytes = new Uint8Array(pad + size).fill(0xee);
  const view = new DataView(bytes.buffer, pad, size);
  const little = !spec.bigEndian;
  spec.points.forEach((p, i) => {
    const o = Math.floor(i / width) * rowStride + (i % width) * spec.pointStride;
    for (const f of spec.fields) {
      const fits = f.offset + numericTypeSize(f.type) <= spec.pointStride; // bad-input fixtures declare fields past the stride
      if (f.name in p && fits) write(view, o + f.offset, f.type, p[f.name], little);
    }
  });
  const fields: PackedField[] = spec.fields.map((f) => ({ ...f, count: f.count ?? 1 }));
  return {
    kind: 'point-cloud',
    stamp: 0n,
    frameId: 'lidar',
    pose: { position: { x: 0, y: 0, z: 0 }, orientation: { x: 0, y: 0, z: 0, w: 1 } },
    fields,
    pointStride: spec.pointStride,
    rowStride,
    width,
    height,
    isBigEndian: !!spec.bigEndian,
    isDense: spec.isDense ?? true,
    data: bytes.subarray(pad, pad + size - (spec.truncate ?? 0)),
  };
}

/** x, y, z float32 at 0, 4, 8 plus the given fields. */
export const XYZ32: FieldSpec[] = [
  { name: 'x', type: 'float32', offset: 0 },
  { name: 'y', type: 'float32', offset: 4 },
  { name: 'z', type: 'float32', offset: 8 },
];
