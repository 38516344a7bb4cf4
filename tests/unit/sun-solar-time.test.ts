// Known solar events and the consistency of local solar time with the sun's place in the sky.
import { describe, expect, test } from 'vitest';
import * as A from 'astronomy-engine';
import {
  equationOfTimeMinutes, localApparentSolarTime, localMeanSolarTime, sunElevationDeg, sunHorizontal,
} from '../../src/core/sun/solar-time';
import { solarEphemeris } from '../../src/core/sun/sun-position';

const HOUR = 3_600_000;
const wrap12 = (h: number) => h - 24 * Math.round(h / 24);

/** The instant of local apparent noon at a longitude on a UTC day (two fixed-point steps). */
function solarNoon(year: number, month: number, day: number, lonDeg: number): number {
  let ms = Date.UTC(year, month - 1, day, 12) - (lonDeg / 15) * HOUR;
  for (let i = 0; i < 3; i++) ms -= wrap12(localApparentSolarTime(ms, lonDeg) - 12) * HOUR;
  return ms;
}

const HELSINKI = { lat: 60.17, lon: 24.95 };

describe('local solar time', () => {
  test('mean solar time is UT shifted 1 h per 15° east, wrapped into [0, 24)', () => {
    const ms = Date.UTC(2024, 2, 1, 6, 30);
    expect(localMeanSolarTime(ms, 0)).toBeCloseTo(6.5, 12);
    expect(localMeanSolarTime(ms, 15)).toBeCloseTo(7.5, 12);
    expect(localMeanSolarTime(ms, -105)).toBeCloseTo(23.5, 12);
    expect(localMeanSolarTime(new Date(ms), 180)).toBeCloseTo(18.5, 12);
  });

  test('apparent − mean solar time is the equation of time, at every longitude', () => {
    for (const ms of [Date.UTC(2024, 1, 11, 3), Date.UTC(2024, 10, 3, 17), Date.UTC(2031, 6, 26, 23, 59)]) {
      for (const lon of [-179.99, -75, 0, 24.95, 179.99]) {
        const d = wrap12(localApparentSolarTime(ms, lon) - localMeanSolarTime(ms, lon)) * 60;
        expect(d).toBeCloseTo(equationOfTimeMinutes(ms), 6); // ms→hours rounding ~1e-10 h
        const last = localApparentSolarTime(ms, lon);
        expect(last >= 0 && last < 24).toBe(true);
      }
    }
  });

  test('is continuous across the date line', () => {
    const ms = Date.UTC(2024, 8, 9, 11, 59);
    const east = localApparentSolarTime(ms, 179.999), west = localApparentSolarTime(ms, -179.999);
    expect(Math.abs(wrap12(east - west)) * 3600).toBeLessThan(1);
  });

  test('at local apparent noon the sun is due south of Helsinki (north of Sydney), at its highest', () => {
    const noon = solarNoon(2024, 4, 15, HELSINKI.lon);
    expect(sunHorizontal(noon, HELSINKI.lat, HELSINKI.lon).azimuthDeg).toBeCloseTo(180, 4);
    for (const dt of [-10, 10]) {
      expect(sunElevationDeg(noon + dt * 60_000, HELSINKI.lat, HELSINKI.lon))
        .toBeLessThan(sunElevationDeg(noon, HELSINKI.lat, HELSINKI.lon));
    }
    const sydNoon = solarNoon(2024, 4, 15, 151.21);
    const az = sunHorizontal(sydNoon, -33.87, 151.21).azimuthDeg;
    expect(Math.min(az, 360 - az)).toBeLessThan(1e-3);
  });
});

describe('known events', () => {
  test('March equinox, lat 0: at 12:00 local solar time the sun is at the zenith', () => {
    for (const year of [2020, 2024, 2025, 2040]) {
      const eq = A.Seasons(year).mar_equinox.date.getTime();
      // The meridian where it is local noon at the moment of the equinox...
      const lon = -solarEphemeris(eq).greenwichHourAngleDeg;
      expect(localApparentSolarTime(eq, lon)).toBeCloseTo(12, 9);
      expect(sunElevationDeg(eq, 0, lon)).toBeGreaterThan(89.99);
      // ...and at Greenwich on the same day: the declination drifts 0.4°/day, so near-zenith.
      const day = new Date(eq);
      const noon = solarNoon(day.getUTCFullYear(), day.getUTCMonth() + 1, day.getUTCDate(), 0);
      expect(sunElevationDeg(noon, 0, 0)).toBeGreaterThan(89.5);
    }
  });

  test('equinox morning on the equator: the sun rises due east and climbs 15° an hour', () => {
    const noon = solarNoon(2024, 3, 20, 0);
    const h = sunHorizontal(noon - 3 * HOUR, 0, 0);
    expect(h.elevationDeg).toBeCloseTo(45, 0);
    expect(Math.abs(h.azimuthDeg - 90)).toBeLessThan(0.2);
  });

  // Noon elevation = 90° − lat + declination (the brief's "≈ 53.4°" is 0.13° high: with
  // δ = 23.44° it is 53.27°; refraction only adds 0.01° at that height).
  test('Helsinki midsummer noon ≈ 53.27°, midwinter noon ≈ 6.39°, as astronomy-engine says', () => {
    const obs = new A.Observer(HELSINKI.lat, HELSINKI.lon, 0);
    for (const [m, d, expected] of [[6, 20, 53.27], [12, 21, 6.39]] as const) {
      const noon = solarNoon(2024, m, d, HELSINKI.lon);
      const el = sunElevationDeg(noon, HELSINKI.lat, HELSINKI.lon);
      expect(Math.abs(el - expected)).toBeLessThan(0.02);
      const eq = A.Equator(A.Body.Sun, new Date(noon), obs, true, true);
      expect(Math.abs(el - A.Horizon(new Date(noon), obs, eq.ra, eq.dec).altitude)).toBeLessThan(0.02);
    }
  });

  test('June solstice: midnight sun at 80°N, polar night at 80°S, and the reverse in December', () => {
    const june = A.Seasons(2024).jun_solstice.date.getTime();
    const dec = A.Seasons(2024).dec_solstice.date.getTime();
    for (let h = 0; h < 24; h++) {
      expect(sunElevationDeg(june + h * HOUR, 80, 10)).toBeGreaterThan(0);
      expect(sunElevationDeg(june + h * HOUR, -80, 10)).toBeLessThan(0);
      expect(sunElevationDeg(dec + h * HOUR, 80, -120)).toBeLessThan(0);
      expect(sunElevationDeg(dec + h * HOUR, -89.9, 0)).toBeCloseTo(23.44 - 0.1, 0);
    }
  });
});
