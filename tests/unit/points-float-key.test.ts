import { describe, expect, test } from 'vitest';
import tgpu from 'typegpu';
import * as d from 'typegpu/data';
import {
  bitsFromFloatKey, bitsFromFloatKeyGpu, cpuScalarBounds, floatBits, floatFromBits, floatFromKey, floatKey,
  floatKeyFromBits, floatKeyFromBitsGpu, floatKeyGpu, isFiniteBits, isFiniteBitsGpu,
} from '../../src/layers/points/float-key';

// Every class of float32, in increasing order (bit patterns written out where JS has no literal).
const MAX = floatFromBits(0x7f7fffff);
const MIN_NORMAL = floatFromBits(0x00800000);
const MIN_SUB = floatFromBits(0x00000001);
const MAX_SUB = floatFromBits(0x007fffff);
const ORDERED = [
  -Infinity, -MAX, -1e20, -2, -1, -0.5, -MIN_NORMAL, -MAX_SUB, -1e-40, -MIN_SUB, -0,
  0, MIN_SUB, 1e-40, MAX_SUB, MIN_NORMAL, 1e-30, 0.5, 1, 1 + 2 ** -23, 2, 1e20, MAX, Infinity,
].map(Math.fround);

/** Deterministic bit patterns (LCG), NaNs included. */
function randomBits(n: number): number[] {
  let s = 12345;
  return Array.from({ length: n }, () => (s = (Math.imul(s, 1664525) + 1013904223) >>> 0));
}
const isNanBits = (b: number) => (b & 0x7fffffff) > 0x7f800000;

describe('order-preserving keys', () => {
  test('strictly increasing across negatives, zeros, subnormals, normals and infinities', () => {
    const keys = ORDERED.map(floatKey);
    for (let i = 1; i < keys.length; i++) expect(keys[i], `${ORDERED[i - 1]} < ${ORDERED[i]}`).toBeGreaterThan(keys[i - 1]);
    expect(keys.every((k) => k >= 0 && k <= 0xffffffff && Number.isInteger(k))).toBe(true);
  });
  test('-0 and +0 are adjacent; the extremes are the lowest and highest non-NaN keys', () => {
    expect(floatKey(-0)).toBe(0x7fffffff);
    expect(floatKey(0)).toBe(0x80000000);
    expect(floatKey(-Infinity)).toBe(0x007fffff);
    expect(floatKey(Infinity)).toBe(0xff800000);
  });
  test('random pairs of non-NaN floats compare like their keys', () => {
    const vals = randomBits(4000).filter((b) => !isNanBits(b)).map(floatFromBits);
    for (let i = 1; i < vals.length; i++) {
      const a = vals[i - 1], b = vals[i];
      const ka = floatKey(a), kb = floatKey(b);
      if (a < b) expect(ka).toBeLessThan(kb);
      else if (a > b) expect(ka).toBeGreaterThan(kb);
      else expect(Math.abs(ka - kb)).toBeLessThanOrEqual(1); // equal, or -0 vs +0
    }
  });
  test('round trips exactly: every bit pattern, and floats including -0', () => {
    for (const b of [...randomBits(2000), 0, 0x80000000, 0x7fc00000, 0xffc00000, 0xffffffff]) {
      expect(bitsFromFloatKey(floatKeyFromBits(b))).toBe(b);
    }
    for (const v of ORDERED) expect(Object.is(floatFromKey(floatKey(v)), v)).toBe(true);
    expect(floatFromKey(floatKey(0.1))).toBe(Math.fround(0.1));
  });
  test('NaN: keys beyond the infinities (positive above, negative below), so reductions skip it', () => {
    expect(floatKey(NaN)).toBeGreaterThan(floatKey(Infinity));
    expect(floatKeyFromBits(0xffc00000)).toBeLessThan(floatKey(-Infinity));
    expect(isFiniteBits(floatBits(NaN))).toBe(false);
    expect(isFiniteBits(floatBits(-Infinity))).toBe(false);
    expect(isFiniteBits(floatBits(MAX))).toBe(true);
    expect(isFiniteBits(floatBits(MIN_SUB))).toBe(true);
  });
});

describe('CPU bounds', () => {
  test('min and max of the finite values', () => {
    expect(cpuScalarBounds([3, NaN, -2, 5, Infinity, -Infinity])).toEqual({ min: -2, max: 5 });
    expect(cpuScalarBounds(Float32Array.from([7]))).toEqual({ min: 7, max: 7 });
    expect(cpuScalarBounds([NaN, Infinity])).toBeUndefined();
    expect(cpuScalarBounds([])).toBeUndefined();
  });
});

describe('TGSL twins, run on the CPU', () => {
  const bits = [...randomBits(500), 0, 0x80000000, 0x7f800000, 0xff800000, 0x7fc00000, 0x00000001, 0xffffffff];
  test('agree with the TypeScript functions', () => {
    for (const b of bits) {
      expect(floatKeyFromBitsGpu(d.u32(b))).toBe(floatKeyFromBits(b));
      expect(bitsFromFloatKeyGpu(d.u32(b))).toBe(bitsFromFloatKey(b));
      expect(isFiniteBitsGpu(d.u32(b))).toBe(isFiniteBits(b));
    }
    // WGSL assumes f32 values are finite (TypeGPU enforces it on the CPU too), hence the
    // bits-based entry points for the raw point words.
    for (const v of ORDERED.filter(Number.isFinite)) expect(floatKeyGpu(v)).toBe(floatKey(v));
  });
  test('resolve to WGSL', () => {
    const wgsl = tgpu.resolve([floatKeyGpu, bitsFromFloatKeyGpu, isFiniteBitsGpu]);
    expect(wgsl).toContain('fn floatKeyFromBitsGpu(bits: u32) -> u32');
    expect(wgsl).toContain('bitcast<u32>(value)');
    expect(wgsl).toContain('fn isFiniteBitsGpu(bits: u32) -> bool');
  });
});
