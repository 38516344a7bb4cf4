// Local solar time and the sun's place in the local sky, from the apparent-sun ephemeris.
// Astronomical, not civil: no time zones, no daylight saving — the sundial time at a longitude.

import { enuToEcefMatrix } from '../enu.js';
import { ephemerisToEcef, instantMs, solarEphemeris, type Instant } from './sun-position.js';

/** Sun position in the local sky (geometric: no refraction, which lifts it ~0.57° at the horizon). */
export interface SunHorizontal {
  /** Angle above the local horizon (the ellipsoid tangent plane), degrees; negative below. */
  elevationDeg: number;
  /** Compass bearing, degrees clockwise from north, [0, 360). */
  azimuthDeg: number;
}

const DEG = Math.PI / 180;
const wrap24 = (h: number) => ((h % 24) + 24) % 24;

/**
 * Local apparent solar time at a longitude (east positive), hours in [0, 24): 12 when the sun
 * crosses that meridian. It is the sun's local hour angle + 12 h.
 */
export function localApparentSolarTime(t: Instant, lonDeg: number): number {
  const gha = solarEphemeris(t).greenwichHourAngleDeg;
  return wrap24((gha + lonDeg) / 15 + 12);
}

/** Local mean solar time at a longitude, hours in [0, 24): UT shifted by 4 min per degree. */
export function localMeanSolarTime(t: Instant, lonDeg: number): number {
  return wrap24(instantMs(t) / 3_600_000 + lonDeg / 15);
}

/** Equation of time (apparent − mean solar time), minutes; within about ±16.5 min over a year. */
export function equationOfTimeMinutes(t: Instant): number {
  return solarEphemeris(t).equationOfTimeMin;
}

const frame = new Float64Array(16);
const sun = new Float64Array(3);

/**
 * Elevation and azimuth of the apparent sun at a geodetic point, from the ECEF sun direction
 * projected on the point's ENU axes. The sun is treated as infinitely far: parallax (< 0.003°)
 * is ignored, so the result does not depend on height.
 */
export function sunHorizontal(t: Instant, latDeg: number, lonDeg: number): SunHorizontal {
  ephemerisToEcef(solarEphemeris(t), sun);
  const m = enuToEcefMatrix(latDeg, lonDeg, 0, frame);
  // ENU axes are the matrix columns: east 0..2, north 4..6, up 8..10.
  const e = m[0] * sun[0] + m[1] * sun[1] + m[2] * sun[2];
  const n = m[4] * sun[0] + m[5] * sun[1] + m[6] * sun[2];
  const u = m[8] * sun[0] + m[9] * sun[1] + m[10] * sun[2];
  const elevationDeg = Math.atan2(u, Math.hypot(e, n)) / DEG;
  const az = Math.atan2(e, n) / DEG;
  return { elevationDeg, azimuthDeg: az < 0 ? az + 360 : az };
}

/** Sun elevation only (degrees), for lighting decisions at a place. */
export function sunElevationDeg(t: Instant, latDeg: number, lonDeg: number): number {
  return sunHorizontal(t, latDeg, lonDeg).elevationDeg;
}
