import { describe, expect, test } from 'vitest';
import { Matrix4 } from '@math.gl/core';
import {
  MAX_RANGE, MIN_RANGE, type OrbitState, cameraFromOrbit, eyeOf, orbitFromGlobeView, rayFromPixel, zoomTowardCursor,
} from '../../src/core/globe-camera/index';
import { DEG, ELL, dot, type V3 } from '../support/reference-geometry';

// References: the grabbed point comes from the reference pinhole ray (math.gl lookAt) and a
// plain quadratic in the ellipsoid's scaled space; it is projected each step with math.gl's
// lookAt + perspective matrices. The engine's own code is only what is under test: the cursor
// ray the controls cast (rayFromPixel) and zoomTowardCursor.

const A = 6378137, B = 6356752.314245179;
const W = 1280, H = 800, FOV = 45;

function matricesRef(s: OrbitState) {
  const e = eyeOf(s);
  const view = new Matrix4().lookAt({ eye: [e[0], e[1], e[2]], center: [s.center[0], s.center[1], s.center[2]], up: [s.up[0], s.up[1], s.up[2]] });
  const proj = new Matrix4().perspective({ fovy: FOV * DEG, aspect: W / H, near: 0.1, far: 1e9 });
  return { eye: e, view, viewProj: new Matrix4(proj).multiplyRight(view) };
}

function projectRef(s: OrbitState, p: ArrayLike<number>): { x: number; y: number } {
  const m = matricesRef(s).viewProj;
  const c = [0, 1, 3].map((r) => m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r]);
  return { x: ((c[0] / c[2] + 1) / 2) * W, y: ((1 - c[1] / c[2]) / 2) * H };
}

/** The ellipsoid point under pixel (x, y), by the reference camera and a textbook quadratic. */
function groundUnderRef(s: OrbitState, x: number, y: number, height: number): V3 | null {
  const { eye, view } = matricesRef(s);
  const tan = Math.tan((FOV * DEG) / 2);
  const cx = ((2 * x) / W - 1) * tan * (W / H), cy = (1 - (2 * y) / H) * tan;
  const d: V3 = [0, 1, 2].map((i) => cx * view[i * 4] + cy * view[i * 4 + 1] - view[i * 4 + 2]) as V3;
  const a2 = (A + height) ** 2, b2 = (B + height) ** 2;
  const qa = (d[0] ** 2 + d[1] ** 2) / a2 + d[2] ** 2 / b2;
  const qb = 2 * ((eye[0] * d[0] + eye[1] * d[1]) / a2 + (eye[2] * d[2]) / b2);
  const qc = (eye[0] ** 2 + eye[1] ** 2) / a2 + eye[2] ** 2 / b2 - 1;
  const disc = qb * qb - 4 * qa * qc;
  if (disc < 0) return null;
  const t = (-qb - Math.sqrt(disc)) / (2 * qa);
  return t > 0 ? [eye[0] + t * d[0], eye[1] + t * d[1], eye[2] + t * d[2]] : null;
}

const heightRef = (p: ArrayLike<number>) => ELL.cartesianToCartographic([p[0], p[1], p[2]])[2];

function wheel(s: OrbitState, factor: number, x: number, y: number): OrbitState {
  return zoomTowardCursor(s, factor, rayFromPixel(cameraFromOrbit(s, W, H, FOV), x, y));
}

describe('zoom toward the cursor keeps the point under it', () => {
  // Centres whose ECEF coordinates are ~5e6 m (where f32 would have a 0.5 m ulp).
  const cases: [string, Parameters<typeof orbitFromGlobeView>[0], number, number][] = [
    ['lat 38 lng 8, tilted', { lat: 38, lng: 8, altitude: 0, range: 4000, heading: 30, tilt: 55 }, 1010, 620],
    ['Helsinki, raised ground, steep', { lat: 60.17, lng: 24.94, altitude: 15, range: 1200, heading: 250, tilt: 75 }, 300, 520],
    ['lat -40 lng 140, top-down', { lat: -40, lng: 140, altitude: 0, range: 9e4, heading: 0, tilt: 0 }, 150, 90],
    ['from space', { lat: 45, lng: -5, altitude: 0, range: 1.2e7, heading: 10, tilt: 0 }, 800, 300],
  ];

  test.each(cases)('%s: 20 wheel steps in, then 20 out, within 1 px', (_n, view, cx, cy) => {
    let s = orbitFromGlobeView(view);
    expect(Math.max(...s.center.map(Math.abs))).toBeGreaterThan(3.5e6);
    const grabbed = groundUnderRef(s, cx, cy, view.altitude)!;
    expect(grabbed).not.toBeNull();
    for (const factor of [0.8, 1.25]) {
      for (let i = 0; i < 20; i++) {
        const before = s.range;
        s = wheel(s, factor, cx, cy);
        const p = projectRef(s, grabbed);
        expect(Math.hypot(p.x - cx, p.y - cy), `step ${i}, range ${s.range}`).toBeLessThan(1);
        if (before * factor >= MIN_RANGE) expect(s.range).toBeCloseTo(before * factor, 6);
        // Heading/tilt frame stays level.
        const n = ELL.geodeticSurfaceNormalCartographic(ELL.cartesianToCartographic([...s.center]));
        const r: V3 = [s.forward[1] * s.up[2] - s.forward[2] * s.up[1], s.forward[2] * s.up[0] - s.forward[0] * s.up[2], s.forward[0] * s.up[1] - s.forward[1] * s.up[0]];
        expect(Math.abs(dot(r, n))).toBeLessThan(1e-9);
        expect(Math.abs(heightRef(s.center) - view.altitude)).toBeLessThan(1e-5);
      }
    }
  });

  test('a plain range change (no cursor) would not: the test above can fail', () => {
    const s = orbitFromGlobeView(cases[0][1]);
    const grabbed = groundUnderRef(s, 1010, 620, 0)!;
    const z = zoomTowardCursor(s, 0.8, null);
    const p = projectRef(z, grabbed);
    expect(Math.hypot(p.x - 1010, p.y - 620)).toBeGreaterThan(20);
    expect(z.center).toEqual(s.center);
  });
});

describe('range limits', () => {
  test('zooming in stops at ~30 m and out at ~25,000 km', () => {
    let s = orbitFromGlobeView({ lat: 38, lng: 8, altitude: 0, range: 500, heading: 0, tilt: 45 });
    for (let i = 0; i < 60; i++) s = wheel(s, 0.7, 640, 500);
    expect(s.range).toBe(MIN_RANGE);
    expect(MIN_RANGE).toBe(30);
    const again = wheel(s, 0.7, 640, 500);
    expect(again).toBe(s); // at the limit nothing moves
    for (let i = 0; i < 120; i++) s = wheel(s, 1.4, 640, 500);
    expect(s.range).toBe(MAX_RANGE);
    expect(MAX_RANGE).toBe(2.5e7);
  });

  test('a cursor in space past the limb zooms toward the centre of the view', () => {
    const s = orbitFromGlobeView({ lat: 0, lng: 0, altitude: 0, range: 2e7, heading: 0, tilt: 0 });
    expect(groundUnderRef(s, 5, 5, 0)).toBeNull();
    const z = wheel(s, 0.5, 5, 5);
    expect(z.range).toBe(1e7);
    expect(z.center).toEqual(s.center);
    expect(z.forward).toEqual(s.forward);
  });

  test('zooming out with the cursor near the limb: finite and level, then toward the centre once in space', () => {
    // Near the limb keeping the point under the cursor needs large turns (the ground there is
    // foreshortened); when the cursor's ray no longer meets the sphere through the point, the
    // move goes to the ray's limb point (continuous with the exact answer at tangency), and once
    // the cursor is over empty space the zoom is about the centre, as specified.
    let s = orbitFromGlobeView({ lat: 30, lng: 60, altitude: 0, range: 5e6, heading: 0, tilt: 20 });
    let inSpace = 0;
    for (let i = 0; i < 15; i++) {
      const overGlobe = groundUnderRef(s, 640, 60, 0) !== null;
      const next = wheel(s, 1.2, 640, 60);
      for (const v of [...next.center, ...next.forward, ...next.up]) expect(Number.isFinite(v)).toBe(true);
      const n = ELL.geodeticSurfaceNormalCartographic(ELL.cartesianToCartographic([...next.center]));
      const r: V3 = [next.forward[1] * next.up[2] - next.forward[2] * next.up[1], next.forward[2] * next.up[0] - next.forward[0] * next.up[2], next.forward[0] * next.up[1] - next.forward[1] * next.up[0]];
      expect(Math.abs(dot(r, n))).toBeLessThan(1e-9);
      if (!overGlobe) {
        inSpace++;
        expect(next.center).toEqual(s.center);
      }
      s = next;
    }
    expect(inSpace).toBeGreaterThan(5);
    expect(s.range).toBe(MAX_RANGE);
  });
});
