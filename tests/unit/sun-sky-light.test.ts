import { describe, expect, test } from 'vitest';
import {
  daylightTint, elevationFromNormalDot, goldenHourFactor, NIGHT_TINT, NOON_TINT, skyAmbient, smoothstep,
  terminatorFactor, type Rgb,
} from '../../src/core/sun/sky-light';

const luminance = (c: Rgb) => 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
const sweep = Array.from({ length: 361 }, (_, i) => -90 + i * 0.5); // −90°…+90°

describe('terminator', () => {
  test('0 at night, ½ at the horizon, 1 in the day, across civil twilight', () => {
    expect(terminatorFactor(-90)).toBe(0);
    expect(terminatorFactor(-6)).toBe(0);
    expect(terminatorFactor(0)).toBe(0.5);
    expect(terminatorFactor(6)).toBe(1);
    expect(terminatorFactor(60)).toBe(1);
    expect(terminatorFactor(-3)).toBeGreaterThan(0);
    expect(terminatorFactor(3)).toBeLessThan(1);
  });

  test('smooth, monotonic and symmetric about the horizon', () => {
    let prev = -1;
    for (const e of sweep) {
      const t = terminatorFactor(e);
      expect(t).toBeGreaterThanOrEqual(prev);
      expect(t + terminatorFactor(-e)).toBeCloseTo(1, 12);
      prev = t;
    }
    expect(smoothstep(0, 1, 0.5)).toBe(0.5);
    expect(smoothstep(0, 1, 2)).toBe(1);
  });

  test('elevationFromNormalDot: dot = sin(elevation), clamped', () => {
    expect(elevationFromNormalDot(1)).toBeCloseTo(90, 12);
    expect(elevationFromNormalDot(0)).toBe(0);
    expect(elevationFromNormalDot(Math.sin(-0.1))).toBeCloseTo(-0.1 * 180 / Math.PI, 12);
    expect(elevationFromNormalDot(1 + 1e-12)).toBeCloseTo(90, 12);
  });
});

describe('sky ambient', () => {
  test('noon is white-ish and the brightest', () => {
    const c = skyAmbient(60);
    expect(c).toEqual([...NOON_TINT]);
    expect(Math.min(...c) / Math.max(...c)).toBeGreaterThan(0.9);
    expect(luminance(c)).toBeGreaterThan(0.9);
  });

  test('sunset is warm (r > g > b) through golden hour and the start of twilight', () => {
    for (const e of [-4, -2, 0, 2, 5, 8]) {
      const [r, g, b] = skyAmbient(e);
      expect(r).toBeGreaterThan(g);
      expect(g).toBeGreaterThan(b);
    }
    const [r, , b] = skyAmbient(0);
    expect(r / b).toBeGreaterThan(3);
    expect(goldenHourFactor(0)).toBe(1);
    expect(goldenHourFactor(10)).toBe(0);
  });

  test('night is dim and bluish (b > g > r)', () => {
    for (const e of [-6, -18, -90]) {
      const c = skyAmbient(e);
      expect(c).toEqual([...NIGHT_TINT]);
      expect(c[2]).toBeGreaterThan(c[1]);
      expect(c[1]).toBeGreaterThan(c[0]);
      expect(luminance(c)).toBeLessThan(0.03 * luminance(skyAmbient(60)));
    }
  });

  test('luminance never decreases as the sun rises; the daylight only warms toward the horizon', () => {
    let prev = 0, prevWarmth = Infinity;
    for (const e of sweep) {
      const l = luminance(skyAmbient(e));
      expect(l).toBeGreaterThanOrEqual(prev - 1e-15);
      prev = l;
      const d = daylightTint(e);
      const warmth = d[0] / d[2];
      expect(warmth).toBeLessThanOrEqual(prevWarmth + 1e-12);
      prevWarmth = warmth;
    }
  });

  test('all channels are finite, non-negative linear values ≤ 1', () => {
    for (const e of sweep) {
      for (const v of skyAmbient(e)) expect(v >= 0 && v <= 1).toBe(true);
    }
  });
});
