// The low-precision apparent sun against astronomy-engine (a full VSOP87-based ephemeris with
// precession, nutation, aberration and light time) as the reference.
import { describe, expect, test } from 'vitest';
import * as A from 'astronomy-engine';
import {
  ASTRONOMICAL_UNIT_M, solarEphemeris, subsolarPoint, sunDirectionEcef, sunDistanceM,
} from '../../src/core/sun/sun-position';
import { equationOfTimeMinutes, localApparentSolarTime, sunHorizontal } from '../../src/core/sun/solar-time';

const DEG = Math.PI / 180;
const HOUR = 3_600_000;

/** Reference apparent sun in ECEF: EQJ → true equator of date → rotate by GAST about z. */
function refEcef(ms: number): { dir: number[]; au: number } {
  const d = new Date(ms);
  const v = A.RotateVector(A.Rotation_EQJ_EQD(d), A.GeoVector(A.Body.Sun, d, true));
  const th = A.SiderealTime(d) * 15 * DEG;
  const x = v.x * Math.cos(th) + v.y * Math.sin(th);
  const y = -v.x * Math.sin(th) + v.y * Math.cos(th);
  const au = Math.hypot(x, y, v.z);
  return { dir: [x / au, y / au, v.z / au], au };
}

const angleDeg = (a: ArrayLike<number>, b: ArrayLike<number>) =>
  Math.acos(Math.min(1, a[0] * b[0] + a[1] * b[1] + a[2] * b[2])) / DEG;

// Several years, two days in every month (all seasons), times of day round the clock.
const instants: number[] = [];
for (const year of [1987, 1999, 2008, 2016, 2024, 2025, 2037, 2050]) {
  for (let month = 0; month < 12; month++) {
    for (const day of [3, 21]) {
      for (let h = 0; h < 24; h += 5) instants.push(Date.UTC(year, month, day, h, 17, 30));
    }
  }
}

describe('sunDirectionEcef vs astronomy-engine', () => {
  test('direction within 0.02° (≪ 1°) over the whole grid', () => {
    let max = 0;
    for (const ms of instants) {
      const s = sunDirectionEcef(ms);
      expect(Math.hypot(s[0], s[1], s[2])).toBeCloseTo(1, 14);
      max = Math.max(max, angleDeg(s, refEcef(ms).dir));
    }
    console.log(`sun direction: max error ${max.toFixed(4)}° over ${instants.length} instants`);
    expect(max).toBeLessThan(0.02);
  });

  test('accepts a Date or ms and writes into out', () => {
    const ms = Date.UTC(2024, 5, 20, 20, 51);
    const out = new Float64Array(3);
    expect(sunDirectionEcef(new Date(ms), out)).toBe(out);
    expect(Array.from(out)).toEqual(Array.from(sunDirectionEcef(ms)));
  });

  test('distance within 2e-4 AU; perihelion in early January, aphelion in early July', () => {
    let max = 0;
    for (const ms of instants) max = Math.max(max, Math.abs(solarEphemeris(ms).distanceAu - refEcef(ms).au));
    console.log(`sun distance: max error ${max.toExponential(2)} AU`);
    expect(max).toBeLessThan(2e-4);
    // 2024: perihelion 147.1006 Gm on 3 Jan, aphelion 152.1000 Gm on 5 Jul.
    expect(Math.abs(sunDistanceM(Date.UTC(2024, 0, 3, 1)) - 147.1006e9)).toBeLessThan(1e-4 * ASTRONOMICAL_UNIT_M);
    expect(Math.abs(sunDistanceM(Date.UTC(2024, 6, 5, 5)) - 152.1e9)).toBeLessThan(1e-4 * ASTRONOMICAL_UNIT_M);
  });
});

describe('equation of time vs astronomy-engine', () => {
  // Reference: the sun's hour angle at Greenwich + 12 h is apparent solar time; UT is mean time.
  const refEot = (ms: number) => {
    const ha = A.HourAngle(A.Body.Sun, new Date(ms), new A.Observer(0, 0, 0));
    const ut = (ms / HOUR) % 24;
    return ((((ha + 12 - ut) * 60 + 720) % 1440) + 1440) % 1440 - 720;
  };

  test('within 10 s (brief: ~30 s) over the grid', () => {
    let max = 0;
    for (const ms of instants) max = Math.max(max, Math.abs(equationOfTimeMinutes(ms) - refEot(ms)) * 60);
    console.log(`equation of time: max error ${max.toFixed(2)} s`);
    expect(max).toBeLessThan(10);
  });

  test('the familiar extremes: ≈ +16.4 min early November, ≈ −14.2 min mid February', () => {
    expect(equationOfTimeMinutes(Date.UTC(2024, 10, 3, 12))).toBeCloseTo(16.4, 0);
    expect(equationOfTimeMinutes(Date.UTC(2024, 1, 11, 12))).toBeCloseTo(-14.2, 0);
  });
});

describe('elevation/azimuth at places vs astronomy-engine', () => {
  const places: [string, number, number][] = [
    ['equator', 0, 0],
    ['Helsinki', 60.17, 24.95],
    ['south pole region', -89.5, 139.27],
    ['McMurdo', -77.85, 166.67],
    ['date line east', -16.5, 179.99],
    ['date line west', 52, -179.99],
  ];
  /** Unit ENU vector from elevation/azimuth, to compare without the azimuth singularity at the zenith. */
  const enu = (el: number, az: number) =>
    [Math.cos(el * DEG) * Math.sin(az * DEG), Math.cos(el * DEG) * Math.cos(az * DEG), Math.sin(el * DEG)];

  for (const [name, lat, lon] of places) {
    test(`${name} (${lat}, ${lon}): sky direction within 0.02°, solar time within 5 s`, () => {
      const obs = new A.Observer(lat, lon, 0);
      let maxDir = 0, maxLast = 0;
      for (const ms of instants) {
        const d = new Date(ms);
        const eq = A.Equator(A.Body.Sun, d, obs, true, true);
        const ref = A.Horizon(d, obs, eq.ra, eq.dec);
        const ours = sunHorizontal(ms, lat, lon);
        maxDir = Math.max(maxDir, angleDeg(enu(ours.elevationDeg, ours.azimuthDeg), enu(ref.altitude, ref.azimuth)));
        const refLast = (A.HourAngle(A.Body.Sun, d, obs) + 12) % 24;
        let dh = localApparentSolarTime(ms, lon) - refLast;
        dh -= 24 * Math.round(dh / 24);
        maxLast = Math.max(maxLast, Math.abs(dh) * 3600);
      }
      console.log(`${name}: max sky-direction error ${maxDir.toFixed(4)}°, solar time ${maxLast.toFixed(2)} s`);
      expect(maxDir).toBeLessThan(0.02);
      expect(maxLast).toBeLessThan(5); // 0.01° of hour angle is 2.4 s
    });
  }
});

describe('subsolar point', () => {
  test('latitude equals the declination, and the sun stands at the zenith there', () => {
    for (const ms of instants.filter((_, i) => i % 7 === 0)) {
      const p = subsolarPoint(ms);
      expect(p.lat).toBe(solarEphemeris(ms).declinationDeg);
      expect(sunHorizontal(ms, p.lat, p.lon).elevationDeg).toBeGreaterThan(90 - 1e-9);
      // And the geocentric reference declination agrees (geodetic normal ≡ sun direction).
      const r = refEcef(ms).dir;
      expect(Math.abs(p.lat - Math.asin(r[2]) / DEG)).toBeLessThan(0.01);
    }
  });

  test('declination reaches ±23.44° at the solstices and crosses 0 at the equinoxes', () => {
    for (const year of [2000, 2024, 2049]) {
      const s = A.Seasons(year);
      expect(solarEphemeris(s.jun_solstice.date).declinationDeg).toBeCloseTo(23.44, 1);
      expect(solarEphemeris(s.dec_solstice.date).declinationDeg).toBeCloseTo(-23.44, 1);
      expect(Math.abs(solarEphemeris(s.mar_equinox.date).declinationDeg)).toBeLessThan(0.01);
      expect(Math.abs(solarEphemeris(s.sep_equinox.date).declinationDeg)).toBeLessThan(0.01);
    }
  });
});
