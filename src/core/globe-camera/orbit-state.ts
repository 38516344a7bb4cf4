// The globe camera's state: a geographic orbit kept as world-space (ECEF, f64) vectors.
//
// The camera always looks at `center` from `range` metres away along `forward`, with `up` as the
// camera's up. Heading and tilt are *derived* from these vectors and the geodetic up at the
// centre, never stored: a north-relative heading is undefined at the poles, whereas a pair of
// world vectors is defined everywhere, so panning straight over a pole needs no special case.
//
// Invariant kept by every constructor and motion here: the view is level, i.e. the camera's
// right vector (forward × up) is perpendicular to the geodetic up at the centre, so the horizon
// is flat on screen. (A state built by hand may break it; `levelState` restores it.)

import type { GlobeView } from '../camera.js';
import { ecefToGeodetic, geodeticToEcef, geodeticUp, sinCosDeg, WGS84 } from '../wgs84.js';
import { type Vec3, cross, dot, length, normalize, scale, sub } from './vec3.js';

const DEG = Math.PI / 180;

export interface OrbitState {
  /** The looked-at point, ECEF metres; on the ellipsoid or at some height above it. */
  readonly center: Vec3;
  /** Distance from the eye to `center`, metres. */
  readonly range: number;
  /** Unit view direction, from the eye toward `center`. */
  readonly forward: Vec3;
  /** Unit camera up, perpendicular to `forward`. */
  readonly up: Vec3;
}

/** Geodetic up (ellipsoid normal) at an ECEF point. */
export function surfaceUp(p: Vec3): Vec3 {
  const g = ecefToGeodetic(p[0], p[1], p[2]);
  const n = geodeticUp(g.lat, g.lon);
  return [n[0], n[1], n[2]];
}

/** Height of an ECEF point above the ellipsoid, metres. */
export const heightOf = (p: Vec3): number => ecefToGeodetic(p[0], p[1], p[2]).height;

export const eyeOf = (s: OrbitState): Vec3 => sub(s.center, scale(s.forward, s.range));
export const rightOf = (s: OrbitState): Vec3 => normalize(cross(s.forward, s.up));

/** Tilt in radians: 0 looks straight down the geodetic up at the centre, π/2 at the horizon. */
export function tiltOf(s: OrbitState, n: Vec3 = surfaceUp(s.center)): number {
  const c = -dot(s.forward, n);
  return Math.atan2(length(cross(s.forward, n)), c);
}

/**
 * Builds the level orientation at a centre whose geodetic up is `n`: right is `rightHint` made
 * horizontal, the ground direction the camera faces is d = n × right, and the view is tipped
 * from straight down toward d by `tilt` radians. Same convention as globeViewPose in ../camera.
 */
export function levelFrame(n: Vec3, rightHint: Vec3, tilt: number): { forward: Vec3; up: Vec3 } {
  let r = sub(rightHint, scale(n, dot(rightHint, n)));
  if (length(r) < 1e-9 * Math.max(length(rightHint), 1e-300)) {
    // The hint is vertical (never happens for a level state); any horizontal vector will do.
    r = Math.abs(n[2]) < 0.9 ? cross([0, 0, 1], n) : cross([1, 0, 0], n);
  }
  r = normalize(r);
  const d = cross(n, r);
  const st = Math.sin(tilt), ct = Math.cos(tilt);
  return {
    forward: [st * d[0] - ct * n[0], st * d[1] - ct * n[1], st * d[2] - ct * n[2]],
    up: [ct * d[0] + st * n[0], ct * d[1] + st * n[1], ct * d[2] + st * n[2]],
  };
}

/** A state at `center` with the given right vector (made level) and tilt, radians. */
export function stateAt(center: Vec3, range: number, rightHint: Vec3, tilt: number, n: Vec3 = surfaceUp(center)): OrbitState {
  const { forward, up } = levelFrame(n, rightHint, tilt);
  return { center, range, forward, up };
}

/** Re-levels a state in place of its centre, keeping its tilt and (as nearly as possible) its right vector. */
export function levelState(s: OrbitState): OrbitState {
  const n = surfaceUp(s.center);
  return stateAt(s.center, s.range, rightOf(s), Math.min(tiltOf(s, n), Math.PI / 2), n);
}

/**
 * Moves p along the line through the Earth's centre until it stands `height` metres above the
 * ellipsoid. Radial (not along the normal) so that a point carried along a great circle stays in
 * that great circle's plane — which is what makes a pan go exactly over a pole.
 */
export function placeAtHeight(p: Vec3, height: number): Vec3 {
  const len = length(p);
  if (len === 0) return geodeticToEcefTuple(0, 0, height);
  const u = scale(p, 1 / len);
  // Start from the scaled ellipsoid (a + h, b + h), then Newton on the true geodetic height:
  // d(height)/d(radius) = u · n, ≈ 1 (the normal is at most 0.2° off the radial direction).
  const ah = WGS84.a + height, bh = WGS84.b + height;
  let r = 1 / Math.sqrt((u[0] * u[0] + u[1] * u[1]) / (ah * ah) + (u[2] * u[2]) / (bh * bh));
  for (let i = 0; i < 4; i++) {
    const q = scale(u, r);
    const g = ecefToGeodetic(q[0], q[1], q[2]);
    const err = g.height - height;
    if (Math.abs(err) < 1e-10 * Math.max(1, Math.abs(height))) break;
    const n = geodeticUp(g.lat, g.lon);
    r -= err / (u[0] * n[0] + u[1] * n[1] + u[2] * n[2]);
  }
  return scale(u, r);
}

function geodeticToEcefTuple(lat: number, lng: number, h: number): Vec3 {
  const p = geodeticToEcef(lat, lng, h);
  return [p[0], p[1], p[2]];
}

/** Local east and north at (lat, lon), as ../enu builds them (sin/cos exact at multiples of 90°). */
function eastNorth(lat: number, lon: number): { east: Vec3; north: Vec3 } {
  const [sl, cl] = sinCosDeg(lon);
  const [sp, cp] = sinCosDeg(lat);
  return { east: [-sl, cl, 0], north: [-sp * cl, -sp * sl, cp] };
}

/** A GlobeView as an orbit state (same camera pose as cameraFromGlobeView; tilt clamped to [0°, 90°]). */
export function orbitFromGlobeView(v: GlobeView): OrbitState {
  const center = geodeticToEcefTuple(v.lat, v.lng, v.altitude);
  const n0 = geodeticUp(v.lat, v.lng);
  const n: Vec3 = [n0[0], n0[1], n0[2]];
  const { east, north } = eastNorth(v.lat, v.lng);
  const [sh, ch] = sinCosDeg(v.heading);
  // The ground direction faced is d = sin h · east + cos h · north; right = d × up.
  const right: Vec3 = [ch * east[0] - sh * north[0], ch * east[1] - sh * north[1], ch * east[2] - sh * north[2]];
  const tilt = Math.min(Math.max(v.tilt, 0), 90) * DEG;
  return stateAt(center, v.range, right, tilt, n);
}

/**
 * The state as a GlobeView (degrees). Heading is measured from the north of the centre's
 * longitude; exactly at a pole that is longitude 0's north, so a pole view round-trips as the
 * same pose with a different (lng, heading) pair.
 */
export function globeViewFromOrbit(s: OrbitState): GlobeView {
  const g = ecefToGeodetic(s.center[0], s.center[1], s.center[2]);
  const n0 = geodeticUp(g.lat, g.lon);
  const n: Vec3 = [n0[0], n0[1], n0[2]];
  const { east, north } = eastNorth(g.lat, g.lon);
  const d = cross(n, rightOf(s));
  let heading = Math.atan2(dot(d, east), dot(d, north)) / DEG;
  if (heading < 0) heading += 360;
  if (heading >= 360) heading -= 360;
  return { lat: g.lat, lng: g.lon, altitude: g.height, range: s.range, heading, tilt: tiltOf(s, n) / DEG };
}

/** Heading (degrees clockwise from north) and tilt (degrees) of a state, for display and events. */
export function headingTiltOf(s: OrbitState): { heading: number; tilt: number } {
  const v = globeViewFromOrbit(s);
  return { heading: v.heading, tilt: v.tilt };
}

/** Copy with another range (the eye moves along the view axis). */
export const withRange = (s: OrbitState, range: number): OrbitState => ({ center: s.center, range, forward: s.forward, up: s.up });
