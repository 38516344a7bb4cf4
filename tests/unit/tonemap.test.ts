import { describe, expect, test } from 'vitest';
import * as d from 'typegpu/data';
import tgpu from 'typegpu';
import {
  applyTonemap, srgbEncode, tonemapAces, tonemapAgx, tonemapNeutral, tonemapNone, tonemapIndex,
} from '../../src/engine/present/tonemap';

const v = (x: number, y = x, z = x) => d.vec3f(x, y, z);
const arr = (c: { x: number; y: number; z: number }) => [c.x, c.y, c.z];

describe('sRGB encode (IEC 61966-2-1)', () => {
  test('reference points', () => {
    expect(srgbEncode(v(0.5)).x).toBeCloseTo(0.7353569830524495, 6);
    expect(srgbEncode(v(0.001)).x).toBeCloseTo(0.01292, 7); // linear toe
    expect(srgbEncode(v(0.0031308)).x).toBeCloseTo(0.04045, 5); // the knee, both pieces meet
    expect(srgbEncode(v(1)).x).toBeCloseTo(1, 6);
    expect(srgbEncode(v(2)).x).toBeCloseTo(1, 6);
    expect(srgbEncode(v(-1)).x).toBe(0);
  });
});

describe('Khronos PBR Neutral', () => {
  test('identity minus 0.04 below the compression start', () => {
    expect(arr(tonemapNeutral(v(0.3, 0.4, 0.5)))).toEqual([0.26, 0.36, 0.46].map((n) => expect.closeTo(n, 6)));
  });
  test('toe: offset x - 6.25 x² when the smallest channel is below 0.08', () => {
    const o = 0.05 - 6.25 * 0.05 * 0.05;
    expect(arr(tonemapNeutral(v(0.05, 0.5, 0.5)))).toEqual([0.05 - o, 0.5 - o, 0.5 - o].map((n) => expect.closeTo(n, 6)));
  });
  test('highlight compression of a grey keeps it grey and below 1', () => {
    const peak = 10 - 0.04;
    const newPeak = 1 - (0.24 * 0.24) / (peak + 0.24 - 0.76);
    const r = tonemapNeutral(v(10));
    expect(arr(r)).toEqual([newPeak, newPeak, newPeak].map((n) => expect.closeTo(n, 5)));
  });
});

describe('ACES (Hill fit)', () => {
  test('white 1.0 → the RRT/ODT fit value, hand-computed', () => {
    // Input and output matrices have unit row sums, so a grey stays grey through them.
    const expected = (1 * (1 + 0.0245786) - 0.000090537) / (1 * (0.983729 * 1 + 0.432951) + 0.238081);
    const r = tonemapAces(v(1));
    expect(r.x).toBeCloseTo(expected, 4);
    expect(r.y).toBeCloseTo(expected, 4);
    expect(r.z).toBeCloseTo(expected, 4);
  });
  test('zero maps to (near) zero and huge values clamp to 1', () => {
    expect(tonemapAces(v(0)).x).toBeLessThan(0.001);
    expect(tonemapAces(v(1e4)).x).toBeCloseTo(1, 2);
  });
});

describe('AgX', () => {
  test('mid grey 0.18 → the log-encoded, polynomial-shaped value', () => {
    const n = (Math.log2(0.18 * 1.000137) + 12.47393) / (4.026069 + 12.47393);
    const p = 15.5 * n ** 6 - 40.14 * n ** 5 + 31.96 * n ** 4 - 6.868 * n ** 3 + 0.4298 * n ** 2 + 0.1191 * n - 0.00232;
    const r = tonemapAgx(v(0.18));
    expect(r.x).toBeCloseTo(p ** 2.2, 3);
    expect(Math.abs(r.x - r.z)).toBeLessThan(2e-3);
  });
  test('monotonic on the grey axis and bounded', () => {
    let prev = -1;
    for (let e = -10; e <= 8; e += 0.5) {
      const y = tonemapAgx(v(2 ** e)).y;
      expect(y).toBeGreaterThanOrEqual(prev);
      expect(y).toBeLessThanOrEqual(1);
      prev = y;
    }
  });
});

describe('dispatch', () => {
  test('the index selects the operator', () => {
    const c = v(0.7, 1.4, 3);
    expect(arr(applyTonemap(c, tonemapIndex('none')))).toEqual(arr(tonemapNone(c)));
    expect(arr(applyTonemap(c, tonemapIndex('aces')))).toEqual(arr(tonemapAces(c)));
    expect(arr(applyTonemap(c, tonemapIndex('agx')))).toEqual(arr(tonemapAgx(c)));
    expect(arr(applyTonemap(c, tonemapIndex('neutral')))).toEqual(arr(tonemapNeutral(c)));
  });
  test('resolves to WGSL', () => {
    const wgsl = tgpu.resolve([applyTonemap]);
    expect(wgsl).toContain('fn applyTonemap');
    expect(wgsl).toContain('fn tonemapAgx');
  });
});
