// PCD to the canonical cloud. `DATA binary` already is a packed little-endian record array,
// so the cloud's data is a view of the file's payload (no copy); `binary_compressed` (LZF of
// the fields one after another, column-major) and `ascii` are rebuilt into that same layout.
// An `rgb`/`rgba` field (PCL writes it as F or U, 4 bytes of 0x00RRGGBB) is declared uint32.

import type { NumericType, PackedField } from '../../core/messages/point-cloud.js';
import { lzfDecompress } from './lzf.js';
import { parsePcdHeader, type PcdField, type PcdHeader } from './pcd-header.js';
import { count, makeCloud, type DecodedFile } from './point-cloud-file.js';

const TYPES: Record<string, NumericType> = {
  F4: 'float32', F8: 'float64', I1: 'int8', I2: 'int16', I4: 'int32', U1: 'uint8', U2: 'uint16', U4: 'uint32',
};

interface Layout {
  /** Byte offset of each PCD field within the record (all of them, kept or not). */
  offsets: number[];
  stride: number;
  fields: PackedField[];
}

function layout(h: PcdHeader, warnings: string[]): Layout {
  const offsets: number[] = [];
  const fields: PackedField[] = [];
  let stride = 0;
  for (const f of h.fields) {
    offsets.push(stride);
    const packed = f.name === 'rgb' || f.name === 'rgba';
    const type = packed && f.size === 4 && f.count === 1 ? 'uint32' : TYPES[f.type + f.size];
    if (f.name === '_') {
      // PCL's padding: the bytes stay in the record, not in the field list.
    } else if (!type) {
      warnings.push(`field "${f.name}" (${f.type}${f.size * 8}) has no canonical type: left out of the fields, its bytes stay in each record`);
    } else {
      fields.push({ name: f.name, offset: stride, type, count: f.count });
    }
    stride += f.size * f.count;
  }
  return { offsets, stride, fields };
}

/** The PCD in `bytes` as a canonical cloud; throws an Error saying what is wrong. */
export function readPcd(bytes: Uint8Array, frameId: string): DecodedFile {
  const h = parsePcdHeader(bytes);
  const warnings: string[] = [];
  const l = layout(h, warnings);
  const need = h.points * l.stride;
  const payload = bytes.subarray(h.dataOffset);
  let data: Uint8Array;
  if (h.data === 'binary') {
    if (payload.length < need) {
      throw new Error(`PCD binary payload is truncated: ${count(payload.length)} bytes after the ${h.dataOffset}-byte header; ` +
        `${h.width}×${h.height} points of ${l.stride} bytes need ${count(need)}`);
    }
    if (payload.length > need) warnings.push(`${count(payload.length - need)} bytes after the ${count(need)}-byte payload were ignored`);
    data = payload.subarray(0, need);
  } else if (h.data === 'binary_compressed') {
    data = decompressColumns(payload, h, l, need);
  } else {
    data = parseAscii(payload, h, l, need);
  }
  const [tx, ty, tz, qw, qx, qy, qz] = h.viewpoint;
  return {
    cloud: makeCloud({
      fields: l.fields, pointStride: l.stride, width: h.width, height: h.height, data, frameId,
      pose: { position: { x: tx, y: ty, z: tz }, orientation: { x: qx, y: qy, z: qz, w: qw } },
    }),
    warnings,
  };
}

function decompressColumns(payload: Uint8Array, h: PcdHeader, l: Layout, need: number): Uint8Array {
  if (payload.length < 8) throw new Error(`PCD binary_compressed payload is truncated: ${payload.length} bytes, the sizes alone need 8`);
  const dv = new DataView(payload.buffer, payload.byteOffset, 8);
  const packedSize = dv.getUint32(0, true), rawSize = dv.getUint32(4, true);
  if (rawSize !== need) {
    throw new Error(`PCD binary_compressed states ${count(rawSize)} uncompressed bytes; ${count(h.points)} points of ${l.stride} bytes are ${count(need)}`);
  }
  if (payload.length < 8 + packedSize) {
    throw new Error(`PCD binary_compressed payload is truncated: ${count(payload.length - 8)} of ${count(packedSize)} compressed bytes`);
  }
  const columns = need === 0 ? new Uint8Array(0) : lzfDecompress(payload.subarray(8, 8 + packedSize), rawSize);
  const out = new Uint8Array(need);
  let src = 0;
  h.fields.forEach((f, k) => {
    const bytes = f.size * f.count, dst = l.offsets[k];
    for (let i = 0; i < h.points; i++, src += bytes) {
      const o = i * l.stride + dst;
      for (let b = 0; b < bytes; b++) out[o + b] = columns[src + b];
    }
  });
  return out;
}

type Writer = (dv: DataView, at: number, token: string) => void;

function asciiNumber(token: string): number {
  const t = token.toLowerCase();
  if (t === 'nan' || t === '-nan') return NaN;
  if (t === 'inf' || t === '+inf') return Infinity;
  if (t === '-inf') return -Infinity;
  return Number(token);
}

function int(token: string): number {
  const v = Number(token);
  if (!Number.isInteger(v)) throw new Error(`"${token}" is not an integer`);
  return v;
}

function writerFor(f: PcdField): Writer {
  if ((f.name === 'rgb' || f.name === 'rgba') && f.type === 'F' && f.size === 4) {
    // PCL writes a float rgb as its uint32 bits in decimal; older writers printed the float.
    return (dv, at, t) => (/^\d+$/.test(t) ? dv.setUint32(at, int(t), true) : dv.setFloat32(at, asciiNumber(t), true));
  }
  switch (f.type + f.size) {
    case 'F4': return (dv, at, t) => dv.setFloat32(at, asciiNumber(t), true);
    case 'F8': return (dv, at, t) => dv.setFloat64(at, asciiNumber(t), true);
    case 'I1': return (dv, at, t) => dv.setInt8(at, int(t));
    case 'U1': return (dv, at, t) => dv.setUint8(at, int(t));
    case 'I2': return (dv, at, t) => dv.setInt16(at, int(t), true);
    case 'U2': return (dv, at, t) => dv.setUint16(at, int(t), true);
    case 'I4': return (dv, at, t) => dv.setInt32(at, int(t), true);
    case 'U4': return (dv, at, t) => dv.setUint32(at, int(t), true);
    case 'I8': return (dv, at, t) => dv.setBigInt64(at, BigInt(t), true);
    default: return (dv, at, t) => dv.setBigUint64(at, BigInt(t), true);
  }
}

function parseAscii(payload: Uint8Array, h: PcdHeader, l: Layout, need: number): Uint8Array {
  const out = new Uint8Array(need);
  const dv = new DataView(out.buffer);
  const slots: { offset: number; write: Writer }[] = [];
  h.fields.forEach((f, k) => {
    const write = writerFor(f);
    for (let e = 0; e < f.count; e++) slots.push({ offset: l.offsets[k] + e * f.size, write });
  });
  const lines = new TextDecoder('latin1').decode(payload).split('\n');
  let point = 0;
  for (let n = 0; n < lines.length; n++) {
    const line = lines[n].trim();
    if (line === '') continue;
    if (point >= h.points) throw new Error(`PCD ascii data has more than the ${count(h.points)} points the header states (line ${n + 1} of the data)`);
    const tokens = line.split(/\s+/);
    if (tokens.length !== slots.length) {
      throw new Error(`PCD ascii line ${n + 1} of the data has ${tokens.length} values; the fields need ${slots.length}`);
    }
    const base = point * l.stride;
    try {
      for (let s = 0; s < slots.length; s++) slots[s].write(dv, base + slots[s].offset, tokens[s]);
    } catch (e) {
      throw new Error(`PCD ascii line ${n + 1} of the data: ${(e as Error).message}`);
    }
    point++;
  }
  if (point < h.points) throw new Error(`PCD ascii data is truncated: ${count(point)} of ${count(h.points)} points`);
  return out;
}
