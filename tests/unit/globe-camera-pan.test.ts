import { describe, expect, test } from 'vitest';
import { Matrix4 } from '@math.gl/core';
import { Ellipsoid } from '@math.gl/geospatial';
import {
  type OrbitState, cameraFromOrbit, eyeOf, intersectEllipsoid, orbitFromGlobeView, panBySurfaceGrab, rayFromPixel,
} from '../../src/core/globe-camera/index';
import { DEG, ELL, dot, len, type V3 } from '../support/reference-geometry';

// References: math.gl's Ellipsoid (geodetic normal, heights, lat/lng) and math.gl's lookAt +
// the pinhole model to project points. The right vector is read from the view matrix the engine
// would render with, and compared against math.gl's geodetic normal at the centre.

const W = 1000, H = 700, FOV = 45;
const angle = (a: ArrayLike<number>, b: ArrayLike<number>) => Math.atan2(len([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]), dot(a, b));
const carto = (p: ArrayLike<number>) => {
  const [lng, lat, h] = ELL.cartesianToCartographic([p[0], p[1], p[2]]);
  return { lat, lng, h };
};
const normalRef = (p: ArrayLike<number>): V3 => ELL.geodeticSurfaceNormalCartographic(ELL.cartesianToCartographic([p[0], p[1], p[2]])) as V3;
const angleDiff = (a: number, b: number) => Math.abs(((a - b + 540) % 360) - 180);

let seed = 4242;
const rnd = () => {
  seed |= 0; seed = (seed + 0x6d2b79f5) | 0;
  let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
  t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
  return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
};

/** Pixel of a world point for the camera of `s`: math.gl lookAt + pinhole. */
function projectRef(s: OrbitState, p: ArrayLike<number>): { x: number; y: number } {
  const v = new Matrix4().lookAt({ eye: [...eyeOf(s)] as V3, center: [...s.center] as V3, up: [...s.up] as V3 });
  const q = [0, 1, 2].map((r) => v[r] * p[0] + v[4 + r] * p[1] + v[8 + r] * p[2] + v[12 + r]);
  const tan = Math.tan((FOV * DEG) / 2);
  return { x: ((q[0] / (-q[2] * tan * (W / H)) + 1) / 2) * W, y: ((1 - q[1] / (-q[2] * tan)) / 2) * H };
}

/** Sine of the angle between the rendered camera's right vector and the local horizontal plane. */
function rollOf(s: OrbitState): number {
  const cam = cameraFromOrbit(s, W, H, FOV);
  const right: V3 = [cam.view[0], cam.view[4], cam.view[8]];
  return Math.asin(Math.abs(dot(right, normalRef(s.center))) / len(right));
}

/** Heading of the view by the ENU definition, at the centre (degrees). */
function headingRef(s: OrbitState): number {
  const { lat, lng } = carto(s.center);
  const sp = Math.sin(lat * DEG), cp = Math.cos(lat * DEG), sl = Math.sin(lng * DEG), cl = Math.cos(lng * DEG);
  const e: V3 = [-sl, cl, 0], n: V3 = [-sp * cl, -sp * sl, cp];
  return ((Math.atan2(dot(s.forward, e), dot(s.forward, n)) / DEG) + 360) % 360;
}

function drag(s: OrbitState, ax: number, ay: number, bx: number, by: number): OrbitState {
  const cam = cameraFromOrbit(s, W, H, FOV);
  return panBySurfaceGrab(s, rayFromPixel(cam, ax, ay), rayFromPixel(cam, bx, by));
}

describe('pan across a pole', () => {
  test.each<[string, number, number]>([['north', 80, 0], ['south', -80, 180]])(
    'over the %s pole: straight over it, the horizon level every step',
    (_name, lat0, heading0) => {
      const lng0 = 30;
      let s = orbitFromGlobeView({ lat: lat0, lng: lng0, altitude: 0, range: 3e5, heading: heading0, tilt: 45 });
      // The meridian plane the pan should stay in: normal = east at lng0.
      const planeNormal: V3 = [-Math.sin(lng0 * DEG), Math.cos(lng0 * DEG), 0];
      let crossedAt = -1;
      let maxLat = 0;
      let prev = s;
      for (let i = 0; i < 160; i++) {
        // Drag the ground down the screen: the camera moves the way it faces (toward the pole).
        s = drag(s, W / 2, H / 2 - 60, W / 2, H / 2 + 60);
        expect(rollOf(s)).toBeLessThan(1e-9);
        const c = carto(s.center);
        expect(Math.abs(dot(s.center, planeNormal)) / len(s.center)).toBeLessThan(1e-9);
        expect(Math.abs(c.h)).toBeLessThan(1e-6); // the centre stays on the ellipsoid
        expect(s.range).toBe(3e5);
        maxLat = Math.max(maxLat, Math.abs(c.lat));
        // No jumps: the view turns smoothly from step to step.
        expect(angle(s.forward, prev.forward)).toBeLessThan(0.05);
        if (crossedAt < 0 && angleDiff(c.lng, lng0) > 90) crossedAt = i;
        prev = s;
      }
      expect(crossedAt).toBeGreaterThan(0);
      expect(maxLat).toBeGreaterThan(89.5);
      const end = carto(s.center);
      expect(angleDiff(end.lng, lng0 + 180)).toBeLessThan(1e-6); // now on the far meridian
      expect(Math.abs(end.lat)).toBeLessThan(Math.abs(lat0)); // well past the pole
      // Still facing the way it travels: away from the pole, i.e. heading turned by 180°.
      expect(angleDiff(headingRef(s), heading0 + 180)).toBeLessThan(1e-6);
    },
  );

  test('random drags around a pole keep the view level and finite', () => {
    let s = orbitFromGlobeView({ lat: 89.7, lng: -120, altitude: 0, range: 5e4, heading: 33, tilt: 60 });
    for (let i = 0; i < 300; i++) {
      s = drag(s, rnd() * W, H * (0.4 + 0.6 * rnd()), rnd() * W, H * (0.4 + 0.6 * rnd()));
      expect(rollOf(s)).toBeLessThan(1e-9);
      for (const v of [...s.center, ...s.forward, ...s.up]) expect(Number.isFinite(v)).toBe(true);
    }
  });
});

describe('grab', () => {
  test.each<[string, Parameters<typeof orbitFromGlobeView>[0]]>([
    ['street level at 5e6 m', { lat: 38, lng: 8, altitude: 0, range: 200, heading: 20, tilt: 60 }],
    ['raised centre', { lat: 60.17, lng: 24.94, altitude: 35, range: 800, heading: 300, tilt: 40 }],
    ['globe', { lat: 10, lng: -60, altitude: 0, range: 1.5e7, heading: 0, tilt: 0 }],
  ])('%s: the grabbed ground point stays under the cursor', (_n, view) => {
    let s = orbitFromGlobeView(view);
    let grabbed = 0;
    for (let i = 0; i < 20; i++) {
      const ax = W * (0.2 + 0.6 * rnd()), ay = H * (0.45 + 0.5 * rnd());
      const bx = ax + (rnd() - 0.5) * 200, by = ay + (rnd() - 0.5) * 100;
      const cam = cameraFromOrbit(s, W, H, FOV);
      const hit = intersectEllipsoid(rayFromPixel(cam, ax, ay), carto(s.center).h);
      // Both ends on the globe (zoomed out, some random cursors are in space).
      if (!hit || !intersectEllipsoid(rayFromPixel(cam, bx, by), carto(s.center).h)) continue;
      grabbed++;
      s = panBySurfaceGrab(s, rayFromPixel(cam, ax, ay), rayFromPixel(cam, bx, by));
      const p = projectRef(s, hit.point);
      expect(Math.hypot(p.x - bx, p.y - by)).toBeLessThan(0.01);
      expect(rollOf(s)).toBeLessThan(1e-9);
    }
    expect(grabbed).toBeGreaterThan(10);
  });

  test('tilt and range are kept; a zero drag is a no-op', () => {
    const s0 = orbitFromGlobeView({ lat: 38, lng: 8, altitude: 0, range: 500, heading: 70, tilt: 50 });
    const s1 = drag(s0, 300, 500, 700, 300);
    expect(s1.range).toBe(500);
    expect(Math.acos(-dot(s1.forward, normalRef(s1.center))) / DEG).toBeCloseTo(50, 8);
    expect(len([s1.center[0] - s0.center[0], s1.center[1] - s0.center[1], s1.center[2] - s0.center[2]])).toBeGreaterThan(100);
    const s2 = drag(s0, 400, 400, 400, 400);
    for (let i = 0; i < 3; i++) expect(Math.abs(s2.center[i] - s0.center[i])).toBeLessThan(1e-6);
  });

  test('dragging across the limb and into space is continuous and keeps turning the globe', () => {
    // Sweep the cursor from the middle of the globe out into space. Near the silhouette the
    // grabbed ground moves ever faster per pixel (foreshortening, an integrable singularity), so
    // "no jump" is checked by refinement: the largest turn per step shrinks with the step,
    // which a jump would not.
    const sweep = (dx: number) => {
      let s = orbitFromGlobeView({ lat: 0, lng: 0, altitude: 0, range: 2e7, heading: 0, tilt: 0 });
      let prev = s, maxStep = 0, inSpace = 0;
      for (let x = W / 2; x < W - 1; x += dx) {
        const cam = cameraFromOrbit(s, W, H, FOV);
        const overGlobe = intersectEllipsoid(rayFromPixel(cam, x, H / 2)) !== null;
        s = drag(s, x, H / 2, x + dx, H / 2);
        const step = angle(s.center, prev.center);
        maxStep = Math.max(maxStep, step);
        if (!overGlobe) {
          inSpace++;
          expect(step).toBeGreaterThan(0); // still turning past the limb
        }
        prev = s;
      }
      return { maxStep, inSpace, lng: carto(s.center).lng };
    };
    const coarse = sweep(2), fine = sweep(0.5);
    expect(coarse.inSpace).toBeGreaterThan(20);
    expect(fine.maxStep).toBeLessThan(0.75 * coarse.maxStep);
    expect(coarse.maxStep).toBeLessThan(0.1);
    expect(coarse.lng).toBeLessThan(-5); // the globe turned east under the cursor
    expect(Math.abs(fine.lng - coarse.lng)).toBeLessThan(1); // and the path does not depend on the step
  });
});
