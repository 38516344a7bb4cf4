import { describe, expect, test } from 'vitest';
import { horizonAdjustedSse, horizonFactor, sseFog } from '../../src/core/lod/horizon-sse';

// References are hand values: the factor is (1 - |cos(view, up)|) · (1 - clamp(alt / fade)), the
// fog is 1 - exp(-(d·k)²). Up is the geocentric radial direction of the eye.

const R = 6378137;
const eyeX = [R, 0, 0]; // on the equator at lon 0: up = +X exactly
// An eye off the axes (up = its own direction), with a horizontal direction built by hand.
const eyeOblique = [3e6, -4e6, 12e6]; // |eye| = 13e6
const horizontalOblique = [4, 3, 0]; // · eye = 12e6 - 12e6 + 0 = 0

describe('horizonFactor', () => {
  test('looking along the ground at altitude 0 gives 1', () => {
    expect(horizonFactor([0, 1, 0], eyeX, 0)).toBeCloseTo(1, 15);
    expect(horizonFactor([0, 0, -1], eyeX, 0)).toBeCloseTo(1, 15);
    expect(horizonFactor(horizontalOblique, eyeOblique, 0)).toBeCloseTo(1, 15);
  });

  test('looking straight down (or up) gives 0', () => {
    expect(horizonFactor([-1, 0, 0], eyeX, 0)).toBeCloseTo(0, 15);
    expect(horizonFactor([1, 0, 0], eyeX, 0)).toBeCloseTo(0, 15);
    expect(horizonFactor([-3, 4, -12], eyeOblique, 0)).toBeCloseTo(0, 14);
  });

  test('0 at and above fadeAltitude', () => {
    expect(horizonFactor([0, 1, 0], eyeX, 4000)).toBe(0);
    expect(horizonFactor([0, 1, 0], eyeX, 25000)).toBe(0);
    expect(horizonFactor([0, 1, 0], eyeX, 1000, 1000)).toBe(0);
  });

  test('linear fade between 0 and fadeAltitude (default 4000 m)', () => {
    expect(horizonFactor([0, 1, 0], eyeX, 1000)).toBeCloseTo(0.75, 15);
    expect(horizonFactor([0, 1, 0], eyeX, 2000)).toBeCloseTo(0.5, 15);
    expect(horizonFactor([0, 1, 0], eyeX, 3000)).toBeCloseTo(0.25, 15);
    expect(horizonFactor([0, 1, 0], eyeX, 500, 2000)).toBeCloseTo(0.75, 15);
    // Below the ellipsoid counts as street level, not as more than 1.
    expect(horizonFactor([0, 1, 0], eyeX, -50)).toBeCloseTo(1, 15);
  });

  test('intermediate angle: 45° below the horizon at 1000 m is (1 - √2/2)·0.75', () => {
    expect(horizonFactor([-1, 1, 0], eyeX, 1000)).toBeCloseTo((1 - Math.SQRT1_2) * 0.75, 14);
    // 60° from the vertical: |cos| = 1/2.
    expect(horizonFactor([-1, Math.sqrt(3), 0], eyeX, 0)).toBeCloseTo(0.5, 14);
  });

  test('symmetric in the sign of the view direction and independent of its length', () => {
    const dirs = [[-1, 1, 0], [0.3, -2, 5], [-3, 4, -12], [7, 0.1, -0.2]];
    for (const d of dirs) {
      for (const alt of [0, 1234, 3999]) {
        const f = horizonFactor(d, eyeOblique, alt);
        expect(horizonFactor(d.map((x) => -x), eyeOblique, alt)).toBeCloseTo(f, 14);
        expect(horizonFactor(d.map((x) => 9 * x), eyeOblique, alt)).toBeCloseTo(f, 14);
      }
    }
  });
});

describe('sseFog', () => {
  test('0 at the eye', () => {
    expect(sseFog(0, 1e-3)).toBe(0);
    expect(sseFog(5000, 0)).toBe(0);
  });

  test('hand-computed points of 1 - exp(-(d·k)²)', () => {
    expect(sseFog(1000, 1e-3)).toBeCloseTo(0.6321205588285577, 14); // 1 - 1/e
    expect(sseFog(500, 1e-3)).toBeCloseTo(0.22119921692859512, 14); // 1 - e^-0.25
    expect(sseFog(2000, 1e-3)).toBeCloseTo(0.9816843611112658, 14); // 1 - e^-4
    // 1 - e^-x with x = 0.0004, by its series x - x²/2 + x³/6 - x⁴/24.
    expect(sseFog(100, 2e-4)).toBeCloseTo(4e-4 - 8e-8 + 6.4e-11 / 6 - 2.56e-14 / 24, 15);
  });

  test('→ 1 far away, monotonic on the way', () => {
    expect(sseFog(1e6, 1e-3)).toBeCloseTo(1, 15);
    let prev = -1;
    for (let d = 0; d <= 5000; d += 250) {
      const f = sseFog(d, 5e-4);
      expect(f).toBeGreaterThan(prev);
      expect(f).toBeLessThanOrEqual(1);
      prev = f;
    }
  });
});

describe('horizonAdjustedSse', () => {
  test('subtracts fog · factor', () => {
    expect(horizonAdjustedSse(10, 1000, 1e-3, 2)).toBeCloseTo(10 - 2 * 0.6321205588285577, 13);
    expect(horizonAdjustedSse(10, 0, 1e-3, 50)).toBe(10);
  });

  test('never negative', () => {
    expect(horizonAdjustedSse(1, 1e5, 1e-3, 24)).toBe(0);
    expect(horizonAdjustedSse(0.5, 1000, 1e-3, 24)).toBe(0);
    for (const sse of [0, 0.1, 3, 20]) {
      for (const d of [0, 10, 1000, 1e6]) {
        for (const f of [0, 1, 24, 1000]) expect(horizonAdjustedSse(sse, d, 1e-3, f)).toBeGreaterThanOrEqual(0);
      }
    }
  });
});
