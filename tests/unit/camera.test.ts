import { describe, expect, test } from 'vitest';
import { Matrix4 } from '@math.gl/core';
import { Ellipsoid } from '@math.gl/geospatial';
import {
  type GlobeView, cameraFromGlobeView, cameraFromLookAt, createCameraMatrices, ecefOf, eyeAltitude, globeViewPose,
} from '../../src/core/camera';
import { adaptiveNearFar } from '../../src/core/projection';
import { DEG, ELL, add, sub, scale, dot, len, lin, enu, ecefRef, geoRef, type V3 } from '../support/reference-geometry';

// References: hand-written ENU formulas, math.gl's Ellipsoid (geodetic <-> ECEF) and math.gl's
// Matrix4.lookAt. Nothing below reuses the engine's own wgs84/enu/mat4 helpers for expectations.





/** Clip coordinates of a world point: viewProj · (p, 1), by hand. */
function clip(m: ArrayLike<number>, p: ArrayLike<number>): [number, number, number, number] {
  const c = [0, 1, 2, 3].map((r) => m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r]);
  return [c[0], c[1], c[2], c[3]];
}
const ndc = (m: ArrayLike<number>, p: ArrayLike<number>) => {
  const [x, y, z, w] = clip(m, p);
  return { x: x / w, y: y / w, z: z / w, w };
};

function expectVec(got: ArrayLike<number>, want: ArrayLike<number>, tol: number) {
  for (let i = 0; i < 3; i++) expect(Math.abs(got[i] - want[i]), `component ${i}: ${got[i]} vs ${want[i]}`).toBeLessThanOrEqual(tol);
}

// [lat, lng, target altitude, range]
const sites: [number, number, number, number][] = [
  [47.3769, 8.5417, 408, 1500],
  [-33.86, 151.21, 0, 2e5],
  [0, 0, 0, 1e7],
  [64.1, -21.9, 50, 30],
  [12, -179.99, -100, 5000],
  [-78.5, 106.9, 3200, 12],
];

const view = (lat: number, lng: number, altitude: number, range: number, heading: number, tilt: number): GlobeView =>
  ({ lat, lng, altitude, range, heading, tilt });

describe('globeViewPose', () => {
  test.each(sites)('tilt 0 looks straight down at (%f, %f, %f m), range %f', (lat, lng, alt, range) => {
    const p = globeViewPose(view(lat, lng, alt, range, 37, 0));
    const { u } = enu(lat, lng);
    expectVec(p.target, ecefRef(lat, lng, alt), 1e-6);
    expectVec(p.forward, scale(u, -1), 1e-12);
    expectVec(p.eye, add(ecefRef(lat, lng, alt), u, range), 1e-6);
    // The eye is on the target's normal, `range` higher.
    const g = geoRef(p.eye);
    expect(g.h).toBeCloseTo(alt + range, 6);
    expect(g.lat).toBeCloseTo(lat, 9);
    expect(g.lng).toBeCloseTo(lng, 9);
  });

  test.each([0, 90, 200, 315])('tilt 0, heading %f: camera up is the heading direction on the ground', (heading) => {
    const [lat, lng] = [47.3769, 8.5417];
    const { e, n } = enu(lat, lng);
    const p = globeViewPose(view(lat, lng, 0, 1000, heading, 0));
    const h = heading * DEG;
    expectVec(p.up, lin([Math.cos(h), n], [Math.sin(h), e]), 1e-12);
  });

  test.each<[number, 'e' | 'n', number]>([[0, 'n', 1], [90, 'e', 1], [180, 'n', -1], [270, 'e', -1]])(
    'tilt 90, heading %f looks along %s × %f (level), up = geodetic up',
    (heading, axis, sign) => {
      const [lat, lng] = [-33.86, 151.21];
      const f = enu(lat, lng);
      const p = globeViewPose(view(lat, lng, 25, 800, heading, 90));
      expectVec(p.forward, scale(f[axis], sign), 1e-12);
      expectVec(p.up, f.u, 1e-12);
      expectVec(p.eye, add(ecefRef(lat, lng, 25), f[axis], -800 * sign), 1e-6);
    },
  );

  test('tilt 45, heading 180: forward is south-and-down, up is south-and-up', () => {
    const [lat, lng] = [10, 20];
    const { n, u } = enu(lat, lng);
    const p = globeViewPose(view(lat, lng, 0, 100, 180, 45));
    const r = Math.SQRT1_2;
    expectVec(p.forward, lin([-r, n], [-r, u]), 1e-12);
    expectVec(p.up, lin([-r, n], [r, u]), 1e-12);
  });

  test('tilt is clamped to [0, 90]', () => {
    const base = view(30, 60, 0, 1000, 45, 0);
    const below = globeViewPose({ ...base, tilt: -20 });
    const zero = globeViewPose(base);
    const above = globeViewPose({ ...base, tilt: 130 });
    const ninety = globeViewPose({ ...base, tilt: 90 });
    expectVec(below.forward, zero.forward, 0);
    expectVec(above.forward, ninety.forward, 0);
    // and the clamp is not a no-op: 0 and 90 really differ.
    expect(dot(zero.forward, ninety.forward)).toBeCloseTo(0, 12);
  });

  test('forward and up are orthonormal and the eye is `range` from the target, for many views', () => {
    let seed = 7;
    const rnd = () => ((seed = (seed * 16807) % 2147483647) / 2147483647);
    for (let k = 0; k < 200; k++) {
      const v = view(rnd() * 178 - 89, rnd() * 360 - 180, rnd() * 9000 - 500, 10 ** (rnd() * 7), rnd() * 360, rnd() * 90);
      const p = globeViewPose(v);
      expect(len(p.forward)).toBeCloseTo(1, 13);
      expect(len(p.up)).toBeCloseTo(1, 13);
      expect(dot(p.forward, p.up)).toBeCloseTo(0, 13);
      // Absolute tolerance: eye and target are ECEF-sized, so their difference carries ~1e-9 m noise.
      expect(Math.abs(len(sub(p.target, p.eye)) - v.range)).toBeLessThan(1e-8 + 1e-14 * v.range);
      // The up vector never points below the local horizon.
      expect(dot(p.up, enu(v.lat, v.lng).u)).toBeGreaterThanOrEqual(-1e-12);
    }
  });
});

describe('cameraFromGlobeView', () => {
  const W = 1600, H = 900;

  test.each(sites)('view matrix equals math.gl lookAt from an independent pose (%f, %f)', (lat, lng, alt, range) => {
    const heading = 33, tilt = 52;
    const h = heading * DEG, t = tilt * DEG;
    const { e, n, u } = enu(lat, lng);
    const fwd = lin([Math.sin(h) * Math.sin(t), e], [Math.cos(h) * Math.sin(t), n], [-Math.cos(t), u]);
    const up = lin([Math.sin(h) * Math.cos(t), e], [Math.cos(h) * Math.cos(t), n], [Math.sin(t), u]);
    const target = ecefRef(lat, lng, alt);
    const eye = add(target, fwd, -range);
    const ref = new Matrix4().lookAt({ eye, center: target, up });
    const c = cameraFromGlobeView(view(lat, lng, alt, range, heading, tilt), W, H);
    for (let i = 0; i < 16; i++) {
      const tol = i >= 12 ? 1e-6 : 1e-12; // translation column holds ECEF-sized numbers
      expect(Math.abs(c.view[i] - ref[i]), `view[${i}]`).toBeLessThanOrEqual(tol);
    }
    expectVec(c.eye, eye, 1e-6);
  });

  test.each(sites)('target at screen centre, depth in (0, 1), near/far adaptive (%f, %f)', (lat, lng, alt, range) => {
    const v = view(lat, lng, alt, range, 120, 35);
    const c = cameraFromGlobeView(v, W, H);
    const target = ecefRef(lat, lng, alt);
    const q = ndc(c.viewProj, target);
    expect(Math.abs(q.x)).toBeLessThan(1e-9);
    expect(Math.abs(q.y)).toBeLessThan(1e-9);
    expect(q.w).toBeGreaterThan(0);
    expect(q.z).toBeGreaterThan(0);
    expect(q.z).toBeLessThan(1);
    // far comes from the eye's height above the ellipsoid (measured here by math.gl); near also
    // stays below the eye's height above the target, which may sit on terrain.
    const hEye = geoRef(c.eye).h;
    expect(c.far).toBeCloseTo(adaptiveNearFar(hEye).far, 3);
    expect(c.near).toBeCloseTo(Math.min(adaptiveNearFar(hEye).near, adaptiveNearFar(hEye - alt).near), 6);
    expect(c.near).toBeLessThan(range);
    expect(c.width).toBe(W);
    expect(c.height).toBe(H);
    expect(c.fovY).toBeCloseTo(45 * DEG, 15);
    expect(Math.abs(eyeAltitude(c) - hEye)).toBeLessThan(1e-6 + 1e-12 * hEye);
  });

  test('reversed-Z: near plane → 1, far plane → 0, beyond far and behind the eye are outside [0, 1]', () => {
    const v = view(47.3769, 8.5417, 408, 1500, 250, 70);
    const c = cameraFromGlobeView(v, W, H);
    const { eye, forward } = globeViewPose(v);
    expect(ndc(c.viewProj, add(eye, forward, c.near)).z).toBeCloseTo(1, 9);
    expect(ndc(c.viewProj, add(eye, forward, c.far)).z).toBeCloseTo(0, 9);
    const mid = ndc(c.viewProj, add(eye, forward, Math.sqrt(c.near * c.far))).z;
    expect(mid).toBeGreaterThan(0);
    expect(mid).toBeLessThan(1);
    const beyond = ndc(c.viewProj, add(eye, forward, c.far * 1.01));
    expect(beyond.w).toBeGreaterThan(0);
    expect(beyond.z).toBeLessThan(0);
    const tooNear = ndc(c.viewProj, add(eye, forward, c.near * 0.5));
    expect(tooNear.z).toBeGreaterThan(1);
    const behind = ndc(c.viewProj, add(eye, forward, -10));
    expect(behind.w).toBeLessThan(0); // clipped by w
    expect(behind.z >= 0 && behind.z <= 1).toBe(false);
  });

  test('field of view and aspect: the frustum edges at the target distance map to ±1', () => {
    const [lat, lng] = [47.3769, 8.5417];
    const range = 1500;
    const { e, n } = enu(lat, lng);
    const c = cameraFromGlobeView(view(lat, lng, 0, range, 0, 0), W, H, 60);
    const target = ecefRef(lat, lng, 0);
    const half = range * Math.tan(30 * DEG);
    const top = ndc(c.viewProj, add(target, n, half)); // heading 0: screen up is north
    expect(top.y).toBeCloseTo(1, 9);
    expect(top.x).toBeCloseTo(0, 9);
    const right = ndc(c.viewProj, add(target, e, half * (W / H))); // screen right is east
    expect(right.x).toBeCloseTo(1, 9);
    expect(right.y).toBeCloseTo(0, 9);
  });

  test('no mirroring: ground ahead appears above the centre, ground to the right appears to the right', () => {
    const [lat, lng, heading] = [-12, 130, 30];
    const h = heading * DEG;
    const { e, n } = enu(lat, lng);
    const c = cameraFromGlobeView(view(lat, lng, 0, 2000, heading, 60), W, H);
    const target = ecefRef(lat, lng, 0);
    const ahead = ndc(c.viewProj, add(target, lin([Math.sin(h), e], [Math.cos(h), n]), 100));
    expect(ahead.y).toBeGreaterThan(0.01);
    expect(Math.abs(ahead.x)).toBeLessThan(1e-9);
    const right = ndc(c.viewProj, add(target, lin([Math.cos(h), e], [-Math.sin(h), n]), 100));
    expect(right.x).toBeGreaterThan(0.01);
    expect(Math.abs(right.y)).toBeLessThan(1e-9);
  });

  test('zoomed in on an elevated target (street level on terrain): the target is not clipped by near', () => {
    // Helsinki street scene at 20 m, zoomed to 2 m; a mountain site at 3200 m viewed from 12 m.
    for (const v of [view(60.16952, 24.95253, 20, 2, 35, 62), view(46.5, 8, 3200, 12, 0, 0), view(46.5, 8, 3200, 40, 0, 89)]) {
      const c = cameraFromGlobeView(v, W, H);
      const q = ndc(c.viewProj, ecefRef(v.lat, v.lng, v.altitude));
      expect(q.z, `${JSON.stringify(v)}: near ${c.near}`).toBeGreaterThan(0);
      expect(q.z, `${JSON.stringify(v)}: near ${c.near}`).toBeLessThan(1);
      expect(c.near).toBeLessThan(v.range);
    }
  });

  test('an explicit near/far overrides the adaptive one; `out` is filled and returned', () => {
    const out = createCameraMatrices();
    const c = cameraFromGlobeView(view(0, 0, 0, 100, 0, 0), 640, 480, 30, out, { near: 2, far: 500 });
    expect(c).toBe(out);
    expect([c.near, c.far]).toEqual([2, 500]);
    const { eye, forward } = globeViewPose(view(0, 0, 0, 100, 0, 0));
    expect(ndc(c.viewProj, add(eye, forward, 2)).z).toBeCloseTo(1, 9);
    expect(ndc(c.viewProj, add(eye, forward, 500)).z).toBeCloseTo(0, 9);
  });
});

describe('cameraFromLookAt', () => {
  // [eye lat, lng, h, target lat, lng, h]
  const cases: [number, number, number, number, number, number][] = [
    [47.3, 8.5, 1500, 47.31, 8.52, 400],
    [-33.9, 151.2, 80, -33.85, 151.3, 0],
    [0.01, 179.999, 300, -0.02, -179.98, 10], // across the antimeridian
    [84, -40, 2e5, 85, -30, 0],
  ];

  test.each(cases)('default up keeps the horizon level (eye %f, %f, %f m)', (la, lo, h, tla, tlo, th) => {
    const eye = ecefRef(la, lo, h);
    const target = ecefRef(tla, tlo, th);
    const c = cameraFromLookAt({ eye, target }, 1280, 720);
    const up = enu(la, lo).u; // geodetic up at the eye
    const right = [c.view[0], c.view[4], c.view[8]];
    const camUp = [c.view[1], c.view[5], c.view[9]];
    const back = [c.view[2], c.view[6], c.view[10]];
    expect(Math.abs(dot(right, up))).toBeLessThan(1e-12);
    expect(dot(camUp, up)).toBeGreaterThan(0); // not upside down
    const d = sub(target, eye);
    expectVec(back, scale(d, -1 / len(d)), 1e-12);
    // Same matrix as math.gl's lookAt with the independently computed up.
    const ref = new Matrix4().lookAt({ eye, center: target, up });
    for (let i = 0; i < 16; i++) expect(Math.abs(c.view[i] - ref[i]), `view[${i}]`).toBeLessThanOrEqual(i >= 12 ? 1e-6 : 1e-12);
    // Target at the centre with a depth inside the frustum.
    const q = ndc(c.viewProj, target);
    expect(Math.abs(q.x)).toBeLessThan(1e-9);
    expect(Math.abs(q.y)).toBeLessThan(1e-9);
    expect(q.z).toBeGreaterThan(0);
    expect(q.z).toBeLessThan(1);
    expectVec(c.eye, eye, 0);
    expect(eyeAltitude(c)).toBeCloseTo(h, 6);
    expect(c.far).toBeCloseTo(adaptiveNearFar(h).far, 3);
    expect(c.near).toBeCloseTo(Math.min(adaptiveNearFar(h).near, adaptiveNearFar(h - th).near), 6);
  });

  test('an explicit up is honoured', () => {
    const eye = ecefRef(47.3, 8.5, 1500);
    const target = ecefRef(47.31, 8.52, 400);
    const c = cameraFromLookAt({ eye, target, up: [0, 0, 1] }, 800, 600);
    const right = [c.view[0], c.view[4], c.view[8]];
    expect(Math.abs(dot(right, [0, 0, 1]))).toBeLessThan(1e-12);
    // ...and differs from the default (geodetic) up here.
    const dflt = cameraFromLookAt({ eye, target }, 800, 600);
    expect(Math.abs(dot([dflt.view[0], dflt.view[4], dflt.view[8]], [0, 0, 1]))).toBeGreaterThan(1e-3);
  });

  test.each([[30, 40], [47.3, 8.5], [-10, 100], [60.16952, 24.95253]])(
    'looking straight down at (%f, %f) (default up ∥ view direction up to rounding): still a rigid camera',
    (lat, lng) => {
      const eye = ecefRef(lat, lng, 1000);
      const target = ecefRef(lat, lng, 0);
      const c = cameraFromLookAt({ eye, target }, 800, 600);
      expect(Array.from(c.viewProj).every(Number.isFinite)).toBe(true);
      const rows = [0, 1, 2].map((r) => [c.view[r], c.view[4 + r], c.view[8 + r]]);
      for (const r of rows) expect(len(r)).toBeCloseTo(1, 12);
      for (const [i, j] of [[0, 1], [0, 2], [1, 2]]) expect(Math.abs(dot(rows[i], rows[j]))).toBeLessThan(1e-12);
      const q = ndc(c.viewProj, target);
      expect(Math.abs(q.x)).toBeLessThan(1e-9);
      expect(Math.abs(q.y)).toBeLessThan(1e-9);
      expect(q.z).toBeGreaterThan(0);
      expect(q.z).toBeLessThan(1);
    },
  );

  test('explicit near/far and fov are used', () => {
    const eye = ecefRef(0, 0, 100);
    const target = ecefRef(0, 0.001, 0);
    const c = cameraFromLookAt({ eye, target }, 400, 400, 90, undefined, { near: 1, far: 1000 });
    expect([c.near, c.far]).toEqual([1, 1000]);
    expect(c.fovY).toBeCloseTo(Math.PI / 2, 15);
    expect(c.proj[5]).toBeCloseTo(1, 12); // cot(45°)
  });
});

describe('ecefOf / eyeAltitude', () => {
  test('ecefOf matches math.gl cartographicToCartesian', () => {
    for (const [lat, lng, h] of [[0, 0, 0], [47.3769, 8.5417, 408], [-89.5, -170, 1e4], [90, 0, 0], [12, 181, -50]]) {
      const p = ecefOf(lat, lng, h);
      expect(Array.isArray(p)).toBe(true);
      expect(p).toHaveLength(3);
      expectVec(p, ecefRef(lat, lng, h), 1e-7);
    }
    expectVec(ecefOf(10, 20), ecefRef(10, 20, 0), 1e-7);
    expect(ecefOf(0, 0)).toEqual([6378137, 0, 0]);
  });

  test('eyeAltitude is the height of the eye above the ellipsoid', () => {
    const c = createCameraMatrices();
    c.eye.set(ecefRef(-20, 33, 12345.678));
    expect(eyeAltitude(c)).toBeCloseTo(12345.678, 6);
    c.eye.set([0, 0, 6356752.314245179 + 10]); // above the north pole (b + 10)
    expect(eyeAltitude(c)).toBeCloseTo(10, 6);
  });
});
