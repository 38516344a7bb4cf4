import { describe, expect, test } from 'vitest';
import { adaptiveNearFar } from '../../src/core/projection';
import {
  DEFAULT_CAMERA_STATE, ROBOT_CAMERA_MODELS, type RobotCameraModel, type RobotCameraState, type SceneBounds, robotCameraMatrices,
  robotNearFar, switchModel,
} from '../../src/core/robot-camera/index';
import { dist, sub, type V3 } from '../support/reference-geometry';

// The planes are checked by what they do: every corner of the scene bounds and the focal that
// lie in front of the camera get a reversed-Z depth inside [0, 1] (nothing clipped), and the
// near plane keeps its floor (>= 1 mm, far / near <= 1e6) without ever hiding the focal.

const VP = { width: 640, height: 480 };
const O: V3 = [5e6, -3.3e6, 0];
const corners = (b: SceneBounds): V3[] =>
  [0, 1, 2, 3, 4, 5, 6, 7].map((i) => [(i & 1 ? b.max : b.min)[0], (i & 2 ? b.max : b.min)[1], (i & 4 ? b.max : b.min)[2]]);
const box = (c: V3, h: V3): SceneBounds => ({ min: sub(c, h), max: [c[0] + h[0], c[1] + h[1], c[2] + h[2]] });

function inModel(model: RobotCameraModel, o: Partial<RobotCameraState>): RobotCameraState {
  const s: RobotCameraState = { ...DEFAULT_CAMERA_STATE, ...o };
  return switchModel(model === 'xy-orbit' ? { ...s, focal: [s.focal[0], s.focal[1], 0] } : s, model);
}

function expectDrawn(s: RobotCameraState, bounds: SceneBounds | null, points: readonly ArrayLike<number>[]) {
  const cam = robotCameraMatrices(s, VP, { bounds });
  const m = cam.viewProj;
  for (const p of points) {
    const c = [2, 3].map((r) => m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r]);
    if (c[1] <= 0 && !cam.orthographic) continue; // behind the eye: not on screen anyway
    const depth = c[0] / c[1];
    expect(depth, `${s.model} point ${Array.from(p)}`).toBeGreaterThanOrEqual(0);
    expect(depth, `${s.model} point ${Array.from(p)}`).toBeLessThanOrEqual(1);
  }
  return cam;
}

const cases: [string, Partial<RobotCameraState>, SceneBounds | null][] = [
  ['close inspection, no bounds', { focal: [O[0], O[1], 0.4], distance: 0.3, elevation: 20 }, null],
  ['a city block', { focal: [O[0], O[1], 1], distance: 25, elevation: 35 }, box([O[0] + 40, O[1] - 10, 5], [150, 90, 25])],
  ['far from a small scene', { focal: [O[0], O[1], 0], distance: 4000, elevation: 60 }, box([O[0], O[1], 1], [10, 10, 1])],
  ['inside a big cloud', { focal: [O[0], O[1], 2], distance: 3, elevation: 5 }, box([O[0], O[1], 10], [2000, 2000, 40])],
];

describe.each(ROBOT_CAMERA_MODELS)('adaptive near/far: %s', (model) => {
  test.each(cases)('%s: scene and focal inside the depth range, floor kept', (_name, o, bounds) => {
    const s = inModel(model, o);
    const cam = expectDrawn(s, bounds, [s.focal, ...(bounds ? corners(bounds) : [])]);
    if (cam.orthographic) {
      expect(cam.far - cam.near).toBeGreaterThanOrEqual(2e-3);
      return;
    }
    expect(cam.near).toBeGreaterThan(0);
    expect(cam.near).toBeLessThanOrEqual(s.distance / 2);
    expect(cam.near === s.distance / 2 || cam.near >= 1e-3).toBe(true);
    expect(cam.near === s.distance / 2 || cam.far / cam.near <= 1e6 * (1 + 1e-12)).toBe(true);
  });
});

describe('adaptive near/far: details', () => {
  test('perspective near follows the working distance (1 %), with a 1 mm floor', () => {
    expect(robotNearFar({ ...DEFAULT_CAMERA_STATE, distance: 50 }).near).toBeCloseTo(0.5, 12);
    expect(robotNearFar({ ...DEFAULT_CAMERA_STATE, distance: 0.04 }).near).toBe(1e-3);
    // Closer than 2 mm the focal wins over the floor.
    expect(robotNearFar({ ...DEFAULT_CAMERA_STATE, distance: 1.5e-3 }).near).toBe(7.5e-4);
  });
  test('far reaches the farthest corner of the bounds, and the horizon when anchored on the globe', () => {
    const s: RobotCameraState = { ...DEFAULT_CAMERA_STATE, focal: O, distance: 10 };
    const b = box([O[0] + 500, O[1], 0], [20, 20, 5]);
    const eye = robotCameraMatrices(s, VP).eye;
    const farthest = Math.max(...corners(b).map((c) => dist(c, eye)));
    expect(robotNearFar(s, { bounds: b }).far).toBeGreaterThanOrEqual(farthest);
    expect(robotNearFar(s, { bounds: b }).far).toBeLessThanOrEqual(farthest * 1.5 + 1e-6);
    expect(robotNearFar(s, { eyeAltitude: 120 }).far).toBeGreaterThanOrEqual(adaptiveNearFar(120).far);
  });
  test('the ratio floor lifts near for a huge far plane, never past half the distance', () => {
    const s: RobotCameraState = { ...DEFAULT_CAMERA_STATE, focal: O, distance: 100 };
    const nf = robotNearFar(s, { bounds: box(O, [3e7, 3e7, 10]) });
    expect(nf.near).toBe(50);
    const mid = robotNearFar(s, { bounds: box(O, [3e6, 3e6, 10]) });
    expect(mid.near).toBeCloseTo(mid.far / 1e6, 12);
    expect(mid.near).toBeGreaterThan(1);
  });
  test('invalid bounds (NaN, inverted) are ignored', () => {
    const s: RobotCameraState = { ...DEFAULT_CAMERA_STATE, distance: 10 };
    const plain = robotNearFar(s);
    expect(robotNearFar(s, { bounds: { min: [NaN, 0, 0], max: [1, 1, 1] } })).toEqual(plain);
    expect(robotNearFar(s, { bounds: { min: [2, 0, 0], max: [1, 1, 1] } })).toEqual(plain);
  });
  test('top-down zoomed in to 1 cm over a costmap still draws the ground and the tallest thing', () => {
    const s = switchModel({ ...DEFAULT_CAMERA_STATE, focal: [O[0], O[1], 0] }, 'top-down');
    const zoomed: RobotCameraState = { ...s, orthoHeight: 0.01 };
    const b = box([O[0], O[1], 1], [50, 50, 1.5]);
    expectDrawn(zoomed, b, [zoomed.focal, ...corners(b)]);
    const nf = robotNearFar(zoomed, { bounds: b });
    expect(nf.far - nf.near).toBeLessThan(3.5); // fitted to the 3 m of content, not to the globe
  });
});
