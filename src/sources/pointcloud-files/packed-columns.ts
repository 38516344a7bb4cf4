// Columns of per-point values packed into one record array, the canonical cloud's layout:
// each field on a multiple of its own size, the stride a multiple of 4 (and of 8 with a
// float64 field), so x/y/z float32 at the front meet the point layer's fast path.

import { numericTypeSize, type NumericType, type PackedField } from '../../core/messages/point-cloud.js';

export interface Column {
  name: string;
  type: NumericType;
  /** Value of point i is values[start + i * step] (defaults: 0 and 1). */
  values: ArrayLike<number>;
  start?: number;
  step?: number;
}

type TypedCtor = new (buffer: ArrayBuffer) => { [i: number]: number };

const CTORS: Record<NumericType, TypedCtor> = {
  int8: Int8Array, uint8: Uint8Array, int16: Int16Array, uint16: Uint16Array,
  int32: Int32Array, uint32: Uint32Array, float32: Float32Array, float64: Float64Array,
};

export interface PackedColumns {
  fields: PackedField[];
  pointStride: number;
  data: Uint8Array;
}

/** Lays the columns out in the order given and writes `n` points (host byte order). */
export function packColumns(columns: readonly Column[], n: number): PackedColumns {
  const fields: PackedField[] = [];
  let offset = 0;
  let align = 4;
  for (const c of columns) {
    const size = numericTypeSize(c.type);
    offset = Math.ceil(offset / size) * size;
    fields.push({ name: c.name, offset, type: c.type, count: 1 });
    offset += size;
    align = Math.max(align, size);
  }
  const pointStride = Math.ceil(offset / align) * align;
  const buffer = new ArrayBuffer(pointStride * n);
  columns.forEach((c, k) => {
    const size = numericTypeSize(c.type);
    const view = new CTORS[c.type](buffer);
    const per = pointStride / size, base = fields[k].offset / size;
    const { values } = c, start = c.start ?? 0, step = c.step ?? 1;
    for (let i = 0; i < n; i++) view[base + i * per] = values[start + i * step];
  });
  return { fields, pointStride, data: new Uint8Array(buffer) };
}

/** 8-bit r, g, b (rgb or rgba interleaved, `channels` apart) as 0x00RRGGBB words. */
export function packRgb(rgb: ArrayLike<number>, n: number, channels: number): Uint32Array {
  const out = new Uint32Array(n);
  for (let i = 0; i < n; i++) {
    const j = i * channels;
    out[i] = ((rgb[j] & 0xff) << 16) | ((rgb[j + 1] & 0xff) << 8) | (rgb[j + 2] & 0xff);
  }
  return out;
}
