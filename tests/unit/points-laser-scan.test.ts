import { describe, expect, test } from 'vitest';
import type { LaserScan } from '../../src/core/messages/laser-scan';
import { laserScanPoints } from '../../src/layers/points/laser-scan-points';

const scan = (over: Partial<LaserScan> = {}): LaserScan => ({
  kind: 'laser-scan', stamp: 0n, frameId: 'laser',
  pose: { position: { x: 0, y: 0, z: 0 }, orientation: { x: 0, y: 0, z: 0, w: 1 } },
  // Five rays at 0, 45, 90, 135 and 180 degrees.
  startAngle: 0, endAngle: Math.PI,
  ranges: Float32Array.from([1, NaN, 2, 0.05, 3]),
  intensities: Float32Array.from([10, 20, 30, 40, 50]),
  rangeMin: 0.1, rangeMax: 30,
  ...over,
});
const near = (a: Float32Array, b: number[]) => {
  expect(a.length).toBe(b.length);
  b.forEach((v, i) => expect(a[i]).toBeCloseTo(v, 5));
};

describe('laser scan → points', () => {
  test('returns in the scan plane; NaN and below-minimum ranges dropped with their intensities', () => {
    const p = laserScanPoints(scan());
    expect(p.count).toBe(3);
    near(p.positions, [1, 0, 0, 0, 2, 0, -3, 0, 0]);
    expect(Array.from(p.scalars!)).toEqual([10, 30, 50]);
  });
  test('the scan pose moves and turns the plane (90° about z, then +10 x, +1 z)', () => {
    const s = Math.SQRT1_2;
    const p = laserScanPoints(scan({ pose: { position: { x: 10, y: 0, z: 1 }, orientation: { x: 0, y: 0, z: s, w: s } } }));
    near(p.positions, [10, 1, 1, 8, 0, 1, 10, -3, 1]);
  });
  test('range limits are inclusive; above-maximum and infinite ranges dropped', () => {
    const p = laserScanPoints(scan({ ranges: Float32Array.from([0.5, 30, 30.5, Infinity, -Infinity]), intensities: new Float32Array(0), rangeMin: 0.5 }));
    expect(p.count).toBe(2);
    near(p.positions, [0.5, 0, 0, 30 * Math.SQRT1_2, 30 * Math.SQRT1_2, 0]); // rays 0 and 1 (0°, 45°)
    expect(p).not.toHaveProperty('scalars'); // no intensities in the message
  });
  test('a NaN limit is no limit; a single ray sits at startAngle', () => {
    const p = laserScanPoints(scan({ startAngle: Math.PI / 2, ranges: Float32Array.from([5]), intensities: Float32Array.from([1]), rangeMin: NaN, rangeMax: NaN }));
    near(p.positions, [0, 5, 0]);
  });
});
