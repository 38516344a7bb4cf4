import { describe, expect, test } from 'vitest';
import { cloudWords } from '../../src/layers/points/cloud-words';
import { depthWords } from '../../src/layers/points/depth-words';
import { DEFAULT_POINT_SETTINGS } from '../../src/layers/points/color-modes';
import { COLOR_KIND } from '../../src/layers/points/point-shader';
import { buildCloud } from '../support/point-clouds';

const xyzi = [
  { name: 'x', type: 'float32' as const, offset: 0 }, { name: 'y', type: 'float32' as const, offset: 4 },
  { name: 'z', type: 'float32' as const, offset: 8 }, { name: 'intensity', type: 'uint16' as const, offset: 12 },
];
const pts = [{ x: 1, y: 2, z: 3, intensity: 40 }, { x: -1, y: 0.5, z: 9, intensity: 7 }];
const byIntensity = { ...DEFAULT_POINT_SETTINGS, mode: 'field' as const, field: 'intensity' };

describe('cloudWords: what the point shader is given', () => {
  test('a little-endian float32 cloud is uploaded as its own bytes (a view, no copy)', () => {
    const cloud = buildCloud({ fields: xyzi, pointStride: 16, points: pts });
    const w = cloudWords(cloud, byIntensity);
    expect(w.path).toBe('fast');
    expect(w.source.buffer).toBe(cloud.data.buffer);
    expect(w.source.byteOffset).toBe(cloud.data.byteOffset);
    expect([w.strideWords, w.xWord, w.yWord, w.zWord, w.count]).toEqual([4, 0, 1, 2, 2]);
    expect(w.color).toEqual({ kind: COLOR_KIND.scalarU16, word: 3, byte: 0 });
  });

  test('a big-endian cloud is packed on the CPU as x, y, z, value: the same numbers', () => {
    const cloud = buildCloud({ fields: xyzi, pointStride: 16, points: pts, bigEndian: true });
    const w = cloudWords(cloud, byIntensity);
    expect(w.path).toBe('cpu');
    expect(w.reason).toMatch(/big-endian/);
    const f = new Float32Array(w.source.buffer, w.source.byteOffset, w.byteLength / 4);
    expect([...f]).toEqual([1, 2, 3, 40, -1, 0.5, 9, 7]);
    expect(w.color).toEqual({ kind: COLOR_KIND.scalarF32, word: 3, byte: 0 });
  });

  test('a depth image is one f32 word per pixel, back-projected by the shader with its pinhole', () => {
    const metres = new Float32Array([1, 2, 0, 4, 5, 6]);
    const w = depthWords({ frameId: 'cam', width: 3, height: 2, metres, sourceEncoding: '32FC1' }, { fx: 500, fy: 500, cx: 1, cy: 0.5 }, 2);
    expect(w.count).toBe(2); // stride 2 over 3×2: columns 0 and 2 of row 0
    expect(w.depth).toEqual({ fx: 500, fy: 500, cx: 1, cy: 0.5, width: 3, height: 2, stride: 2 });
    expect(w.source.buffer).toBe(metres.buffer);
    expect(w.strideWords).toBe(1);
  });
});
