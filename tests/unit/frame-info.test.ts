import { describe, expect, test } from 'vitest';
import { Matrix4, Vector4 } from '@math.gl/core';
import { Ellipsoid } from '@math.gl/geospatial';
import { cameraFromLookAt } from '../../src/core/camera';
import { frameMatrixHelpers } from '../../src/engine/frame/frame-info';

// Reference: math.gl Matrix4 products in f64 (viewProj · M, viewProj · translate(c)), rounded to
// f32 only at the end. The camera sits ~6.4e6 m from the Earth's centre, where doing the same
// product in f32 would be off by metres; the helpers must match to f32 rounding.

const ELL = Ellipsoid.WGS84;
const site = [8.5417, 47.3769] as const; // lng, lat
const eye = ELL.cartographicToCartesian([site[0], site[1], 650]) as [number, number, number];
const target = ELL.cartographicToCartesian([site[0] + 0.004, site[1] + 0.003, 420]) as [number, number, number];
const camera = cameraFromLookAt({ eye, target }, 1280, 720);
const vp = new Matrix4(Array.from(camera.viewProj));

/** ECEF-from-local: ENU frame at a point near the target, rotated about up and scaled. */
function placement(dLng: number, dLat: number, h: number, yaw: number, s: number): Matrix4 {
  const origin = ELL.cartographicToCartesian([site[0] + 0.004 + dLng, site[1] + 0.003 + dLat, h]);
  return ELL.eastNorthUpToFixedFrame(origin).rotateZ(yaw).scale([s, s, s]);
}

const OFF = 5;
const SENTINEL = -12345;

/** Each of the 16 values is within 1.5 f32 ulps of the f64 reference (and never NaN). */
function expectF32Match(got: Float32Array, off: number, ref: ArrayLike<number>) {
  for (let i = 0; i < 16; i++) {
    const r = ref[i];
    const tol = 1.5 * 2 ** -23 * Math.max(Math.abs(r), 1e-30);
    expect(Math.abs(got[off + i] - r), `element ${i}: ${got[off + i]} vs ${r}`).toBeLessThanOrEqual(tol);
  }
  // Everything outside the written range is untouched.
  for (let i = 0; i < got.length; i++) if (i < off || i >= off + 16) expect(got[i]).toBe(SENTINEL);
}

const fresh = () => new Float32Array(16 + 2 * OFF + 3).fill(SENTINEL);

describe('frameMatrixHelpers', () => {
  const h = frameMatrixHelpers(camera);

  test('the camera really is at ECEF scale', () => {
    expect(Math.hypot(...camera.eye)).toBeGreaterThan(6.3e6);
  });

  test.each([
    [0, 0, 420, 0, 1],
    [0.0005, -0.0002, 430, 0.7, 2.5],
    [-0.001, 0.001, 415, -2.1, 0.01],
  ])('clipFromLocal = viewProj · M, written at an offset (%f, %f, %f)', (dLng, dLat, hgt, yaw, s) => {
    const M = placement(dLng, dLat, hgt, yaw, s);
    const ref = new Matrix4(vp).multiplyRight(M);
    const out = fresh();
    expect(h.clipFromLocal(Array.from(M), out, OFF)).toBe(out);
    expectF32Match(out, OFF, ref);
  });

  test.each([
    [0, 0, 420], [0.0005, -0.0002, 430], [-0.002, 0.0015, 390],
  ])('clipFromCentre = viewProj · translate(c), written at an offset (%f, %f, %f)', (dLng, dLat, hgt) => {
    const c = ELL.cartographicToCartesian([site[0] + 0.004 + dLng, site[1] + 0.003 + dLat, hgt]);
    const ref = new Matrix4(vp).translate(c);
    const out = fresh();
    expect(h.clipFromCentre(c, out, OFF)).toBe(out);
    expectF32Match(out, OFF, ref);
  });

  test('offset defaults to 0', () => {
    const out = new Float32Array(16);
    const M = placement(0, 0, 420, 0.3, 1);
    h.clipFromLocal(Array.from(M), out);
    expectF32Match(out, 0, new Matrix4(vp).multiplyRight(M));
    const c = ELL.cartographicToCartesian([site[0], site[1], 0]);
    h.clipFromCentre(c, out);
    expectF32Match(out, 0, new Matrix4(vp).translate(c));
  });

  test('a small local vertex through the f32 matrix lands where the f64 ECEF point does', () => {
    // The point of the helpers: f32 matrix · small f32 offset ≈ f64 viewProj · (centre + offset).
    const c = ELL.cartographicToCartesian([site[0] + 0.004, site[1] + 0.003, 425]);
    const local = [1.25, -0.5, 2];
    const m = h.clipFromCentre(c, new Float32Array(16));
    const got = new Vector4(local[0], local[1], local[2], 1).transform(Array.from(m));
    const want = new Vector4(c[0] + local[0], c[1] + local[1], c[2] + local[2], 1).transform(vp);
    const ndc = (v: Vector4) => [v[0] / v[3], v[1] / v[3], v[2] / v[3]];
    const [g, w] = [ndc(got), ndc(want)];
    expect(Math.abs(w[0])).toBeLessThan(1);
    expect(Math.abs(w[1])).toBeLessThan(1);
    // 1e-6 in NDC is well under a thousandth of a pixel at 1280 × 720.
    for (let i = 0; i < 2; i++) expect(Math.abs(g[i] - w[i])).toBeLessThan(1e-6);
    expect(Math.abs(g[2] - w[2]) / w[2]).toBeLessThan(1e-5);
  });

  test('the helpers follow the camera object as it changes', () => {
    const cam = cameraFromLookAt({ eye, target }, 1280, 720);
    const hh = frameMatrixHelpers(cam);
    const c = ELL.cartographicToCartesian([site[0], site[1], 420]);
    const before = Array.from(hh.clipFromCentre(c, new Float32Array(16)));
    const eye2 = ELL.cartographicToCartesian([site[0] - 0.001, site[1], 800]) as [number, number, number];
    cameraFromLookAt({ eye: eye2, target }, 1280, 720, 45, cam);
    const after = hh.clipFromCentre(c, new Float32Array(16));
    const ref = new Matrix4(Array.from(cam.viewProj)).translate(c);
    expectF32Match(after, 0, ref);
    expect(Array.from(after)).not.toEqual(before);
  });
});
