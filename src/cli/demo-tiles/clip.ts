// Sutherland-Hodgman clipping of rings to an axis-aligned tile rectangle, so flat areas (squares,
// parks, ponds) are split exactly along tile edges instead of stretching a tile's bounds.

import type { Vec2 } from './local-frame.js';
import type { Polygon } from './osm-polygons.js';
import { signedArea, type Rect, type Ring } from './rings.js';

function clipEdge(ring: Ring, inside: (p: Vec2) => boolean, cut: (a: Vec2, b: Vec2) => Vec2): Ring {
  const out: Ring = [];
  for (let i = 0; i < ring.length; i++) {
    const a = ring[(i + ring.length - 1) % ring.length], b = ring[i];
    const ia = inside(a), ib = inside(b);
    if (ib) {
      if (!ia) out.push(cut(a, b));
      out.push(b);
    } else if (ia) {
      out.push(cut(a, b));
    }
  }
  return out;
}

const atX = (x: number) => (a: Vec2, b: Vec2): Vec2 => [x, a[1] + ((x - a[0]) * (b[1] - a[1])) / (b[0] - a[0])];
const atY = (y: number) => (a: Vec2, b: Vec2): Vec2 => [a[0] + ((y - a[1]) * (b[0] - a[0])) / (b[1] - a[1]), y];

export function clipRing(ring: Ring, r: Rect): Ring {
  let out = ring;
  out = clipEdge(out, (p) => p[0] >= r.minE, atX(r.minE));
  out = clipEdge(out, (p) => p[0] <= r.maxE, atX(r.maxE));
  out = clipEdge(out, (p) => p[1] >= r.minN, atY(r.minN));
  out = clipEdge(out, (p) => p[1] <= r.maxN, atY(r.maxN));
  return out;
}

/** The part of a polygon inside the rectangle, or undefined when nothing of it is. */
export function clipPolygon(polygon: Polygon, r: Rect): Polygon | undefined {
  const outer = clipRing(polygon.outer, r);
  if (outer.length < 3 || Math.abs(signedArea(outer)) < 1e-3) return undefined;
  const holes = polygon.holes.map((h) => clipRing(h, r)).filter((h) => h.length >= 3 && Math.abs(signedArea(h)) >= 1e-3);
  return { outer, holes };
}
