import { describe, expect, test } from 'vitest';
import { Matrix4 } from '@math.gl/core';
import {
  DEFAULT_CAMERA_STATE, type RobotCameraState, cameraInEcef, createRobotCameraMatrices, eyeOf, eyeRelativeClip,
  eyeRelativeViewPosition, forwardOf, robotCameraMatrices, robotRayFromPixel, robotViewMatrix,
} from '../../src/core/robot-camera/index';
import { DEG, add, dist, dot, norm, sub, type V3 } from '../support/reference-geometry';

// References: hand-computed eyes for simple angles, math.gl's Matrix4.lookAt / perspective /
// ortho for the matrices, and plain vector algebra. The camera code is only what is under test.

const VP = { width: 800, height: 600 };
const st = (o: Partial<RobotCameraState>): RobotCameraState => ({ ...DEFAULT_CAMERA_STATE, ...o });
const close = (a: ArrayLike<number>, b: ArrayLike<number>, tol: number) =>
  Array.from(a).forEach((v, i) => expect(Math.abs(v - b[i]), `component ${i}: ${v} vs ${b[i]}`).toBeLessThanOrEqual(tol));

describe('eye position from the angles', () => {
  test('azimuth 0, elevation 45°, distance √2: eye one metre out along +x and one up', () => {
    const e = eyeOf(st({ focal: [2, 3, 4], azimuth: 0, elevation: 45, distance: Math.SQRT2 }));
    close(e, [3, 3, 5], 1e-15 * 8);
  });
  test('azimuth 90: eye on +y; azimuth 180, elevation 0: eye on -x', () => {
    close(eyeOf(st({ focal: [0, 0, 0], azimuth: 90, elevation: 0, distance: 5 })), [0, 5, 0], 0);
    close(eyeOf(st({ focal: [1, 1, 1], azimuth: 180, elevation: 0, distance: 2 })), [-1, 1, 1], 0);
  });
  test('elevation 90 (and top-down) look exactly straight down', () => {
    close(forwardOf(st({ elevation: 90, azimuth: 37 })), [0, 0, -1], 0);
    const td = st({ model: 'top-down', elevation: 90, azimuth: 37, focal: [1, 2, 3], orthoHeight: 2 * Math.tan(22.5 * DEG) * 7 });
    close(eyeOf(td), [1, 2, 10], 1e-14);
  });
});

describe('view and projection matrices', () => {
  // At 5e6 m math.gl's lookAt itself loses ~1e-11 to eye − centre; it is the reference, so the
  // bound there is its own rounding (5e6 · 2⁻⁵² / 37 per axis), tight at small coordinates.
  test.each([[[50, -42, 12], 1e-14], [[5e6, -4.2e6, 120], 1e-10]] as const)('the view equals math.gl lookAt from the hand-computed eye (focal %j)', (focal, tol) => {
    for (const [az, el] of [[0, 45], [123, -30], [-77, 80], [180, 10]]) {
      const s = st({ focal: [...focal], azimuth: az, elevation: el, distance: 37 });
      const e: V3 = add(s.focal, [Math.cos(el * DEG) * Math.cos(az * DEG) * 37, Math.cos(el * DEG) * Math.sin(az * DEG) * 37, Math.sin(el * DEG) * 37]);
      const ref = new Matrix4().lookAt({ eye: e, center: [...s.focal], up: [0, 0, 1] });
      const v = robotViewMatrix(s);
      close(v.subarray(0, 12), ref.slice(0, 12), tol);
      close(v.subarray(12, 15), ref.slice(12, 15), tol * 7e6 + 1e-12); // translation up to ~7e6 m
    }
  });
  test('perspective for the orbit models, orthographic for top-down, both reversed-Z', () => {
    const nf = { near: 0.5, far: 500 };
    const p = robotCameraMatrices(st({ fov: 60 }), VP, { nearFar: nf });
    // math.gl's is a GL projection (depth in [-1, 1]): only x, y and w rows compare.
    const gl = new Matrix4().perspective({ fovy: 60 * DEG, aspect: 4 / 3, near: 0.5, far: 500 });
    close([p.proj[0], p.proj[5], p.proj[11], p.proj[15]], [gl[0], gl[5], gl[11], gl[15]], 1e-15);
    // Reversed-Z: the near plane maps to depth 1, the far plane to 0.
    const depth = (z: number) => (p.proj[10] * z + p.proj[14]) / -z;
    expect(depth(-0.5)).toBeCloseTo(1, 12);
    expect(depth(-500)).toBeCloseTo(0, 12);
    const o = robotCameraMatrices(st({ model: 'top-down', elevation: 90, orthoHeight: 20 }), VP, { nearFar: { near: -3, far: 40 } });
    expect(o.orthographic).toBe(true);
    expect(o.proj[15]).toBe(1);
    expect(o.proj[5]).toBeCloseTo(2 / 20, 15);
    expect(o.proj[0]).toBeCloseTo(2 / (20 * 4 / 3), 15);
    expect(o.proj[10] * 3 + o.proj[14]).toBeCloseTo(1, 12); // z_view = -near -> 1
    expect(o.proj[10] * -40 + o.proj[14]).toBeCloseTo(0, 12);
  });
  test('the centre ray goes through the focal; corner rays span the field of view', () => {
    const s = st({ focal: [10, -4, 2], azimuth: 33, elevation: 21, distance: 12, fov: 50 });
    const r = robotRayFromPixel(s, VP, { x: 400, y: 300 });
    close(r.direction, norm(sub(s.focal, eyeOf(s))), 1e-15);
    const top = robotRayFromPixel(s, VP, { x: 400, y: 0 });
    expect(Math.acos(dot(top.direction, r.direction)) / DEG).toBeCloseTo(25, 10);
  });
});

describe('camera-relative rendering at 5e6 m', () => {
  const s = st({ focal: [5e6, 5e6, 3], azimuth: 40, elevation: 25, distance: 8 });
  const point: V3 = [5e6 + 1.25, 5e6 - 0.75, 2.5];
  test('a 1 mm eye move moves the eye-relative f32 position by 1 mm; the full f32 view cannot see it', () => {
    const a = robotCameraMatrices(s, VP);
    const b = robotCameraMatrices({ ...s, focal: [s.focal[0] + 1e-3, s.focal[1], s.focal[2]] }, VP);
    const ra = eyeRelativeViewPosition(a, point, new Float32Array(3));
    const rb = eyeRelativeViewPosition(b, point, new Float32Array(3));
    expect(Math.abs(dist(ra, rb) - 1e-3)).toBeLessThan(2e-6);
    // The naive path: f32 view matrix times f32 point, on the GPU. Translation ~7e6 has a 0.5 m step.
    const f = (m: Float64Array, p: V3) => {
      const m32 = Float32Array.from(m), p32 = Float32Array.from(p);
      return [0, 1, 2].map((r) => Math.fround(Math.fround(Math.fround(m32[r] * p32[0]) + Math.fround(m32[4 + r] * p32[1])) + Math.fround(m32[8 + r] * p32[2]) + m32[12 + r]));
    };
    const na = f(a.view, point), nb = f(b.view, point);
    expect(Math.abs(dist(na, nb) - 1e-3)).toBeGreaterThan(5e-4); // no change at all, or a 0.5 m jump
    expect(dist(na, eyeRelativeViewPosition(a, point, [0, 0, 0]))).toBeGreaterThan(0.01);
  });
  test('eyeRelativeClip of a centre equals viewProj applied to it, with small numbers only', () => {
    const cam = robotCameraMatrices(s, VP);
    const clip = eyeRelativeClip(cam, point);
    const want = [0, 1, 2, 3].map((r) => cam.viewProj[r] * point[0] + cam.viewProj[4 + r] * point[1] + cam.viewProj[8 + r] * point[2] + cam.viewProj[12 + r]);
    close(clip.subarray(12, 16), want, 1e-7);
    expect(Math.max(...Array.from(clip).map(Math.abs))).toBeLessThan(100);
  });
  test('cameraInEcef: the same picture through ecef_from_fixed', () => {
    // A rigid ecef_from_fixed: rotation by 30° about z (then a tilt), translation to ~ECEF.
    const m = new Matrix4().translate([3.1e6, 1.4e6, 5.3e6]).rotateZ(30 * DEG).rotateX(50 * DEG);
    const cam = robotCameraMatrices(s, VP);
    const ecef = cameraInEcef(cam, Float64Array.from(m), createRobotCameraMatrices());
    const pe = m.transformAsPoint([...point]);
    close(ecef.eye, m.transformAsPoint([...cam.eye]), 1e-8);
    close(eyeRelativeViewPosition(ecef, pe, [0, 0, 0]), eyeRelativeViewPosition(cam, point, [0, 0, 0]), 1e-8);
    expect(ecef.near).toBe(cam.near);
  });
});
