import { describe, expect, test } from 'vitest';
import { Matrix4 } from '@math.gl/core';
import { adaptiveNearFar, orthographicReversedZ, perspectiveReversedZ, perspectiveReversedZInfinite } from '../../src/core/projection';

/** NDC (x, y, z) of a view-space point, computed directly from the matrix. */
function ndc(m: ArrayLike<number>, x: number, y: number, z: number): number[] {
  const c = [0, 1, 2, 3].map((r) => m[r] * x + m[4 + r] * y + m[8 + r] * z + m[12 + r]);
  return [c[0] / c[3], c[1] / c[3], c[2] / c[3]];
}

const fov = Math.PI / 3, aspect = 1.5;

describe('perspectiveReversedZ', () => {
  const near = 0.5, far = 2000;
  const m = perspectiveReversedZ(fov, aspect, near, far);

  test('near maps to 1, far to 0', () => {
    expect(ndc(m, 0, 0, -near)[2]).toBeCloseTo(1, 14);
    expect(ndc(m, 0, 0, -far)[2]).toBeCloseTo(0, 14);
  });

  test('depth strictly decreases with distance', () => {
    let prev = Infinity;
    for (let d = near; d <= far; d *= 1.05) {
      const z = ndc(m, 0, 0, -d)[2];
      expect(z).toBeLessThan(prev);
      expect(z).toBeGreaterThanOrEqual(-1e-15);
      expect(z).toBeLessThanOrEqual(1 + 1e-15);
      prev = z;
    }
    expect(ndc(m, 0, 0, -far * 2)[2]).toBeLessThan(0); // beyond far is clipped
    expect(ndc(m, 0, 0, -near / 2)[2]).toBeGreaterThan(1); // in front of near is clipped
  });

  test('x and y match a standard perspective (math.gl) — only z is remapped', () => {
    const ref = new Matrix4().perspective({ fovy: fov, aspect, near, far });
    for (const p of [[1, 2, -10], [-30, 5, -400], [0.1, -0.1, -1]]) {
      const a = ndc(m, p[0], p[1], p[2]);
      const b = ndc(ref, p[0], p[1], p[2]);
      expect(a[0]).toBeCloseTo(b[0], 12);
      expect(a[1]).toBeCloseTo(b[1], 12);
    }
    // Frustum edge: top of the field of view at distance d maps to y = 1.
    const d = 10;
    expect(ndc(m, 0, d * Math.tan(fov / 2), -d)[1]).toBeCloseTo(1, 12);
    expect(ndc(m, d * Math.tan(fov / 2) * aspect, 0, -d)[0]).toBeCloseTo(1, 12);
  });

  test('writes into out and clears stale entries', () => {
    const out = new Float64Array(16).fill(7);
    expect(perspectiveReversedZ(fov, aspect, near, far, out)).toBe(out);
    expect(Array.from(out)).toEqual(Array.from(m));
  });
});

describe('perspectiveReversedZInfinite', () => {
  const near = 0.1;
  const m = perspectiveReversedZInfinite(fov, aspect, near);

  test('z_ndc = near / distance: 1 at near, -> 0 at infinity', () => {
    expect(ndc(m, 0, 0, -near)[2]).toBe(1);
    for (const d of [1, 10, 1e3, 1e6, 1e9]) expect(ndc(m, 0, 0, -d)[2]).toBeCloseTo(near / d, 15);
    expect(ndc(m, 0, 0, -1e15)[2]).toBeLessThan(1e-15);
    expect(ndc(m, 0, 0, -1e15)[2]).toBeGreaterThan(0);
  });

  test('strictly decreasing and still distinct in f32 at planetary distances', () => {
    let prev = Infinity;
    for (let d = near; d < 1e8; d *= 1.1) {
      const z = ndc(m, 0, 0, -d)[2];
      expect(z).toBeLessThan(prev);
      prev = z;
    }
    // Reversed-Z in f32: 1e6 m and 1e6 m + 1 m still get different depths.
    expect(Math.fround(ndc(m, 0, 0, -1e6)[2])).not.toBe(Math.fround(ndc(m, 0, 0, -(1e6 + 1))[2]));
  });

  test('is the far -> infinity limit of the finite matrix', () => {
    const finite = perspectiveReversedZ(fov, aspect, near, 1e15);
    for (let i = 0; i < 16; i++) expect(finite[i]).toBeCloseTo(m[i], 12);
  });
});

describe('orthographicReversedZ', () => {
  const m = orthographicReversedZ(-4, 6, -2, 3, 1, 101);

  test('endpoints: near -> 1, far -> 0, box edges -> ±1', () => {
    expect(ndc(m, 0, 0, -1)[2]).toBeCloseTo(1, 14);
    expect(ndc(m, 0, 0, -101)[2]).toBeCloseTo(0, 14);
    expect(ndc(m, 0, 0, -51)[2]).toBeCloseTo(0.5, 14); // linear in depth
    for (const [x, y, e] of [[-4, -2, -1], [6, 3, 1]]) {
      const p = ndc(m, x, y, -1);
      expect(p[0]).toBeCloseTo(e, 14);
      expect(p[1]).toBeCloseTo(e, 14);
    }
  });

  test('x/y match math.gl ortho; depth decreases with distance', () => {
    const ref = new Matrix4().ortho({ left: -4, right: 6, bottom: -2, top: 3, near: 1, far: 101 });
    const a = ndc(m, 1.5, -0.5, -20), b = ndc(ref, 1.5, -0.5, -20);
    expect(a[0]).toBeCloseTo(b[0], 14);
    expect(a[1]).toBeCloseTo(b[1], 14);
    expect(ndc(m, 0, 0, -30)[2]).toBeGreaterThan(ndc(m, 0, 0, -31)[2]);
  });
});

describe('adaptiveNearFar', () => {
  const R = 6378137;
  const horizon = (h: number) => Math.sqrt(h * (2 * R + h));

  test('at the ground: near is the minimum, far reaches mountains beyond the horizon', () => {
    const { near, far } = adaptiveNearFar(0);
    expect(near).toBe(0.05);
    expect(far).toBeGreaterThan(horizon(9000)); // a 9 km peak's own horizon distance (~339 km)
  });

  test('near grows with altitude but stays closer than the ground; far covers the horizon', () => {
    let prev = { near: 0, far: 0 };
    for (const h of [1, 2, 10, 100, 1e3, 1e4, 1e5, 1e6, 1e7, 4e7]) {
      const nf = adaptiveNearFar(h);
      expect(nf.near).toBeGreaterThanOrEqual(0.05);
      expect(nf.near).toBeLessThan(Math.max(h, 0.1)); // ground is at distance >= h
      expect(nf.far).toBeGreaterThan(horizon(h) + horizon(9000));
      expect(nf.far).toBeGreaterThan(nf.near);
      expect(nf.near).toBeGreaterThanOrEqual(prev.near);
      expect(nf.far).toBeGreaterThan(prev.far);
      prev = nf;
    }
  });

  test('near/far ratio stays sane (f32 reversed-Z handles ~1e-8 easily)', () => {
    for (const h of [0, 1, 100, 1e4, 1e6, 1e7]) {
      const { near, far } = adaptiveNearFar(h);
      expect(near / far).toBeGreaterThan(1e-8);
    }
  });

  test('below the ellipsoid and bad input still give near < far', () => {
    for (const h of [-100, -10000, Number.NaN, Number.POSITIVE_INFINITY * 0]) {
      const { near, far } = adaptiveNearFar(h);
      expect(near).toBeGreaterThan(0);
      expect(far).toBeGreaterThan(near);
    }
  });

  test('options: minFar, maxFeatureHeight 0, custom minNear', () => {
    expect(adaptiveNearFar(0, { minFar: 5e6 }).far).toBe(5e6);
    const flat = adaptiveNearFar(0, { maxFeatureHeight: 0, minNear: 1 });
    expect(flat.near).toBe(1);
    expect(flat.far).toBeGreaterThan(flat.near);
  });
});
