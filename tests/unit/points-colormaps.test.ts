import { describe, expect, test } from 'vitest';
import {
  colormapNames, colormapTable, sampleColormap, sampleColormapSrgb, srgbToLinear, type ColormapName,
} from '../../src/layers/points/colormaps';

const hex = (h: string) => [0, 2, 4].map((i) => parseInt(h.slice(i, i + 2), 16) / 255);
const expectRgb = (got: number[], want: number[], tol: number) =>
  want.forEach((w, i) => expect(Math.abs(got[i] - w), `channel ${i}: ${got[i]} vs ${w}`).toBeLessThanOrEqual(tol));
// Independent sRGB encode, to compare linear output with published (sRGB) values.
const encode = (c: number) => (c <= 0.0031308 ? 12.92 * c : 1.055 * c ** (1 / 2.4) - 0.055);

describe('published reference values (sRGB), within one or two 8-bit steps', () => {
  test('viridis and plasma (matplotlib)', () => {
    expectRgb(sampleColormapSrgb('viridis', 0), hex('440154'), 0.02);
    expectRgb(sampleColormapSrgb('viridis', 0.5), hex('21918c'), 0.02);
    expectRgb(sampleColormapSrgb('viridis', 1), hex('fde725'), 0.02);
    expectRgb(sampleColormapSrgb('plasma', 0), hex('0d0887'), 0.02);
    expectRgb(sampleColormapSrgb('plasma', 0.5), hex('cc4778'), 0.02);
    expectRgb(sampleColormapSrgb('plasma', 1), hex('f0f921'), 0.02);
  });
  test('turbo at table entries, on and between the stored stops', () => {
    const table: [number, number[]][] = [
      [0, [0.18995, 0.07176, 0.23217]], [37, [0.2768, 0.47151, 0.94214]], [100, [0.24797, 0.96423, 0.54303]],
      [128, [0.64362, 0.98999, 0.23356]], [133, [0.69525, 0.9761, 0.21294]], [201, [0.95398, 0.38836, 0.08362]],
      [250, [0.54583, 0.03593, 0.00638]], [255, [0.4796, 0.01583, 0.01055]],
    ];
    for (const [i, want] of table) expectRgb(sampleColormapSrgb('turbo', i / 255), want, 0.01);
  });
  test('grayscale is an even sRGB ramp; rainbow runs magenta → blue → cyan → green → yellow → red', () => {
    expectRgb(sampleColormapSrgb('grayscale', 0.25), [0.25, 0.25, 0.25], 1e-12);
    const stops = [[1, 0, 1], [0, 0, 1], [0, 1, 1], [0, 1, 0], [1, 1, 0], [1, 0, 0]];
    stops.forEach((want, k) => expectRgb(sampleColormapSrgb('rainbow', k / 5), want, 1e-9));
  });
});

describe('linear light', () => {
  test('sampleColormap is the sRGB value decoded', () => {
    expect(srgbToLinear(0.5)).toBeCloseTo(0.21404114, 7);
    expect(srgbToLinear(0.04)).toBeCloseTo(0.04 / 12.92, 9);
    for (const name of colormapNames) {
      for (const t of [0, 0.3, 0.77, 1]) {
        expectRgb(sampleColormap(name, t).map(encode), sampleColormapSrgb(name, t), 1e-9);
      }
    }
    expect(sampleColormap('grayscale', 0.5)[0]).toBeCloseTo(0.21404114, 7);
  });
  test('outputs stay in [0, 1]; t is clamped and NaN reads as 0', () => {
    for (const name of colormapNames) {
      for (let i = 0; i <= 100; i++) for (const c of sampleColormap(name, i / 100)) expect(c).toBeGreaterThanOrEqual(0), expect(c).toBeLessThanOrEqual(1);
      expect(sampleColormap(name, -3)).toEqual(sampleColormap(name, 0));
      expect(sampleColormap(name, 7)).toEqual(sampleColormap(name, 1));
      expect(sampleColormap(name, NaN)).toEqual(sampleColormap(name, 0));
    }
  });
  test('viridis and plasma grow steadily brighter (relative luminance)', () => {
    for (const name of ['viridis', 'plasma'] as ColormapName[]) {
      let prev = -1;
      for (let i = 0; i <= 64; i++) {
        const [r, g, b] = sampleColormap(name, i / 64);
        const y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
        expect(y).toBeGreaterThan(prev);
        prev = y;
      }
    }
  });
});

test('colormapTable: n linear rgba samples at i / (n - 1)', () => {
  const t = colormapTable('viridis');
  expect(t.length).toBe(256 * 4);
  const s = sampleColormap('viridis', 100 / 255);
  expect(Array.from(t.subarray(400, 404))).toEqual([...s, 1].map((v) => Math.fround(v)));
  const small = colormapTable('turbo', 3);
  expect(small.length).toBe(12);
  expect(Array.from(small.subarray(4, 8))).toEqual([...sampleColormap('turbo', 0.5), 1].map((v) => Math.fround(v)));
  expect(Array.from(small.subarray(8, 12))).toEqual([...sampleColormap('turbo', 1), 1].map((v) => Math.fround(v)));
});
