import { describe, expect, test } from 'vitest';
import { boundingSphere } from '../../src/layers/mesh/solid-mesh-layer';

const pts = (...ps: number[][]) => new Float32Array(ps.flat());
const dist = (p: ArrayLike<number>, q: ArrayLike<number>) => Math.hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);

describe('boundingSphere', () => {
  test('unit cube corners: centre (½, ½, ½), radius √3 / 2', () => {
    const corners: number[][] = [];
    for (const x of [0, 1]) for (const y of [0, 1]) for (const z of [0, 1]) corners.push([x, y, z]);
    const s = boundingSphere(pts(...corners));
    expect(s.centre).toEqual([0.5, 0.5, 0.5]);
    expect(s.radius).toBeCloseTo(Math.sqrt(3) / 2, 15);
  });

  test('hand-computed cases', () => {
    // Two points: the midpoint, half the distance.
    expect(boundingSphere(pts([0, 0, 0], [2, 0, 0]))).toEqual({ centre: [1, 0, 0], radius: 1 });
    // One point: a sphere of radius 0 at it.
    expect(boundingSphere(pts([3, -4, 5]))).toEqual({ centre: [3, -4, 5], radius: 0 });
    // Box [-1, -2, -3] .. [4, 5, 6] (any points spanning it): centre (1.5, 1.5, 1.5), radius ½ √(5² + 7² + 9²).
    const s = boundingSphere(pts([-1, 5, 0], [4, -2, 6], [0, 0, -3], [1, 1, 1]));
    expect(s.centre).toEqual([1.5, 1.5, 1.5]);
    expect(s.radius).toBeCloseTo(Math.sqrt(25 + 49 + 81) / 2, 12);
    // A flat quad: radius is half its diagonal.
    const q = boundingSphere(pts([-1, -1.5, 0], [1, -1.5, 0], [1, 1.5, 0], [-1, 1.5, 0]));
    expect(q.centre).toEqual([0, 0, 0]);
    expect(q.radius).toBeCloseTo(Math.hypot(1, 1.5), 12);
  });

  test('empty input: radius 0 at the origin', () => {
    expect(boundingSphere(new Float32Array(0))).toEqual({ centre: [0, 0, 0], radius: 0 });
  });

  test('contains every point of random clouds', () => {
    let seed = 11;
    const rnd = () => ((seed = (seed * 16807) % 2147483647) / 2147483647);
    for (let k = 0; k < 50; k++) {
      const n = 1 + Math.floor(rnd() * 200);
      const scale = 10 ** (rnd() * 6 - 2);
      const off = [rnd() - 0.5, rnd() - 0.5, rnd() - 0.5].map((v) => v * 1e3);
      const p = new Float32Array(n * 3);
      for (let i = 0; i < p.length; i++) p[i] = off[i % 3] + (rnd() - 0.5) * scale;
      const s = boundingSphere(p);
      let far = 0;
      for (let i = 0; i < n; i++) {
        const d = dist(s.centre, p.subarray(i * 3, i * 3 + 3));
        far = Math.max(far, d);
        expect(d).toBeLessThanOrEqual(s.radius * (1 + 1e-12));
      }
      // Box-based but not wasteful: at most √3 × the distance to the farthest point.
      expect(s.radius).toBeLessThanOrEqual(far * Math.sqrt(3) * (1 + 1e-9) + 1e-12);
    }
  });
});
