import { describe, expect, test } from 'vitest';
import { Ellipsoid } from '@math.gl/geospatial';
import {
  type OrbitState, easeInOutCubic, eyeOf, flyTo, orbitFromGlobeView, suggestedFlightMs,
} from '../../src/core/globe-camera/index';
import { DEG, ELL, dot, len, dist, type V3 } from '../support/reference-geometry';

// References: math.gl's Ellipsoid (heights, normals, lat/lng), the haversine ground distance on
// the mean sphere, and plain vector geometry for continuity.

const angle = (a: ArrayLike<number>, b: ArrayLike<number>) => Math.atan2(len([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]), dot(a, b));
const carto = (p: ArrayLike<number>) => {
  const [lng, lat, h] = ELL.cartesianToCartographic([p[0], p[1], p[2]]);
  return { lat, lng, h };
};
function haversine(lat1: number, lng1: number, lat2: number, lng2: number): number {
  const p1 = lat1 * DEG, p2 = lat2 * DEG, dp = (lat2 - lat1) * DEG, dl = (lng2 - lng1) * DEG;
  const h = Math.sin(dp / 2) ** 2 + Math.cos(p1) * Math.cos(p2) * Math.sin(dl / 2) ** 2;
  return 2 * 6371008.8 * Math.asin(Math.sqrt(h));
}
const view = (lat: number, lng: number, altitude: number, range: number, heading: number, tilt: number) =>
  orbitFromGlobeView({ lat, lng, altitude, range, heading, tilt });

const helsinki = view(60.1699, 24.9384, 10, 500, 30, 60);
const newYork = view(40.7484, -73.9857, 5, 800, 200, 45);
const nearby = view(60.1712, 24.9412, 10, 400, 60, 50); // ~200 m away

/** Largest per-step change of eye (m), forward and up (rad) and log range along n samples. */
function maxSteps(path: (t: number) => OrbitState, n: number) {
  let prev = path(0);
  const m = { eye: 0, forward: 0, up: 0, logRange: 0 };
  for (let i = 1; i <= n; i++) {
    const s = path(i / n);
    m.eye = Math.max(m.eye, dist(eyeOf(s), eyeOf(prev)));
    m.forward = Math.max(m.forward, angle(s.forward, prev.forward));
    m.up = Math.max(m.up, angle(s.up, prev.up));
    m.logRange = Math.max(m.logRange, Math.abs(Math.log(s.range / prev.range)));
    prev = s;
  }
  return m;
}

describe('flyTo', () => {
  test.each<[string, OrbitState, OrbitState]>([
    ['Helsinki → New York', helsinki, newYork],
    ['a short hop', helsinki, nearby],
    ['over the north pole', view(75, 10, 0, 3000, 0, 40), view(75, -170, 0, 2000, 90, 20)],
    ['antipodes', view(10, 20, 0, 1e5, 10, 30), view(-10, -160, 0, 1e5, 200, 30)],
    ['turn in place', helsinki, view(60.1699, 24.9384, 10, 500, 350, 10)],
  ])('%s: starts and ends exactly on the states (deep equality)', (_n, from, to) => {
    const path = flyTo(from, to);
    expect(path(1)).toEqual(to);
    for (let k = 0; k < 3; k++) {
      expect(Object.is(path(1).center[k], to.center[k])).toBe(true);
      expect(Object.is(path(1).forward[k], to.forward[k])).toBe(true);
      expect(Object.is(path(1).up[k], to.up[k])).toBe(true);
    }
    expect(Object.is(path(1).range, to.range)).toBe(true);
    expect(path(0)).toEqual(from);
    expect(path(1.5)).toEqual(to);
    expect(path(-0.5)).toEqual(from);
  });

  test.each<[string, OrbitState, OrbitState]>([
    ['Helsinki → New York', helsinki, newYork],
    ['a short hop', helsinki, nearby],
    ['over the north pole', view(75, 10, 0, 3000, 0, 40), view(75, -170, 0, 2000, 90, 20)],
    ['antipodes', view(10, 20, 0, 1e5, 10, 30), view(-10, -160, 0, 1e5, 200, 30)],
    ['heading across north', view(60.1699, 24.9384, 10, 500, 350, 10), view(60.2, 24.9, 10, 500, 10, 10)],
  ])('%s: continuous (steps shrink with the step size, no jump at either end)', (_n, from, to) => {
    const path = flyTo(from, to);
    const a = maxSteps(path, 1000), b = maxSteps(path, 4000);
    // Halving the step halves a Lipschitz path's largest step; a jump would not shrink at all.
    expect(b.eye).toBeLessThan(0.4 * a.eye + 1e-6);
    expect(b.forward).toBeLessThan(0.4 * a.forward + 1e-12);
    expect(b.up).toBeLessThan(0.4 * a.up + 1e-12);
    expect(b.logRange).toBeLessThan(0.4 * a.logRange + 1e-12);
    // Arrival and departure: just before t = 1 the state is already (almost exactly) the target.
    const end = path(1 - 1e-7), start = path(1e-7);
    expect(dist(eyeOf(end), eyeOf(to))).toBeLessThan(1e-3);
    expect(angle(end.forward, to.forward)).toBeLessThan(1e-6);
    expect(angle(end.up, to.up)).toBeLessThan(1e-6);
    expect(dist(eyeOf(start), eyeOf(from))).toBeLessThan(1e-3);
    expect(angle(start.up, from.up)).toBeLessThan(1e-6);
  });

  test('the arc rises with the distance between the centres', () => {
    const peak = (from: OrbitState, to: OrbitState) => {
      const path = flyTo(from, to);
      let m = 0;
      for (let i = 0; i <= 200; i++) m = Math.max(m, path(i / 200).range);
      return m;
    };
    const d = haversine(60.1699, 24.9384, 40.7484, -73.9857);
    const long = peak(helsinki, newYork), short = peak(helsinki, nearby);
    expect(long).toBeGreaterThan(0.5 * d);
    expect(long).toBeLessThan(2 * d);
    expect(short).toBeLessThan(2000);
    expect(short).toBeGreaterThanOrEqual(500 * (1 - 1e-12));
    expect(peak(helsinki, view(59.4370, 24.7536, 0, 500, 0, 45))).toBeLessThan(long); // Tallinn: lower
  });

  test('the centre follows the great circle, stays on its height, and the view stays level', () => {
    const from = view(75, 10, 0, 3000, 0, 40), to = view(75, -170, 0, 2000, 90, 20);
    const path = flyTo(from, to);
    let maxLat = 0;
    let sawFarSide = false;
    for (let i = 1; i < 1000; i++) {
      const s = path(i / 1000);
      const c = carto(s.center);
      maxLat = Math.max(maxLat, c.lat);
      if (Math.abs(c.lng + 170) < 1e-6 && i < 999) sawFarSide = true;
      expect(Math.abs(c.h)).toBeLessThan(1e-5);
      // In the plane of the meridians 10° / -170°: normal (−sin 10°, cos 10°, 0).
      expect(Math.abs(dot(s.center, [-Math.sin(10 * DEG), Math.cos(10 * DEG), 0])) / len(s.center)).toBeLessThan(1e-9);
      const n = ELL.geodeticSurfaceNormalCartographic([c.lng, c.lat, c.h]);
      const r: V3 = [s.forward[1] * s.up[2] - s.forward[2] * s.up[1], s.forward[2] * s.up[0] - s.forward[0] * s.up[2], s.forward[0] * s.up[1] - s.forward[1] * s.up[0]];
      expect(Math.abs(dot(r, n))).toBeLessThan(1e-9);
    }
    expect(maxLat).toBeGreaterThan(89.5); // over the pole, not around it
    expect(sawFarSide).toBe(true);
  });

  test('a heading change from 350° to 10° turns 20° through north, not 340°', () => {
    const from = view(60.1699, 24.9384, 10, 500, 350, 30), to = view(60.1699, 24.9384, 10, 500, 10, 30);
    const path = flyTo(from, to);
    let total = 0;
    let prev = path(0);
    for (let i = 1; i <= 100; i++) {
      const s = path(i / 100);
      total += angle(s.up, prev.up);
      prev = s;
    }
    expect(total).toBeLessThan(25 * DEG);
    expect(total).toBeGreaterThan(15 * DEG);
  });

  test('easing and duration', () => {
    expect(easeInOutCubic(0)).toBe(0);
    expect(easeInOutCubic(1)).toBe(1);
    expect(easeInOutCubic(0.5)).toBeCloseTo(0.5, 15);
    expect(easeInOutCubic(0.01)).toBeLessThan(0.001); // slow start
    const long = suggestedFlightMs(helsinki, newYork), short = suggestedFlightMs(helsinki, nearby);
    expect(long).toBeGreaterThan(short);
    expect(long).toBeLessThanOrEqual(6000);
    expect(short).toBeGreaterThanOrEqual(800);
  });
});
