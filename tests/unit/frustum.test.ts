import { describe, expect, test } from 'vitest';
import {
  PLANE_FAR, PLANE_NEAR, boxInFrustum, frustumPlanes, obbInFrustum, sphereInFrustum,
} from '../../src/core/frustum';

// Hand-built camera at the origin looking down -Z, 90° fov, aspect 1, near 1,
// far 100: the frustum at depth d spans x, y in [-d, d].
const n = 1, f = 100;
// Reversed-Z WebGPU: z_ndc = n (f + z) / ((f - n)(-z)).
const reversed = new Float64Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, n / (f - n), -1, 0, 0, (n * f) / (f - n), 0]);
// Standard WebGPU (z_ndc 0 at near, 1 at far): z_clip = f/(n-f) z + n f/(n-f).
const standard = new Float64Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, f / (n - f), -1, 0, 0, (n * f) / (n - f), 0]);
// Infinite reversed-Z: z_clip = n, w = -z.
const infinite = new Float64Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, -1, 0, 0, n, 0]);

/** Independent reference: is a point inside the clip volume 0 <= z <= w, |x|,|y| <= w? */
function clipInside(m: ArrayLike<number>, p: number[]): boolean {
  const c = [0, 1, 2, 3].map((r) => m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r]);
  const w = c[3];
  return w > 0 && Math.abs(c[0]) <= w && Math.abs(c[1]) <= w && c[2] >= 0 && c[2] <= w;
}

const matrices: [string, Float64Array, boolean][] = [['reversed-Z', reversed, true], ['standard', standard, false]];

describe.each(matrices)('frustumPlanes + sphereInFrustum (%s)', (_name, m, rev) => {
  const planes = frustumPlanes(m, undefined, rev);

  test('planes are unit-normal and labelled: near at z = -1, far at z = -100', () => {
    for (let i = 0; i < 6; i++) expect(Math.hypot(planes[i * 4], planes[i * 4 + 1], planes[i * 4 + 2])).toBeCloseTo(1, 14);
    const nearP = Array.from(planes.subarray(PLANE_NEAR * 4, PLANE_NEAR * 4 + 4));
    const farP = Array.from(planes.subarray(PLANE_FAR * 4, PLANE_FAR * 4 + 4));
    [0, 0, -1, -1].forEach((v, i) => expect(nearP[i]).toBeCloseTo(v, 12)); // inside: -z - 1 >= 0
    [0, 0, 1, 100].forEach((v, i) => expect(farP[i]).toBeCloseTo(v, 10)); // inside: z + 100 >= 0
  });

  test('in front, behind, beside', () => {
    expect(sphereInFrustum(planes, 0, 0, -50, 1)).toBe('inside');
    expect(sphereInFrustum(planes, 0, 0, 10, 1)).toBe('outside');
    expect(sphereInFrustum(planes, 200, 0, -50, 1)).toBe('outside');
    expect(sphereInFrustum(planes, 0, -200, -50, 1)).toBe('outside');
    expect(sphereInFrustum(planes, 0, 0, -150, 10)).toBe('outside'); // beyond far
  });

  test('straddling each plane', () => {
    expect(sphereInFrustum(planes, -50, 0, -50, 1)).toBe('intersect'); // left
    expect(sphereInFrustum(planes, 50, 0, -50, 1)).toBe('intersect'); // right
    expect(sphereInFrustum(planes, 0, -50, -50, 1)).toBe('intersect'); // bottom
    expect(sphereInFrustum(planes, 0, 50, -50, 1)).toBe('intersect'); // top
    expect(sphereInFrustum(planes, 0, 0, -1, 0.5)).toBe('intersect'); // near
    expect(sphereInFrustum(planes, 0, 0, -100, 0.5)).toBe('intersect'); // far
    expect(sphereInFrustum(planes, 0, 0, -0.2, 0.5)).toBe('outside'); // just in front of near
    // 1 m left of the left plane (x = z) in x is 1/sqrt(2) m along its normal.
    expect(sphereInFrustum(planes, -50 - 1, 0, -50, (1 / Math.SQRT2) * 1.01)).toBe('intersect');
    expect(sphereInFrustum(planes, -50 - 1, 0, -50, (1 / Math.SQRT2) * 0.99)).toBe('outside');
  });

  test('points (r = 0) agree with the clip-space test', () => {
    let s = 12345;
    const rnd = () => ((s = (s * 1664525 + 1013904223) >>> 0) / 2 ** 32) * 2 - 1;
    for (let k = 0; k < 2000; k++) {
      const p = [rnd() * 150, rnd() * 150, rnd() * 130 + 10];
      const res = sphereInFrustum(planes, p[0], p[1], p[2], 0);
      expect(res !== 'outside').toBe(clipInside(m, p));
    }
  });
});

describe.each(matrices)('boxInFrustum / obbInFrustum (%s)', (_name, m, rev) => {
  const planes = frustumPlanes(m, undefined, rev);

  test('AABB fully inside, outside, intersecting', () => {
    expect(boxInFrustum(planes, [-1, -1, -20], [1, 1, -10])).toBe('inside');
    expect(boxInFrustum(planes, [-1, -1, 5], [1, 1, 10])).toBe('outside'); // behind
    expect(boxInFrustum(planes, [60, -1, -20], [70, 1, -10])).toBe('outside'); // right
    expect(boxInFrustum(planes, [-1, -1, -300], [1, 1, -200])).toBe('outside'); // beyond far
    expect(boxInFrustum(planes, [-1, -1, -20], [30, 1, -10])).toBe('intersect'); // crosses right
    expect(boxInFrustum(planes, [-1, -1, -5], [1, 1, 5])).toBe('intersect'); // crosses near
    expect(boxInFrustum(planes, [-1, -1, -120], [1, 1, -90])).toBe('intersect'); // crosses far
    expect(boxInFrustum(planes, [-500, -500, -500], [500, 500, 500])).toBe('intersect'); // contains frustum
  });

  test('axis-aligned OBB agrees with the AABB test', () => {
    const boxes: [number[], number[]][] = [
      [[-1, -1, -20], [1, 1, -10]], [[-1, -1, 5], [1, 1, 10]], [[60, -1, -20], [70, 1, -10]],
      [[-1, -1, -20], [30, 1, -10]], [[-1, -1, -5], [1, 1, 5]], [[-500, -500, -500], [500, 500, 500]],
    ];
    for (const [lo, hi] of boxes) {
      const c = [0, 1, 2].map((i) => (lo[i] + hi[i]) / 2);
      const h = [0, 1, 2].map((i) => (hi[i] - lo[i]) / 2);
      expect(obbInFrustum(planes, c, [h[0], 0, 0, 0, h[1], 0, 0, 0, h[2]])).toBe(boxInFrustum(planes, lo, hi));
    }
  });

  test('rotated OBB', () => {
    const s = Math.SQRT1_2;
    // A 20 m-long thin plank turned 45° about Y, centred on the axis: inside.
    const plank = [10 * s, 0, -10 * s, 0, 0.1, 0, 0.1 * s, 0, 0.1 * s];
    expect(obbInFrustum(planes, [0, 0, -50], plank)).toBe('inside');
    // The same plank near the near plane pokes through it.
    expect(obbInFrustum(planes, [0, 0, -5], plank)).toBe('intersect');
    // Rotated box well to the left of the frustum.
    expect(obbInFrustum(planes, [-200, 0, -50], plank)).toBe('outside');
    // 4.95 m outside the left plane, but its long axis lies along that plane's
    // normal (half-extent 5 m along it), so it reaches across.
    expect(obbInFrustum(planes, [-57, 0, -50], [5 * s, 0, -5 * s, 0, 1, 0, 0.1 * s, 0, 0.1 * s])).toBe('intersect');
  });
});

describe('world-space view-projection and infinite far', () => {
  test('infinite reversed-Z: degenerate far plane is always inside', () => {
    const planes = frustumPlanes(infinite);
    expect(Array.from(planes.subarray(PLANE_FAR * 4, PLANE_FAR * 4 + 4))).toEqual([0, 0, 0, 1]);
    expect(sphereInFrustum(planes, 0, 0, -1e12, 1)).toBe('inside');
    expect(sphereInFrustum(planes, 0, 0, 5, 1)).toBe('outside');
    expect(boxInFrustum(planes, [-1, -1, -1e9], [1, 1, -1e8])).toBe('inside');
    expect(obbInFrustum(planes, [0, 0, -1e10], [1, 0, 0, 0, 1, 0, 0, 0, 1])).toBe('inside');
  });

  test('works on an ECEF-sized view-projection (large translations)', () => {
    // View: camera at x = 6.4e6 looking toward the Earth's centre (-X), up = +Z.
    // Rows of the view: right = (0, -1, 0), up = (0, 0, 1), back = (1, 0, 0).
    const ex = 6.4e6;
    const view = new Float64Array([0, 0, 1, 0, -1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -ex, 1]);
    // vp = reversed · view (hand-multiplied via column loop)
    const vp = new Float64Array(16);
    for (let c = 0; c < 4; c++) for (let r = 0; r < 4; r++) {
      let s = 0;
      for (let k = 0; k < 4; k++) s += reversed[k * 4 + r] * view[c * 4 + k];
      vp[c * 4 + r] = s;
    }
    const planes = frustumPlanes(vp);
    expect(sphereInFrustum(planes, ex - 50, 0, 0, 1)).toBe('inside');
    expect(sphereInFrustum(planes, ex + 50, 0, 0, 1)).toBe('outside'); // behind
    expect(sphereInFrustum(planes, ex - 50, 50, 0, 1)).toBe('intersect'); // on a side plane
    expect(boxInFrustum(planes, [ex - 20, -1, -1], [ex - 10, 1, 1])).toBe('inside');
    // Float32 input is accepted too.
    const p32 = frustumPlanes(Float32Array.from(vp));
    expect(sphereInFrustum(p32, ex - 50, 0, 0, 1)).toBe('inside');
  });
});
