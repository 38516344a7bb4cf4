import { Matrix4 } from '@math.gl/core';
import { describe, expect, test } from 'vitest';
import { maxScale, screenSpaceError, type SseView } from '../../src/core/lod/screen-space-error';

const DEG = Math.PI / 180;
const view = (heightPx: number, fovDeg: number, horizonDensity = 0, horizonStrength = 0): SseView => ({
  heightPx, fovY: fovDeg * DEG, horizonDensity, horizonStrength,
});

describe('screenSpaceError', () => {
  test('hand formula geometricError·H / (d·2·tan(fov/2))', () => {
    // fov 90°: tan 45° = 1, so sse = e·H / (2d).
    expect(screenSpaceError(10, 500, view(1000, 90))).toBeCloseTo(10, 12);
    expect(screenSpaceError(1, 1, view(720, 90))).toBeCloseTo(360, 10);
    // fov 60°: tan 30° = 1/√3, so sse = e·H·√3 / (2d).
    expect(screenSpaceError(16, 1000, view(1080, 60))).toBeCloseTo((16 * 1080 * Math.sqrt(3)) / 2000, 12);
    // fov 45°: tan 22.5° = √2 - 1.
    expect(screenSpaceError(4, 250, view(800, 45))).toBeCloseTo((4 * 800) / (500 * (Math.SQRT2 - 1)), 10);
  });

  test('inversely proportional to distance', () => {
    const v = view(900, 50);
    expect(screenSpaceError(3, 100, v) / screenSpaceError(3, 400, v)).toBeCloseTo(4, 12);
  });

  test('zero geometric error is 0 at any distance, even with a horizon term', () => {
    expect(screenSpaceError(0, 1000, view(1080, 60))).toBe(0);
    expect(screenSpaceError(0, 0, view(1080, 60))).toBe(0);
    expect(screenSpaceError(0, 5000, view(1080, 60, 1e-3, 24))).toBe(0);
  });

  test('distance 0 does not divide by zero', () => {
    expect(Number.isFinite(screenSpaceError(1, 0, view(1080, 60)))).toBe(true);
    expect(screenSpaceError(1, 0, view(1080, 60))).toBeGreaterThan(1e6);
  });

  test('the horizon term subtracts fog · strength', () => {
    // d·k = 1: fog = 1 - 1/e. Plain sse = 100·1000/(2·1000) = 50.
    expect(screenSpaceError(100, 1000, view(1000, 90, 1e-3, 24))).toBeCloseTo(50 - 24 * (1 - Math.exp(-1)), 12);
    // d·k = 0.5: fog = 1 - e^-0.25.
    expect(screenSpaceError(100, 500, view(1000, 90, 1e-3, 10))).toBeCloseTo(100 - 10 * (1 - Math.exp(-0.25)), 12);
    // Density 0 removes the term whatever the strength.
    expect(screenSpaceError(100, 1000, view(1000, 90, 0, 24))).toBeCloseTo(50, 12);
  });
});

describe('maxScale', () => {
  test('diag(2, 3, 4) → 4, whatever the order and translation', () => {
    expect(maxScale(new Matrix4().scale([2, 3, 4]))).toBeCloseTo(4, 15);
    expect(maxScale([4, 0, 0, 0, 0, 3, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1])).toBeCloseTo(4, 15);
    expect(maxScale([2, 0, 0, 0, 0, 4, 0, 0, 0, 0, 3, 0, 1e6, -2e6, 3e6, 1])).toBeCloseTo(4, 15);
    expect(maxScale([-7, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1])).toBeCloseTo(7, 15);
  });

  test('rotation × scale built with math.gl keeps the largest scale', () => {
    const m = new Matrix4().translate([10, 20, 30]).rotateZ(0.3).rotateX(0.7).rotateY(-1.1).scale([2, 5, 3]);
    expect(maxScale(m)).toBeCloseTo(5, 13);
    const m2 = new Matrix4().rotateXYZ([0.4, -0.9, 2.2]).scale([0.25, 0.5, 0.125]);
    expect(maxScale(m2)).toBeCloseTo(0.5, 14);
    // The real dragon root transform of TilesetWithDiscreteLOD scales uniformly by 100.
    const dragon = [
      96.86356343768793, 24.848542777253734, 0, 0, -15.986465724980844, 62.317780594908875, 76.5566922962899, 0,
      19.02322243409411, -74.15554020821229, 64.3356267137516, 0, 1215107.7612304366, -4736682.902037748, 4081926.095098698, 1,
    ];
    expect(maxScale(dragon)).toBeCloseTo(100, 9);
  });
});
