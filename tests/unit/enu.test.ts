import { describe, expect, test } from 'vitest';
import { Matrix4 } from '@math.gl/core';
import { ecefToEnuMatrix, enuFrameAtEcef, enuToEcefMatrix } from '../../src/core/enu';
import { WGS84, geodeticToEcef } from '../../src/core/wgs84';

const col = (m: ArrayLike<number>, c: number) => [m[c * 4], m[c * 4 + 1], m[c * 4 + 2]];
const dot = (a: number[], b: number[]) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const apply = (m: ArrayLike<number>, p: number[]) =>
  [0, 1, 2].map((r) => m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r]);

/** Ellipsoid normal from the gradient of x²/a² + y²/a² + z²/b² (independent of the code). */
function gradientNormal(p: ArrayLike<number>): number[] {
  const { a, b } = WGS84;
  const g = [p[0] / (a * a), p[1] / (a * a), p[2] / (b * b)];
  const l = Math.hypot(g[0], g[1], g[2]);
  return g.map((v) => v / l);
}

const sites: [number, number, number][] = [
  [0, 0, 0], [47.3769, 8.5417, 408], [-33.86, 151.21, 5], [89.9, -45, 100], [90, 0, 0], [-90, 120, 0], [12, -179.99, -100], [30, 60, 1e7],
];

describe('enuToEcefMatrix', () => {
  test.each(sites)('orthonormal, det +1, up = ellipsoid normal, east horizontal (%f, %f, %f)', (lat, lon, h) => {
    const m = enuToEcefMatrix(lat, lon, h);
    const [e, n, u] = [col(m, 0), col(m, 1), col(m, 2)];
    for (const v of [e, n, u]) expect(dot(v, v)).toBeCloseTo(1, 14);
    expect(dot(e, n)).toBeCloseTo(0, 14);
    expect(dot(e, u)).toBeCloseTo(0, 14);
    expect(dot(n, u)).toBeCloseTo(0, 14);
    expect(new Matrix4(Array.from(m)).determinant()).toBeCloseTo(1, 12);
    expect([m[3], m[7], m[11], m[15]]).toEqual([0, 0, 0, 1]);
    // Origin column is the geodetic point.
    expect(col(m, 3)).toEqual(Array.from(geodeticToEcef(lat, lon, h)));
    // Up is the normal of the ellipsoid at the foot point (h = 0).
    const foot = geodeticToEcef(lat, lon, 0);
    const gn = gradientNormal(foot);
    for (let i = 0; i < 3; i++) expect(u[i]).toBeCloseTo(gn[i], 14);
    // East is horizontal (no z component, perpendicular to up); north heads to the pole.
    expect(e[2]).toBe(0);
    if (Math.abs(lat) < 90) expect(n[2]).toBeGreaterThan(0);
    // East points to increasing longitude.
    const east1 = geodeticToEcef(lat, lon + 1e-6, h);
    const origin = col(m, 3);
    if (Math.abs(lat) < 90) expect(dot(e, [east1[0] - origin[0], east1[1] - origin[1], east1[2] - origin[2]])).toBeGreaterThan(0);
  });

  test('equator at lon 0: east = +Y, north = +Z, up = +X', () => {
    const m = enuToEcefMatrix(0, 0, 0);
    expect(Array.from(m)).toEqual([0, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, WGS84.a, 0, 0, 1]);
  });

  test('north pole: up = +Z', () => {
    const m = enuToEcefMatrix(90, 0, 0);
    expect(col(m, 2)).toEqual([0, 0, 1]);
    expect(col(m, 3)).toEqual([0, 0, WGS84.b]);
  });
});

describe('ecefToEnuMatrix', () => {
  test.each(sites)('is the inverse of enuToEcefMatrix (%f, %f, %f)', (lat, lon, h) => {
    const fwd = enuToEcefMatrix(lat, lon, h);
    const inv = ecefToEnuMatrix(lat, lon, h);
    const prod = new Matrix4(Array.from(inv)).multiplyRight(Array.from(fwd));
    const id = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
    for (let i = 0; i < 16; i++) expect(Math.abs(prod[i] - id[i])).toBeLessThan(i >= 12 ? 1e-8 : 1e-15);
    // Compare with a general inverse from math.gl.
    const ref = new Matrix4(Array.from(fwd)).invert();
    for (let i = 0; i < 16; i++) expect(Math.abs(inv[i] - ref[i])).toBeLessThan(i >= 12 ? 1e-7 : 1e-14);
  });

  test('maps ECEF points to local metres', () => {
    const [lat, lon] = [47.3769, 8.5417];
    const inv = ecefToEnuMatrix(lat, lon, 0);
    const originEnu = apply(inv, Array.from(geodeticToEcef(lat, lon, 0)));
    for (const v of originEnu) expect(Math.abs(v)).toBeLessThan(1e-8);
    const above = apply(inv, Array.from(geodeticToEcef(lat, lon, 100)));
    expect(above[0]).toBeCloseTo(0, 8);
    expect(above[1]).toBeCloseTo(0, 8);
    expect(above[2]).toBeCloseTo(100, 8);
    const north = apply(inv, Array.from(geodeticToEcef(lat + 0.001, lon, 0)));
    expect(north[1]).toBeGreaterThan(111); // ~111.2 m per 0.001° of latitude
    expect(north[1]).toBeLessThan(112);
    expect(Math.abs(north[0])).toBeLessThan(1e-6);
  });
});

describe('enuFrameAtEcef', () => {
  test('origin is exactly the input point and axes match the geodetic frame', () => {
    for (const [lat, lon, h] of sites) {
      const p = geodeticToEcef(lat, lon, h);
      const m = enuFrameAtEcef(p[0], p[1], p[2]);
      expect(col(m, 3)).toEqual(Array.from(p));
      const ref = enuToEcefMatrix(lat, lon, h);
      // At the poles longitude is undefined: only up is determined there.
      const cols = Math.abs(lat) === 90 ? [2] : [0, 1, 2];
      for (const c of cols) for (let r = 0; r < 3; r++) expect(m[c * 4 + r]).toBeCloseTo(ref[c * 4 + r], 12);
    }
  });
});
