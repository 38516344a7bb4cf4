// Planar ring helpers in local east/north metres. Rings are open (no repeated closing point).

import type { Vec2 } from './local-frame.js';

export type Ring = Vec2[];

/** Shoelace area: positive for counter-clockwise seen from above (east right, north up). */
export function signedArea(ring: readonly Vec2[]): number {
  let s = 0;
  for (let i = 0, j = ring.length - 1; i < ring.length; j = i++) {
    s += (ring[j][0] - ring[i][0]) * (ring[j][1] + ring[i][1]);
  }
  return s / 2;
}

/** Drops the closing duplicate and consecutive points closer than `eps` metres. */
export function cleanRing(ring: readonly Vec2[], eps = 0.01): Ring {
  const out: Ring = [];
  for (const p of ring) {
    const q = out[out.length - 1];
    if (!q || Math.hypot(p[0] - q[0], p[1] - q[1]) > eps) out.push(p);
  }
  while (out.length > 1 && Math.hypot(out[0][0] - out[out.length - 1][0], out[0][1] - out[out.length - 1][1]) <= eps) {
    out.pop();
  }
  return out;
}

/** Returns the ring oriented counter-clockwise (ccw = true) or clockwise. */
export function orient(ring: Ring, ccw: boolean): Ring {
  return (signedArea(ring) > 0) === ccw ? ring : ring.slice().reverse();
}

export function pointInRing(p: Vec2, ring: readonly Vec2[]): boolean {
  let inside = false;
  for (let i = 0, j = ring.length - 1; i < ring.length; j = i++) {
    const a = ring[i], b = ring[j];
    if ((a[1] > p[1]) !== (b[1] > p[1]) && p[0] < ((b[0] - a[0]) * (p[1] - a[1])) / (b[1] - a[1]) + a[0]) {
      inside = !inside;
    }
  }
  return inside;
}

/** Area centroid of a simple ring (falls back to the vertex mean for degenerate rings). */
export function ringCentroid(ring: readonly Vec2[]): Vec2 {
  let a = 0, cx = 0, cy = 0;
  const o = ring[0];
  for (let i = 0, j = ring.length - 1; i < ring.length; j = i++) {
    const x0 = ring[j][0] - o[0], y0 = ring[j][1] - o[1];
    const x1 = ring[i][0] - o[0], y1 = ring[i][1] - o[1];
    const c = x0 * y1 - x1 * y0;
    a += c; cx += (x0 + x1) * c; cy += (y0 + y1) * c;
  }
  if (Math.abs(a) < 1e-9) {
    let sx = 0, sy = 0;
    for (const p of ring) { sx += p[0]; sy += p[1]; }
    return [sx / ring.length, sy / ring.length];
  }
  return [o[0] + cx / (3 * a), o[1] + cy / (3 * a)];
}

export interface Rect { minE: number; minN: number; maxE: number; maxN: number }

export function ringBounds(ring: readonly Vec2[]): Rect {
  const r = { minE: Infinity, minN: Infinity, maxE: -Infinity, maxN: -Infinity };
  for (const p of ring) {
    r.minE = Math.min(r.minE, p[0]); r.maxE = Math.max(r.maxE, p[0]);
    r.minN = Math.min(r.minN, p[1]); r.maxN = Math.max(r.maxN, p[1]);
  }
  return r;
}

/**
 * A point guaranteed inside the polygon (outer minus holes), for containment tests between
 * footprints: the centroid when it is inside, else the midpoint of the widest horizontal
 * chord through the bounding-box middle.
 */
export function interiorPoint(outer: readonly Vec2[], holes: readonly (readonly Vec2[])[] = []): Vec2 {
  const inside = (p: Vec2) => pointInRing(p, outer) && !holes.some((h) => pointInRing(p, h));
  const c = ringCentroid(outer);
  if (inside(c)) return c;
  const b = ringBounds(outer);
  const y = (b.minN + b.maxN) / 2;
  const xs: number[] = [];
  for (const ring of [outer, ...holes]) {
    for (let i = 0, j = ring.length - 1; i < ring.length; j = i++) {
      const a = ring[i], q = ring[j];
      if ((a[1] > y) !== (q[1] > y)) xs.push(a[0] + ((y - a[1]) * (q[0] - a[0])) / (q[1] - a[1]));
    }
  }
  xs.sort((p, q) => p - q);
  let best: Vec2 = c, width = -1;
  for (let i = 0; i + 1 < xs.length; i += 2) {
    if (xs[i + 1] - xs[i] > width) { width = xs[i + 1] - xs[i]; best = [(xs[i] + xs[i + 1]) / 2, y]; }
  }
  return best;
}
