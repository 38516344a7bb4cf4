import { describe, expect, test } from 'vitest';
import { Matrix4 } from '@math.gl/core';
import {
  DEFAULT_CAMERA_STATE, LIMITS, type RobotCameraState, applyZoom, eyeOf, switchModel, zoomPivot,
} from '../../src/core/robot-camera/index';
import { DEG, add, dist, dot, scale, sub, type V3 } from '../support/reference-geometry';

// References: the eye from the textbook spherical formula, pixels from math.gl's lookAt +
// perspective (or the hand-written top-down projection). The zoom code is only what is tested.

const W = 1280, H = 800, VP = { width: W, height: H };
const CURSOR = { x: 1010, y: 605 };
const BIG: V3 = [5.1e6, 4.9e6, 0];

function refEye(s: RobotCameraState): V3 {
  const el = (s.model === 'top-down' ? 90 : s.elevation) * DEG, az = s.azimuth * DEG;
  const d = s.model === 'top-down' ? s.orthoHeight / (2 * Math.tan((s.fov * DEG) / 2)) : s.distance;
  return add(s.focal, [Math.cos(el) * Math.cos(az) * d, Math.cos(el) * Math.sin(az) * d, Math.sin(el) * d]);
}

/** Where a fixed-frame point lands on screen, by the reference camera. */
function pixelOf(s: RobotCameraState, p: ArrayLike<number>): { x: number; y: number } {
  const az = s.azimuth * DEG;
  if (s.model === 'top-down') {
    const rel = sub(p, s.focal), hh = s.orthoHeight / 2;
    const sx = dot(rel, [-Math.sin(az), Math.cos(az), 0]) / (hh * (W / H)), sy = dot(rel, [-Math.cos(az), -Math.sin(az), 0]) / hh;
    return { x: ((sx + 1) / 2) * W, y: ((1 - sy) / 2) * H };
  }
  const view = new Matrix4().lookAt({ eye: refEye(s), center: [...s.focal], up: [0, 0, 1] });
  const m = new Matrix4().perspective({ fovy: s.fov * DEG, aspect: W / H, near: 0.01, far: 1e9 }).multiplyRight(view);
  const c = [0, 1, 3].map((r) => m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r]);
  return { x: ((c[0] / c[2] + 1) / 2) * W, y: ((1 - c[1] / c[2]) / 2) * H };
}

const expectUnderCursor = (s: RobotCameraState, p: ArrayLike<number>) => {
  const q = pixelOf(s, p);
  expect(Math.hypot(q.x - CURSOR.x, q.y - CURSOR.y) / H, `pixel (${q.x}, ${q.y})`).toBeLessThan(1e-6);
};

const states: Record<string, RobotCameraState> = {
  orbit: { ...DEFAULT_CAMERA_STATE, focal: [BIG[0], BIG[1], 37.5], distance: 60, azimuth: 123.4, elevation: 31.7 },
  'xy-orbit': { ...DEFAULT_CAMERA_STATE, model: 'xy-orbit', focal: BIG, distance: 80, azimuth: -61.3, elevation: 42.1 },
  'top-down': switchModel({ ...DEFAULT_CAMERA_STATE, focal: [BIG[0], BIG[1], 2], distance: 45, azimuth: 17.9 }, 'top-down'),
};
// A long session: 60 uneven ticks in (to ~1/500 of the distance), then 60 out. (Much closer than
// that, f64's 1e-9 m step at 5e6 m is itself a 1e-6 share of the distance.)
const WHEEL = Array.from({ length: 120 }, (_, i) => (i < 60 ? -1 : 1) * (40 + ((i * 37) % 60)));

describe('zoom to the cursor is a homothety: at 5e6 m the angles stay bit-identical', () => {
  test.each(Object.keys(states))('%s: angles bit-identical, the point under the cursor stays under it', (name) => {
    let s = states[name];
    const p = zoomPivot(s, CURSOR, VP);
    expect(p).not.toBeNull();
    expectUnderCursor(s, p!);
    for (const w of WHEEL) {
      const next = applyZoom(s, w, CURSOR, VP);
      expect(Object.is(next.azimuth, s.azimuth) && Object.is(next.elevation, s.elevation)).toBe(true);
      expect(next.model).toBe(s.model);
      s = next;
      expectUnderCursor(s, p!);
    }
    expect(Object.is(s.azimuth, states[name].azimuth)).toBe(true);
    expect(Object.is(s.elevation, states[name].elevation)).toBe(true);
    if (name === 'xy-orbit') expect(s.focal[2]).toBe(0);
  });

  test('a given point (a depth pick on a rooftop) stays under the cursor; XY-orbit re-pivots to z = 0', () => {
    for (const s0 of [states.orbit, states['xy-orbit']]) {
      let s = s0;
      const ray = sub(zoomPivot(s, CURSOR, VP)!, eyeOf(s));
      const roof = add(eyeOf(s), scale(ray, 0.7)); // 30 % closer than the ground/focal plane
      for (const w of WHEEL) {
        s = applyZoom(s, w, CURSOR, VP, roof);
        expectUnderCursor(s, roof);
        if (s.model === 'xy-orbit') expect(s.focal[2]).toBe(0);
      }
      expect(Object.is(s.azimuth, s0.azimuth) && Object.is(s.elevation, s0.elevation)).toBe(true);
    }
  });

  test('a view-space depth under the cursor gives the point at that depth', () => {
    const s = states.orbit;
    const p = zoomPivot(s, CURSOR, VP, { depth: 25 })!;
    const fwd = sub(s.focal, refEye(s));
    expect(dot(sub(p, refEye(s)), scale(fwd, 1 / Math.hypot(...fwd)))).toBeCloseTo(25, 8);
    expectUnderCursor(s, p);
    expectUnderCursor(applyZoom(s, -300, CURSOR, VP, { depth: 25 }), p);
  });

  test('at the distance limit the zoom stops, and still keeps the point locked', () => {
    let s: RobotCameraState = { ...states.orbit, distance: 0.5 };
    const p = zoomPivot(s, CURSOR, VP)!;
    for (let i = 0; i < 20; i++) s = applyZoom(s, -500, CURSOR, VP, null, { minDistance: 0.05 });
    expect(s.distance).toBe(0.05);
    expectUnderCursor(s, p);
    const o = applyZoom({ ...states['top-down'], orthoHeight: LIMITS.maxDistance / 1.01 }, 500, CURSOR, VP);
    expect(o.orthoHeight).toBe(LIMITS.maxDistance);
  });

  test('a cursor above the horizon in XY-orbit zooms about the focal (no ground hit)', () => {
    const s: RobotCameraState = { ...states['xy-orbit'], elevation: 2 };
    const sky = { x: W / 2, y: 5 };
    expect(zoomPivot(s, sky, VP)).toBeNull();
    const z = applyZoom(s, -100, sky, VP);
    expect(z.focal).toEqual(s.focal);
    expect(z.distance).toBeCloseTo(s.distance * Math.exp(-0.15), 10);
  });

  test('fly: the wheel dollies along the view, angles and distance kept', () => {
    const s: RobotCameraState = { ...states.orbit, model: 'fly' };
    const z = applyZoom(s, -200, CURSOR, VP);
    const moved = sub(refEye(z), refEye(s));
    const fwd = sub(s.focal, refEye(s));
    expect(dist(moved, scale(fwd, 1 - Math.exp(-0.3)))).toBeLessThan(1e-8);
    expect(Object.is(z.azimuth, s.azimuth) && Object.is(z.elevation, s.elevation) && z.distance === s.distance).toBe(true);
  });
});
