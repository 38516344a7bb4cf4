// Depth images, whatever they came as, in one form: metres per pixel, NaN where nothing returned.

import { decode as decodePng } from 'fast-png';
import type { CompressedImage, RawImage } from '../../core/messages/index.js';
import { repairPng } from './png-repair.js';

/** Depth in metres, row-major, `width × height`; NaN marks a pixel with no return. */
export interface DepthImage {
  frameId: string;
  width: number;
  height: number;
  metres: Float32Array;
  /** The encoding the pixels came in: '16UC1' (millimetres) or '32FC1' (metres). */
  sourceEncoding: DepthEncoding;
}

export type DepthDecode =
  | { ok: true; image: DepthImage; /** A repair made on the way, for status text. */ note?: string }
  | { ok: false; reason: string };

const DEPTH_ENCODINGS = ['16UC1', '32FC1'] as const;
export type DepthEncoding = (typeof DEPTH_ENCODINGS)[number];

const asDepthEncoding = (encoding: string): DepthEncoding | undefined =>
  DEPTH_ENCODINGS.find((e) => e === encoding.trim().toUpperCase());

/**
 * Whether a message is a depth image (16UC1, 32FC1 or compressedDepth), read from its encoding
 * alone: depth and colour images share a schema, so a topic is told apart by its first sample.
 */
export function isDepthImage(msg: RawImage | CompressedImage): boolean {
  return msg.kind === 'raw-image' ? asDepthEncoding(msg.encoding) !== undefined : msg.depth !== undefined;
}

/** Decodes a raw or compressedDepth image to metres, or says why it cannot. */
export function decodeDepthImage(msg: RawImage | CompressedImage): DepthDecode {
  return msg.kind === 'raw-image' ? decodeRaw(msg) : decodeCompressed(msg);
}

/**
 * A raw 16UC1 (millimetres, 0 = no return) or 32FC1 (metres) image. 32FC1 pixels that are not
 * finite, or not in front of the camera (≤ 0: writers converted from 16UC1 keep 0 for "none"),
 * become NaN. Rows are `step` bytes apart; samples are in the image's byte order.
 */
function decodeRaw(msg: RawImage): DepthDecode {
  const encoding = asDepthEncoding(msg.encoding);
  if (!encoding) return { ok: false, reason: `encoding '${msg.encoding}' is not a depth encoding (16UC1 or 32FC1)` };
  const { width, height, step } = msg;
  if (!Number.isInteger(width) || !Number.isInteger(height) || width <= 0 || height <= 0) {
    return { ok: false, reason: `image size ${width}×${height} is empty or invalid` };
  }
  const bytesPerPixel = encoding === '16UC1' ? 2 : 4;
  if (step < width * bytesPerPixel) {
    return { ok: false, reason: `row step ${step} is shorter than ${width} ${encoding} pixels (${width * bytesPerPixel} bytes)` };
  }
  const needed = step * (height - 1) + width * bytesPerPixel;
  if (msg.data.byteLength < needed) {
    return { ok: false, reason: `${msg.data.byteLength} bytes of pixels, ${width}×${height} ${encoding} with step ${step} needs ${needed}` };
  }
  const view = new DataView(msg.data.buffer, msg.data.byteOffset, msg.data.byteLength);
  const little = !msg.isBigEndian;
  const metres = new Float32Array(width * height);
  for (let v = 0; v < height; v++) {
    const row = v * step;
    const out = v * width;
    if (encoding === '16UC1') {
      for (let u = 0; u < width; u++) metres[out + u] = millimetres(view.getUint16(row + 2 * u, little));
    } else {
      for (let u = 0; u < width; u++) metres[out + u] = validMetres(view.getFloat32(row + 4 * u, little));
    }
  }
  return { ok: true, image: { frameId: msg.frameId, width, height, metres, sourceEncoding: encoding } };
}

const millimetres = (mm: number): number => (mm === 0 ? NaN : mm * 0.001);
const validMetres = (m: number): number => (Number.isFinite(m) && m > 0 ? m : NaN);

/**
 * A compressed_depth_image_transport PNG: 16-bit grey, holding millimetres (16UC1) or, for
 * 32FC1, quantised inverse depth with depth = a / (value − b) and 0 for no return.
 */
function decodeCompressed(msg: CompressedImage): DepthDecode {
  const { depth } = msg;
  if (!depth) return { ok: false, reason: `format '${msg.formatText}' is not compressedDepth` };
  const encoding = asDepthEncoding(depth.encoding);
  if (!encoding) return { ok: false, reason: `compressedDepth of '${depth.encoding}' is not a depth encoding (16UC1 or 32FC1)` };
  if (depth.compression !== 'png') return { ok: false, reason: `compressedDepth ${depth.compression.toUpperCase()} is not supported yet (PNG only)` };
  const quantization = encoding === '32FC1' ? usableQuantization(depth.quantization) : undefined;
  if (typeof quantization === 'string') return { ok: false, reason: quantization };

  const repaired = repairPng(msg.data);
  if (!repaired.ok) return { ok: false, reason: `compressedDepth PNG: ${repaired.reason}` };
  if (quantization && repaired.rebuiltBytes > 12) {
    return { ok: false, reason: 'compressedDepth 32FC1: the PNG had no config header (its first bytes were read as one), so the inverse-depth quantisation (a, b) is unknown' };
  }
  let png;
  try {
    png = decodePng(repaired.png, { checkCrc: true });
  } catch (e) {
    return { ok: false, reason: `compressedDepth PNG does not decode: ${(e as Error).message}` };
  }
  if (png.depth !== 16 || png.channels !== 1 || png.palette) {
    return { ok: false, reason: `compressedDepth PNG is ${png.depth}-bit with ${png.channels} channel(s); depth needs 16-bit grey` };
  }
  const { width, height } = png;
  const stored = png.data;
  const metres = new Float32Array(width * height);
  if (quantization) {
    const [a, b] = quantization;
    for (let i = 0; i < metres.length; i++) metres[i] = stored[i] === 0 ? NaN : validMetres(a / (stored[i] - b));
  } else {
    for (let i = 0; i < metres.length; i++) metres[i] = millimetres(stored[i]);
  }
  const image: DepthImage = { frameId: msg.frameId, width, height, metres, sourceEncoding: encoding };
  return repaired.repair ? { ok: true, image, note: `compressedDepth PNG: ${repaired.repair}` } : { ok: true, image };
}

/** The [a, b] of a 32FC1 compressedDepth header, or why it cannot be used. */
function usableQuantization(q: [number, number] | undefined): [number, number] | string {
  if (!q) return 'compressedDepth 32FC1 without its config header: the inverse-depth quantisation (a, b) is unknown';
  const [a, b] = q;
  if (!Number.isFinite(a) || !Number.isFinite(b) || a === 0) {
    return `compressedDepth 32FC1 config header is corrupt: quantisation a=${a}, b=${b}`;
  }
  return q;
}
