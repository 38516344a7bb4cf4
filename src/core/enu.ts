// Local East-North-Up tangent frames on the WGS84 ellipsoid, as f64 4x4
// column-major matrices (element [col * 4 + row]).

import { ecefToGeodetic, geodeticToEcef, sinCosDeg } from './wgs84.js';

const scLat = [0, 0];
const scLon = [0, 0];
const origin = new Float64Array(3);

function writeFrame(out: Float64Array, latDeg: number, lonDeg: number, ox: number, oy: number, oz: number): Float64Array {
  sinCosDeg(latDeg, scLat);
  sinCosDeg(lonDeg, scLon);
  const sp = scLat[0], cp = scLat[1], sl = scLon[0], cl = scLon[1];
  // east: d(position)/d(lon), normalised; stays defined at the poles via lon.
  out[0] = 0 - sl; out[1] = cl; out[2] = 0; out[3] = 0; // 0 - x avoids -0
  // north = up x east
  out[4] = 0 - sp * cl; out[5] = 0 - sp * sl; out[6] = cp; out[7] = 0;
  // up: the ellipsoid normal (geodetic, not geocentric)
  out[8] = cp * cl; out[9] = cp * sl; out[10] = sp; out[11] = 0;
  out[12] = ox; out[13] = oy; out[14] = oz; out[15] = 1;
  return out;
}

/** Maps local ENU metres to ECEF: columns are east, north, up, origin. */
export function enuToEcefMatrix(latDeg: number, lonDeg: number, heightM: number, out?: Float64Array): Float64Array {
  geodeticToEcef(latDeg, lonDeg, heightM, origin);
  return writeFrame(out ?? new Float64Array(16), latDeg, lonDeg, origin[0], origin[1], origin[2]);
}

/** ECEF -> local ENU; the exact rigid inverse (transpose + -R^T t). */
export function ecefToEnuMatrix(latDeg: number, lonDeg: number, heightM: number, out?: Float64Array): Float64Array {
  const m = enuToEcefMatrix(latDeg, lonDeg, heightM, scratch);
  const o = out ?? new Float64Array(16);
  const ox = m[12], oy = m[13], oz = m[14];
  for (let c = 0; c < 3; c++) {
    for (let r = 0; r < 3; r++) o[c * 4 + r] = m[r * 4 + c];
    o[c * 4 + 3] = 0;
  }
  o[12] = -(m[0] * ox + m[1] * oy + m[2] * oz);
  o[13] = -(m[4] * ox + m[5] * oy + m[6] * oz);
  o[14] = -(m[8] * ox + m[9] * oy + m[10] * oz);
  o[15] = 1;
  return o;
}
const scratch = new Float64Array(16);

/**
 * ENU->ECEF frame whose origin is exactly (x, y, z); axes come from the
 * point's geodetic latitude/longitude (round-tripping the origin would add
 * sub-nanometre error for no benefit).
 */
export function enuFrameAtEcef(x: number, y: number, z: number, out?: Float64Array): Float64Array {
  const g = ecefToGeodetic(x, y, z);
  return writeFrame(out ?? new Float64Array(16), g.lat, g.lon, x, y, z);
}
