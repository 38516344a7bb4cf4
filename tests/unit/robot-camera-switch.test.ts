import { describe, expect, test } from 'vitest';
import {
  DEFAULT_CAMERA_STATE, type RobotCameraModel, type RobotCameraState, eyeOf, followUpdate, forwardOf, recenterOn,
  robotCameraMatrices, switchModel,
} from '../../src/core/robot-camera/index';
import { dist, dot, type V3 } from '../support/reference-geometry';

const VP = { width: 800, height: 600 };
const BIG: V3 = [5.2e6, -3.9e6, 4.5];
const base: RobotCameraState = { ...DEFAULT_CAMERA_STATE, focal: BIG, distance: 35, azimuth: 63.5, elevation: 28, fov: 50 };

const expectSameView = (a: RobotCameraState, b: RobotCameraState) => {
  const ea = eyeOf(a), eb = eyeOf(b);
  expect(dist(ea, eb) / Math.hypot(...ea), `eye ${ea} vs ${eb}`).toBeLessThan(1e-9);
  expect(dot(forwardOf(a), forwardOf(b))).toBeGreaterThan(1 - 1e-12);
};

describe('switching model keeps the view where the model allows', () => {
  const perspective: RobotCameraModel[] = ['orbit', 'fly'];
  test.each(perspective.flatMap((a) => perspective.map((b) => [a, b])))('%s → %s: same eye, same look, same focal', (a, b) => {
    const s = switchModel({ ...base, model: a }, b);
    expect(s.model).toBe(b);
    expectSameView(s, base);
    expect(s.focal).toEqual(base.focal);
  });

  test('→ XY-orbit: eye and look kept, pivot slid down the view ray onto z = 0', () => {
    for (const from of ['orbit', 'fly'] as const) {
      const s = switchModel({ ...base, model: from }, 'xy-orbit');
      expectSameView(s, base);
      expect(s.focal[2]).toBe(0);
      expect(s.distance).toBeCloseTo(35 + 4.5 / Math.sin((28 * Math.PI) / 180), 8);
    }
  });

  test('→ XY-orbit while looking up: the pivot drops onto the ground, the eye cannot stay', () => {
    const s = switchModel({ ...base, model: 'fly', elevation: -20 }, 'xy-orbit');
    expect(s.elevation).toBe(0);
    expect(s.focal).toEqual([BIG[0], BIG[1], 0]);
  });

  test('→ top-down keeps focal and heading, looks straight down from the same distance, at the same scale', () => {
    const td = switchModel(base, 'top-down');
    expect([td.focal, td.azimuth]).toEqual([base.focal, base.azimuth]);
    expect(dot(forwardOf(td), [0, 0, -1])).toBe(1);
    const eye = eyeOf(td);
    expect(dist(eye, [BIG[0], BIG[1], BIG[2] + 35]) / 5e6).toBeLessThan(1e-15);
    // Same metres per pixel at the focal as the perspective camera looking straight down.
    const down = robotCameraMatrices({ ...base, elevation: 90 }, VP).proj[5] / base.distance;
    const ortho = robotCameraMatrices(td, VP).proj[5];
    expect(ortho / down).toBeCloseTo(1, 12);
  });

  test('top-down → orbit / fly: the straight-down perspective view from the same eye', () => {
    const td = switchModel(base, 'top-down');
    for (const m of ['orbit', 'fly'] as const) {
      const s = switchModel(td, m);
      expect(s.elevation).toBe(90);
      expectSameView(s, td);
      expect(s.distance).toBeCloseTo(35, 10);
    }
  });

  test('top-down → XY-orbit: the pivot below the focal on the ground, eye kept', () => {
    const s = switchModel(switchModel(base, 'top-down'), 'xy-orbit');
    expectSameView(s, switchModel(base, 'top-down'));
    expect(s.focal).toEqual([BIG[0], BIG[1], 0]);
  });
});

describe('follow a TF frame (position only)', () => {
  test('the first update only seeds; later ones move focal and eye by exactly the target delta', () => {
    const s: RobotCameraState = { ...base, focal: [5e6 + 0.25, -3e6 - 0.5, 1.5] };
    const t0: V3 = [5e6 + 10, -3e6 + 4, 0.75];
    const seeded = followUpdate(s, null, t0);
    expect(seeded.state).toBe(s);
    const t1: V3 = [t0[0] + 0.5, t0[1] - 0.125, t0[2] + 0.0625];
    const moved = followUpdate(seeded.state, seeded.previous, t1);
    expect(moved.state.focal).toEqual([s.focal[0] + 0.5, s.focal[1] - 0.125, s.focal[2] + 0.0625]);
    const eye0 = eyeOf(s), eye1 = eyeOf(moved.state);
    expect(Math.abs(eye1[0] - eye0[0] - 0.5) + Math.abs(eye1[1] - eye0[1] + 0.125) + Math.abs(eye1[2] - eye0[2] - 0.0625)).toBeLessThan(3e-9);
    expect([moved.state.azimuth, moved.state.elevation, moved.state.distance]).toEqual([s.azimuth, s.elevation, s.distance]);
    expect(moved.previous).toEqual(t1);
  });

  test('a lookup gap holds the camera and re-seeds: no jump when the frame comes back', () => {
    const a = followUpdate(base, [1, 2, 3], null);
    expect(a).toEqual({ state: base, previous: null });
    const b = followUpdate(a.state, a.previous, [100, 200, 3]);
    expect(b.state).toBe(base);
  });

  test('XY-orbit follows in the plane only; top-down follows in full', () => {
    const xy = switchModel(base, 'xy-orbit');
    const f = followUpdate(xy, [0, 0, 0], [1.5, -2, 9]).state;
    expect(f.focal).toEqual([xy.focal[0] + 1.5, xy.focal[1] - 2, 0]);
    const td = switchModel(base, 'top-down');
    expect(followUpdate(td, [0, 0, 0], [1, 1, 1]).state.focal).toEqual([BIG[0] + 1, BIG[1] + 1, BIG[2] + 1]);
  });

  test('recenter puts the focal on the target (its ground point for XY-orbit), angles and zoom kept', () => {
    const target: V3 = [5.3e6 + 0.1, -3.8e6 + 0.2, 2.3];
    const r = recenterOn(base, target);
    expect(r.focal).toEqual(target);
    expect([r.azimuth, r.elevation, r.distance]).toEqual([base.azimuth, base.elevation, base.distance]);
    expect(recenterOn(switchModel(base, 'xy-orbit'), target).focal).toEqual([target[0], target[1], 0]);
    expect(recenterOn(base, [NaN, 0, 0])).toBe(base);
  });
});
