import { describe, expect, test } from 'vitest';
import { Matrix4 } from '@math.gl/core';
import { Ellipsoid } from '@math.gl/geospatial';
import { type GlobeView, cameraFromGlobeView } from '../../src/core/camera';
import { adaptiveNearFar } from '../../src/core/projection';
import {
  type OrbitState, cameraFromOrbit, eyeOf, globeViewFromOrbit, levelState, orbitFromGlobeView, orbitNearFar, tiltOf,
} from '../../src/core/globe-camera/index';
import { DEG, ELL, dot, len, cross, lin, enu, ecefRef, geoRef, type V3 } from '../support/reference-geometry';

// References: textbook ENU formulas, math.gl's Ellipsoid (geodetic <-> ECEF, surface normals)
// and math.gl's Matrix4.lookAt. The engine's own wgs84/enu/mat4 helpers are not used for expectations.


const normalRef = (p: ArrayLike<number>): V3 => {
  const g = ELL.cartesianToCartographic([p[0], p[1], p[2]]);
  return ELL.geodeticSurfaceNormalCartographic(g) as V3;
};
const angleDiff = (a: number, b: number) => Math.abs(((a - b + 540) % 360) - 180);

let seed = 12345;
const rnd = () => {
  // mulberry32
  seed |= 0; seed = (seed + 0x6d2b79f5) | 0;
  let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
  t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
  return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
};

describe('orbitFromGlobeView', () => {
  test.each<[number, number, number, number, number, number]>([
    [47.3769, 8.5417, 408, 1500, 0, 0],
    [38, 8, 0, 2000, 30, 45],
    [-33.86, 151.21, 25, 800, 180, 90],
    [60.17, 24.94, 12, 300, 271, 70],
    [0, -179.5, 0, 2e7, 90, 10],
  ])('pose at (%f, %f, %f m), range %f, heading %f, tilt %f matches the ENU construction', (lat, lng, alt, range, heading, tilt) => {
    const s = orbitFromGlobeView({ lat, lng, altitude: alt, range, heading, tilt });
    const { e, n, u } = enu(lat, lng);
    const h = heading * DEG, t = tilt * DEG;
    const d = lin([Math.sin(h), e], [Math.cos(h), n]); // ground direction faced
    const forward = lin([Math.sin(t), d], [-Math.cos(t), u]);
    const up = lin([Math.cos(t), d], [Math.sin(t), u]);
    const c = ecefRef(lat, lng, alt);
    for (let i = 0; i < 3; i++) {
      expect(Math.abs(s.center[i] - c[i])).toBeLessThan(1e-6);
      expect(Math.abs(s.forward[i] - forward[i])).toBeLessThan(1e-12);
      expect(Math.abs(s.up[i] - up[i])).toBeLessThan(1e-12);
    }
    expect(s.range).toBe(range);
    // Level: the right vector is horizontal at the centre.
    expect(Math.abs(dot(cross(s.forward, s.up), u))).toBeLessThan(1e-12);
  });

  test('gives the same view matrix as math.gl lookAt from the same eye, target and up', () => {
    const v: GlobeView = { lat: 38, lng: 8, altitude: 100, range: 2500, heading: 123, tilt: 60 };
    const s = orbitFromGlobeView(v);
    const cam = cameraFromOrbit(s, 800, 600);
    const eye = eyeOf(s);
    const ref = new Matrix4().lookAt({ eye: [...eye], center: [...s.center], up: [...s.up] });
    for (let i = 0; i < 16; i++) expect(Math.abs(cam.view[i] - ref[i]), `view[${i}]`).toBeLessThan(1e-6 * Math.max(1, Math.abs(ref[i])) );
    // ... and the same matrices as the existing GlobeView camera, so existing scenes look the same.
    const old = cameraFromGlobeView(v, 800, 600);
    for (let i = 0; i < 16; i++) expect(Math.abs(cam.viewProj[i] - old.viewProj[i])).toBeLessThan(1e-9 * Math.max(1, Math.abs(old.viewProj[i])));
  });
});

describe('GlobeView → state → GlobeView', () => {
  test('round trips for random views (away from the exact poles)', () => {
    for (let k = 0; k < 500; k++) {
      const v: GlobeView = {
        lat: rnd() * 179.8 - 89.9, lng: rnd() * 359.9 - 179.9, altitude: rnd() * 9000 - 400,
        range: 10 ** (1 + rnd() * 6.4), heading: rnd() * 359.99, tilt: rnd() * 90,
      };
      const back = globeViewFromOrbit(orbitFromGlobeView(v));
      expect(Math.abs(back.lat - v.lat)).toBeLessThan(1e-9);
      expect(angleDiff(back.lng, v.lng)).toBeLessThan(1e-9);
      expect(Math.abs(back.altitude - v.altitude)).toBeLessThan(1e-6);
      expect(back.range).toBe(v.range);
      expect(angleDiff(back.heading, v.heading)).toBeLessThan(1e-7);
      expect(Math.abs(back.tilt - v.tilt)).toBeLessThan(1e-7);
    }
  });

  test('heading is in [0, 360) and tilt is clamped to [0, 90]', () => {
    const b = globeViewFromOrbit(orbitFromGlobeView({ lat: 10, lng: 20, altitude: 0, range: 100, heading: -30, tilt: 120 }));
    expect(b.heading).toBeCloseTo(330, 9);
    expect(b.tilt).toBeCloseTo(90, 9);
    const c = globeViewFromOrbit(orbitFromGlobeView({ lat: 10, lng: 20, altitude: 0, range: 100, heading: 720, tilt: -5 }));
    expect(angleDiff(c.heading, 0)).toBeLessThan(1e-9);
    expect(c.tilt).toBeCloseTo(0, 9);
  });

  test('tilt 0 keeps the heading (carried by the up vector, not by the view direction)', () => {
    for (const heading of [0, 45, 135, 222, 359]) {
      const back = globeViewFromOrbit(orbitFromGlobeView({ lat: -40, lng: 175, altitude: 0, range: 5000, heading, tilt: 0 }));
      expect(angleDiff(back.heading, heading)).toBeLessThan(1e-9);
    }
  });

  test('at the exact pole the pose survives even though (lng, heading) is re-expressed', () => {
    const v: GlobeView = { lat: 90, lng: 37, altitude: 0, range: 4000, heading: 10, tilt: 30 };
    const s = orbitFromGlobeView(v);
    const s2 = orbitFromGlobeView(globeViewFromOrbit(s));
    for (let i = 0; i < 3; i++) {
      expect(Math.abs(s2.center[i] - s.center[i])).toBeLessThan(1e-6);
      expect(Math.abs(s2.forward[i] - s.forward[i])).toBeLessThan(1e-9);
      expect(Math.abs(s2.up[i] - s.up[i])).toBeLessThan(1e-9);
    }
  });
});

describe('levelState and tilt', () => {
  test('levelState removes roll and keeps the tilt', () => {
    const s = orbitFromGlobeView({ lat: 50, lng: 10, altitude: 0, range: 1000, heading: 40, tilt: 50 });
    // Roll the camera by 10° about its view axis.
    const r = cross(s.forward, s.up), a = 10 * DEG;
    const rolled: OrbitState = { ...s, up: lin([Math.cos(a), s.up], [Math.sin(a), r]) };
    const n = normalRef(s.center);
    expect(Math.abs(dot(cross(rolled.forward, rolled.up), n))).toBeGreaterThan(0.1);
    const l = levelState(rolled);
    expect(Math.abs(dot(cross(l.forward, l.up), n))).toBeLessThan(1e-12);
    expect(Math.acos(-dot(l.forward, n)) / DEG).toBeCloseTo(50, 9);
    expect(tiltOf(l) / DEG).toBeCloseTo(50, 9);
  });
});

describe('cameraFromOrbit near/far', () => {
  const s = orbitFromGlobeView({ lat: 60.17, lng: 24.94, altitude: 5, range: 60, heading: 0, tilt: 60 });
  const eyeH = geoRef(eyeOf(s)).h;

  test('without ground data: adaptive for the eye height, below the clearance over the centre', () => {
    const cam = cameraFromOrbit(s, 640, 480);
    const a = adaptiveNearFar(eyeH);
    expect(cam.far).toBeCloseTo(a.far, 6);
    expect(cam.near).toBeLessThanOrEqual(a.near);
    expect(cam.near).toBeLessThan(eyeH - 5);
  });

  test('a probed roof under the eye pulls near below the clearance over it', () => {
    const roof = eyeH - 2; // 2 m under the eye
    const without = cameraFromOrbit(s, 640, 480);
    const withRoof = cameraFromOrbit(s, 640, 480, 45, undefined, { groundHeight: roof });
    expect(withRoof.near).toBeLessThan(without.near);
    expect(withRoof.near).toBeLessThanOrEqual(0.1 * 2 + 1e-9);
    expect(withRoof.near).toBeGreaterThan(0);
    expect(withRoof.far).toBe(without.far);
    // Ground above the eye (a stale probe) still gives a positive near.
    expect(orbitNearFar(eyeH, 5, eyeH + 50).near).toBeGreaterThan(0);
    // No data changes nothing.
    expect(cameraFromOrbit(s, 640, 480, 45, undefined, { groundHeight: null }).near).toBe(without.near);
    expect(cameraFromOrbit(s, 640, 480, 45, undefined, { groundHeight: NaN }).near).toBe(without.near);
  });

  test('fixed near/far are used as given; the projection is reversed-Z', () => {
    const cam = cameraFromOrbit(s, 640, 480, 45, undefined, { nearFar: { near: 0.5, far: 1e5 } });
    expect(cam.near).toBe(0.5);
    expect(cam.far).toBe(1e5);
    // A point just beyond the near plane along the view axis has depth ≈ 1, the centre less.
    const depth = (p: ArrayLike<number>) => {
      const m = cam.viewProj;
      const z = m[2] * p[0] + m[6] * p[1] + m[10] * p[2] + m[14];
      const w = m[3] * p[0] + m[7] * p[1] + m[11] * p[2] + m[15];
      return z / w;
    };
    const eye = eyeOf(s);
    expect(depth(lin([1, eye], [0.5, s.forward]))).toBeCloseTo(1, 9);
    expect(depth(s.center)).toBeGreaterThan(0);
    expect(depth(s.center)).toBeLessThan(0.05);
  });
});

test('eye is `range` from the centre, opposite to forward', () => {
  const s = orbitFromGlobeView({ lat: 38, lng: 8, altitude: 0, range: 12345, heading: 77, tilt: 33 });
  const e = eyeOf(s);
  const d: V3 = [s.center[0] - e[0], s.center[1] - e[1], s.center[2] - e[2]];
  expect(len(d)).toBeCloseTo(12345, 6);
  expect(dot(d, s.forward) / len(d)).toBeCloseTo(1, 12);
});
