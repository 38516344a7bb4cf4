import { describe, expect, test } from 'vitest';
import { MAX_TILT_DEG, type OrbitState, eyeOf, orbit, orbitFromGlobeView, withTilt } from '../../src/core/globe-camera/index';
import { DEG, ELL, dot, len, type V3 } from '../support/reference-geometry';

// References: math.gl's geodetic normal at the centre (tilt = angle between the reversed view
// direction and it) and textbook ENU axes at the centre's math.gl latitude/longitude (heading).

const angleDiff = (a: number, b: number) => Math.abs(((a - b + 540) % 360) - 180);

function frameRef(s: OrbitState) {
  const [lng, lat] = ELL.cartesianToCartographic([s.center[0], s.center[1], s.center[2]]);
  const sp = Math.sin(lat * DEG), cp = Math.cos(lat * DEG), sl = Math.sin(lng * DEG), cl = Math.cos(lng * DEG);
  return { e: [-sl, cl, 0] as V3, n: [-sp * cl, -sp * sl, cp] as V3, u: [cp * cl, cp * sl, sp] as V3 };
}
const tiltRef = (s: OrbitState) => Math.acos(Math.min(1, -dot(s.forward, frameRef(s).u))) / DEG;
/** Heading from the up vector's ground direction (defined at tilt 0 too). */
function headingRef(s: OrbitState): number {
  const { e, n, u } = frameRef(s);
  // The ground direction faced: forward + up both lean toward it; their sum has no vertical
  // cancellation problem at either tilt extreme.
  const d: V3 = [s.forward[0] + s.up[0], s.forward[1] + s.up[1], s.forward[2] + s.up[2]];
  const k = dot(d, u);
  const h: V3 = [d[0] - k * u[0], d[1] - k * u[1], d[2] - k * u[2]];
  return ((Math.atan2(dot(h, e), dot(h, n)) / DEG) + 360) % 360;
}

let seed = 777;
const rnd = () => {
  seed |= 0; seed = (seed + 0x6d2b79f5) | 0;
  let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
  t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
  return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
};

const base = orbitFromGlobeView({ lat: 60.17, lng: 24.94, altitude: 12, range: 400, heading: 30, tilt: 40 });

describe('tilt clamp', () => {
  test('tilt stops at 85° and at 0°', () => {
    expect(MAX_TILT_DEG).toBe(85);
    expect(tiltRef(orbit(base, 0, 50))).toBeCloseTo(85, 9);
    expect(tiltRef(orbit(base, 0, 44))).toBeCloseTo(84, 9); // inside the range: not clamped
    expect(tiltRef(orbit(base, 0, -70))).toBeCloseTo(0, 9);
    expect(tiltRef(orbit(orbit(base, 0, 100), 0, 100))).toBeCloseTo(85, 9);
    expect(tiltRef(orbit(base, 0, 100, { maxTiltDeg: 60 }))).toBeCloseTo(60, 9);
  });

  test('random orbits never leave [0°, 85°] and keep the centre and the range', () => {
    let s = base;
    for (let i = 0; i < 500; i++) {
      s = orbit(s, (rnd() - 0.5) * 200, (rnd() - 0.5) * 60);
      const t = tiltRef(s);
      expect(t).toBeGreaterThanOrEqual(-1e-9);
      expect(t).toBeLessThanOrEqual(85 + 1e-9);
      for (let k = 0; k < 3; k++) expect(s.center[k]).toBe(base.center[k]);
      expect(s.range).toBe(400);
      const e = eyeOf(s);
      expect(len([s.center[0] - e[0], s.center[1] - e[1], s.center[2] - e[2]])).toBeCloseTo(400, 7);
      // Level every time.
      const r: V3 = [s.forward[1] * s.up[2] - s.forward[2] * s.up[1], s.forward[2] * s.up[0] - s.forward[0] * s.up[2], s.forward[0] * s.up[1] - s.forward[1] * s.up[0]];
      expect(Math.abs(dot(r, frameRef(s).u))).toBeLessThan(1e-12);
    }
  });

  test('a view set steeper than 85° is not snapped back by a heading-only orbit, and cannot be tilted further', () => {
    const steep = orbitFromGlobeView({ lat: 60.17, lng: 24.94, altitude: 12, range: 400, heading: 30, tilt: 88 });
    expect(tiltRef(orbit(steep, 15, 0))).toBeCloseTo(88, 9);
    expect(tiltRef(orbit(steep, 0, 5))).toBeCloseTo(88, 9);
    expect(tiltRef(orbit(steep, 0, -10))).toBeCloseTo(78, 9);
  });
});

describe('heading', () => {
  test('turns clockwise seen from above, by the given degrees, at any tilt (also 0)', () => {
    for (const tilt of [0, 30, 85]) {
      const s = withTilt(base, tilt);
      expect(angleDiff(headingRef(s), 30)).toBeLessThan(1e-9);
      expect(angleDiff(headingRef(orbit(s, 45, 0)), 75)).toBeLessThan(1e-9);
      expect(angleDiff(headingRef(orbit(s, -100, 0)), 290)).toBeLessThan(1e-9);
      expect(tiltRef(orbit(s, 45, 0))).toBeCloseTo(tilt, 9);
    }
  });

  test('orbiting exactly at a pole works (no singularity)', () => {
    const p = orbitFromGlobeView({ lat: 90, lng: 0, altitude: 0, range: 1000, heading: 0, tilt: 50 });
    let s = p;
    for (let i = 0; i < 8; i++) s = orbit(s, 45, 0);
    for (let k = 0; k < 3; k++) expect(Math.abs(s.forward[k] - p.forward[k])).toBeLessThan(1e-12);
    expect(tiltRef(orbit(p, 90, 10))).toBeCloseTo(60, 9);
  });
});
