// LAS/LAZ point records to f64 coordinates (scale and offset applied) plus intensity,
// classification and 8-bit rgb. loaders.gl's LAS loader (laz-perf) reads LAS and LAZ up to
// 1.3 with point formats 0–3; LAZ 1.4 goes to its laz-rs loader, whose WebAssembly is fetched
// next to the module at run time (so not in Node, where fetch cannot read file: URLs). Uncompressed LAS outside that range (1.4, formats 4–10) is read here:
// records are fixed-offset, so that is a strided read.

import { parse } from '@loaders.gl/core';
import { LAS_RECORD_LENGTH, type LasHeader } from './las-header.js';
import { packRgb } from './packed-columns.js';

export interface LasPoints {
  count: number;
  /** x, y, z interleaved, in the file's CRS units (scale and offset applied). */
  positions: Float64Array;
  intensity: Uint16Array;
  /** The class number (0–31 for formats 0–5, 0–255 for 6–10), flag bits removed. */
  classification: Uint8Array;
  /** 0x00RRGGBB; 16-bit channels reduced to 8 bits. */
  rgb?: Uint32Array;
}

/** Byte of the red channel in each point format that has colour. */
const RGB_OFFSET: Record<number, number> = { 2: 20, 3: 28, 5: 28, 7: 30, 8: 30, 10: 30 };

/** Whether loaders.gl's laz-perf loader reads this file (LAS/LAZ ≤ 1.3, formats 0–3). */
export function loadersGlReads(h: LasHeader): boolean {
  return h.versionMajor === 1 && h.versionMinor <= 3 && h.pointFormat <= 3;
}

/** Uncompressed records read directly; the caller has checked the records fit the file. */
export function readLasRecords(bytes: Uint8Array, h: LasHeader): LasPoints {
  const n = h.pointCount;
  const dv = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const positions = new Float64Array(n * 3);
  const intensity = new Uint16Array(n);
  const classification = new Uint8Array(n);
  const [sx, sy, sz] = h.scale, [ox, oy, oz] = h.offset;
  const classAt = h.pointFormat >= 6 ? 16 : 15, classMask = h.pointFormat >= 6 ? 0xff : 0x1f;
  const rgbAt = RGB_OFFSET[h.pointFormat];
  const wide = rgbAt !== undefined ? new Uint16Array(n * 3) : undefined;
  for (let i = 0, o = h.pointOffset; i < n; i++, o += h.recordLength) {
    positions[i * 3] = dv.getInt32(o, true) * sx + ox;
    positions[i * 3 + 1] = dv.getInt32(o + 4, true) * sy + oy;
    positions[i * 3 + 2] = dv.getInt32(o + 8, true) * sz + oz;
    intensity[i] = dv.getUint16(o + 12, true);
    classification[i] = dv.getUint8(o + classAt) & classMask;
    if (wide) for (let c = 0; c < 3; c++) wide[i * 3 + c] = dv.getUint16(o + rgbAt + 2 * c, true);
  }
  let rgb: Uint32Array | undefined;
  if (wide) {
    // As loaders.gl's colorDepth 'auto': 16-bit colour when any channel passes 255.
    const shift = wide.some((v) => v > 255) ? 8 : 0;
    rgb = packRgb(shift ? wide.map((v) => v >> shift) : wide, n, 3);
  }
  return { count: n, positions, intensity, classification, ...(rgb && { rgb }) };
}

interface LasMeshLike {
  attributes: Record<string, { value: ArrayLike<number> & { length: number } } | undefined>;
}

/** Through loaders.gl (LAS/LAZ); 1.4 LAZ through its laz-rs loader. */
export async function decodeWithLoadersGl(bytes: Uint8Array, h: LasHeader): Promise<LasPoints> {
  const las = await import('@loaders.gl/las');
  const loader = loadersGlReads(h) ? las.LASLoader : las.LAZRsLoader;
  const whole = bytes.byteOffset === 0 && bytes.byteLength === bytes.buffer.byteLength && bytes.buffer instanceof ArrayBuffer
    ? bytes.buffer
    : bytes.slice().buffer;
  let mesh: LasMeshLike;
  try {
    mesh = (await parse(whole, loader, { worker: false, las: { fp64: true, colorDepth: 'auto' } } as never)) as LasMeshLike;
  } catch (e) {
    const why = (e as Error).message || String(e);
    throw new Error(loader === las.LASLoader
      ? `loaders.gl could not decode the ${h.compressed ? 'LAZ' : 'LAS'} points (${why})`
      : `LAZ ${h.versionMajor}.${h.versionMinor} needs loaders.gl's laz-rs decoder (laz-perf stops at 1.3, formats 0–3), which failed: ${why}`);
  }
  const a = mesh.attributes;
  const positions = a.POSITION?.value;
  if (!(positions instanceof Float64Array)) throw new Error('loaders.gl returned no float64 positions');
  const n = positions.length / 3;
  if (n !== h.pointCount) throw new Error(`loaders.gl decoded ${n} points; the header states ${h.pointCount}`);
  const classification = Uint8Array.from(a.classification?.value ?? new Uint8Array(n), (c) => c & (h.pointFormat >= 6 ? 0xff : 0x1f));
  const color = RGB_OFFSET[h.pointFormat] !== undefined ? a.COLOR_0?.value : undefined;
  return {
    count: n,
    positions,
    intensity: Uint16Array.from(a.intensity?.value ?? new Uint16Array(n)),
    classification,
    ...(color && { rgb: packRgb(color, n, 4) }),
  };
}

/** Bytes the uncompressed records need, for the truncation check. */
export function lasRecordBytes(h: LasHeader): number {
  return h.pointOffset + h.pointCount * Math.max(h.recordLength, LAS_RECORD_LENGTH[h.pointFormat]);
}
