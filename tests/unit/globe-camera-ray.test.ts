import { describe, expect, test } from 'vitest';
import { Matrix4 } from '@math.gl/core';
import { Ellipsoid } from '@math.gl/geospatial';
import {
  cameraFromOrbit, eyeOf, intersectEllipsoid, intersectSphere, limbPoint, orbitFromGlobeView, rayFromPixel, type Ray,
} from '../../src/core/globe-camera/index';
import { DEG, ELL, dot, len, norm, type V3 } from '../support/reference-geometry';

// References: math.gl's Matrix4.lookAt for the camera rotation, the pinhole model
// (tan(fov/2) · aspect) for pixel directions, math.gl's Ellipsoid heights, and bisection along
// the ray for the first crossing of the surface.

const A = 6378137, B = 6356752.314245179;
const at = (r: Ray, t: number): V3 => [r.origin[0] + t * r.direction[0], r.origin[1] + t * r.direction[1], r.origin[2] + t * r.direction[2]];
const heightRef = (p: ArrayLike<number>) => ELL.cartesianToCartographic([p[0], p[1], p[2]])[2];
const angle = (a: ArrayLike<number>, b: ArrayLike<number>) => Math.atan2(len([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]), dot(a, b));

let seed = 99;
const rnd = () => {
  seed |= 0; seed = (seed + 0x6d2b79f5) | 0;
  let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
  t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
  return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
};

/** Pinhole reference: the world direction of pixel (x, y) from math.gl's lookAt rotation. */
function pixelDirRef(eye: ArrayLike<number>, center: ArrayLike<number>, up: ArrayLike<number>, x: number, y: number, w: number, h: number, fovDeg: number): V3 {
  const v = new Matrix4().lookAt({ eye: [eye[0], eye[1], eye[2]], center: [center[0], center[1], center[2]], up: [up[0], up[1], up[2]] });
  const tan = Math.tan((fovDeg * DEG) / 2);
  const cx = ((2 * x) / w - 1) * tan * (w / h), cy = (1 - (2 * y) / h) * tan;
  // Camera axes are the rows of the view rotation.
  const right: V3 = [v[0], v[4], v[8]], upv: V3 = [v[1], v[5], v[9]], back: V3 = [v[2], v[6], v[10]];
  return norm([cx * right[0] + cy * upv[0] - back[0], cx * right[1] + cy * upv[1] - back[1], cx * right[2] + cy * upv[2] - back[2]]);
}

/** First surface crossing along the ray by bracketing and bisection on math.gl's height. */
function firstHitRef(r: Ray, tMax: number, height = 0): number | null {
  const steps = 20000;
  let prev = 0;
  for (let i = 1; i <= steps; i++) {
    const t = (tMax * i) / steps;
    if (heightRef(at(r, t)) < height) {
      let lo = prev, hi = t;
      for (let k = 0; k < 100; k++) {
        const m = (lo + hi) / 2;
        if (heightRef(at(r, m)) < height) hi = m; else lo = m;
      }
      return (lo + hi) / 2;
    }
    prev = t;
  }
  return null;
}

describe('rayFromPixel', () => {
  const cases: [string, Parameters<typeof orbitFromGlobeView>[0], { near: number; far: number } | undefined][] = [
    ['street level at 5e6 m', { lat: 38, lng: 8, altitude: 0, range: 30, heading: 200, tilt: 80 }, undefined],
    ['drone', { lat: 60.17, lng: 24.94, altitude: 10, range: 300, heading: 45, tilt: 55 }, undefined],
    ['orbit', { lat: 20, lng: 0, altitude: 0, range: 2.2e7, heading: 0, tilt: 0 }, undefined],
    ['fixed near/far', { lat: -33.86, lng: 151.21, altitude: 0, range: 1500, heading: 300, tilt: 30 }, { near: 1, far: 1e6 }],
  ];
  test.each(cases)('%s: starts at the eye and matches the pinhole direction', (_n, view, nearFar) => {
    const W = 1280, H = 720, fov = 50;
    const s = orbitFromGlobeView(view);
    const cam = cameraFromOrbit(s, W, H, fov, undefined, { nearFar });
    for (let k = 0; k < 50; k++) {
      const x = rnd() * W, y = rnd() * H;
      const r = rayFromPixel(cam, x, y);
      expect(r.origin).toEqual([cam.eye[0], cam.eye[1], cam.eye[2]]);
      expect(len(r.direction)).toBeCloseTo(1, 14);
      const ref = pixelDirRef(eyeOf(s), s.center, s.up, x, y, W, H, fov);
      expect(angle(r.direction, ref)).toBeLessThan(1e-9);
    }
  });

  test('the centre pixel looks along forward; y grows downward; CSS size may differ from the matrices', () => {
    const s = orbitFromGlobeView({ lat: 38, lng: 8, altitude: 0, range: 500, heading: 0, tilt: 40 });
    const cam = cameraFromOrbit(s, 1600, 1200); // device pixels
    const r = rayFromPixel(cam, 400, 300, 800, 600); // CSS pixels of the same canvas
    expect(angle(r.direction, s.forward)).toBeLessThan(1e-12);
    const top = rayFromPixel(cam, 400, 0, 800, 600), bottom = rayFromPixel(cam, 400, 600, 800, 600);
    expect(dot(top.direction, s.up)).toBeGreaterThan(0);
    expect(dot(bottom.direction, s.up)).toBeLessThan(0);
  });

  test('the ray through the pixel a point projects to passes through that point (reversed-Z unprojection)', () => {
    const s = orbitFromGlobeView({ lat: 38, lng: 8, altitude: 0, range: 80, heading: 10, tilt: 75 });
    const cam = cameraFromOrbit(s, 800, 600);
    for (let k = 0; k < 50; k++) {
      const p: V3 = [s.center[0] + (rnd() - 0.5) * 400, s.center[1] + (rnd() - 0.5) * 400, s.center[2] + (rnd() - 0.5) * 400];
      const m = cam.viewProj;
      const c = [0, 1, 2, 3].map((i) => m[i] * p[0] + m[4 + i] * p[1] + m[8 + i] * p[2] + m[12 + i]);
      if (c[3] <= 0) continue; // behind the eye
      const x = ((c[0] / c[3] + 1) / 2) * 800, y = ((1 - c[1] / c[3]) / 2) * 600;
      const r = rayFromPixel(cam, x, y);
      const toP: V3 = [p[0] - r.origin[0], p[1] - r.origin[1], p[2] - r.origin[2]];
      expect(angle(r.direction, toP)).toBeLessThan(1e-9);
    }
  });
});

describe('intersectEllipsoid', () => {
  test('known answers: equator, pole, raised surface', () => {
    const h1 = intersectEllipsoid({ origin: [A + 1000, 0, 0], direction: [-1, 0, 0] })!;
    expect(h1.t).toBeCloseTo(1000, 8);
    expect(h1.point[0]).toBeCloseTo(A, 8);
    const h2 = intersectEllipsoid({ origin: [0, 0, B + 500], direction: [0, 0, -1] })!;
    expect(h2.t).toBeCloseTo(500, 8);
    const h3 = intersectEllipsoid({ origin: [0, 0, B + 500], direction: [0, 0, -1] }, 100)!;
    expect(h3.t).toBeCloseTo(400, 8);
    // A chord 1 cm inside the equator's tangent: half-length sqrt(a² − x0²) ≈ 357.16 m. The problem
    // itself is ill-conditioned there: one ulp of the origin (1e-9 m) moves the half-chord by
    // a / 357 × 1e-9 ≈ 2e-5 m, so that is the tolerance.
    const x0 = A - 0.01;
    const h4 = intersectEllipsoid({ origin: [x0, -1e6, 0], direction: [0, 1, 0] })!;
    expect(Math.abs(h4.t - (1e6 - Math.sqrt((A - x0) * (A + x0))))).toBeLessThan(5e-5);
  });

  test('misses, rays pointing away, and an origin inside', () => {
    expect(intersectEllipsoid({ origin: [2 * A, 0, 0], direction: [0, 1, 0] })).toBeNull();
    expect(intersectEllipsoid({ origin: [A + 10, 0, 0], direction: [1, 0, 0] })).toBeNull();
    expect(intersectEllipsoid({ origin: [A + 0.02, -1e6, 0], direction: [0, 1, 0] })).toBeNull(); // passes 2 cm above
    const inside = intersectEllipsoid({ origin: [0, 0, 0], direction: [0, 1, 0] })!;
    expect(inside.t).toBeCloseTo(A, 6);
  });

  test('street level: nearest hit agrees with bisection on math.gl heights to a micrometre', () => {
    for (let k = 0; k < 40; k++) {
      const lat = rnd() * 170 - 85, lng = rnd() * 360 - 180, eyeH = 1.5 + rnd() * 50;
      const o = ELL.cartographicToCartesian([lng, lat, eyeH]) as V3;
      const [up] = [ELL.geodeticSurfaceNormalCartographic([lng, lat, 0]) as V3];
      const east: V3 = norm([-o[1], o[0], 0]);
      const down = 2 + rnd() * 60; // degrees below the horizon
      const d = norm([
        Math.cos(down * DEG) * east[0] - Math.sin(down * DEG) * up[0],
        Math.cos(down * DEG) * east[1] - Math.sin(down * DEG) * up[1],
        Math.cos(down * DEG) * east[2] - Math.sin(down * DEG) * up[2],
      ]);
      const r: Ray = { origin: o, direction: d };
      const hit = intersectEllipsoid(r)!;
      const ref = firstHitRef(r, 4 * eyeH / Math.sin(down * DEG))!;
      expect(Math.abs(hit.t - ref)).toBeLessThan(1e-6);
      expect(Math.abs(heightRef(hit.point))).toBeLessThan(1e-6);
    }
  });

  test('from orbit: hits are on the surface, on the ray, and the ray is outside before them', () => {
    let hits = 0;
    for (let k = 0; k < 200; k++) {
      const o = ELL.cartographicToCartesian([rnd() * 360 - 180, rnd() * 180 - 90, 1e5 + rnd() * 3e7]) as V3;
      // Aim near the Earth's centre, with scatter so that some rays miss.
      const aim: V3 = [(rnd() - 0.5) * 1.6e7, (rnd() - 0.5) * 1.6e7, (rnd() - 0.5) * 1.6e7];
      const r: Ray = { origin: o, direction: norm([aim[0] - o[0], aim[1] - o[1], aim[2] - o[2]]) };
      const hit = intersectEllipsoid(r);
      // Reference for hit/miss: the ray's closest approach, in the ellipsoid's scaled space.
      const os: V3 = [o[0] / A, o[1] / A, o[2] / B], ds: V3 = [r.direction[0] / A, r.direction[1] / A, r.direction[2] / B];
      const tc = -dot(os, ds) / dot(ds, ds);
      const closest = len([os[0] + tc * ds[0], os[1] + tc * ds[1], os[2] + tc * ds[2]]);
      if (Math.abs(closest - 1) < 1e-9) continue; // tangent within rounding: either answer is right
      expect(hit !== null).toBe(closest < 1 && tc > 0);
      if (!hit) continue;
      hits++;
      expect(Math.abs(heightRef(hit.point))).toBeLessThan(1e-5);
      expect(heightRef(at(r, hit.t * (1 - 1e-9) - 1e-3))).toBeGreaterThan(0);
    }
    expect(hits).toBeGreaterThan(40);
  });
});

describe('sphere and limb', () => {
  test('intersectSphere and limbPoint', () => {
    const R = 6.4e6;
    expect(intersectSphere({ origin: [R + 10, 0, 0], direction: [-1, 0, 0] }, R)!.t).toBeCloseTo(10, 7);
    const r: Ray = { origin: [2 * R, 0, 0], direction: [0, 1, 0] };
    expect(intersectSphere(r, R)).toBeNull();
    const l = limbPoint(r, R);
    expect(len(l)).toBeCloseTo(R, 6);
    expect(l[0]).toBeCloseTo(R, 6); // closest approach is at (2R, 0, 0), pushed onto the sphere
  });
});
