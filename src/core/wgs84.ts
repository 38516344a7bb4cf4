// WGS84 ellipsoid and geodetic <-> ECEF conversion, all in f64.

const a = 6378137;
const f = 1 / 298.257223563;
const b = a * (1 - f);
const e2 = f * (2 - f); // first eccentricity squared
const ep2 = e2 / (1 - e2); // second eccentricity squared

export const WGS84 = { a, f, b, e2, ep2 } as const;

export interface Geodetic {
  lat: number; // degrees
  lon: number; // degrees
  height: number; // metres above the ellipsoid
}

const DEG = Math.PI / 180;

/**
 * sin/cos of an angle in degrees, exact at multiples of 90°. Reducing to
 * [-45°, 45°] first means the poles give cos = 0 exactly (so x = y = 0) rather
 * than 6e-17, and large angles keep full precision.
 */
export function sinCosDeg(deg: number, out: number[] | Float64Array = [0, 0]): number[] | Float64Array {
  let r = deg % 360;
  const q = Math.round(r / 90);
  r = (r - q * 90) * DEG;
  const s = Math.sin(r);
  const c = Math.cos(r);
  switch (((q % 4) + 4) % 4) {
    case 0: out[0] = s; out[1] = c; break;
    case 1: out[0] = c; out[1] = -s; break;
    case 2: out[0] = -s; out[1] = -c; break;
    default: out[0] = -c; out[1] = s; break;
  }
  // Avoid -0 so exact values compare cleanly.
  if (out[0] === 0) out[0] = 0;
  if (out[1] === 0) out[1] = 0;
  return out;
}

const scLat = [0, 0];
const scLon = [0, 0];

export function geodeticToEcef(
  latDeg: number,
  lonDeg: number,
  heightM: number,
  out?: Float64Array | number[],
): Float64Array {
  const o = (out ?? new Float64Array(3)) as Float64Array;
  sinCosDeg(latDeg, scLat);
  sinCosDeg(lonDeg, scLon);
  const sp = scLat[0], cp = scLat[1];
  const n = a / Math.sqrt(1 - e2 * sp * sp); // prime vertical radius
  const r = (n + heightM) * cp;
  o[0] = r * scLon[1];
  o[1] = r * scLon[0];
  o[2] = (n * (1 - e2) + heightM) * sp;
  return o;
}

/**
 * ECEF -> geodetic with Vermeille's closed form (J. Geodesy 2002/2011): no
 * iteration, sub-micrometre from the Earth's interior to beyond GEO,
 * including exactly at the poles (handled explicitly: rho = 0). Height is then recomputed from the
 * latitude with the well-conditioned projection formula, which avoids the
 * k + e2 - 1 cancellation of the closed-form height.
 */
export function ecefToGeodetic(x: number, y: number, z: number): Geodetic {
  const rho2 = x * x + y * y;
  const rho = Math.sqrt(rho2);
  const lon = rho === 0 ? 0 : Math.atan2(y, x) / DEG;
  let phi: number;
  if (rho === 0) {
    phi = z >= 0 ? Math.PI / 2 : -Math.PI / 2;
  } else {
    const e4 = e2 * e2;
    const p = rho2 / (a * a);
    const q = ((1 - e2) / (a * a)) * z * z;
    const r = (p + q - e4) / 6;
    let k: number;
    if (r > 0 || q > 0) {
      // Vermeille 2011, eqs. for u: real-root form outside the evolute,
      // trigonometric form inside it (only within ~43 km of the centre).
      const epq = e4 * p * q;
      const ev = 8 * r * r * r + epq;
      let u: number;
      if (ev > 0) {
        const c1 = Math.cbrt(Math.sqrt(ev) + Math.sqrt(epq));
        const c2 = Math.cbrt(Math.sqrt(ev) - Math.sqrt(epq));
        u = r + 0.5 * c1 * c1 + 0.5 * c2 * c2;
      } else {
        const ang = (2 / 3) * Math.atan2(Math.sqrt(epq), Math.sqrt(-ev) + Math.sqrt(-8 * r * r * r));
        u = -4 * r * Math.sin(ang) * Math.cos(Math.PI / 6 + ang);
      }
      const v = Math.sqrt(u * u + e4 * q);
      const w = (e2 * (u + v - q)) / (2 * v);
      k = (u + v) / (Math.sqrt(w * w + u + v) + w);
    } else {
      // Equatorial plane inside the focal disc: latitude is 0 regardless.
      k = 1 - e2;
    }
    const d = (k * rho) / (k + e2);
    phi = 2 * Math.atan2(z, d + Math.hypot(d, z));
  }
  const sp = Math.sin(phi), cp = Math.cos(phi);
  // h = rho cos(phi) + z sin(phi) - a^2/N: stable at every latitude.
  const height = rho * cp + z * sp - a * Math.sqrt(1 - e2 * sp * sp);
  return { lat: phi / DEG, lon, height };
}

/** Unit vector from the Earth's centre through (x, y, z). */
export function geocentricUp(x: number, y: number, z: number, out?: Float64Array | number[]): Float64Array {
  const o = (out ?? new Float64Array(3)) as Float64Array;
  const l = Math.hypot(x, y, z);
  const inv = l > 0 ? 1 / l : 0;
  o[0] = x * inv; o[1] = y * inv; o[2] = z * inv;
  return o;
}

/** Ellipsoid surface normal at a geodetic latitude/longitude (the local "up"). */
export function geodeticUp(latDeg: number, lonDeg: number, out?: Float64Array | number[]): Float64Array {
  const o = (out ?? new Float64Array(3)) as Float64Array;
  sinCosDeg(latDeg, scLat);
  sinCosDeg(lonDeg, scLon);
  o[0] = scLat[1] * scLon[1];
  o[1] = scLat[1] * scLon[0];
  o[2] = scLat[0];
  return o;
}
