import { describe, expect, test } from 'vitest';
import { Matrix4 } from '@math.gl/core';
import { TfBuffer } from '../../src/core/tf/buffer';
import { ecefFromFrame } from '../../src/core/tf/ecef';
import { enuToEcefMatrix } from '../../src/core/enu';
import { geodeticToEcef } from '../../src/core/wgs84';

const S = Math.SQRT1_2;
const ID = [0, 0, 0, 1];
const SEC = 1_000_000_000n;
const col = (m: ArrayLike<number>, c: number) => [m[c * 4], m[c * 4 + 1], m[c * 4 + 2]];

// Helsinki, the default scene: map is an ENU frame anchored there.
const LAT = 60.1699, LON = 24.9384, H = 12;

function robotOnGlobe() {
  const b = new TfBuffer();
  // base_link at (100 m east, 50 m north, 2 m up), turned 90° left (its x points north).
  b.setTransform({ parent: 'map', child: 'base_link', stampNs: SEC, translation: [100, 50, 2], rotation: [0, 0, S, S] });
  // A sensor 0.1 mm ahead of base_link: far below f32 resolution at ECEF scale (~0.5 m).
  b.setTransform({ parent: 'base_link', child: 'tip', stampNs: 0n, translation: [1e-4, 0, 0], rotation: ID }, { isStatic: true });
  return b;
}

describe('ecefFromFrame', () => {
  const ecefFromMap = enuToEcefMatrix(LAT, LON, H);
  const origin = geodeticToEcef(LAT, LON, H);
  const [east, north, up] = [col(ecefFromMap, 0), col(ecefFromMap, 1), col(ecefFromMap, 2)];
  const enuToEcef = (e: number, n: number, u: number) => [0, 1, 2].map((i) => origin[i] + e * east[i] + n * north[i] + u * up[i]);

  test('places a TF frame in ECEF: origin + east/north/up components, axes rotated', () => {
    const r = ecefFromFrame(robotOnGlobe(), 'map', 'base_link', SEC, ecefFromMap);
    expect(r.ok).toBe(true);
    if (!r.ok) return;
    const m = r.matrix;
    const ref = enuToEcef(100, 50, 2);
    for (let i = 0; i < 3; i++) expect(Math.abs(m[12 + i] - ref[i])).toBeLessThan(1e-8);
    // base_link's x axis is map north, its y axis map west, z stays up.
    for (let i = 0; i < 3; i++) {
      expect(m[i]).toBeCloseTo(north[i], 14);
      expect(m[4 + i]).toBeCloseTo(-east[i], 14);
      expect(m[8 + i]).toBeCloseTo(up[i], 14);
    }
    expect(new Matrix4(Array.from(m)).determinant()).toBeCloseTo(1, 12);
  });

  test('keeps sub-millimetre offsets at ECEF scale (f64 all the way)', () => {
    const b = robotOnGlobe();
    const base = ecefFromFrame(b, 'map', 'base_link', SEC, ecefFromMap);
    const tip = ecefFromFrame(b, 'map', 'tip', SEC, ecefFromMap);
    if (!base.ok || !tip.ok) throw new Error('lookup failed');
    const d = [0, 1, 2].map((i) => tip.matrix[12 + i] - base.matrix[12 + i]);
    // 0.1 mm along base_link's x = map north.
    for (let i = 0; i < 3; i++) expect(Math.abs(d[i] - 1e-4 * north[i])).toBeLessThan(1e-8);
    // Rounded to f32, the two positions would be indistinguishable or ~0.5 m apart.
    const f32 = [0, 1, 2].map((i) => Math.fround(tip.matrix[12 + i]) - Math.fround(base.matrix[12 + i]));
    expect(f32.some((v, i) => Math.abs(v - 1e-4 * north[i]) > 1e-6)).toBe(true);
  });

  test('reuses the out matrix and matches ecef_from_map · map_from_frame built with math.gl', () => {
    const out = new Float64Array(16);
    const b = robotOnGlobe();
    const r = ecefFromFrame(b, 'map', 'tip', SEC, ecefFromMap, { out });
    expect(r.ok && r.matrix).toBe(out);
    const mapFromTip = new Matrix4().translate([100, 50, 2]).multiplyRight(new Matrix4().fromQuaternion([0, 0, S, S])).translate([1e-4, 0, 0]);
    const ref = new Matrix4(Array.from(ecefFromMap)).multiplyRight(mapFromTip);
    for (let i = 0; i < 16; i++) expect(Math.abs(out[i] - ref[i])).toBeLessThan(1e-8);
  });

  test('interpolation passes through to the lookup', () => {
    const b = robotOnGlobe();
    b.setTransform({ parent: 'map', child: 'base_link', stampNs: 3n * SEC, translation: [200, 50, 2], rotation: [0, 0, S, S] });
    const r = ecefFromFrame(b, 'map', 'base_link', 2n * SEC, ecefFromMap, { interpolate: true });
    if (!r.ok) throw new Error(r.message);
    const ref = enuToEcef(150, 50, 2);
    for (let i = 0; i < 3; i++) expect(Math.abs(r.matrix[12 + i] - ref[i])).toBeLessThan(1e-8);
  });

  test('failures carry the lookup reason', () => {
    const b = robotOnGlobe();
    const r = ecefFromFrame(b, 'map', 'ghost', SEC, ecefFromMap);
    expect(r.ok).toBe(false);
    if (!r.ok) { expect(r.reason).toBe('unknown-frame'); expect(r.frame).toBe('ghost'); }
    const early = ecefFromFrame(b, 'map', 'tip', 0n, ecefFromMap);
    expect(early.ok || early.reason).toBe('no-data-at-time');
  });
});
