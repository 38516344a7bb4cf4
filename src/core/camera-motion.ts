// Pure camera motions on a GlobeView, used by the pointer controls and by scripted moves.

import type { GlobeView } from './camera.js';
import { WGS84 } from './wgs84.js';

const clamp = (x: number, lo: number, hi: number) => Math.min(Math.max(x, lo), hi);

/** Zoom by a factor (< 1 moves in); range kept within [minRange, maxRange]. */
export function zoomView(v: GlobeView, factor: number, minRange = 1, maxRange = 5e7): GlobeView {
  return { ...v, range: clamp(v.range * factor, minRange, maxRange) };
}

/** Orbit around the looked-at point: degrees of heading and tilt. */
export function orbitView(v: GlobeView, dHeading: number, dTilt: number): GlobeView {
  let heading = (v.heading + dHeading) % 360;
  if (heading < 0) heading += 360;
  if (heading >= 360) heading = 0; // a tiny negative remainder + 360 rounds to exactly 360
  return { ...v, heading, tilt: clamp(v.tilt + dTilt, 0, 89) };
}

/**
 * Pan the looked-at point by a screen drag of (dxPx, dyPx), at `metresPerPixel` on the
 * ground; moves along the ground in the camera's heading frame.
 */
export function panView(v: GlobeView, dxPx: number, dyPx: number, metresPerPixel: number): GlobeView {
  const h = (v.heading * Math.PI) / 180;
  // Screen right on the ground is (cos h, -sin h) in (east, north), screen up is (sin h, cos h);
  // the target moves against the drag: -dx · right + dy · up.
  const east = (-dxPx * Math.cos(h) + dyPx * Math.sin(h)) * metresPerPixel;
  const north = (dxPx * Math.sin(h) + dyPx * Math.cos(h)) * metresPerPixel;
  const latRad = (v.lat * Math.PI) / 180;
  const lat = clamp(v.lat + (north / WGS84.a) * (180 / Math.PI), -89.9, 89.9);
  let lng = v.lng + (east / (WGS84.a * Math.max(Math.cos(latRad), 1e-6))) * (180 / Math.PI);
  lng = ((((lng + 180) % 360) + 360) % 360) - 180;
  return { ...v, lat, lng };
}
