import type { Pose } from '../../core/messages/geometry.js';
import { pointCount, type NumericType, type PackedField, type PointCloud } from '../../core/messages/point-cloud.js';
import { createTransform, transformToMat4 } from '../../core/tf/transform.js';
import { create as mat4Create, type Mat4 } from '../../core/mat4.js';
import {
  checkCloud, colorSourceFields, pointByteOffset, resolveColorSource, xyzFields,
  type CloudColorOptions, type ColorSource, type FastCloudLayout,
} from './cloud-layout.js';

// The CPU decoder: any field type, either byte order, any stride and row padding. It is the
// fallback for layouts the GPU cannot read in place, and the reference the fast path is tested
// against (decodeFastWords does, on the CPU, what the vertex shader does with the raw words).
//
// Positions are in the cloud's own point coordinates, before `cloud.pose`: the fast path
// cannot move points either, so the layer folds frameFromPoints(pose) into the model matrix
// for both paths alike.
//
// Dropped points: non-finite x/y/z (after rounding to float32) always, whatever isDense says,
// since a NaN vertex is undefined behaviour on the GPU; and when the cloud is not dense, also
// points whose colour scalar is NaN/±Inf (such a point is marked invalid). Count > 1 fields
// contribute element 0.

export interface DecodedCloud {
  /** xyz per point, float32. */
  positions: Float32Array<ArrayBuffer>;
  /** The colour field's value per point (scalar colouring). */
  scalars?: Float32Array<ArrayBuffer>;
  /** rgba per point, 0..255, sRGB-encoded as the message carries them. */
  colors?: Uint8Array<ArrayBuffer>;
  count: number;
}

type Reader = (byteOffset: number) => number;

function reader(view: DataView, type: NumericType, little: boolean): Reader {
  switch (type) {
    case 'int8': return (o) => view.getInt8(o);
    case 'uint8': return (o) => view.getUint8(o);
    case 'int16': return (o) => view.getInt16(o, little);
    case 'uint16': return (o) => view.getUint16(o, little);
    case 'int32': return (o) => view.getInt32(o, little);
    case 'uint32': return (o) => view.getUint32(o, little);
    case 'float32': return (o) => view.getFloat32(o, little);
    case 'float64': return (o) => view.getFloat64(o, little);
  }
}

/** A colour channel as a byte: integers are 0..255, floats 0..1 (Foxglove's convention). */
function channelReader(view: DataView, f: PackedField, little: boolean): Reader {
  const read = reader(view, f.type, little);
  const scale = f.type === 'float32' || f.type === 'float64' ? 255 : 1;
  return (o) => {
    const v = Math.round(read(o + f.offset) * scale);
    return v > 255 ? 255 : v >= 0 ? v : 0; // NaN → 0
  };
}

/** Writes rgba of the point at byte `o` into out[j..j+3]. */
type ColorWriter = (o: number, out: Uint8Array, j: number) => void;

function colorWriter(view: DataView, src: ColorSource | undefined, little: boolean): ColorWriter | undefined {
  if (!src || src.kind === 'scalar') return undefined;
  if (src.kind === 'channels') {
    const [r, g, b] = [src.r, src.g, src.b].map((f) => channelReader(view, f, little));
    const a = src.a && channelReader(view, src.a, little);
    return (o, out, j) => { out[j] = r(o); out[j + 1] = g(o); out[j + 2] = b(o); out[j + 3] = a ? a(o) : 255; };
  }
  // A packed float32 or uint32 field: its bits, in the cloud's byte order, are 0xAARRGGBB.
  const off = src.field.offset;
  const alpha = src.kind === 'rgba';
  return (o, out, j) => {
    const u = view.getUint32(o + off, little);
    out[j] = (u >>> 16) & 255; out[j + 1] = (u >>> 8) & 255; out[j + 2] = u & 255;
    out[j + 3] = alpha ? u >>> 24 : 255;
  };
}

/** Decodes any cloud on the CPU. Throws an Error naming the field or size on bad input. */
export function decodeCloud(cloud: PointCloud, opts: CloudColorOptions = {}): DecodedCloud {
  const [fx, fy, fz] = xyzFields(cloud);
  const src = resolveColorSource(cloud, opts.colorField);
  checkCloud(cloud, [fx, fy, fz, ...colorSourceFields(src)]);
  const n = pointCount(cloud);
  const little = !cloud.isBigEndian;
  const view = new DataView(cloud.data.buffer, cloud.data.byteOffset, cloud.data.byteLength);
  const rx = reader(view, fx.type, little), ry = reader(view, fy.type, little), rz = reader(view, fz.type, little);
  const scalarField = src?.kind === 'scalar' ? src.field : undefined;
  const rs = scalarField && reader(view, scalarField.type, little);
  const writeColor = colorWriter(view, src, little);
  const dropScalar = !cloud.isDense;

  const positions = new Float32Array(n * 3);
  const scalars = rs ? new Float32Array(n) : undefined;
  const colors = writeColor ? new Uint8Array(n * 4) : undefined;
  let k = 0;
  for (let row = 0; row < cloud.height; row++) {
    for (let col = 0; col < cloud.width; col++) {
      const o = pointByteOffset(cloud, col, row);
      const x = Math.fround(rx(o + fx.offset)), y = Math.fround(ry(o + fy.offset)), z = Math.fround(rz(o + fz.offset));
      if (!Number.isFinite(x) || !Number.isFinite(y) || !Number.isFinite(z)) continue;
      if (rs) {
        const s = Math.fround(rs(o + scalarField!.offset));
        if (dropScalar && !Number.isFinite(s)) continue;
        scalars![k] = s;
      }
      if (writeColor) writeColor(o, colors!, k * 4);
      positions[k * 3] = x; positions[k * 3 + 1] = y; positions[k * 3 + 2] = z;
      k++;
    }
  }
  return trim({ positions, scalars, colors, count: n }, k);
}

/** Cuts the arrays to the points kept (a copy only when something was dropped). */
function trim(c: DecodedCloud, kept: number): DecodedCloud {
  if (kept === c.count) return dropUndefined(c);
  return dropUndefined({
    positions: c.positions.slice(0, kept * 3),
    scalars: c.scalars?.slice(0, kept),
    colors: c.colors?.slice(0, kept * 4),
    count: kept,
  });
}

function dropUndefined(c: DecodedCloud): DecodedCloud {
  const out: DecodedCloud = { positions: c.positions, count: c.count };
  if (c.scalars) out.scalars = c.scalars;
  if (c.colors) out.colors = c.colors;
  return out;
}

/**
 * The words the fast path uploads: a view of the message bytes when they start on a 4-byte
 * boundary, else a copy. (Uint32Array reads host order; WebGPU hosts are little-endian, and
 * WGSL reads buffer words little-endian, so the view holds what the shader sees.)
 */
export function fastPathWords(cloud: PointCloud, layout: FastCloudLayout): Uint32Array {
  const words = layout.count * layout.strideWords;
  const d = cloud.data;
  if (d.byteOffset % 4 === 0) return new Uint32Array(d.buffer, d.byteOffset, words);
  const out = new Uint32Array(words);
  new Uint8Array(out.buffer).set(d.subarray(0, words * 4));
  return out;
}

/** The shader's extraction of a scalar from its word: shift, mask, sign-extend or bitcast. */
function wordScalar(u: number, f: number, type: string, byteInWord: number): number {
  const s = u >>> (byteInWord * 8);
  switch (type) {
    case 'float32': return f;
    case 'uint32': return u >>> 0;
    case 'int32': return u | 0;
    case 'uint16': return s & 0xffff;
    case 'int16': return (s << 16) >> 16;
    case 'uint8': return s & 0xff;
    default: return (s << 24) >> 24; // int8
  }
}

/**
 * CPU model of the fast-path vertex shader over the uploaded words: bitcast x/y/z, pull the
 * colour out of its word, and drop what the shader culls. Same output as decodeCloud.
 */
export function decodeFastWords(words: Uint32Array, layout: FastCloudLayout): DecodedCloud {
  const floats = new Float32Array(words.buffer, words.byteOffset, words.length);
  const { count, strideWords, xWord, yWord, zWord, color } = layout;
  const positions = new Float32Array(count * 3);
  const scalars = color?.kind === 'scalar' ? new Float32Array(count) : undefined;
  const colors = color && color.kind !== 'scalar' ? new Uint8Array(count * 4) : undefined;
  let k = 0;
  for (let i = 0; i < count; i++) {
    const base = i * strideWords;
    const x = floats[base + xWord], y = floats[base + yWord], z = floats[base + zWord];
    if (!Number.isFinite(x) || !Number.isFinite(y) || !Number.isFinite(z)) continue;
    if (color) {
      const u = words[base + color.word];
      if (color.kind === 'scalar') {
        const s = Math.fround(wordScalar(u, floats[base + color.word], color.type, color.byteInWord));
        if (layout.dropNonFiniteScalar && !Number.isFinite(s)) continue;
        scalars![k] = s;
      } else {
        const j = k * 4;
        const byte = (b: number) => (u >>> (b * 8)) & 255;
        const rgba = color.kind === 'channels'
          ? [byte(color.r), byte(color.g), byte(color.b), color.a === undefined ? 255 : byte(color.a)]
          : [byte(2), byte(1), byte(0), color.kind === 'rgba' ? byte(3) : 255];
        colors!.set(rgba, j);
      }
    }
    positions[k * 3] = x; positions[k * 3 + 1] = y; positions[k * 3 + 2] = z;
    k++;
  }
  return trim({ positions, scalars, colors, count }, k);
}

/** frame_from_points for a cloud's `pose` (column-major, core/mat4 layout). */
export function frameFromPoints(pose: Pose, out: Mat4 = mat4Create()): Mat4 {
  const p = pose.position, q = pose.orientation;
  return transformToMat4(out, createTransform([p.x, p.y, p.z], [q.x, q.y, q.z, q.w]));
}
