// A cloud as the point shader reads it: 32-bit words, a stride and the word offsets of x, y,
// z and the colour. The fast path is a view of the message's own bytes (no pass over the
// points); every other layout (big-endian, float64, odd strides, separate colour channels,
// laser scans) is decoded once on the CPU and packed as x, y, z, colour.

import type { LaserScan, PointCloud } from '../../core/messages/index.js';
import type { Mat4 } from '../../core/mat4.js';
import { decodeCloud, fastPathWords, frameFromPoints, type DecodedCloud } from './cloud-decode.js';
import { analyzeCloudLayout, type FastColor } from './cloud-layout.js';
import { colorFieldFor, type PointColorSettings } from './color-modes.js';
import { laserScanPoints } from './laser-scan-points.js';
import { COLOR_KIND } from './point-shader.js';

export interface CloudWords {
  /** The bytes to upload (a view of the message where possible). */
  source: Uint8Array;
  byteLength: number;
  strideWords: number;
  xWord: number;
  yWord: number;
  zWord: number;
  count: number;
  /** Colour as the shader reads it; absent: solid or axis colouring only. */
  color?: { kind: number; word: number; byte: number };
  path: 'fast' | 'cpu';
  /** Why the fast path was not taken. */
  reason?: string;
  /** frame_from_points: the cloud's own pose in its header frame. */
  frameFromPoints: Mat4;
  /** A depth image (one f32 of metres per pixel) the shader back-projects through a pinhole. */
  depth?: { fx: number; fy: number; cx: number; cy: number; width: number; height: number; stride: number };
}

const SCALAR_KIND: Record<string, number> = {
  float32: COLOR_KIND.scalarF32, uint8: COLOR_KIND.scalarU8, int8: COLOR_KIND.scalarI8, uint16: COLOR_KIND.scalarU16,
  int16: COLOR_KIND.scalarI16, uint32: COLOR_KIND.scalarU32, int32: COLOR_KIND.scalarI32,
};

function fastColor(c: FastColor | undefined): CloudWords['color'] | 'cpu' {
  if (!c) return undefined;
  if (c.kind === 'scalar') return { kind: SCALAR_KIND[c.type], word: c.word, byte: c.byteInWord };
  if (c.kind === 'rgb' || c.kind === 'rgba') return { kind: c.kind === 'rgb' ? COLOR_KIND.rgb : COLOR_KIND.rgba, word: c.word, byte: 0 };
  return 'cpu'; // separate channel fields: packed on the CPU
}

function packDecoded(d: DecodedCloud, frame: Mat4, reason: string): CloudWords {
  const words = new Uint32Array(d.count * 4);
  const f = new Float32Array(words.buffer);
  for (let i = 0; i < d.count; i++) {
    f[i * 4] = d.positions[i * 3];
    f[i * 4 + 1] = d.positions[i * 3 + 1];
    f[i * 4 + 2] = d.positions[i * 3 + 2];
    if (d.scalars) f[i * 4 + 3] = d.scalars[i];
    else if (d.colors) {
      const c = d.colors;
      words[i * 4 + 3] = ((c[i * 4 + 3] << 24) | (c[i * 4] << 16) | (c[i * 4 + 1] << 8) | c[i * 4 + 2]) >>> 0;
    }
  }
  const color = d.scalars ? { kind: COLOR_KIND.scalarF32, word: 3, byte: 0 } : d.colors ? { kind: COLOR_KIND.rgba, word: 3, byte: 0 } : undefined;
  return {
    source: new Uint8Array(words.buffer), byteLength: words.byteLength, strideWords: 4, xWord: 0, yWord: 1, zWord: 2,
    count: d.count, ...(color ? { color } : {}), path: 'cpu', reason, frameFromPoints: frame,
  };
}

/** Throws an Error naming the field/offset when the cloud contradicts itself. */
export function cloudWords(msg: PointCloud | LaserScan, settings: PointColorSettings): CloudWords {
  if (msg.kind === 'laser-scan') return packDecoded(laserScanPoints(msg), frameFromPoints(msg.pose), 'a laser scan');
  const colorField = colorFieldFor(settings);
  const frame = frameFromPoints(msg.pose);
  const layout = analyzeCloudLayout(msg, { colorField });
  if (layout.path === 'fast') {
    const color = fastColor(layout.color);
    // The shader culls points with non-finite xyz or a non-finite float colour scalar itself.
    if (color !== 'cpu') {
      const w = fastPathWords(msg, layout);
      return {
        source: new Uint8Array(w.buffer, w.byteOffset, w.byteLength), byteLength: w.byteLength,
        strideWords: layout.strideWords, xWord: layout.xWord, yWord: layout.yWord, zWord: layout.zWord,
        count: layout.count, ...(color ? { color } : {}), path: 'fast', frameFromPoints: frame,
      };
    }
  }
  return packDecoded(decodeCloud(msg, { colorField }), frame, layout.path === 'cpu' ? layout.reason : 'separate colour channel fields');
}
