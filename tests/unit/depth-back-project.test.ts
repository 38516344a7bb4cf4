import { describe, expect, test } from 'vitest';
import tgpu from 'typegpu';
import * as d from 'typegpu/data';
import {
  backProject, backProjectPixel, depthCloudParams, isFloatDepthReturn, pointSlots, slotPixel, type PinholeIntrinsics,
} from '../../src/layers/depth/back-project';

const K: PinholeIntrinsics = { fx: 500, fy: 500, cx: 320, cy: 240 };

/** A width × height depth image of NaN with some pixels set: [u, v, metres]. */
function sparse(width: number, height: number, pixels: [number, number, number][]): Float32Array {
  const depth = new Float32Array(width * height).fill(NaN);
  for (const [u, v, z] of pixels) depth[v * width + u] = z;
  return depth;
}

describe('pinhole back-projection (CPU reference)', () => {
  test('hand-computed: fx = fy = 500, cx = 320, cy = 240, pixel (420, 140) at 2 m → (0.4, −0.4, 2)', () => {
    // X = (420 − 320) · 2 / 500 = 0.4; Y = (140 − 240) · 2 / 500 = −0.4; Z = 2.
    const points = backProject(sparse(640, 480, [[420, 140, 2]]), 640, 480, K);
    expect(points.length).toBe(3);
    expect(points[0]).toBeCloseTo(0.4, 6);
    expect(points[1]).toBeCloseTo(-0.4, 6);
    expect(points[2]).toBe(2);
  });

  test('no +0.5: the principal point itself maps onto the optical axis; fx ≠ fy', () => {
    const k = { fx: 600, fy: 400, cx: 10, cy: 20 };
    // (10, 20) at 5 m → (0, 0, 5). (0, 0) at 3 m → X = (0 − 10) · 3 / 600 = −0.05, Y = (0 − 20) · 3 / 400 = −0.15.
    const points = backProject(sparse(32, 24, [[0, 0, 3], [10, 20, 5]]), 32, 24, k);
    expect(Array.from(points)).toEqual([-0.05, -0.15, 3, 0, 0, 5].map((n) => expect.closeTo(n, 6)));
  });

  test('NaN pixels make no point; rows are read in order', () => {
    const depth = Float32Array.of(1, NaN, 2, NaN, NaN, 4);
    const points = backProject(depth, 3, 2, { fx: 1, fy: 1, cx: 0, cy: 0 });
    // (0,0)@1 → (0,0,1); (2,0)@2 → (4,0,2); (2,1)@4 → (8,4,4).
    expect(Array.from(points)).toEqual([0, 0, 1, 4, 0, 2, 8, 4, 4]);
  });

  test('stride takes every s-th column of every s-th row from (0, 0)', () => {
    expect(pointSlots(5, 3, 2)).toEqual({ cols: 3, rows: 2, count: 6 });
    const depth = new Float32Array(15).fill(1);
    const points = backProject(depth, 5, 3, { fx: 1, fy: 1, cx: 0, cy: 0 }, 2);
    const pixels = [];
    for (let i = 0; i < points.length; i += 3) pixels.push([points[i], points[i + 1]]);
    expect(pixels).toEqual([[0, 0], [2, 0], [4, 0], [0, 2], [2, 2], [4, 2]]);
    expect(() => pointSlots(5, 3, 0)).toThrow(RangeError);
    expect(() => backProject(depth, 5, 3, K, 1.5)).toThrow(RangeError);
  });

  test('a depth buffer smaller than the image is refused', () => {
    expect(() => backProject(new Float32Array(5), 3, 2, K)).toThrow(/6/);
  });
});

describe('the shader formula (TGSL, run on the CPU)', () => {
  test('the hand-computed case', () => {
    const p = depthCloudParams(K, 640, 480);
    const r = backProjectPixel(p, d.vec2u(420, 140), 2);
    expect([r.x, r.y, r.z]).toEqual([0.4, -0.4, 2].map((n) => expect.closeTo(n, 6)));
  });

  test('depth scale: 16UC1 millimetres uploaded as they are', () => {
    const p = depthCloudParams(K, 640, 480, 0.001);
    expect(backProjectPixel(p, d.vec2u(420, 140), 2000).z).toBeCloseTo(2, 6);
  });

  test.each([1, 2, 3])('slot by slot equal to the CPU reference (stride %i)', (stride) => {
    const width = 7, height = 5;
    const k = { fx: 525.25, fy: 519.5, cx: 3.25, cy: 2.75 };
    const depth = Float32Array.from({ length: width * height }, (_, i) => 0.5 + 0.37 * i);
    const cpu = backProject(depth, width, height, k, stride);
    const p = depthCloudParams(k, width, height, 1, stride);
    const { count } = pointSlots(width, height, stride);
    expect(cpu.length).toBe(3 * count);
    for (let i = 0; i < count; i++) {
      const px = slotPixel(p, i);
      const g = backProjectPixel(p, px, depth[px.y * width + px.x]);
      expect([g.x, g.y, g.z]).toEqual([cpu[3 * i], cpu[3 * i + 1], cpu[3 * i + 2]]);
    }
  });

  test('no-return test on float bits: finite and in front of the camera', () => {
    const bits = (x: number) => new Uint32Array(Float32Array.of(x).buffer)[0];
    expect(isFloatDepthReturn(bits(1.5))).toBe(true);
    expect(isFloatDepthReturn(bits(1e-40))).toBe(true); // subnormal, still a depth
    for (const x of [0, -0, -1, NaN, Infinity, -Infinity]) expect(isFloatDepthReturn(bits(x))).toBe(false);
  });

  test('resolves to WGSL', () => {
    const wgsl = tgpu.resolve([backProjectPixel, slotPixel, isFloatDepthReturn]);
    expect(wgsl).toContain('struct DepthCloudParams');
    expect(wgsl).toContain('fn backProjectPixel');
    expect(wgsl).toContain('fn slotPixel');
  });
});
