// The apparent sun as a direction in ECEF, from a UTC instant.
//
// A low-precision solar ephemeris (Meeus, "Astronomical Algorithms" ch. 25, the one behind NOAA's
// solar calculator): mean longitude and anomaly, the equation of centre, aberration and the main
// nutation term give the apparent ecliptic longitude; the obliquity of date turns it into right
// ascension / declination on the true equator and equinox of date; Greenwich apparent sidereal
// time (GMST + the equation of the equinoxes) turns that into the Earth-fixed frame.
//
// Accuracy against a full ephemeris (astronomy-engine, see tests/unit/sun-position.test.ts):
// at most 0.01° in direction over 1600–2200 (planetary and lunar perturbations are left out),
// 3 s in the equation of time, 1e-4 AU in distance; it degrades slowly beyond (0.03° at 1000 and
// 2500, 0.06° at 3000, where the constant ΔT below also drifts). Polar motion (< 0.5″) and UT1−UTC (< 0.9 s, i.e. < 0.004° of Earth rotation) are
// ignored: JS time is UTC without leap seconds and is taken as UT1.

export type Instant = Date | number;

/** Apparent geocentric position of the sun at one instant; angles in degrees. */
export interface SolarEphemeris {
  /** Apparent ecliptic longitude (true equinox of date). */
  eclipticLongitudeDeg: number;
  /** True obliquity of the ecliptic. */
  obliquityDeg: number;
  /** Apparent right ascension, [0, 360). */
  rightAscensionDeg: number;
  /** Apparent declination: the geodetic latitude of the subsolar point. */
  declinationDeg: number;
  /** Greenwich apparent sidereal time, [0, 360). */
  siderealTimeDeg: number;
  /** Greenwich hour angle of the sun, [−180, 180): 0 at Greenwich apparent noon. */
  greenwichHourAngleDeg: number;
  /** Apparent minus mean solar time, minutes (positive: the sundial runs ahead of the clock). */
  equationOfTimeMin: number;
  /** Earth–sun distance, astronomical units. */
  distanceAu: number;
}

export const ASTRONOMICAL_UNIT_M = 149_597_870_700;

const DEG = Math.PI / 180;
const MS_PER_DAY = 86_400_000;
const J2000_UNIX_DAYS = 10_957.5; // 2000-01-01T12:00Z in days since 1970
// TT − UT. The solar theory runs on TT; ~69 s over 2000–2030, and a 30 s error here moves
// the sun by only 0.0003°, so a constant is enough.
const DELTA_T_S = 69;

const wrap360 = (d: number) => ((d % 360) + 360) % 360;
const wrap180 = (d: number) => wrap360(d + 180) - 180;

/** Milliseconds since 1970-01-01T00:00Z for a Date or a number (already ms). */
export function instantMs(t: Instant): number {
  return typeof t === 'number' ? t : t.getTime();
}

/** The full apparent-sun state at a UTC instant. */
export function solarEphemeris(t: Instant): SolarEphemeris {
  const ms = instantMs(t);
  const dUt = ms / MS_PER_DAY - J2000_UNIX_DAYS; // UT days from J2000
  const T = (dUt + DELTA_T_S / 86_400) / 36_525; // TT Julian centuries

  const L0 = 280.46646 + T * (36000.76983 + T * 0.0003032); // mean longitude
  const M = 357.52911 + T * (35999.05029 - T * 0.0001537); // mean anomaly
  const e = 0.016708634 - T * (0.000042037 + T * 0.0000001267); // orbit eccentricity
  const Mr = M * DEG;
  const C = // equation of centre
    (1.914602 - T * (0.004817 + T * 0.000014)) * Math.sin(Mr) +
    (0.019993 - T * 0.000101) * Math.sin(2 * Mr) +
    0.000289 * Math.sin(3 * Mr);
  const trueLon = L0 + C;
  const v = (M + C) * DEG; // true anomaly
  const distanceAu = (1.000001018 * (1 - e * e)) / (1 + e * Math.cos(v));

  // Longitude of the Moon's ascending node drives the main nutation term.
  const omega = (125.04452 - 1934.136261 * T) * DEG;
  const dPsi = -0.00478 * Math.sin(omega); // nutation in longitude, degrees
  const aberration = -0.00569; // -20.49″ (nearly constant: varies with 1/R by ±1.7 %)
  const lambda = trueLon + aberration + dPsi;

  const eps0 = 23.439291111 - T * (0.013004167 + T * (1.64e-7 - T * 5.036e-7)); // mean obliquity
  const eps = eps0 + 0.00256 * Math.cos(omega); // true obliquity (nutation in obliquity)

  const lr = lambda * DEG, er = eps * DEG;
  const sinL = Math.sin(lr);
  const ra = wrap360(Math.atan2(Math.cos(er) * sinL, Math.cos(lr)) / DEG);
  const dec = Math.asin(Math.sin(er) * sinL) / DEG;

  // GMST (IAU 1982, UT-based); + Δψ cos ε gives apparent sidereal time, consistent with the
  // apparent (true-equinox) right ascension above. The Earth rotation angle alone would not do:
  // it is measured from the CIO, so it differs from GMST by the accumulated precession in RA.
  const Tu = dUt / 36_525;
  const gmst = 280.46061837 + 360.98564736629 * dUt + Tu * Tu * (0.000387933 - Tu / 38_710_000);
  const gast = wrap360(gmst + dPsi * Math.cos(er));
  const gha = wrap180(gast - ra);

  // Apparent solar time at Greenwich is gha/15 + 12 h; mean solar time there is UT.
  const utDeg = (((ms / MS_PER_DAY) % 1) + 1) % 1 * 360;
  const equationOfTimeMin = wrap180(gha + 180 - utDeg) * 4;

  return {
    eclipticLongitudeDeg: wrap360(lambda),
    obliquityDeg: eps,
    rightAscensionDeg: ra,
    declinationDeg: dec,
    siderealTimeDeg: gast,
    greenwichHourAngleDeg: gha,
    equationOfTimeMin,
    distanceAu,
  };
}

/**
 * Unit vector from the Earth's centre toward the apparent sun, in ECEF (x through (0°, 0°),
 * z through the north pole). The subsolar point's longitude is −(Greenwich hour angle).
 */
export function sunDirectionEcef(t: Instant, out?: Float64Array | number[]): Float64Array {
  return ephemerisToEcef(solarEphemeris(t), out);
}

/** The ECEF sun direction of an already computed ephemeris (saves recomputing it). */
export function ephemerisToEcef(eph: SolarEphemeris, out?: Float64Array | number[]): Float64Array {
  const o = (out ?? new Float64Array(3)) as Float64Array;
  const dec = eph.declinationDeg * DEG;
  const lon = -eph.greenwichHourAngleDeg * DEG;
  const c = Math.cos(dec);
  o[0] = c * Math.cos(lon);
  o[1] = c * Math.sin(lon);
  o[2] = Math.sin(dec);
  return o;
}

/** Earth–sun distance in metres (centre to centre). */
export function sunDistanceM(t: Instant): number {
  return solarEphemeris(t).distanceAu * ASTRONOMICAL_UNIT_M;
}

/** Where the sun is at the zenith: geodetic latitude = declination, longitude = −GHA. */
export function subsolarPoint(t: Instant): { lat: number; lon: number } {
  const eph = solarEphemeris(t);
  return { lat: eph.declinationDeg, lon: wrap180(-eph.greenwichHourAngleDeg) };
}
