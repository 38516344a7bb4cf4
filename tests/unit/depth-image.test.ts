import { describe, expect, test } from 'vitest';
import { encode } from 'fast-png';
import type { CompressedDepth, CompressedImage, RawImage } from '../../src/core/messages/index';
import { sensorMappers } from '../../src/sources/decode/canonical/sensors';
import { decodeDepthImage, isDepthImage, type DepthDecode } from '../../src/layers/depth/depth-image';

const PAD = 0xab; // row padding bytes: must never be read as pixels

/** A raw image of `rows`, each sample written by `put` in the given byte order, rows `step` apart. */
function raw(encoding: string, rows: number[][], step: number, bigEndian: boolean): RawImage {
  const size = encoding === '16UC1' ? 2 : 4;
  const data = new Uint8Array(step * rows.length).fill(PAD);
  const view = new DataView(data.buffer);
  rows.forEach((row, v) => row.forEach((x, u) => {
    if (size === 2) view.setUint16(v * step + 2 * u, x, !bigEndian);
    else view.setFloat32(v * step + 4 * u, x, !bigEndian);
  }));
  return { kind: 'raw-image', stamp: 0n, frameId: 'cam', width: rows[0].length, height: rows.length, encoding, step, isBigEndian: bigEndian, data };
}

function metres(r: DepthDecode): number[] {
  if (!r.ok) throw new Error(r.reason);
  return Array.from(r.image.metres);
}

const reason = (r: DepthDecode): string => (r.ok ? 'decoded' : r.reason);

describe('raw 16UC1 (millimetres, 0 = no return)', () => {
  const rows = [[0, 1000, 65535], [1500, 1, 2]];
  const expected = [NaN, 1, 65.535, 1.5, 0.001, 0.002].map(Math.fround); // metres as float32
  test.each([false, true])('rows padded to step 8, big-endian %s', (bigEndian) => {
    const r = decodeDepthImage(raw('16UC1', rows, 8, bigEndian));
    expect(metres(r)).toEqual(expected);
    expect(r.ok && [r.image.width, r.image.height, r.image.frameId, r.image.sourceEncoding]).toEqual([3, 2, 'cam', '16UC1']);
  });
  test('the last row may end without its padding', () => {
    const img = raw('16UC1', rows, 8, false);
    expect(metres(decodeDepthImage({ ...img, data: img.data.subarray(0, 14) }))).toEqual(expected);
  });
});

describe('raw 32FC1 (metres)', () => {
  test.each([false, true])('non-finite and ≤ 0 are no return; padded rows; big-endian %s', (bigEndian) => {
    const img = raw('32FC1', [[1.25, NaN, 0], [Infinity, 7.5, -2]], 16, bigEndian);
    expect(metres(decodeDepthImage(img))).toEqual([1.25, NaN, NaN, NaN, 7.5, NaN]);
  });
});

describe('raw refusals name the reason', () => {
  const ok = raw('16UC1', [[1, 2, 3]], 6, false);
  test.each([
    ['colour', { encoding: 'rgb8' }, /rgb8.*not a depth encoding/],
    ['short step', { step: 4 }, /step 4 is shorter than 3 16UC1 pixels/],
    ['short data', { data: ok.data.subarray(0, 5) }, /5 bytes of pixels.*needs 6/],
    ['empty', { width: 0 }, /0×1/],
  ] as const)('%s', (_, change, why) => {
    expect(reason(decodeDepthImage({ ...ok, ...change }))).toMatch(why);
  });
});

// ---- compressedDepth PNG ----

const W = 257; // two non-zero width bytes, so a lost width really has to be found
const H = 3;
const mm = Uint16Array.from({ length: W * H }, (_, i) => (i % 7 === 0 ? 0 : 500 + i));
const PNG16 = encode({ width: W, height: H, data: mm, depth: 16, channels: 1 });
const mmExpected = Array.from(mm, (x) => (x === 0 ? NaN : Math.fround(x / 1000)));

function compressed(data: Uint8Array, depth: CompressedDepth = { encoding: '16UC1', compression: 'png' }): CompressedImage {
  const formatText = `${depth.encoding}; compressedDepth ${depth.compression}`;
  return { kind: 'compressed-image', stamp: 0n, frameId: 'cam', format: depth.compression, formatText, depth, data };
}

describe('compressedDepth PNG', () => {
  test('16UC1: 16-bit grey millimetres', () => {
    const r = decodeDepthImage(compressed(PNG16));
    expect(metres(r)).toEqual(mmExpected);
    expect(r.ok && [r.image.width, r.image.height, r.note]).toEqual([W, H, undefined]);
  });

  test('32FC1: quantised inverse depth, depth = a / (value − b), 0 = no return', () => {
    // The transport's defaults: a = q (q + 1) = 100 · 101 = 10100, b = 1 − a / depth_max = 1 − 10100 / 10 = −1009.
    // 0.5 m → 10100 / 0.5 − 1009 = 19191; 2 m → 5050 − 1009 = 4041; 10 m → 1010 − 1009 = 1.
    const inv = Uint16Array.of(19191, 4041, 1, 0);
    const png = encode({ width: 2, height: 2, data: inv, depth: 16, channels: 1 });
    const r = decodeDepthImage(compressed(png, { encoding: '32FC1', compression: 'png', quantization: [10100, -1009] }));
    expect(metres(r)).toEqual([0.5, 2, 10, NaN]);
    expect(r.ok && r.image.sourceEncoding).toBe('32FC1');
  });

  test.each([
    ['signature stripped', 8, /restored the missing PNG signature$/],
    ['signature and IHDR length stripped (starts at "IHDR")', 12, /signature and IHDR length/],
  ])('%s: repaired, with a note', (_, cut, note) => {
    const r = decodeDepthImage(compressed(PNG16.subarray(cut)));
    expect(metres(r)).toEqual(mmExpected);
    expect(r.ok && r.note).toMatch(note);
  });

  test('a bare PNG without its signature, through the canonical decoder (which takes 12 bytes for a config header)', () => {
    const msg = sensorMappers['sensor_msgs/CompressedImage']({
      header: { stamp: { sec: 1, nsec: 0 }, frame_id: 'cam' }, format: '16UC1; compressedDepth', data: PNG16.subarray(8),
    }) as CompressedImage;
    expect(msg.data.length).toBe(PNG16.length - 20); // arrives cut 4 bytes into IHDR's data: the width is gone
    const r = decodeDepthImage(msg);
    expect(metres(r)).toEqual(mmExpected);
    expect(r.ok && r.note).toMatch(/first 20 bytes \(width confirmed by IHDR.s CRC\)/);
  });

  test('the same for 32FC1 is refused: the bytes read as its quantisation were PNG', () => {
    const msg = sensorMappers['sensor_msgs/CompressedImage']({
      header: { stamp: { sec: 1, nsec: 0 }, frame_id: 'cam' }, format: '32FC1; compressedDepth', data: PNG16.subarray(8),
    }) as CompressedImage;
    expect(msg.depth?.quantization).toBeDefined(); // garbage, from IHDR's first bytes
    expect(reason(decodeDepthImage(msg))).toMatch(/had no config header.*quantisation \(a, b\) is unknown/);
  });

  test('a config header in front of a PNG that starts at "IHDR", through the canonical decoder', () => {
    const header = new Uint8Array(12);
    const payload = new Uint8Array([...header, ...PNG16.subarray(12)]);
    const msg = sensorMappers['sensor_msgs/CompressedImage']({
      header: { stamp: { sec: 1, nsec: 0 }, frame_id: 'cam' }, format: '16UC1; compressedDepth png', data: payload,
    }) as CompressedImage;
    expect(metres(decodeDepthImage(msg))).toEqual(mmExpected);
  });

  test('truncated: refused, saying where it ends', () => {
    const r = decodeDepthImage(compressed(PNG16.subarray(0, PNG16.length - 30)));
    expect(reason(r)).toMatch(/^compressedDepth PNG: the PNG is truncated: chunk IDAT at byte 33 declares \d+ bytes, \d+ remain$/);
  });

  test('a flipped byte in the pixels: refused by the chunk CRC, not decoded wrong', () => {
    const bad = PNG16.slice();
    bad[50] ^= 0xff;
    expect(reason(decodeDepthImage(compressed(bad)))).toMatch(/does not decode: CRC mismatch for chunk IDAT/);
  });

  test.each([
    ['not a PNG at all', () => compressed(new Uint8Array(100).fill(7)), /no PNG signature or IHDR chunk/],
    ['8-bit grey', () => compressed(encode({ width: 2, height: 1, data: Uint8Array.of(1, 2), depth: 8, channels: 1 })), /8-bit with 1 channel/],
    ['RGB', () => compressed(encode({ width: 1, height: 1, data: Uint16Array.of(1, 2, 3), depth: 16, channels: 3 })), /3 channel/],
    ['32FC1 without its config header', () => compressed(PNG16, { encoding: '32FC1', compression: 'png' }), /quantisation \(a, b\) is unknown/],
    ['32FC1 with a corrupt config header', () => compressed(PNG16, { encoding: '32FC1', compression: 'png', quantization: [NaN, 3] }), /config header is corrupt/],
    ['RVL', () => compressed(new Uint8Array(8), { encoding: '16UC1', compression: 'rvl' }), /RVL is not supported yet/],
    ['a JPEG', () => ({ ...compressed(PNG16), depth: undefined, format: 'jpeg', formatText: 'jpeg' }), /'jpeg' is not compressedDepth/],
  ] as const)('refused: %s', (_, make, why) => {
    expect(reason(decodeDepthImage(make()))).toMatch(why);
  });
});

test('isDepthImage: by encoding, never by topic', () => {
  expect(isDepthImage(raw('16UC1', [[1]], 2, false))).toBe(true);
  expect(isDepthImage(raw('32FC1', [[1]], 4, false))).toBe(true);
  expect(isDepthImage({ ...raw('16UC1', [[1]], 2, false), encoding: 'mono8' })).toBe(false);
  expect(isDepthImage(compressed(PNG16))).toBe(true);
  expect(isDepthImage({ ...compressed(PNG16), depth: undefined })).toBe(false);
});
