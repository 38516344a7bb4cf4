import { describe, expect, test } from 'vitest';
import { Matrix4 } from '@math.gl/core';
import * as m4 from '../../src/core/mat4';
import { geodeticToEcef, geodeticUp } from '../../src/core/wgs84';
import { perspectiveReversedZ } from '../../src/core/projection';

// Deterministic pseudo-random numbers (no dependency on Math.random).
function rng(seed: number) {
  let s = seed >>> 0;
  return () => ((s = (s * 1664525 + 1013904223) >>> 0) / 2 ** 32) * 2 - 1;
}

function randomMatrix(r: () => number): Float64Array {
  const m = new Float64Array(16);
  for (let i = 0; i < 16; i++) m[i] = r() * 10;
  return m;
}

/** A rotation (via math.gl) plus translation: an independent rigid matrix. */
function rigid(r: () => number): Float64Array {
  const m = new Matrix4().translate([r() * 1e6, r() * 1e6, r() * 1e6]).rotateXYZ([r() * 3, r() * 3, r() * 3]);
  return Float64Array.from(m);
}

function expectClose(a: ArrayLike<number>, b: ArrayLike<number>, tol: number) {
  expect(a.length).toBe(b.length);
  for (let i = 0; i < a.length; i++) expect(Math.abs(a[i] - b[i])).toBeLessThanOrEqual(tol);
}

describe('basic ops vs math.gl Matrix4', () => {
  test('create / identity / translation', () => {
    expect(Array.from(m4.create())).toEqual(Array.from(new Matrix4().identity()));
    expect(Array.from(m4.translation(new Float64Array(16), 1, 2, 3))).toEqual(Array.from(new Matrix4().translate([1, 2, 3])));
  });

  test('multiply matches Matrix4.multiplyRight (a · b)', () => {
    const r = rng(1);
    for (let k = 0; k < 50; k++) {
      const a = randomMatrix(r), b = randomMatrix(r);
      const ref = new Matrix4(Array.from(a)).multiplyRight(Array.from(b));
      expectClose(m4.multiply(new Float64Array(16), a, b), ref, 1e-12);
    }
  });

  test('multiply allows out to alias an input', () => {
    const r = rng(2);
    const a = randomMatrix(r), b = randomMatrix(r);
    const ref = m4.multiply(new Float64Array(16), a, b);
    const a2 = a.slice();
    expectClose(m4.multiply(a2, a2, b), ref, 0);
    const b2 = b.slice();
    expectClose(m4.multiply(b2, a, b2), ref, 0);
  });

  test('invert matches Matrix4.invert and gives the identity', () => {
    const r = rng(3);
    for (let k = 0; k < 50; k++) {
      const a = randomMatrix(r);
      const inv = m4.invert(new Float64Array(16), a)!;
      expect(inv).not.toBeNull();
      const ref = new Matrix4(Array.from(a)).invert();
      for (let i = 0; i < 16; i++) expect(Math.abs(inv[i] - ref[i])).toBeLessThanOrEqual(1e-9 * Math.max(1, Math.abs(ref[i])));
      expectClose(m4.multiply(new Float64Array(16), a, inv), m4.create(), 1e-9);
    }
  });

  test('invert returns null for a singular matrix', () => {
    const s = new Float64Array([1, 2, 3, 4, 2, 4, 6, 8, 0, 1, 0, 0, 0, 0, 1, 0]);
    expect(m4.invert(new Float64Array(16), s)).toBeNull();
  });

  test('rigidInvert equals the general inverse for rotation + translation', () => {
    const r = rng(4);
    for (let k = 0; k < 20; k++) {
      const m = rigid(r);
      const ref = new Matrix4(Array.from(m)).invert();
      const inv = m4.rigidInvert(new Float64Array(16), m);
      for (let i = 0; i < 16; i++) expect(Math.abs(inv[i] - ref[i])).toBeLessThan(i >= 12 ? 1e-8 : 1e-14);
      expectClose(m4.multiply(new Float64Array(16), m, inv), m4.create(), 1e-9);
      // aliasing
      const m2 = m.slice();
      expectClose(m4.rigidInvert(m2, m2), inv, 0);
    }
  });

  test('lookAt matches Matrix4.lookAt and looks down -Z', () => {
    const cases: [number[], number[], number[]][] = [
      [[1, 2, 3], [4, 5, 7], [0, 0, 1]],
      [[0, 0, 5], [0, 0, 0], [0, 1, 0]],
      [[-3, 10, 2], [1, -1, 0.5], [0, 1, 0]],
    ];
    for (const [eye, center, up] of cases) {
      const v = m4.lookAt(new Float64Array(16), eye, center, up);
      expectClose(v, new Matrix4().lookAt({ eye, center, up }), 1e-12);
      const d = Math.hypot(center[0] - eye[0], center[1] - eye[1], center[2] - eye[2]);
      const t = m4.transformPoint([0, 0, 0], v, center);
      expectClose(t, [0, 0, -d], 1e-12);
      expectClose(m4.transformPoint([0, 0, 0], v, eye), [0, 0, 0], 1e-12);
      expectClose(m4.eyeFromView(v), eye, 1e-12);
    }
  });

  test('lookAt with up parallel to the view direction stays orthonormal', () => {
    const v = m4.lookAt(new Float64Array(16), [0, 0, 10], [0, 0, 0], [0, 0, 1]);
    const det = new Matrix4(Array.from(v)).determinant();
    expect(det).toBeCloseTo(1, 12);
    expectClose(m4.transformPoint([0, 0, 0], v, [0, 0, 0]), [0, 0, -10], 1e-12);
  });

  test('transformPoint / transformDirection / transformVec4 vs math.gl', () => {
    const r = rng(5);
    for (let k = 0; k < 20; k++) {
      const a = randomMatrix(r);
      const p = [r() * 5, r() * 5, r() * 5];
      const M = new Matrix4(Array.from(a));
      expectClose(m4.transformPoint([0, 0, 0], a, p), M.transformAsPoint(p), 1e-9);
      // math.gl divides directions by a projective w; compare on an affine matrix.
      const aff = a.slice();
      aff[3] = aff[7] = aff[11] = 0;
      aff[15] = 1;
      expectClose(m4.transformDirection([0, 0, 0], aff, p), new Matrix4(Array.from(aff)).transformAsVector(p), 1e-12);
      expectClose(m4.transformDirection([0, 0, 0], aff, p), m4.transformVec4([0, 0, 0, 0], aff, p[0], p[1], p[2], 0).slice(0, 3), 0);
      expectClose(m4.transformVec4([0, 0, 0, 0], a, p[0], p[1], p[2], 1), M.transform([...p, 1]), 1e-12);
    }
  });

  test('toFloat32 rounds each element like Math.fround', () => {
    const a = randomMatrix(rng(6)).map((v) => v * 1e6 + 0.1);
    const f = m4.toFloat32(a);
    expect(f).toBeInstanceOf(Float32Array);
    for (let i = 0; i < 16; i++) expect(f[i]).toBe(Math.fround(a[i]));
    const out = new Float32Array(16);
    expect(m4.toFloat32(a, out)).toBe(out);
  });
});

describe('camera-relative precision', () => {
  // A camera 300 m above Zurich looking at a point ~500 m away on the ground.
  const target = geodeticToEcef(47.3769, 8.5417, 408);
  const eye = geodeticToEcef(47.3739, 8.5397, 708);
  const up = geodeticUp(47.3739, 8.5397);
  const view = m4.lookAt(new Float64Array(16), eye, target, up);
  const proj = perspectiveReversedZ(Math.PI / 3, 16 / 9, 0.5, 50000);
  const vp = m4.multiply(new Float64Array(16), proj, view);

  const centre = [target[0] + 0.3, target[1] - 0.7, target[2] + 0.2];
  const offsets = [[1.234567, -2.345678, 0.5], [-12.3456789, 7.7777777, 3.3333333], [0.01, 0.02, -0.03]];

  const relErr = (a: ArrayLike<number>, b: ArrayLike<number>) => {
    const scale = Math.hypot(b[0], b[1], b[2], b[3]);
    return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2], a[3] - b[3]) / scale;
  };

  test('relativeToCentre equals vp · translate(centre) (math.gl reference)', () => {
    const ref = new Matrix4(Array.from(vp)).multiplyRight(new Matrix4().translate(centre));
    const rtc = m4.relativeToCentre(vp, centre);
    for (let i = 0; i < 16; i++) expect(Math.abs(rtc[i] - ref[i])).toBeLessThanOrEqual(1e-9 * Math.max(1, Math.abs(ref[i])));
  });

  test('f32 offsets through the RTC matrix match f64 clip coords; naive f32 absolute does not', () => {
    const rtc = m4.relativeToCentre(vp, centre);
    for (const off of offsets) {
      const o32 = off.map(Math.fround); // what a Float32Array vertex buffer stores
      // Reference: the true point centre + o32 through vp, all in f64.
      const p = [centre[0] + o32[0], centre[1] + o32[1], centre[2] + o32[2]];
      const ref = m4.transformVec4([0, 0, 0, 0], vp, p[0], p[1], p[2], 1);
      const got = m4.transformVec4([0, 0, 0, 0], rtc, o32[0], o32[1], o32[2], 1);
      expect(relErr(got, ref)).toBeLessThan(1e-9);

      // Same matrix rounded to f32 as the GPU would see it: still ~f32 epsilon.
      const rtc32 = m4.toFloat32(rtc);
      const gpu = m4.transformVec4([0, 0, 0, 0], rtc32, o32[0], o32[1], o32[2], 1);
      expect(relErr(gpu, ref)).toBeLessThan(1e-6);

      // Naive: absolute ECEF vertex and full matrix in f32 — off by ~1e-3.
      const p32 = p.map(Math.fround);
      const naive = m4.transformVec4([0, 0, 0, 0], m4.toFloat32(vp), p32[0], p32[1], p32[2], 1);
      expect(relErr(naive, ref)).toBeGreaterThan(1e-5);
      // Even with an f64 matrix, just rounding the absolute position to f32 hurts.
      const naive64 = m4.transformVec4([0, 0, 0, 0], vp, p32[0], p32[1], p32[2], 1);
      expect(relErr(naive64, ref)).toBeGreaterThan(1e-5);
    }
  });

  test('viewMatrixRelativeToEye · (p - eye) equals view · p', () => {
    const rte = m4.viewMatrixRelativeToEye(view);
    expect([rte[12], rte[13], rte[14], rte[15]]).toEqual([0, 0, 0, 1]);
    const e = m4.eyeFromView(view);
    expectClose(e, eye, 1e-6);
    for (const off of offsets) {
      const p = [centre[0] + off[0], centre[1] + off[1], centre[2] + off[2]];
      const rel = m4.relativeToEye(p, eye, new Float64Array(3));
      const a = m4.transformPoint([0, 0, 0], rte, rel);
      const b = m4.transformPoint([0, 0, 0], view, p);
      expectClose(a, b, 1e-7);
    }
    const f32 = m4.relativeToEye(centre, eye, new Float32Array(3));
    expect(f32[0]).toBe(Math.fround(centre[0] - eye[0]));
  });
});
