import { Matrix4, Vector3 } from '@math.gl/core';
import { Ellipsoid } from '@math.gl/geospatial';
import { describe, expect, test } from 'vitest';
import { cameraFromGlobeView, type GlobeView } from '../../src/core/camera';
import { SelectionViewport } from '../../src/sources/tiles/selection-viewport';

// A street-to-roof view over Helsinki: looking at a point 20 m up from 1500 m away, heading 30°,
// tilted 60° from straight down. References come from math.gl's WGS84 ellipsoid and ENU frames.
const DEG = Math.PI / 180;
const gv: GlobeView = { lat: 60.1699, lng: 24.9384, altitude: 20, range: 1500, heading: 30, tilt: 60 };
const NEAR = 0.5, FAR = 50000;
const camera = cameraFromGlobeView(gv, 1280, 720, 45, undefined, { near: NEAR, far: FAR });
const vp = new SelectionViewport().update(camera);

/**
 * math.gl's ENU frame with the axes of geodetic (lng, lat) and origin at height h. math.gl's
 * eastNorthUpToFixedFrame takes "up" as the ellipsoid-function gradient at the point it is given,
 * which equals the geodetic normal only ON the ellipsoid (about 4e-10 rad of tilt per metre of
 * height: 3e-7 at 770 m), so the axes come from the surface point and only the origin is raised.
 */
function mathglEnu(ecef: ArrayLike<number>): Matrix4 {
  const [lng, lat] = Ellipsoid.WGS84.cartesianToCartographic([ecef[0], ecef[1], ecef[2]], new Vector3());
  const m = Ellipsoid.WGS84.eastNorthUpToFixedFrame(Ellipsoid.WGS84.cartographicToCartesian([lng, lat, 0], new Vector3()), new Matrix4());
  m[12] = ecef[0]; m[13] = ecef[1]; m[14] = ecef[2];
  return m;
}

// Independent eye: math.gl's ENU frame at the target, offset back along the hand-built view
// direction f = (sin h sin t, cos h sin t, -cos t) by the range.
const targetEcef = Ellipsoid.WGS84.cartographicToCartesian([gv.lng, gv.lat, gv.altitude], new Vector3());
const enuAtTarget = mathglEnu(targetEcef);
const h = gv.heading * DEG, t = gv.tilt * DEG;
const fLocal = [Math.sin(h) * Math.sin(t), Math.cos(h) * Math.sin(t), -Math.cos(t)];
const eyeEcef = new Vector3(fLocal.map((x) => -gv.range * x)).transformAsPoint(enuAtTarget);

const dot = (a: ArrayLike<number>, b: ArrayLike<number>) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const v = camera.view;
const forwardEcef = [-v[2], -v[6], -v[10]];
const upEcef = [v[1], v[5], v[9]];
const rightEcef = [v[0], v[4], v[8]];
const along = (p: ArrayLike<number>, d: number[], s: number) => [p[0] + d[0] * s, p[1] + d[1] * s, p[2] + d[2] * s];

describe('SelectionViewport.update', () => {
  test('cameraPosition is the eye, and its geodetic position matches math.gl', () => {
    for (let k = 0; k < 3; k++) expect(vp.cameraPosition[k]).toBeCloseTo(eyeEcef[k], 5);
    const [lng, lat, height] = vp.unprojectPosition(vp.cameraPosition);
    const ref = Ellipsoid.WGS84.cartesianToCartographic(eyeEcef, new Vector3());
    expect(lng).toBeCloseTo(ref[0], 10);
    expect(lat).toBeCloseTo(ref[1], 10);
    expect(height).toBeCloseTo(ref[2], 5);
    // Hand: 20 m + 1500·cos 60° = 770 m, less the curvature drop over 1299 m (≈ d²/2R ≈ 0.13 m).
    expect(height).toBeGreaterThan(770);
    expect(height).toBeLessThan(770.3);
    // The eye is south-south-west of the target (heading 30° looks NNE).
    expect(lat).toBeLessThan(gv.lat);
    expect(lng).toBeLessThan(gv.lng);
    // The viewport's own lng/lat agree with math.gl.
    expect(vp.longitude).toBeCloseTo(ref[0], 10);
    expect(vp.latitude).toBeCloseTo(ref[1], 10);
    expect(vp.width).toBe(1280);
    expect(vp.height).toBe(720);
  });

  test('projectPosition inverts unprojectPosition', () => {
    const p = vp.projectPosition(vp.unprojectPosition(vp.cameraPosition));
    for (let k = 0; k < 3; k++) expect(p[k]).toBeCloseTo(vp.cameraPosition[k], 6);
  });

  test('cameraDirection and cameraUp are in ENU at center: back to ECEF they are the view -Z and +Y rows', () => {
    const enuAtCenter = mathglEnu(vp.center);
    const dir = new Vector3(vp.cameraDirection).transformAsVector(enuAtCenter);
    const up = new Vector3(vp.cameraUp).transformAsVector(enuAtCenter);
    for (let k = 0; k < 3; k++) {
      expect(Math.abs(dir[k] - forwardEcef[k])).toBeLessThan(1e-9);
      expect(Math.abs(up[k] - upEcef[k])).toBeLessThan(1e-9);
    }
    // And the view's forward is the hand-built one (from the target's frame).
    const fEcef = new Vector3(fLocal).transformAsVector(enuAtTarget);
    for (let k = 0; k < 3; k++) expect(forwardEcef[k]).toBeCloseTo(fEcef[k], 12);
    // In ENU at the eye, only ~1.3 km from the target, the direction is nearly the local one.
    for (let k = 0; k < 3; k++) expect(vp.cameraDirection[k]).toBeCloseTo(fLocal[k], 3);
    expect(Math.hypot(...vp.cameraDirection)).toBeCloseTo(1, 12);
    expect(dot(vp.cameraDirection, vp.cameraUp)).toBeCloseTo(0, 12);
  });

  describe('getFrustumPlanes (points ON a plane satisfy normal·x = distance; inside: normal·x ≥ distance)', () => {
    const planes = vp.getFrustumPlanes();
    const names = ['left', 'right', 'bottom', 'top', 'near', 'far'];
    const signed = (name: string, p: ArrayLike<number>) => dot(planes[name].normal, p) - planes[name].distance;

    test('six unit-normal planes', () => {
      expect(Object.keys(planes).sort()).toEqual([...names].sort());
      for (const n of names) expect(planes[n].normal.len()).toBeCloseTo(1, 12);
    });

    test('the looked-at target is inside all six', () => {
      for (const n of names) expect(signed(n, targetEcef)).toBeGreaterThan(0);
    });

    test('near plane: 1 m in front inside, exactly at near on it, 1 m behind the eye outside', () => {
      const eye = vp.cameraPosition;
      expect(signed('near', along(eye, forwardEcef, 1))).toBeCloseTo(1 - NEAR, 6);
      expect(Math.abs(signed('near', along(eye, forwardEcef, NEAR)))).toBeLessThan(1e-6);
      expect(signed('near', along(eye, forwardEcef, -1))).toBeCloseTo(-1 - NEAR, 6);
      // Its normal points forward.
      expect(dot(planes.near.normal, forwardEcef)).toBeCloseTo(1, 12);
    });

    test('far plane: just before far inside, beyond far outside', () => {
      const eye = vp.cameraPosition;
      expect(signed('far', along(eye, forwardEcef, FAR - 10))).toBeGreaterThan(9);
      expect(signed('far', along(eye, forwardEcef, FAR + 10))).toBeLessThan(-9);
    });

    test('side planes carry their names: a point far to the left fails only "left", far below only "bottom"', () => {
      const eye = vp.cameraPosition;
      const ahead = along(eye, forwardEcef, 100);
      const left = along(ahead, rightEcef, -1000);
      const right = along(ahead, rightEcef, 1000);
      const below = along(ahead, upEcef, -1000);
      const above = along(ahead, upEcef, 1000);
      expect(signed('left', left)).toBeLessThan(0);
      expect(signed('right', left)).toBeGreaterThan(0);
      expect(signed('right', right)).toBeLessThan(0);
      expect(signed('left', right)).toBeGreaterThan(0);
      expect(signed('bottom', below)).toBeLessThan(0);
      expect(signed('top', below)).toBeGreaterThan(0);
      expect(signed('top', above)).toBeLessThan(0);
      expect(signed('bottom', above)).toBeGreaterThan(0);
      // The eye lies on the four side planes (they all pass through it).
      for (const n of ['left', 'right', 'bottom', 'top']) expect(Math.abs(signed(n, eye))).toBeLessThan(1e-6);
    });

    test('side-plane angles: the top plane is tilted by half the vertical fov from forward', () => {
      // Its inward normal makes 90° + 22.5° with +up… i.e. normal·forward = sin 22.5°.
      expect(dot(planes.top.normal, forwardEcef)).toBeCloseTo(Math.sin(22.5 * DEG), 10);
      expect(dot(planes.top.normal, upEcef)).toBeCloseTo(-Math.cos(22.5 * DEG), 10);
      // Horizontal half-angle: atan(tan 22.5° · 16/9).
      const hh = Math.atan(Math.tan(22.5 * DEG) * (1280 / 720));
      expect(dot(planes.left.normal, forwardEcef)).toBeCloseTo(Math.sin(hh), 10);
      expect(dot(planes.left.normal, rightEcef)).toBeCloseTo(Math.cos(hh), 10);
    });
  });
});
