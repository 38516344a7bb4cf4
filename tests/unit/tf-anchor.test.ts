import { describe, expect, test } from 'vitest';
import { anchorFromGnss, anchorFromOrigin } from '../../src/core/tf/anchor';
import { ecefToGeodetic, geodeticToEcef, WGS84 } from '../../src/core/wgs84';

const apply = (m: Float64Array, p: number[]) => [0, 1, 2].map((r) => m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r]);
const ORIGIN = { lat: 60.1699, lng: 24.9469, altitude: 25.7 };
const DEG = Math.PI / 180;

describe('anchorFromOrigin', () => {
  test('the map origin is the stated point; ENU map (heading 90): +x is east, +z is the ellipsoid normal', () => {
    const a = anchorFromOrigin(ORIGIN);
    const o = apply(a.ecefFromMap, [0, 0, 0]);
    const ref = geodeticToEcef(ORIGIN.lat, ORIGIN.lng, ORIGIN.altitude);
    for (let i = 0; i < 3; i++) expect(o[i]).toBeCloseTo(ref[i], 6);
    const east = apply(a.ecefFromMap, [1, 0, 0]).map((v, i) => v - o[i]);
    const l = ORIGIN.lng * DEG, p = ORIGIN.lat * DEG;
    expect(east[0]).toBeCloseTo(-Math.sin(l), 9);
    expect(east[1]).toBeCloseTo(Math.cos(l), 9);
    expect(east[2]).toBeCloseTo(0, 9);
    const up = apply(a.ecefFromMap, [0, 0, 1]).map((v, i) => v - o[i]);
    expect(up[0]).toBeCloseTo(Math.cos(p) * Math.cos(l), 9);
    expect(up[2]).toBeCloseTo(Math.sin(p), 9);
  });

  test('heading 0: +x points north, 100 m of x is 100 m of meridian arc', () => {
    const a = anchorFromOrigin({ ...ORIGIN, headingDeg: 0 });
    const g = ecefToGeodetic(...(apply(a.ecefFromMap, [100, 0, 0]) as [number, number, number]));
    const e2 = WGS84.e2, s = Math.sin(ORIGIN.lat * DEG);
    const meridianRadius = (WGS84.a * (1 - e2)) / (1 - e2 * s * s) ** 1.5;
    expect((g.lat - ORIGIN.lat) * DEG * meridianRadius).toBeCloseTo(100, 3);
    expect(g.lon).toBeCloseTo(ORIGIN.lng, 9);
  });
});

describe('anchorFromGnss', () => {
  const truth = anchorFromOrigin({ ...ORIGIN, headingDeg: 30 });
  const fixesAlong = (path: number[][]) => path.map((p) => {
    const g = ecefToGeodetic(...(apply(truth.ecefFromMap, p) as [number, number, number]));
    return { mapPosition: p, lat: g.lat, lng: g.lon, altitude: g.height };
  });

  test('a driven path recovers the anchor: heading and every point within millimetres', () => {
    const path = Array.from({ length: 40 }, (_, i) => [i * 2 + 5, Math.sin(i / 5) * 10 - 3, 1.5]);
    const a = anchorFromGnss(fixesAlong(path))!;
    expect(a.headingFitted).toBe(true);
    expect(a.origin.headingDeg).toBeCloseTo(30, 4);
    expect(a.residualM!).toBeLessThan(0.005);
    for (const p of [[0, 0, 0], [200, -150, 10]]) {
      const got = apply(a.ecefFromMap, p), want = apply(truth.ecefFromMap, p);
      expect(Math.hypot(got[0] - want[0], got[1] - want[1], got[2] - want[2])).toBeLessThan(0.01);
    }
    expect(a.origin.lat).toBeCloseTo(ORIGIN.lat, 7);
    expect(a.origin.altitude).toBeCloseTo(ORIGIN.altitude, 2);
  });

  test('a robot standing still: the map is taken as ENU and the antenna lands on its fix', () => {
    const fixes = fixesAlong([[12, 7, 1.5], [12.01, 7, 1.5]]);
    const a = anchorFromGnss(fixes)!;
    expect(a.headingFitted).toBe(false);
    expect(a.origin.headingDeg).toBeCloseTo(90, 3); // ENU at the fix; meridians converge ~1e-4° over 14 m
    const got = apply(a.ecefFromMap, [12, 7, 1.5]);
    const want = geodeticToEcef(fixes[0].lat, fixes[0].lng, fixes[0].altitude);
    expect(Math.hypot(got[0] - want[0], got[1] - want[1], got[2] - want[2])).toBeLessThan(0.01);
  });

  test('no fixes: no anchor', () => { expect(anchorFromGnss([])).toBeUndefined(); });
});
