import { describe, expect, test } from 'vitest';
import { depthRange, normalizeDepth, normalizedDepths } from '../../src/layers/depth/depth-colors';

describe('depth range', () => {
  test('auto: min/max of the finite values', () => {
    expect(depthRange([3, NaN, 1.5, Infinity, 7, -Infinity], { mode: 'auto' })).toEqual({ min: 1.5, max: 7 });
  });
  test('auto over packed x, y, z positions reads z (offset 2, stride 3)', () => {
    const positions = Float32Array.of(-9, 9, 2, 100, -100, 4, 0, 0, 3);
    expect(depthRange(positions, { mode: 'auto' }, 2, 3)).toEqual({ min: 2, max: 4 });
  });
  test('auto with nothing finite has no range', () => {
    expect(depthRange([NaN, Infinity], { mode: 'auto' })).toBeUndefined();
    expect(depthRange([], { mode: 'auto' })).toBeUndefined();
  });
  test('fixed: as stated, swapped when given the wrong way round, none if not finite', () => {
    expect(depthRange([100], { mode: 'fixed', min: 0.5, max: 8 })).toEqual({ min: 0.5, max: 8 });
    expect(depthRange([], { mode: 'fixed', min: 8, max: 0.5 })).toEqual({ min: 0.5, max: 8 });
    expect(depthRange([], { mode: 'fixed', min: 0, max: NaN })).toBeUndefined();
  });
});

describe('normalised depth', () => {
  const range = { min: 1, max: 5 };
  test('0 at min, 1 at max, linear between, clamped outside; NaN stays NaN', () => {
    expect([1, 2, 3, 5, 0, 9].map((z) => normalizeDepth(z, range))).toEqual([0, 0.25, 0.5, 1, 0, 1]);
    expect(normalizeDepth(NaN, range)).toBeNaN();
  });
  test('a range of one value maps everything to 0', () => {
    expect(normalizeDepth(4, { min: 4, max: 4 })).toBe(0);
    expect(normalizeDepth(NaN, { min: 4, max: 4 })).toBeNaN();
  });
  test('per point from packed positions', () => {
    const positions = Float32Array.of(0, 0, 1, 0, 0, 3, 0, 0, 5);
    expect(Array.from(normalizedDepths(positions, range, 2, 3))).toEqual([0, 0.5, 1]);
    expect(Array.from(normalizedDepths([2, 4], range))).toEqual([0.25, 0.75]);
  });
});
