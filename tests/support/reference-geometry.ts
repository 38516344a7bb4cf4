import { Ellipsoid } from '@math.gl/geospatial';

// Independent references for camera and geodesy tests: plain vector algebra, textbook ENU
// formulas and math.gl's ellipsoid. The engine's own wgs84/enu/mat4 helpers are never used here.

export const DEG = Math.PI / 180;
export const ELL = Ellipsoid.WGS84;
export type V3 = [number, number, number];

export const add = (p: ArrayLike<number>, q: ArrayLike<number>, s = 1): V3 => [p[0] + s * q[0], p[1] + s * q[1], p[2] + s * q[2]];
export const sub = (p: ArrayLike<number>, q: ArrayLike<number>): V3 => [p[0] - q[0], p[1] - q[1], p[2] - q[2]];
export const scale = (p: ArrayLike<number>, s: number): V3 => [p[0] * s, p[1] * s, p[2] * s];
export const dot = (p: ArrayLike<number>, q: ArrayLike<number>) => p[0] * q[0] + p[1] * q[1] + p[2] * q[2];
export const len = (p: ArrayLike<number>) => Math.hypot(p[0], p[1], p[2]);
export const dist = (p: ArrayLike<number>, q: ArrayLike<number>) => Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
export const norm = (p: ArrayLike<number>): V3 => {
  const l = len(p);
  return [p[0] / l, p[1] / l, p[2] / l];
};
export const cross = (a: ArrayLike<number>, b: ArrayLike<number>): V3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
/** Σ sᵢ·vᵢ. */
export const lin = (...terms: [number, ArrayLike<number>][]): V3 => terms.reduce<V3>((acc, [s, v]) => add(acc, v, s), [0, 0, 0]);

/** East, north, up at a geodetic lat/lng (textbook formulas). */
export function enu(latDeg: number, lngDeg: number): { e: V3; n: V3; u: V3 } {
  const sp = Math.sin(latDeg * DEG), cp = Math.cos(latDeg * DEG);
  const sl = Math.sin(lngDeg * DEG), cl = Math.cos(lngDeg * DEG);
  return { e: [-sl, cl, 0], n: [-sp * cl, -sp * sl, cp], u: [cp * cl, cp * sl, sp] };
}

/** math.gl: geodetic → ECEF. */
export const ecefRef = (lat: number, lng: number, h: number): V3 => ELL.cartographicToCartesian([lng, lat, h]) as V3;
/** math.gl: ECEF → geodetic. */
export const geoRef = (p: ArrayLike<number>) => {
  const [lng, lat, h] = ELL.cartesianToCartographic([p[0], p[1], p[2]]);
  return { lat, lng, h };
};
