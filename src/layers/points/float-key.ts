import tgpu from 'typegpu';
import * as d from 'typegpu/data';
import * as std from 'typegpu/std';

// Order-preserving float32 → uint32 keys, so a GPU reduction can find min/max bounds with
// atomicMin/atomicMax on u32 (WGSL has no float atomics). A positive float's bit pattern
// already sorts like an unsigned integer; setting the sign bit lifts all positives above all
// negatives. A negative float's bits sort backwards, so flipping every bit both reverses
// that order and clears the sign bit. The map is a bijection on the 2^32 bit patterns.
//
// Order, lowest first: -NaN < -Infinity < negatives < -0 < +0 < positives < +Infinity < +NaN.
// -0 and +0 get adjacent keys (0x7fffffff, 0x80000000). NaNs have keys too (beyond the
// infinities), so a min/max reduction must skip them first: `isFiniteBits` below does that
// from the bits, because WGSL compilers may assume NaN never occurs and fold `x != x` away.

const SIGN = 0x80000000;
const scratchF = new Float32Array(1);
const scratchU = new Uint32Array(scratchF.buffer);

/** The IEEE-754 single-precision bits of `value` (rounded to f32 first). */
export function floatBits(value: number): number {
  scratchF[0] = value;
  return scratchU[0];
}

/** The float32 with these bits, as a JS number. */
export function floatFromBits(bits: number): number {
  scratchU[0] = bits >>> 0;
  return scratchF[0];
}

/** Key of a float32 bit pattern: flip all bits of negatives, set the sign bit of positives. */
export function floatKeyFromBits(bits: number): number {
  const b = bits >>> 0;
  return (b & SIGN ? ~b : b | SIGN) >>> 0;
}

/** Inverse of floatKeyFromBits: exact for every bit pattern, NaN payloads included. */
export function bitsFromFloatKey(key: number): number {
  const k = key >>> 0;
  return (k & SIGN ? k & 0x7fffffff : ~k) >>> 0;
}

/** Order-preserving key of `value` rounded to float32. */
export function floatKey(value: number): number {
  return floatKeyFromBits(floatBits(value));
}

/** The float32 (as a JS number) whose key is `key`; floatFromKey(floatKey(x)) === fround(x). */
export function floatFromKey(key: number): number {
  return floatFromBits(bitsFromFloatKey(key));
}

/** Exponent not all ones: neither an infinity nor a NaN. */
export function isFiniteBits(bits: number): boolean {
  return ((bits >>> 0) & 0x7f800000) !== 0x7f800000;
}

/**
 * Min and max of the finite values. NaN and ±Infinity are skipped: a colormap range that
 * ends at infinity would paint every point one colour. Undefined when nothing is finite.
 */
export function cpuScalarBounds(values: ArrayLike<number>): { min: number; max: number } | undefined {
  let min = Infinity;
  let max = -Infinity;
  for (let i = 0; i < values.length; i++) {
    const v = values[i];
    if (!Number.isFinite(v)) continue;
    if (v < min) min = v;
    if (v > max) max = v;
  }
  return min <= max ? { min, max } : undefined;
}

// ---- The same on the GPU (TGSL). The fast path reads point words as u32, so the reduction
// works on bits directly; the f32 entry is for values already computed in a shader.

/** WGSL twin of floatKeyFromBits. */
export const floatKeyFromBitsGpu = tgpu.fn([d.u32], d.u32)((bits) => {
  'use gpu';
  if ((bits & d.u32(0x80000000)) !== d.u32(0)) {
    return ~bits;
  }
  return bits | d.u32(0x80000000);
});

/** WGSL twin of bitsFromFloatKey. */
export const bitsFromFloatKeyGpu = tgpu.fn([d.u32], d.u32)((key) => {
  'use gpu';
  if ((key & d.u32(0x80000000)) !== d.u32(0)) {
    return key & d.u32(0x7fffffff);
  }
  return ~key;
});

/** WGSL twin of isFiniteBits. */
export const isFiniteBitsGpu = tgpu.fn([d.u32], d.bool)((bits) => {
  'use gpu';
  return (bits & d.u32(0x7f800000)) !== d.u32(0x7f800000);
});

/**
 * Key of an f32 computed in a shader (bitcast, then the same map). WGSL's finite-math
 * assumption leaves infinities and NaNs here undefined; raw point words go through the bits.
 */
export const floatKeyGpu = tgpu.fn([d.f32], d.u32)((value) => {
  'use gpu';
  return floatKeyFromBitsGpu(std.bitcastF32toU32(value));
});
