import { describe, expect, test } from 'vitest';
import { Ellipsoid } from '@math.gl/geospatial';
import { type GlobeView, cameraFromGlobeView } from '../../src/core/camera';
import { orbitView, panView, zoomView } from '../../src/core/camera-motion';

// References: the haversine distance and initial bearing on a sphere of radius WGS84 a
// (the ground model panView documents), math.gl's ellipsoid for a ground-truth cross-check,
// and the camera's projection for "the dragged ground follows the pointer".

const A = 6378137;
const DEG = Math.PI / 180;

const base: GlobeView = { lat: 47.3769, lng: 8.5417, altitude: 408, range: 1500, heading: 0, tilt: 0 };

function haversine(lat1: number, lng1: number, lat2: number, lng2: number): number {
  const p1 = lat1 * DEG, p2 = lat2 * DEG, dp = (lat2 - lat1) * DEG, dl = (lng2 - lng1) * DEG;
  const h = Math.sin(dp / 2) ** 2 + Math.cos(p1) * Math.cos(p2) * Math.sin(dl / 2) ** 2;
  return 2 * A * Math.asin(Math.sqrt(h));
}

/** Initial great-circle bearing from 1 to 2, degrees clockwise from north in [0, 360). */
function bearing(lat1: number, lng1: number, lat2: number, lng2: number): number {
  const p1 = lat1 * DEG, p2 = lat2 * DEG, dl = (lng2 - lng1) * DEG;
  const y = Math.sin(dl) * Math.cos(p2);
  const x = Math.cos(p1) * Math.sin(p2) - Math.sin(p1) * Math.cos(p2) * Math.cos(dl);
  return ((Math.atan2(y, x) / DEG) % 360 + 360) % 360;
}

/** Smallest difference between two compass angles, degrees. */
const angleDiff = (a: number, b: number) => Math.abs(((a - b + 540) % 360) - 180);

describe('zoomView', () => {
  test('scales the range and keeps everything else', () => {
    const v = zoomView(base, 0.5);
    expect(v.range).toBe(750);
    expect({ ...v, range: base.range }).toEqual(base);
    expect(base.range).toBe(1500); // input untouched
    expect(zoomView(base, 3).range).toBe(4500);
  });

  test('clamps to [minRange, maxRange] (defaults 1 m and 5e7 m)', () => {
    expect(zoomView({ ...base, range: 1.5 }, 0.1).range).toBe(1);
    expect(zoomView({ ...base, range: 4e7 }, 2).range).toBe(5e7);
    expect(zoomView(base, 0.001, 100).range).toBe(100);
    expect(zoomView(base, 10, 1, 2000).range).toBe(2000);
    expect(zoomView({ ...base, range: 1 }, 1).range).toBe(1);
  });
});

describe('orbitView', () => {
  test.each([
    [350, 20, 10], [10, -30, 340], [0, 720, 0], [0, -725, 355], [359, 1, 0], [180, 0, 180], [90, -90, 0],
  ])('heading %f + %f wraps to %f', (h, dh, want) => {
    const v = orbitView({ ...base, heading: h }, dh, 0);
    expect(v.heading).toBeCloseTo(want, 9);
    expect(v.heading).toBeGreaterThanOrEqual(0);
    expect(v.heading).toBeLessThan(360);
  });

  test('a tiny negative heading wraps into [0, 360), not onto 360', () => {
    // 10 - 10.000000000000002 = -1.8e-15; adding 360 to that rounds to exactly 360.
    for (const [h, dh] of [[10, -10.000000000000002], [0, -1e-14], [0, -360]]) {
      const v = orbitView({ ...base, heading: h }, dh, 0);
      expect(v.heading, `${h} + ${dh}`).toBeGreaterThanOrEqual(0);
      expect(v.heading, `${h} + ${dh}`).toBeLessThan(360);
      expect(angleDiff(v.heading, 0)).toBeLessThan(1e-9);
    }
  });

  test('a long random walk of orbit steps stays in [0, 360) and tracks the summed angle', () => {
    let seed = 3;
    const rnd = () => ((seed = (seed * 16807) % 2147483647) / 2147483647);
    let v = { ...base, heading: 0 };
    let sum = 0;
    for (let k = 0; k < 5000; k++) {
      const d = (rnd() - 0.5) * 400;
      sum += d;
      v = orbitView(v, d, 0);
      expect(v.heading).toBeGreaterThanOrEqual(0);
      expect(v.heading).toBeLessThan(360);
    }
    // Compare as directions (independent of where the wrap happens).
    expect(Math.cos(v.heading * DEG)).toBeCloseTo(Math.cos(sum * DEG), 9);
    expect(Math.sin(v.heading * DEG)).toBeCloseTo(Math.sin(sum * DEG), 9);
  });

  test('tilt is clamped to [0, 89]', () => {
    expect(orbitView({ ...base, tilt: 45 }, 0, 10).tilt).toBe(55);
    expect(orbitView({ ...base, tilt: 80 }, 0, 20).tilt).toBe(89);
    expect(orbitView({ ...base, tilt: 5 }, 0, -10).tilt).toBe(0);
    expect(orbitView({ ...base, tilt: 89 }, 0, 0).tilt).toBe(89);
  });

  test('keeps the looked-at point and range', () => {
    const v = orbitView(base, 30, 20);
    expect([v.lat, v.lng, v.altitude, v.range]).toEqual([base.lat, base.lng, base.altitude, base.range]);
  });
});

describe('panView', () => {
  const M = 2; // metres per pixel

  // [heading, dx, dy, expected bearing of the target's motion]
  // Grab-the-ground: dragging down (+dy) moves the target forward (the heading direction, which
  // is screen-up), dragging right (+dx) moves it against screen-right (heading + 90).
  const moves: [number, number, number, number][] = [
    [0, 0, 100, 0], [0, 100, 0, 270], [0, 0, -100, 180], [0, -100, 0, 90],
    [90, 0, 100, 90], [90, 100, 0, 0], [90, 0, -100, 270], [90, -100, 0, 180],
    [180, 0, 100, 180], [180, 100, 0, 90],
    [270, 0, 100, 270], [270, 100, 0, 180],
    [30, 0, 100, 30], [30, 100, 0, 300],
  ];

  test.each(moves)('heading %f, drag (%f, %f) px moves the target 200 m on bearing %f', (heading, dx, dy, want) => {
    const v0 = { ...base, heading };
    const v = panView(v0, dx, dy, M);
    const d = haversine(v0.lat, v0.lng, v.lat, v.lng);
    // 1e-5 relative: panView steps lat and lng separately in the local tangent plane.
    expect(Math.abs(d - Math.hypot(dx, dy) * M)).toBeLessThan(2e-3);
    expect(angleDiff(bearing(v0.lat, v0.lng, v.lat, v.lng), want)).toBeLessThan(0.01);
    expect([v.altitude, v.range, v.heading, v.tilt]).toEqual([v0.altitude, v0.range, v0.heading, v0.tilt]);
  });

  test('heading 0, +dy: moves due north by dy · m metres (lng unchanged)', () => {
    const v = panView(base, 0, 250, 0.4);
    expect(v.lng).toBeCloseTo(base.lng, 12);
    expect(v.lat).toBeGreaterThan(base.lat);
    expect(haversine(base.lat, base.lng, v.lat, v.lng)).toBeCloseTo(100, 6);
    // On the real ellipsoid the spherical step is within 1 % of the intended distance.
    const p = Ellipsoid.WGS84.cartographicToCartesian([base.lng, base.lat, 0]);
    const q = Ellipsoid.WGS84.cartographicToCartesian([v.lng, v.lat, 0]);
    const chord = Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
    expect(Math.abs(chord - 100)).toBeLessThan(1);
  });

  test.each([0, 35, 90, 200, 300])('heading %f, tilt 0: the grabbed ground point follows the pointer', (heading) => {
    const W = 1200, H = 800, fov = 45;
    const v0: GlobeView = { ...base, altitude: 0, heading, range: 3000 };
    const mpp = (2 * v0.range * Math.tan((fov / 2) * DEG)) / H; // ground metres per pixel at tilt 0
    const [dx, dy] = [60, -40];
    const v = panView(v0, dx, dy, mpp);
    const c = cameraFromGlobeView(v, W, H, fov);
    const old = Ellipsoid.WGS84.cartographicToCartesian([v0.lng, v0.lat, 0]);
    const m = c.viewProj;
    const cl = [0, 1, 3].map((r) => m[r] * old[0] + m[4 + r] * old[1] + m[8 + r] * old[2] + m[12 + r]);
    const px = ((cl[0] / cl[2] + 1) / 2) * W - W / 2;
    const py = ((1 - cl[1] / cl[2]) / 2) * H - H / 2; // CSS pixels, y down
    // Within 1 % of the drag: panView steps on a sphere of radius a, the ground is the ellipsoid.
    expect(Math.hypot(px - dx, py - dy)).toBeLessThan(0.01 * Math.hypot(dx, dy) + 0.05);
  });

  test('longitude wraps across ±180', () => {
    const east = panView({ ...base, lat: 0, lng: 179.9999, heading: 90 }, 0, 25, 2); // 50 m east
    expect(east.lng).toBeLessThan(-179.99);
    expect(east.lng).toBeGreaterThanOrEqual(-180);
    expect(haversine(0, 179.9999, east.lat, east.lng)).toBeCloseTo(50, 4);
    const west = panView({ ...base, lat: 10, lng: -179.9999, heading: 0 }, 25, 0, 2); // 50 m west
    expect(west.lng).toBeGreaterThan(179.99);
    expect(west.lng).toBeLessThan(180);
    expect(haversine(10, -179.9999, west.lat, west.lng)).toBeCloseTo(50, 4);
    expect(angleDiff(bearing(10, -179.9999, west.lat, west.lng), 270)).toBeLessThan(0.01);
  });

  test('latitude is clamped short of the poles', () => {
    expect(panView({ ...base, lat: 89.8 }, 0, 1e5, 1).lat).toBe(89.9);
    expect(panView({ ...base, lat: -89.8 }, 0, -1e5, 1).lat).toBe(-89.9);
  });

  test('no drag, no move', () => {
    const v = panView(base, 0, 0, 5);
    expect(v.lat).toBe(base.lat);
    expect(v.lng).toBeCloseTo(base.lng, 12); // the ±180 wrap may round in the last bit
    expect({ ...v, lng: base.lng }).toEqual(base);
  });
});
