import { describe, expect, test } from 'vitest';
import { gridLines } from '../../src/layers/grid/grid-geometry';

describe('gridLines', () => {
  test('a 2 m grid with 1 m spacing: 5 lines each way, cut per cell, majors on multiples', () => {
    const g = gridLines({ halfSize: 2, spacing: 1, majorEvery: 2, minorColor: [0, 0, 0], majorColor: [1, 1, 1] });
    // 5 lines × 4 cells × 2 directions = 40 segments = 80 vertices.
    expect(g.positions.length).toBe(80 * 3);
    expect(g.colors.length).toBe(80 * 3);
    let lengthSum = 0;
    for (let i = 0; i < g.positions.length; i += 6) {
      const [x0, y0, z0, x1, y1, z1] = g.positions.subarray(i, i + 6);
      expect(z0).toBe(0);
      expect(z1).toBe(0);
      lengthSum += Math.hypot(x1 - x0, y1 - y0);
      // Major lines sit where the constant coordinate is a multiple of 2 m.
      const constant = x0 === x1 ? x0 : y0;
      expect(g.colors[i]).toBe(Math.abs(constant) % 2 === 0 ? 1 : 0);
    }
    // Every line spans the full 4 m: 10 lines × 4 m.
    expect(lengthSum).toBeCloseTo(40, 9);
  });

  test('refuses a zero spacing', () => {
    expect(() => gridLines({ spacing: 0 })).toThrow(/spacing/);
  });
});
