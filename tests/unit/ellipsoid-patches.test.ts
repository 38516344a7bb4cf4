import { describe, expect, test } from 'vitest';
import { Ellipsoid } from '@math.gl/geospatial';
import { DEFAULT_PATCHES, PATCH_VERTEX_FLOATS, ellipsoidPatches, type EllipsoidPatch } from '../../src/layers/globe/ellipsoid-patches';

// References: the implicit WGS84 surface (x² + y²)/a² + z²/b² = 1 and its gradient, math.gl's
// Ellipsoid for geodetic coordinates, and the analytic surface area of the oblate spheroid.

const A = 6378137;
const F = 1 / 298.257223563;
const B = A * (1 - F);
const E2 = F * (2 - F);
const ELL = Ellipsoid.WGS84;
const F32_EPS = 2 ** -23;

type V3 = [number, number, number];
const sub = (p: V3, q: V3): V3 => [p[0] - q[0], p[1] - q[1], p[2] - q[2]];
const cross = (p: V3, q: V3): V3 => [p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0]];
const dot = (p: ArrayLike<number>, q: ArrayLike<number>) => p[0] * q[0] + p[1] * q[1] + p[2] * q[2];

function gradientNormal(p: ArrayLike<number>): V3 {
  const g: V3 = [p[0] / (A * A), p[1] / (A * A), p[2] / (B * B)];
  const l = Math.hypot(...g);
  return [g[0] / l, g[1] / l, g[2] / l];
}

const vertexCount = (p: EllipsoidPatch) => p.vertices.length / PATCH_VERTEX_FLOATS;
const offset = (p: EllipsoidPatch, i: number): V3 => {
  const o = i * PATCH_VERTEX_FLOATS;
  return [p.vertices[o], p.vertices[o + 1], p.vertices[o + 2]];
};
/** The vertex's ECEF position: f32 offset re-added to the f64 centre, in f64. */
const world = (p: EllipsoidPatch, i: number): V3 => {
  const d = offset(p, i);
  return [p.centre[0] + d[0], p.centre[1] + d[1], p.centre[2] + d[2]];
};
/** Worst-case f32 rounding of an offset of length ≤ r (half an ulp per component). */
const f32Error = (r: number) => Math.sqrt(3) * F32_EPS * r;

const patches = ellipsoidPatches();
const small = { latBands: 5, lngSegments: 7, resolution: 6 };
const smallPatches = ellipsoidPatches(small);

describe('ellipsoidPatches', () => {
  test('defaults: latBands × lngSegments patches of (n + 1)² vertices and 6 n² indices', () => {
    const { latBands, lngSegments, resolution: n } = DEFAULT_PATCHES;
    expect(patches).toHaveLength(latBands * lngSegments);
    for (const p of patches) {
      expect(p.vertices).toBeInstanceOf(Float32Array);
      expect(p.indices).toBeInstanceOf(Uint16Array);
      expect(vertexCount(p)).toBe((n + 1) ** 2);
      expect(p.indices.length).toBe(6 * n * n);
    }
    expect(smallPatches).toHaveLength(5 * 7);
    expect(vertexCount(smallPatches[0])).toBe(49);
  });

  test.each([['default', patches], ['small', smallPatches]] as const)('%s: every vertex, re-added to its centre, lies on the ellipsoid', (_n, ps) => {
    for (const p of ps) {
      // The centre itself is an f64 point on the surface...
      const c = p.centre;
      expect(Math.abs((c[0] ** 2 + c[1] ** 2) / A ** 2 + c[2] ** 2 / B ** 2 - 1)).toBeLessThan(1e-12);
      // ...and vertices are off it by no more than the f32 rounding of their offsets
      // (≈ 0.1 m for the default 15° patches, whose offsets reach ~1200 km).
      const tolM = f32Error(p.radius) + 1e-6;
      let worstImplicit = 0, worstH = 0;
      for (let i = 0; i < vertexCount(p); i++) {
        const q = world(p, i);
        worstImplicit = Math.max(worstImplicit, Math.abs((q[0] ** 2 + q[1] ** 2) / A ** 2 + q[2] ** 2 / B ** 2 - 1));
        worstH = Math.max(worstH, Math.abs(ELL.cartesianToCartographic(q)[2]));
      }
      expect(worstImplicit).toBeLessThan((2 * tolM) / B);
      expect(worstH).toBeLessThan(tolM);
    }
  });

  test('with 1° patches the f32 offsets are precise enough for the 1e-9 implicit-surface bound', () => {
    // Offsets ≤ ~80 km, so f32 rounding is ≤ ~8 mm (the default 15° patches reach ~2e-8).
    let worst = 0;
    for (const p of ellipsoidPatches({ latBands: 180, lngSegments: 360, resolution: 1 })) {
      for (let i = 0; i < vertexCount(p); i++) {
        const q = world(p, i);
        worst = Math.max(worst, Math.abs((q[0] ** 2 + q[1] ** 2) / A ** 2 + q[2] ** 2 / B ** 2 - 1));
      }
    }
    expect(worst).toBeLessThan(1e-9);
  });

  test.each([['default', patches], ['small', smallPatches]] as const)('%s: normals are the ellipsoid normals; lat/lng match math.gl', (_n, ps) => {
    let worstN = 0, worstLat = 0, worstLng = 0;
    for (const p of ps) {
      for (let i = 0; i < vertexCount(p); i++) {
        const o = i * PATCH_VERTEX_FLOATS;
        const q = world(p, i);
        const g = gradientNormal(q);
        for (let k = 0; k < 3; k++) worstN = Math.max(worstN, Math.abs(p.vertices[o + 3 + k] - g[k]));
        const [lng, lat] = ELL.cartesianToCartographic(q);
        const sLat = p.vertices[o + 6], sLng = p.vertices[o + 7];
        worstLat = Math.max(worstLat, Math.abs(sLat - lat));
        if (Math.abs(sLat) < 90) {
          // ±180 are the same meridian; measure along the parallel (metres-like) near the poles.
          const dl = Math.abs(((sLng - lng + 540) % 360) - 180) * Math.cos((lat * Math.PI) / 180);
          worstLng = Math.max(worstLng, dl);
        }
      }
    }
    expect(worstN).toBeLessThan(1e-6);
    expect(worstLat).toBeLessThan(1e-5); // f32 degrees near 90 have a 7.6e-6 ulp
    expect(worstLng).toBeLessThan(1e-5);
  });

  test.each([['default', patches], ['small', smallPatches]] as const)('%s: the patch radius bounds all its vertices, tightly', (_n, ps) => {
    for (const p of ps) {
      let max = 0;
      for (let i = 0; i < vertexCount(p); i++) max = Math.max(max, Math.hypot(...offset(p, i)));
      expect(max).toBeLessThanOrEqual(p.radius * (1 + 4 * F32_EPS));
      expect(max).toBeGreaterThan(p.radius * (1 - 4 * F32_EPS)); // not just "big"
    }
  });

  test.each([['default', DEFAULT_PATCHES, patches], ['small', small, smallPatches]] as const)(
    '%s: patches tile the whole globe in lat/lng without gaps or overlaps',
    (_n, o, ps) => {
      const nb = o.latBands, ns = o.lngSegments;
      expect(ps).toHaveLength(nb * ns);
      let sumArea = 0;
      for (let b = 0; b < nb; b++) {
        for (let s = 0; s < ns; s++) {
          const p = ps[b * ns + s];
          let latMin = Infinity, latMax = -Infinity, lngMin = Infinity, lngMax = -Infinity;
          for (let i = 0; i < vertexCount(p); i++) {
            const lat = p.vertices[i * PATCH_VERTEX_FLOATS + 6], lng = p.vertices[i * PATCH_VERTEX_FLOATS + 7];
            latMin = Math.min(latMin, lat); latMax = Math.max(latMax, lat);
            lngMin = Math.min(lngMin, lng); lngMax = Math.max(lngMax, lng);
          }
          // Band b spans [-90 + 180 b / nb, -90 + 180 (b + 1) / nb]; segment s likewise in lng.
          expect(latMin).toBeCloseTo(-90 + (180 * b) / nb, 4);
          expect(latMax).toBeCloseTo(-90 + (180 * (b + 1)) / nb, 4);
          expect(lngMin).toBeCloseTo(-180 + (360 * s) / ns, 4);
          expect(lngMax).toBeCloseTo(-180 + (360 * (s + 1)) / ns, 4);
          // Spherical-rectangle share of the sphere: (sin φ1 − sin φ0) Δλ / 4π.
          sumArea += ((Math.sin((latMax * Math.PI) / 180) - Math.sin((latMin * Math.PI) / 180)) * (lngMax - lngMin) * Math.PI) / 180;
        }
      }
      expect(sumArea / (4 * Math.PI)).toBeCloseTo(1, 5);
    },
  );

  test('the triangles add up to the WGS84 surface area (analytic) within the tessellation deficit', () => {
    const e = Math.sqrt(E2);
    const analytic = 2 * Math.PI * A * A * (1 + ((1 - E2) / e) * Math.atanh(e)); // ≈ 5.10066e14 m²
    expect(analytic / 1e14).toBeCloseTo(5.10066, 4);
    let area = 0;
    for (const p of patches) {
      for (let t = 0; t < p.indices.length; t += 3) {
        const [a, b, c] = [offset(p, p.indices[t]), offset(p, p.indices[t + 1]), offset(p, p.indices[t + 2])];
        area += Math.hypot(...cross(sub(b, a), sub(c, a))) / 2;
      }
    }
    // Chords sit inside the surface, so a bit less; 16 × 16 quads per 15° patch lose ~1e-4.
    expect(area).toBeLessThan(analytic);
    expect(area / analytic).toBeGreaterThan(1 - 5e-4);
  });

  test.each([['default', patches], ['small', smallPatches]] as const)(
    '%s: triangles wind counter-clockwise seen from outside; only pole rows are degenerate',
    (_n, ps) => {
      let worst = 1;
      for (const p of ps) {
        for (let t = 0; t < p.indices.length; t += 3) {
          const ids = [p.indices[t], p.indices[t + 1], p.indices[t + 2]];
          const [a, b, c] = ids.map((i) => offset(p, i));
          const n = cross(sub(b, a), sub(c, a));
          const len = Math.hypot(...n);
          const lats = ids.map((i) => p.vertices[i * PATCH_VERTEX_FLOATS + 6]);
          if (len === 0) {
            // Two corners on the same pole.
            expect(lats.filter((l) => Math.abs(l) === 90).length).toBeGreaterThanOrEqual(2);
            continue;
          }
          const centroid: V3 = [0, 1, 2].map((k) => p.centre[k] + (a[k] + b[k] + c[k]) / 3) as V3;
          worst = Math.min(worst, dot(n, gradientNormal(centroid)) / len);
        }
      }
      expect(worst).toBeGreaterThan(0.99); // outward, and nearly tangent to the surface
    },
  );

  test.each([['default', patches], ['small', smallPatches]] as const)('%s: indices are in range and use every vertex', (_n, ps) => {
    for (const p of ps) {
      const nv = vertexCount(p);
      const used = new Uint8Array(nv);
      let max = 0;
      for (const i of p.indices) {
        max = Math.max(max, i);
        used[i] = 1;
      }
      expect(max).toBeLessThan(nv);
      expect(used.every((u) => u === 1)).toBe(true);
    }
  });

  test('neighbouring patches share their edge vertices (no cracks)', () => {
    const o = small;
    const n = o.resolution;
    const at = (p: EllipsoidPatch, i: number, j: number) => world(p, j * (n + 1) + i);
    const tol = 2 * f32Error(smallPatches[0].radius * 2);
    const close = (u: V3, v: V3) => Math.hypot(...sub(u, v)) <= tol;
    for (let b = 0; b < o.latBands; b++) {
      for (let s = 0; s < o.lngSegments; s++) {
        const p = smallPatches[b * o.lngSegments + s];
        const east = smallPatches[b * o.lngSegments + ((s + 1) % o.lngSegments)]; // wraps at 180°
        for (let j = 0; j <= n; j++) expect(close(at(p, n, j), at(east, 0, j))).toBe(true);
        if (b + 1 < o.latBands) {
          const north = smallPatches[(b + 1) * o.lngSegments + s];
          for (let i = 0; i <= n; i++) expect(close(at(p, i, n), at(north, i, 0))).toBe(true);
        }
      }
    }
  });

  test('refuses resolutions whose vertices do not fit 16-bit indices', () => {
    expect(() => ellipsoidPatches({ latBands: 1, lngSegments: 1, resolution: 256 })).toThrow(/16-bit/);
    const [p] = ellipsoidPatches({ latBands: 1, lngSegments: 1, resolution: 255 }); // 65536 vertices
    expect(vertexCount(p)).toBe(65536);
    expect(p.indices.reduce((m, i) => Math.max(m, i), 0)).toBe(65535);
  });
});
