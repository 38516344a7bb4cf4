// The route polyline made drivable: every vertex is replaced by a circular arc tangent to both
// of its segments (a fillet), so heading is continuous and curvature is piecewise constant.
// Each arc may use at most half of each neighbouring segment, so fillets never overlap; on
// short segments the radius shrinks and the speed profile slows down for it.

import type { Vec2 } from '../demo-tiles/local-frame.js';
import type { Route } from './route.js';

/** A piece of constant curvature (0 = straight) starting at (x, y) with heading `heading`. */
export interface Piece {
  x: number; y: number; heading: number;
  length: number;
  curvature: number;
  /** Arc length along the whole path where the piece starts. */
  start: number;
  /** Index of the route segment the piece belongs to (for street names). */
  segment: number;
}

export interface PathSample { x: number; y: number; heading: number; curvature: number; segment: number }

export const FILLET_RADIUS_M = 6;

function wrap(a: number): number {
  while (a > Math.PI) a -= 2 * Math.PI;
  while (a < -Math.PI) a += 2 * Math.PI;
  return a;
}

function pointOn(p: Piece, u: number): PathSample {
  const h = p.heading + p.curvature * u;
  if (p.curvature === 0) return { x: p.x + u * Math.cos(p.heading), y: p.y + u * Math.sin(p.heading), heading: p.heading, curvature: 0, segment: p.segment };
  const k = p.curvature;
  return {
    x: p.x + (Math.sin(h) - Math.sin(p.heading)) / k,
    y: p.y - (Math.cos(h) - Math.cos(p.heading)) / k,
    heading: wrap(h), curvature: k, segment: p.segment,
  };
}

export class SmoothPath {
  readonly pieces: Piece[] = [];
  readonly length: number;

  constructor(route: Route, radius = FILLET_RADIUS_M) {
    const pts = route.points;
    const seg = (i: number) => { const a = pts[i], b = pts[i + 1]; return { len: Math.hypot(b[0] - a[0], b[1] - a[1]), h: Math.atan2(b[1] - a[1], b[0] - a[0]) }; };
    // Tangent length used at each interior vertex.
    const tangent: number[] = pts.map(() => 0);
    const radii: number[] = pts.map(() => 0);
    for (let i = 1; i < pts.length - 1; i++) {
      const a = seg(i - 1), b = seg(i);
      const turn = Math.abs(wrap(b.h - a.h));
      if (turn < 1e-9) continue;
      const t = Math.min(radius * Math.tan(turn / 2), a.len / 2, b.len / 2);
      tangent[i] = t;
      radii[i] = t / Math.tan(turn / 2);
    }
    let s = 0;
    const push = (p: Omit<Piece, 'start'>) => { if (p.length > 1e-9) { this.pieces.push({ ...p, start: s }); s += p.length; } };
    for (let i = 0; i < pts.length - 1; i++) {
      const { len, h } = seg(i);
      const from = tangent[i], to = tangent[i + 1];
      const a: Vec2 = pts[i];
      push({ x: a[0] + from * Math.cos(h), y: a[1] + from * Math.sin(h), heading: h, length: len - from - to, curvature: 0, segment: i });
      if (to > 0) {
        const next = seg(i + 1), turn = wrap(next.h - h), r = radii[i + 1];
        const b = pts[i + 1];
        push({ x: b[0] - to * Math.cos(h), y: b[1] - to * Math.sin(h), heading: h, length: r * Math.abs(turn), curvature: Math.sign(turn) / r, segment: i });
      }
    }
    this.length = s;
  }

  /** Position, heading and curvature at arc length s (clamped to the path). */
  at(s: number): PathSample {
    const ps = this.pieces;
    let lo = 0, hi = ps.length - 1;
    while (lo < hi) { const mid = (lo + hi + 1) >> 1; if (ps[mid].start <= s) lo = mid; else hi = mid - 1; }
    const p = ps[lo];
    return pointOn(p, Math.min(Math.max(s - p.start, 0), p.length));
  }
}
