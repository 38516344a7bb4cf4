import { describe, expect, test } from 'vitest';
import { Ellipsoid } from '@math.gl/geospatial';
import {
  DEFAULT_CLEARANCE, type OrbitState, cameraFromOrbit, clampToGround, clearanceOf, eyeOf, orbit, orbitFromGlobeView,
  panBySurfaceGrab, rayFromPixel, withTilt, zoomTowardCursor,
} from '../../src/core/globe-camera/index';
import { DEG, ELL, dot } from '../support/reference-geometry';

// References: eye heights and lat/lng from math.gl's Ellipsoid; tilt from math.gl's geodetic
// normal. The ground is a synthetic city (blocks up to ~60 m) sampled under the eye, standing
// in for the engine's height probe.

const W = 1000, H = 700, FOV = 45;
const carto = (p: ArrayLike<number>) => {
  const [lng, lat, h] = ELL.cartesianToCartographic([p[0], p[1], p[2]]);
  return { lat, lng, h };
};
const eyeHeight = (s: OrbitState) => carto(eyeOf(s)).h;
const tiltRef = (s: OrbitState) => {
  const n = ELL.geodeticSurfaceNormalCartographic(ELL.cartesianToCartographic([s.center[0], s.center[1], s.center[2]]));
  return Math.acos(Math.min(1, -dot(s.forward, n))) / DEG;
};

function mulberry32(seed: number) {
  return () => {
    seed |= 0; seed = (seed + 0x6d2b79f5) | 0;
    let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** Blocky city: street at 8 m, buildings 8 + 10..55 m on a ~80 m grid (metres above the ellipsoid). */
function groundAt(p: ArrayLike<number>): number {
  const { lat, lng } = carto(p);
  const gx = Math.floor((lng * 111320 * Math.cos(60 * DEG)) / 80), gy = Math.floor((lat * 110540) / 80);
  const h = Math.abs(Math.sin(gx * 12.9898 + gy * 78.233) * 43758.5453) % 1;
  return h < 0.35 ? 8 : 8 + 10 + 45 * h;
}

const start = orbitFromGlobeView({ lat: 60.1699, lng: 24.9384, altitude: 8, range: 300, heading: 20, tilt: 50 });

describe('clampToGround', () => {
  test('random motions with a (sometimes stale, sometimes missing) probe never put the eye below ground + clearance', () => {
    const rnd = mulberry32(20240601);
    let s = start;
    let lastProbe: number | null = groundAt(eyeOf(s));
    let engaged = 0, checked = 0;
    for (let i = 0; i < 1500; i++) {
      const kind = rnd();
      let next: OrbitState;
      let lever: 'range' | 'tilt' = 'range';
      const cam = cameraFromOrbit(s, W, H, FOV);
      if (kind < 0.35) {
        next = zoomTowardCursor(s, Math.exp((rnd() - 0.6) * 1.2), rayFromPixel(cam, rnd() * W, H * (0.3 + 0.7 * rnd())));
      } else if (kind < 0.7) {
        next = orbit(s, (rnd() - 0.5) * 60, (rnd() - 0.35) * 40);
        lever = 'tilt';
      } else {
        const ax = rnd() * W, ay = H * (0.4 + 0.6 * rnd());
        next = panBySurfaceGrab(s, rayFromPixel(cam, ax, ay), rayFromPixel(cam, ax + (rnd() - 0.5) * 300, ay + (rnd() - 0.5) * 300));
      }
      // The probe: usually fresh (under the moved eye), sometimes a frame stale, sometimes absent.
      const r = rnd();
      const probe = r < 0.15 ? null : r < 0.35 ? lastProbe : groundAt(eyeOf(next));
      const clearance = rnd() < 0.5 ? DEFAULT_CLEARANCE : 0.5 + rnd() * 30;
      const out = clampToGround(next, probe, clearance, { lever });
      if (probe === null) {
        expect(out).toBe(next);
      } else {
        checked++;
        // The guarantee, measured with the reference ellipsoid.
        expect(eyeHeight(out), `step ${i}`).toBeGreaterThanOrEqual(probe + clearance - 1e-6);
        if (out !== next) engaged++;
        if (eyeHeight(next) >= probe + clearance + 1e-6) expect(out).toBe(next); // one-sided
        // The lever: orbit keeps the range unless even tilt 0 is too low; zoom/pan keep tilt ≤ 85°.
        if (lever === 'tilt' && tiltRef(out) > 1e-6) expect(out.range).toBe(next.range);
        if (lever === 'range' && tiltRef(next) <= 85) expect(tiltRef(out)).toBeCloseTo(tiltRef(next), 6);
        expect(out.center).toEqual(next.center);
      }
      lastProbe = groundAt(eyeOf(out));
      s = out;
    }
    // The property was exercised, not vacuous.
    expect(checked).toBeGreaterThan(1000);
    expect(engaged).toBeGreaterThan(100);
  });

  test('without the clamp the same motions do go below ground (the property test can fail)', () => {
    let s = start;
    let below = 0;
    const rnd = mulberry32(7);
    for (let i = 0; i < 200; i++) {
      const cam = cameraFromOrbit(s, W, H, FOV);
      s = zoomTowardCursor(s, 0.8, rayFromPixel(cam, W / 2, H * (0.5 + 0.4 * rnd())));
      s = orbit(s, 0, 5);
      if (eyeHeight(s) < groundAt(eyeOf(s)) + DEFAULT_CLEARANCE) below++;
    }
    expect(below).toBeGreaterThan(10);
  });

  test('zoom lever raises the range (the eye rises along the view axis), tilt kept', () => {
    const s = orbitFromGlobeView({ lat: 60.1699, lng: 24.9384, altitude: 8, range: 30, heading: 0, tilt: 60 });
    const ground = 40; // a roof above the eye (eye ≈ 8 + 15 m)
    const out = clampToGround(s, ground, 8);
    expect(out.range).toBeGreaterThan(s.range);
    expect(eyeHeight(out)).toBeGreaterThanOrEqual(48 - 1e-6);
    expect(eyeHeight(out)).toBeLessThan(48 + 1e-3); // just enough, not more
    expect(tiltRef(out)).toBeCloseTo(60, 9);
    expect(out.forward).toEqual(s.forward);
  });

  test('orbit lever caps the tilt where the eye meets the ground, range kept', () => {
    const s = orbitFromGlobeView({ lat: 60.1699, lng: 24.9384, altitude: 8, range: 100, heading: 0, tilt: 80 });
    const ground = 30; // eye at 80° is 8 + 17 m: too low for 30 + 8
    const out = clampToGround(s, ground, 8, { lever: 'tilt' });
    expect(out.range).toBe(100);
    expect(eyeHeight(out)).toBeGreaterThanOrEqual(38 - 1e-6);
    // Flat-ground answer: cos(tilt) = (38 − 8) / 100 (curvature is ~1 mm here).
    expect(tiltRef(out)).toBeCloseTo(Math.acos(30 / 100) / DEG, 3);
    // ... and tilting further stops there: the clamp of a steeper candidate lands on the same tilt.
    const further = clampToGround(orbit(out, 0, 5), ground, 8, { lever: 'tilt' });
    expect(tiltRef(further)).toBeCloseTo(tiltRef(out), 6);
  });

  test('fallbacks: tilt lever with even a top-down view too low raises range; a near-flat view is brought to 85° first', () => {
    const s = orbitFromGlobeView({ lat: 60.1699, lng: 24.9384, altitude: 8, range: 40, heading: 0, tilt: 30 });
    const out = clampToGround(s, 60, 8, { lever: 'tilt' });
    expect(tiltRef(out)).toBeCloseTo(0, 9);
    expect(eyeHeight(out)).toBeGreaterThanOrEqual(68 - 1e-6);
    const flat = withTilt(s, 89.5);
    const o2 = clampToGround(flat, 20, 8);
    expect(tiltRef(o2)).toBeCloseTo(85, 9);
    expect(eyeHeight(o2)).toBeGreaterThanOrEqual(28 - 1e-6);
  });

  test('no data leaves the state alone; clearanceOf reports it', () => {
    const s = orbitFromGlobeView({ lat: 0, lng: 0, altitude: 0, range: 50, heading: 0, tilt: 0 });
    expect(clampToGround(s, null)).toBe(s);
    expect(clampToGround(s, undefined)).toBe(s);
    expect(clampToGround(s, NaN)).toBe(s);
    expect(clearanceOf(s, null)).toBeNull();
    expect(clearanceOf(s, 20)).toBeCloseTo(30, 6);
    expect(clampToGround(s, 20, 8)).toBe(s); // 30 m clear: untouched
    expect(DEFAULT_CLEARANCE).toBe(8);
  });
});
