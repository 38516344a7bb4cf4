import { Matrix4, Vector3 } from '@math.gl/core';
import { Ellipsoid } from '@math.gl/geospatial';
import { describe, expect, test } from 'vitest';
import { useHarness } from '../support/harness';
import { PRECISION_SITE } from '../../src/scenes/precision-quad';

// A 1 m quad at ECEF ~6.4e6 m seen from 10 m. Its edges must land within 0.5 px of an
// independent f64 projection (math.gl), and a 1 mm eye move must shift it by the expected
// sub-pixel amount. Naive f32 ECEF (ulp 0.5 m here) fails both by tens of pixels.

const W = 256;
const H = 256;
const FOV_Y_DEG = 10;

const session = useHarness();

/** The quad's corners in pixel coordinates, from math.gl's ellipsoid and matrices. */
function analyticCorners(dxMetres: number): Array<[number, number]> {
  const { lat, lng, height, distance, rollDeg } = PRECISION_SITE;
  const origin = Ellipsoid.WGS84.cartographicToCartesian([lng, lat, height], new Vector3());
  const enu = Ellipsoid.WGS84.eastNorthUpToFixedFrame(origin, new Matrix4());
  const east = new Vector3(enu[0], enu[1], enu[2]);
  const north = new Vector3(enu[4], enu[5], enu[6]);
  const up = new Vector3(enu[8], enu[9], enu[10]);
  const at = (e: number, n: number, u: number) =>
    new Vector3(origin).add(new Vector3(east).scale(e)).add(new Vector3(north).scale(n)).add(new Vector3(up).scale(u));
  const eye = at(dxMetres, -distance, 0);
  const view = new Matrix4().lookAt({ eye, center: at(dxMetres, 0, 0), up });
  const proj = new Matrix4().perspective({ fovy: (FOV_Y_DEG * Math.PI) / 180, aspect: W / H, near: 0.5, far: 100 });
  const vp = new Matrix4(proj).multiplyRight(view);
  const r = (rollDeg * Math.PI) / 180;
  // The quad's plane: x' = cos r · east + sin r · up, y' = -sin r · east + cos r · up.
  return [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]].map(([x, y]) => {
    const e = x * Math.cos(r) - y * Math.sin(r);
    const u = x * Math.sin(r) + y * Math.cos(r);
    const p = at(e, 0, u);
    const c = vp.transform([p.x, p.y, p.z, 1]) as number[];
    return [((c[0] / c[3] + 1) / 2) * W, ((1 - c[1] / c[3]) / 2) * H];
  });
}

/** Area of a convex polygon clipped to the unit pixel [px, px+1] × [py, py+1]. */
function pixelArea(poly: Array<[number, number]>, px: number, py: number): number {
  let pts = poly;
  const clip = (inside: (p: [number, number]) => boolean, cut: (a: [number, number], b: [number, number]) => [number, number]) => {
    const out: Array<[number, number]> = [];
    for (let i = 0; i < pts.length; i++) {
      const a = pts[i], b = pts[(i + 1) % pts.length];
      if (inside(a)) out.push(a);
      if (inside(a) !== inside(b)) out.push(cut(a, b));
    }
    pts = out;
  };
  const atX = (x: number) => (a: [number, number], b: [number, number]): [number, number] => [x, a[1] + ((b[1] - a[1]) * (x - a[0])) / (b[0] - a[0])];
  const atY = (y: number) => (a: [number, number], b: [number, number]): [number, number] => [a[0] + ((b[0] - a[0]) * (y - a[1])) / (b[1] - a[1]), y];
  clip((p) => p[0] >= px, atX(px));
  clip((p) => p[0] <= px + 1, atX(px + 1));
  clip((p) => p[1] >= py, atY(py));
  clip((p) => p[1] <= py + 1, atY(py + 1));
  let a = 0;
  for (let i = 0; i < pts.length; i++) {
    const p = pts[i], q = pts[(i + 1) % pts.length];
    a += p[0] * q[1] - q[0] * p[1];
  }
  return Math.abs(a) / 2;
}

const decode = (v: number) => {
  const c = v / 255;
  return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
};

async function measured(dxMm: number): Promise<Float64Array> {
  const img = await session().call('render', { scene: 'precision-quad', params: { dx: dxMm }, width: W, height: H });
  expect(img.errors).toEqual([]);
  const rgba = Buffer.from(img.rgba, 'base64');
  const cov = new Float64Array(W * H);
  for (let i = 0; i < W * H; i++) cov[i] = decode(rgba[i * 4]);
  return cov;
}

function analytic(poly: Array<[number, number]>): Float64Array {
  const cov = new Float64Array(W * H);
  for (let y = 0; y < H; y++) for (let x = 0; x < W; x++) cov[y * W + x] = pixelArea(poly, x, y);
  return cov;
}

const centroidX = (cov: Float64Array) => {
  let sx = 0, s = 0;
  for (let i = 0; i < cov.length; i++) {
    sx += ((i % W) + 0.5) * cov[i];
    s += cov[i];
  }
  return sx / s;
};

describe('relative-to-centre precision at ECEF ~6.4e6 m', () => {
  test('edges within 0.5 px of the analytic projection', async () => {
    const poly = analyticCorners(0);
    const want = analytic(poly);
    const got = await measured(0);
    const ys = poly.map((p) => p[1]);
    const top = Math.ceil(Math.min(...ys)) + 1;
    const bottom = Math.floor(Math.max(...ys)) - 1;
    const midX = poly.reduce((s, p) => s + p[0], 0) / 4;
    let worst = 0;
    let rows = 0;
    for (let y = top; y < bottom; y++) {
      // The coverage a row is missing (or has extra) on one side is that edge's offset in pixels.
      let left = 0, right = 0;
      for (let x = 0; x < W; x++) {
        const d = want[y * W + x] - got[y * W + x];
        if (x + 0.5 < midX) left += d;
        else right += d;
      }
      worst = Math.max(worst, Math.abs(left), Math.abs(right));
      rows++;
    }
    console.info(`precision: worst edge offset ${worst.toFixed(3)} px over ${rows} rows`);
    expect(rows).toBeGreaterThan(100);
    expect(worst, `worst edge offset ${worst.toFixed(3)} px`).toBeLessThan(0.5);
    const area = got.reduce((a, b) => a + b, 0);
    const areaWant = want.reduce((a, b) => a + b, 0);
    expect(Math.abs(area - areaWant) / areaWant).toBeLessThan(0.005);
  });

  test('a 1 mm eye move shifts the quad by the expected sub-pixel amount', async () => {
    const expected = centroidX(analytic(analyticCorners(0.001))) - centroidX(analytic(analyticCorners(0)));
    // ~0.15 px at this focal length: sub-pixel, but far from zero.
    expect(expected).toBeLessThan(-0.1);
    expect(expected).toBeGreaterThan(-0.2);
    const shift = centroidX(await measured(1)) - centroidX(await measured(0));
    console.info(`precision: 1 mm eye move shifted the quad ${shift.toFixed(4)} px (expected ${expected.toFixed(4)} px)`);
    expect(Math.abs(shift - expected), `shift ${shift.toFixed(4)} px, expected ${expected.toFixed(4)} px`).toBeLessThan(0.03);
  });
});
