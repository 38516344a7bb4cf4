import { describe, expect, test } from 'vitest';
import {
  DEFAULT_CAMERA_STATE, type RobotCameraState, applyFlyKeys, applyFlyLook, applyOrbitDrag, applyPan, applyZoom, eyeOf,
  followShift, forwardOf, robotCameraMatrices, switchModel,
} from '../../src/core/robot-camera/index';
import { DEG, dist, dot, norm, scale, sub, type V3 } from '../support/reference-geometry';

// References: hand-computed positions for axis-aligned views (fov 90°, so one pixel is a round
// number of metres) and plain vector algebra.

const H = 400, VP = { width: 600, height: H };
const st = (o: Partial<RobotCameraState>): RobotCameraState => ({ ...DEFAULT_CAMERA_STATE, ...o });
const close = (a: ArrayLike<number>, b: ArrayLike<number>, tol: number) =>
  Array.from(a).forEach((v, i) => expect(Math.abs(v - b[i]), `component ${i}: ${v} vs ${b[i]}`).toBeLessThanOrEqual(tol));

function pixelOf(s: RobotCameraState, p: V3): [number, number] {
  const m = robotCameraMatrices(s, VP).viewProj;
  const c = [0, 1, 3].map((r) => m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r]);
  return [((c[0] / c[2] + 1) / 2) * VP.width, ((1 - c[1] / c[2]) / 2) * H];
}

describe('orbit drag', () => {
  test('half a viewport height turns the eye 90° clockwise; a quarter raises it 45°', () => {
    const s = applyOrbitDrag(st({ azimuth: 0, elevation: 0 }), H / 2, H / 4, VP);
    expect(s.azimuth).toBe(-90);
    expect(s.elevation).toBe(45);
    close(eyeOf({ ...s, focal: [0, 0, 0], distance: Math.SQRT2 }), [0, -1, 1], 1e-15);
  });
  test('elevation clamps at straight down (orbit: straight up too; XY-orbit: at the ground)', () => {
    expect(applyOrbitDrag(st({ elevation: 80 }), 0, H, VP).elevation).toBe(90);
    expect(applyOrbitDrag(st({ elevation: -80 }), 0, -H, VP).elevation).toBe(-90);
    expect(applyOrbitDrag(st({ model: 'xy-orbit', elevation: 10 }), 0, -H, VP).elevation).toBe(0);
  });
  test('top-down turns its heading only; fly looks around its eye', () => {
    const td = switchModel(st({ focal: [3, 4, 0] }), 'top-down');
    const t = applyOrbitDrag(td, 100, 100, VP);
    expect([t.azimuth, t.elevation, t.focal]).toEqual([td.azimuth - 45, 90, td.focal]);
    const fly = st({ model: 'fly', focal: [5e6, 5e6, 2] });
    const f = applyOrbitDrag(fly, 37, -21, VP);
    expect(dist(eyeOf(f), eyeOf(fly)) / 5e6).toBeLessThan(1e-15);
  });
});

describe('pan', () => {
  test('orbit, fov 90° from +x: a drag of H/20 px right slides the camera 1 m along -y', () => {
    const s = applyPan(st({ focal: [0, 0, 0], azimuth: 0, elevation: 0, distance: 10, fov: 90 }), H / 20, -H / 10, VP);
    close(s.focal, [0, -1, -2], 1e-14);
  });
  test.each(['orbit', 'fly', 'top-down'] as const)('%s: the point at the focal follows the cursor', (model) => {
    const s = switchModel(st({ focal: [5e6, 2e6, 7], azimuth: 41, elevation: 33, distance: 20 }), model);
    const moved = applyPan(s, 13, -29, VP);
    const [x, y] = pixelOf(moved, [...s.focal]);
    close([x, y], [VP.width / 2 + 13, H / 2 - 29], 1e-6);
  });
  test('XY-orbit slides on the ground; looking straight down the grabbed ground point follows exactly', () => {
    const s = st({ model: 'xy-orbit', focal: [5e6, 2e6, 0], azimuth: 41, elevation: 90, distance: 20 });
    const moved = applyPan(s, 13, -29, VP);
    expect(moved.focal[2]).toBe(0);
    close(pixelOf(moved, [...s.focal]), [VP.width / 2 + 13, H / 2 - 29], 1e-6);
    const tilted = applyPan({ ...s, elevation: 30 }, 0, 10, VP);
    expect(tilted.focal[2]).toBe(0);
    // Screen-down pulls the ground toward the viewer: the camera moves forward (1 / sin 30° = 2×).
    const step = sub(tilted.focal, s.focal);
    close(step, scale(norm([-Math.cos(41 * DEG), -Math.sin(41 * DEG), 0]), (2 * 20 * Math.tan(22.5 * DEG) * 10 / H) * 2), 1e-8);
  });
});

describe('XY-orbit: the pivot never leaves z = 0', () => {
  test('through a long mixed session', () => {
    let s = switchModel(st({ focal: [5e6, -4e6, 12], elevation: 35 }), 'xy-orbit');
    let seed = 7;
    const rnd = () => ((seed = (seed * 16807) % 2147483647) / 2147483647) * 2 - 1;
    for (let i = 0; i < 400; i++) {
      const k = i % 6;
      if (k === 0) s = applyOrbitDrag(s, 80 * rnd(), 80 * rnd(), VP);
      else if (k === 1) s = applyPan(s, 50 * rnd(), 50 * rnd(), VP);
      else if (k === 2) s = applyZoom(s, 200 * rnd(), { x: 300 + 290 * rnd(), y: 200 + 190 * rnd() }, VP);
      else if (k === 3) s = applyFlyKeys(s, ['KeyW', 'KeyE', rnd() > 0 ? 'KeyA' : 'KeyS'], 16);
      else if (k === 4) s = applyFlyLook(s, 30 * rnd(), 30 * rnd(), VP);
      else s = followShift(s, [rnd(), rnd(), 5 * rnd()]);
      expect(s.focal[2]).toBe(0);
      expect(s.elevation).toBeGreaterThanOrEqual(0);
      expect(s.model).toBe('xy-orbit');
    }
  });
});

describe('fly', () => {
  const s = st({ model: 'fly', focal: [5e6, 5e6, 3], azimuth: 210, elevation: 20, distance: 8 });
  const look = forwardOf(s);
  test('W for one second at 2 m/s moves the eye 2 m along the look direction (3D)', () => {
    const m = applyFlyKeys(s, ['KeyW'], 1000, { speed: 2 });
    close(sub(eyeOf(m), eyeOf(s)), scale(look, 2), 1e-8);
    expect([m.azimuth, m.elevation, m.distance]).toEqual([s.azimuth, s.elevation, s.distance]);
  });
  test('horizontal: W walks along the ground heading; A/D strafe level; Q/E move along z', () => {
    const heading = norm([look[0], look[1], 0]);
    close(sub(eyeOf(applyFlyKeys(s, ['KeyW'], 500, { speed: 2, horizontal: true })), eyeOf(s)), heading, 1e-8);
    const right: V3 = [heading[1], -heading[0], 0];
    close(sub(eyeOf(applyFlyKeys(s, ['KeyD'], 500, { speed: 2 })), eyeOf(s)), right, 1e-8);
    close(sub(eyeOf(applyFlyKeys(s, ['KeyA', 'KeyE'], 500, { speed: 2 })), eyeOf(s)), [-right[0], -right[1], 1], 1e-8);
    expect(applyFlyKeys(s, ['KeyW', 'KeyS'], 500)).toBe(s);
  });
  test('speed scales with the distance by default, Shift is 4× faster', () => {
    close(sub(eyeOf(applyFlyKeys(s, ['KeyQ'], 250)), eyeOf(s)), [0, 0, -2], 1e-8);
    close(sub(eyeOf(applyFlyKeys(s, ['KeyQ', 'ShiftLeft'], 250)), eyeOf(s)), [0, 0, -8], 1e-8);
  });
  test('mouse look turns about the eye: right looks right, up looks up', () => {
    const m = applyFlyLook(s, H / 2, -H / 18, VP);
    expect(dist(eyeOf(m), eyeOf(s)) / 5e6).toBeLessThan(1e-15);
    const f = forwardOf(m);
    // 90° right of the old heading, level with the ground... and 10° further up.
    const headingOld = norm([look[0], look[1], 0]);
    expect(dot(norm([f[0], f[1], 0]), [headingOld[1], -headingOld[0], 0])).toBeCloseTo(1, 12);
    expect(Math.asin(f[2]) / DEG).toBeCloseTo(Math.asin(look[2]) / DEG + 10, 10);
  });
});
