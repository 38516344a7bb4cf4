// Douglas-Peucker simplification of footprints for the coarse levels. It reports the largest
// distance of a dropped vertex from the simplified outline: that is the footprint's share of the
// tile's geometric error, measured rather than assumed.

import type { Vec2 } from './local-frame.js';
import type { Polygon } from './osm-polygons.js';
import { signedArea, type Ring } from './rings.js';

function segmentDistance(p: Vec2, a: Vec2, b: Vec2): number {
  const dx = b[0] - a[0], dy = b[1] - a[1];
  const l2 = dx * dx + dy * dy;
  const t = l2 > 0 ? Math.max(0, Math.min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2)) : 0;
  return Math.hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy);
}

/** Marks the vertices kept between i and j (exclusive) and returns the worst dropped distance. */
function dp(ring: Ring, i: number, j: number, tol: number, keep: boolean[]): number {
  let worst = -1, at = -1;
  for (let k = i + 1; k < j; k++) {
    const d = segmentDistance(ring[k], ring[i], ring[j % ring.length]);
    if (d > worst) { worst = d; at = k; }
  }
  if (at < 0) return 0;
  if (worst <= tol) return worst;
  keep[at] = true;
  return Math.max(dp(ring, i, at, tol, keep), dp(ring, at, j, tol, keep));
}

/**
 * A ring with vertices closer than `tol` to the simplified outline removed. Anchors are the
 * first vertex and the vertex farthest from it. A result that collapses (fewer than 4 points,
 * flipped or less than half the area) is refused: the original comes back with error 0.
 */
export function simplifyRing(ring: Ring, tol: number): { ring: Ring; error: number } {
  if (tol <= 0 || ring.length <= 4) return { ring, error: 0 };
  let far = 0, farD = -1;
  for (let k = 1; k < ring.length; k++) {
    const d = Math.hypot(ring[k][0] - ring[0][0], ring[k][1] - ring[0][1]);
    if (d > farD) { farD = d; far = k; }
  }
  const keep = ring.map((_, k) => k === 0 || k === far);
  const error = Math.max(dp(ring, 0, far, tol, keep), dp(ring, far, ring.length, tol, keep));
  const out = ring.filter((_, k) => keep[k]);
  const a0 = signedArea(ring), a1 = signedArea(out);
  if (out.length < 4 || Math.sign(a0) !== Math.sign(a1) || Math.abs(a1) < 0.5 * Math.abs(a0)) return { ring, error: 0 };
  return { ring: out, error };
}

export function simplifyPolygon(p: Polygon, tol: number): { polygon: Polygon; error: number } {
  const o = simplifyRing(p.outer, tol);
  let error = o.error;
  const holes = p.holes.map((h) => {
    const s = simplifyRing(h, tol);
    error = Math.max(error, s.error);
    return s.ring;
  });
  return { polygon: { outer: o.ring, holes }, error };
}
