// Anchoring the robot's fixed frame ("map") on the globe: one rigid ecef_from_map, either from
// an origin the user (or the recording's metadata) states, or fitted to GNSS fixes. With the
// anchor, robot content and tiles share one world and one depth buffer.

import { enuToEcefMatrix } from '../enu.js';
import { multiply, type Mat4 } from '../mat4.js';
import { ecefToGeodetic, geodeticToEcef } from '../wgs84.js';

/**
 * Where the fixed frame's origin is and which way it faces. `headingDeg` is the compass
 * bearing (clockwise from north) of the frame's +x axis: 90 means +x east, +y north, i.e. an
 * ENU frame as REP-103/105 expect of a GNSS-referenced map.
 */
export interface MapOrigin { lat: number; lng: number; altitude: number; headingDeg?: number }

export interface MapAnchor {
  /** Column-major f64 ECEF_from_map. */
  ecefFromMap: Mat4;
  origin: Required<MapOrigin>;
  source: 'origin' | 'gnss';
  /** GNSS: RMS distance between the fixes and where the anchored TF puts the antenna (m). */
  residualM?: number;
  /** GNSS: whether the heading was fitted (the robot moved enough) or assumed ENU. */
  headingFitted?: boolean;
}

/** A GNSS fix and where TF put the antenna frame in the map frame at the fix's stamp. */
export interface GnssSample { mapPosition: ArrayLike<number>; lat: number; lng: number; altitude: number }

/** Below this much horizontal travel a heading fit is noise: the map is assumed ENU. */
export const MIN_HEADING_BASELINE_M = 5;

function yawMatrix(yawRad: number, tx = 0, ty = 0, tz = 0): Mat4 {
  const c = Math.cos(yawRad), s = Math.sin(yawRad);
  return new Float64Array([c, s, 0, 0, -s, c, 0, 0, 0, 0, 1, 0, tx, ty, tz, 1]);
}

const headingToYaw = (headingDeg: number) => ((90 - headingDeg) * Math.PI) / 180;

export function anchorFromOrigin(origin: MapOrigin): MapAnchor {
  const headingDeg = origin.headingDeg ?? 90;
  const enu = enuToEcefMatrix(origin.lat, origin.lng, origin.altitude);
  return {
    ecefFromMap: multiply(new Float64Array(16), enu, yawMatrix(headingToYaw(headingDeg))),
    origin: { lat: origin.lat, lng: origin.lng, altitude: origin.altitude, headingDeg },
    source: 'origin',
  };
}

/**
 * Fits ecef_from_map to fixes: positions in a tangent frame at the first fix, a 2-D
 * Procrustes rotation about up when the antenna travelled far enough, then the translation
 * that matches the centroids. Over a few km the tangent plane stays within centimetres.
 */
export function anchorFromGnss(samples: readonly GnssSample[]): MapAnchor | undefined {
  const n = samples.length;
  if (!n) return undefined;
  const ref = samples[0];
  const enu0 = enuToEcefMatrix(ref.lat, ref.lng, ref.altitude);
  const e = samples.map((s) => toLocal(enu0, geodeticToEcef(s.lat, s.lng, s.altitude)));
  const p = samples.map((s) => [s.mapPosition[0], s.mapPosition[1], s.mapPosition[2]]);
  const mean = (v: number[][], i: number) => v.reduce((a, x) => a + x[i], 0) / n;
  const pc = [mean(p, 0), mean(p, 1), mean(p, 2)], ec = [mean(e, 0), mean(e, 1), mean(e, 2)];

  let spread = 0, sxx = 0, sxy = 0;
  for (let i = 0; i < n; i++) {
    const px = p[i][0] - pc[0], py = p[i][1] - pc[1], ex = e[i][0] - ec[0], ey = e[i][1] - ec[1];
    spread = Math.max(spread, Math.hypot(px, py));
    sxx += px * ex + py * ey;
    sxy += px * ey - py * ex;
  }
  const headingFitted = 2 * spread >= MIN_HEADING_BASELINE_M;
  const yaw = headingFitted ? Math.atan2(sxy, sxx) : 0;
  const c = Math.cos(yaw), s = Math.sin(yaw);
  const t = [ec[0] - (c * pc[0] - s * pc[1]), ec[1] - (s * pc[0] + c * pc[1]), ec[2] - pc[2]];
  const localFromMap = yawMatrix(yaw, t[0], t[1], t[2]);

  let sq = 0;
  for (let i = 0; i < n; i++) {
    const x = c * p[i][0] - s * p[i][1] + t[0], y = s * p[i][0] + c * p[i][1] + t[1], z = p[i][2] + t[2];
    sq += (x - e[i][0]) ** 2 + (y - e[i][1]) ** 2 + (z - e[i][2]) ** 2;
  }
  const ecefFromMap = multiply(new Float64Array(16), enu0, localFromMap);
  const o = geodeticOf(ecefFromMap);
  return {
    ecefFromMap,
    origin: { ...o, headingDeg: headingAtOrigin(ecefFromMap, o) },
    source: 'gnss', residualM: Math.sqrt(sq / n), headingFitted,
  };
}

/** ECEF point into the frame whose ENU->ECEF matrix is m (rigid inverse). */
function toLocal(m: Mat4, q: ArrayLike<number>): number[] {
  const dx = q[0] - m[12], dy = q[1] - m[13], dz = q[2] - m[14];
  return [0, 1, 2].map((c) => m[c * 4] * dx + m[c * 4 + 1] * dy + m[c * 4 + 2] * dz);
}

/** Bearing of the map's +x in the tangent frame at the map origin (meridians converge). */
function headingAtOrigin(m: Mat4, o: { lat: number; lng: number; altitude: number }): number {
  const enu = enuToEcefMatrix(o.lat, o.lng, o.altitude);
  const e = m[0] * enu[0] + m[1] * enu[1] + m[2] * enu[2];
  const n = m[0] * enu[4] + m[1] * enu[5] + m[2] * enu[6];
  const h = (Math.atan2(e, n) * 180) / Math.PI;
  return ((h % 360) + 360) % 360;
}

function geodeticOf(m: Mat4): { lat: number; lng: number; altitude: number } {
  const g = ecefToGeodetic(m[12], m[13], m[14]);
  return { lat: g.lat, lng: g.lon, altitude: g.height };
}
