import { describe, expect, test } from 'vitest';
import { Ellipsoid } from '@math.gl/geospatial';
import { WGS84, ecefToGeodetic, geocentricUp, geodeticToEcef, geodeticUp, sinCosDeg } from '../../src/core/wgs84';

const A = 6378137;
const F = 1 / 298.257223563;
const RAD = Math.PI / 180;

/** Independent closed form written out here, in radians with Math.sin/cos. */
function refEcef(latDeg: number, lonDeg: number, h: number): number[] {
  const e2 = 2 * F - F * F;
  const phi = latDeg * RAD, lam = lonDeg * RAD;
  const N = A / Math.sqrt(1 - e2 * Math.sin(phi) ** 2);
  return [(N + h) * Math.cos(phi) * Math.cos(lam), (N + h) * Math.cos(phi) * Math.sin(lam), (N * (1 - e2) + h) * Math.sin(phi)];
}

/**
 * Independent inverse reference: build the point from a *parametric*
 * latitude beta on the ellipse plus h along the gradient normal, and read the
 * geodetic latitude off that normal. No geodetic formula is shared with the
 * code under test.
 */
function pointFromParametric(betaDeg: number, lonDeg: number, h: number) {
  const b = A * (1 - F);
  const be = betaDeg * RAD, lam = lonDeg * RAD;
  const s = [A * Math.cos(be) * Math.cos(lam), A * Math.cos(be) * Math.sin(lam), b * Math.sin(be)];
  const g = [s[0] / (A * A), s[1] / (A * A), s[2] / (b * b)];
  const gl = Math.hypot(g[0], g[1], g[2]);
  const n = g.map((v) => v / gl);
  const lat = Math.atan2(n[2], Math.hypot(n[0], n[1])) / RAD;
  return { p: [s[0] + h * n[0], s[1] + h * n[1], s[2] + h * n[2]], lat, lon: lonDeg, h };
}

function dist(a: ArrayLike<number>, b: ArrayLike<number>): number {
  return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

describe('WGS84 constants', () => {
  test('match published values', () => {
    expect(WGS84.a).toBe(6378137);
    expect(WGS84.f).toBe(1 / 298.257223563);
    expect(WGS84.b).toBeCloseTo(6356752.314245, 6); // NIMA TR8350.2
    expect(WGS84.e2).toBeCloseTo(0.00669437999014, 14);
    expect(WGS84.ep2).toBeCloseTo(0.00673949674228, 14);
  });
});

describe('sinCosDeg', () => {
  test('exact at multiples of 90 degrees', () => {
    const cases: [number, number, number][] = [[0, 0, 1], [90, 1, 0], [180, 0, -1], [270, -1, 0], [-90, -1, 0], [360, 0, 1], [450, 1, 0], [-180, 0, -1]];
    for (const [deg, s, c] of cases) expect(Array.from(sinCosDeg(deg))).toEqual([s, c]);
  });
  test('agrees with Math.sin/cos elsewhere', () => {
    for (let d = -720; d <= 720; d += 7.3) {
      const [s, c] = sinCosDeg(d);
      expect(s).toBeCloseTo(Math.sin(d * RAD), 14);
      expect(c).toBeCloseTo(Math.cos(d * RAD), 14);
    }
  });
});

describe('geodeticToEcef', () => {
  test('analytic points', () => {
    expect(Array.from(geodeticToEcef(0, 0, 0))).toEqual([A, 0, 0]);
    expect(Array.from(geodeticToEcef(0, 90, 0))).toEqual([0, A, 0]);
    expect(Array.from(geodeticToEcef(0, 180, 100))).toEqual([-(A + 100), 0, 0]);
    expect(Array.from(geodeticToEcef(90, 0, 0))).toEqual([0, 0, WGS84.b]);
    expect(Array.from(geodeticToEcef(-90, 33, 5))).toEqual([0, 0, -(WGS84.b + 5)]);
  });

  test('cities match the hand-written closed form and math.gl', () => {
    const cities: [number, number, number][] = [
      [47.3769, 8.5417, 408], // Zurich
      [-33.8568, 151.2153, 5], // Sydney Opera House
      [40.6892, -74.0445, 93], // Statue of Liberty
      [27.9881, 86.925, 8848.86], // Everest summit
      [-77.85, 166.67, 10], // McMurdo
    ];
    for (const [lat, lon, h] of cities) {
      const got = geodeticToEcef(lat, lon, h);
      expect(dist(got, refEcef(lat, lon, h))).toBeLessThan(1e-8);
      expect(dist(got, Ellipsoid.WGS84.cartographicToCartesian([lon, lat, h]))).toBeLessThan(1e-8);
    }
  });

  test('writes into out', () => {
    const out = [0, 0, 0];
    geodeticToEcef(0, 0, 10, out);
    expect(out).toEqual([A + 10, 0, 0]);
  });
});

describe('ecefToGeodetic', () => {
  const heights = [-10000, -100, 0, 10000, 1e5, 1e6, 1e7];

  test('independent parametric-latitude construction, sub-micrometre', () => {
    for (const h of heights) {
      for (let beta = -90; beta <= 90; beta += 3.75) {
        for (const lon of [-179.5, -60, 0, 12.5, 90, 180]) {
          const ref = pointFromParametric(beta, lon, h);
          const g = ecefToGeodetic(ref.p[0], ref.p[1], ref.p[2]);
          const R = A + h;
          expect(Math.abs(g.lat - ref.lat) * RAD * R).toBeLessThan(1e-6);
          expect(Math.abs(g.height - h)).toBeLessThan(1e-6);
          if (Math.abs(beta) !== 90) {
            const dLon = ((g.lon - lon + 540) % 360) - 180;
            expect(Math.abs(dLon) * RAD * R * Math.cos(ref.lat * RAD)).toBeLessThan(1e-6);
          }
        }
      }
    }
  });

  test('round trips under 1 mm at poles, equator, mid-latitude, -100 m .. 1e7 m', () => {
    for (const h of heights) {
      for (const [lat, lon] of [[90, 0], [-90, 0], [0, 0], [0, -90], [45, 45], [-37.8, 144.9], [89.9999, 10], [-0.0001, 179.9999]]) {
        const p = geodeticToEcef(lat, lon, h);
        const g = ecefToGeodetic(p[0], p[1], p[2]);
        const R = A + h;
        const horiz = Math.abs(lat) === 90 ? 0 : ((((g.lon - lon + 540) % 360) - 180) * RAD * R * Math.cos(lat * RAD));
        const err = Math.hypot((g.lat - lat) * RAD * R, horiz, g.height - h);
        expect(err).toBeLessThan(1e-3);
        expect(err).toBeLessThan(1e-7); // far better than required, in fact
      }
    }
  });

  test('exactly at the poles (x = y = 0)', () => {
    expect(ecefToGeodetic(0, 0, WGS84.b)).toEqual({ lat: 90, lon: 0, height: 0 });
    const s = ecefToGeodetic(0, 0, -(WGS84.b + 1234.5));
    expect(s.lat).toBe(-90);
    expect(s.height).toBeCloseTo(1234.5, 9);
    const deep = ecefToGeodetic(0, 0, WGS84.b - 10000);
    expect(deep.lat).toBe(90);
    expect(deep.height).toBeCloseTo(-10000, 9);
  });

  test('equator and tiny offsets from the pole', () => {
    const e = ecefToGeodetic(A - 100, 0, 0);
    expect(e.lat).toBe(0);
    expect(e.height).toBeCloseTo(-100, 9);
    const near = ecefToGeodetic(1e-6, 0, WGS84.b);
    expect(90 - near.lat).toBeLessThan(1e-10);
    expect(Math.abs(near.height)).toBeLessThan(1e-9);
  });

  test('agrees with math.gl Ellipsoid at ordinary points', () => {
    for (const [x, y, z] of [[4e6, 3e5, 4.9e6], [-2.7e6, -4.6e6, 3.4e6], [1.2e7, 1e6, -3e6]]) {
      const g = ecefToGeodetic(x, y, z);
      const [lon, lat, h] = Ellipsoid.WGS84.cartesianToCartographic([x, y, z]);
      expect(Math.abs(g.lat - lat) * RAD * A).toBeLessThan(1e-6);
      expect(Math.abs(g.lon - lon) * RAD * A).toBeLessThan(1e-6);
      expect(Math.abs(g.height - h)).toBeLessThan(1e-6);
    }
  });
});

describe('up vectors', () => {
  test('geocentricUp is the unit radial direction', () => {
    const u = geocentricUp(3, 4, 12);
    expect(Array.from(u)).toEqual([3 / 13, 4 / 13, 12 / 13]);
    expect(Array.from(geocentricUp(0, 0, 0))).toEqual([0, 0, 0]);
  });

  test('geodeticUp is the ellipsoid gradient normal', () => {
    const b = A * (1 - F);
    for (const [lat, lon] of [[0, 0], [45, 30], [-60, -120], [89, 5], [90, 0]]) {
      const p = refEcef(lat, lon, 0);
      const g = [p[0] / (A * A), p[1] / (A * A), p[2] / (b * b)];
      const l = Math.hypot(g[0], g[1], g[2]);
      const n = geodeticUp(lat, lon);
      expect(dist(n, g.map((v) => v / l))).toBeLessThan(1e-14);
    }
  });

  test('geodetic and geocentric up differ away from equator and poles', () => {
    const p = geodeticToEcef(45, 0, 0);
    const gc = geocentricUp(p[0], p[1], p[2]);
    const gd = geodeticUp(45, 0);
    const angleDeg = Math.acos(gc[0] * gd[0] + gc[1] * gd[1] + gc[2] * gd[2]) / RAD;
    expect(angleDeg).toBeCloseTo(0.1924, 3); // the well-known max geocentric/geodetic difference
  });
});
