// Street centre lines widened into flat ribbons. Corner offsets are mitred over the whole line,
// so consecutive segments share their edges exactly even when they land in different tiles.

import type { Vec2 } from './local-frame.js';
import type { MeshPart } from './mesh.js';

export interface RibbonQuad {
  /** Segment midpoint: decides the tile. */
  mid: Vec2;
  /** Counter-clockwise from above: right start, right end, left end, left start. */
  corners: [Vec2, Vec2, Vec2, Vec2];
}

/** Miters longer than this many half-widths (very sharp turns) are cut back to it. */
const MITER_LIMIT = 2;

export function ribbonQuads(points: readonly Vec2[], width: number): RibbonQuad[] {
  const n = points.length;
  const half = width / 2;
  // Left-hand unit normal of each segment.
  const normals: Vec2[] = [];
  for (let i = 0; i + 1 < n; i++) {
    const dx = points[i + 1][0] - points[i][0], dy = points[i + 1][1] - points[i][1];
    const l = Math.hypot(dx, dy) || 1;
    normals.push([-dy / l, dx / l]);
  }
  const closed = n > 2 && points[0][0] === points[n - 1][0] && points[0][1] === points[n - 1][1];
  const offsets: Vec2[] = points.map((_, i) => {
    const prev = i > 0 ? normals[i - 1] : closed ? normals[normals.length - 1] : undefined;
    const next = i < n - 1 ? normals[i] : closed ? normals[0] : undefined;
    const a = prev ?? next!, b = next ?? prev!;
    const mx = a[0] + b[0], my = a[1] + b[1];
    const ml = Math.hypot(mx, my);
    if (ml < 1e-9) return [a[0] * half, a[1] * half]; // U-turn
    const ux = mx / ml, uy = my / ml;
    const scale = Math.min(half / Math.max(ux * b[0] + uy * b[1], 1e-9), half * MITER_LIMIT);
    return [ux * scale, uy * scale];
  });
  const quads: RibbonQuad[] = [];
  for (let i = 0; i + 1 < n; i++) {
    const p = points[i], q = points[i + 1], o = offsets[i], r = offsets[i + 1];
    quads.push({
      mid: [(p[0] + q[0]) / 2, (p[1] + q[1]) / 2],
      corners: [[p[0] - o[0], p[1] - o[1]], [q[0] - r[0], q[1] - r[1]], [q[0] + r[0], q[1] + r[1]], [p[0] + o[0], p[1] + o[1]]],
    });
  }
  return quads;
}

/**
 * One ribbon quad at height z, facing up, with planar UVs of `periodM` metres. `start` reuses the
 * previous quad's end vertices (right, left) when this quad continues it in the same part.
 * Returns this quad's end vertices.
 */
export function addRibbonQuad(part: MeshPart, quad: RibbonQuad, z: number, periodM: number, start?: [number, number]): [number, number] {
  const v = (c: Vec2) => part.vertex(c[0], c[1], z, 0, 0, 1, c[0] / periodM, -c[1] / periodM);
  const [c0, c1, c2, c3] = quad.corners;
  const r0 = start ? start[0] : v(c0);
  const l0 = start ? start[1] : v(c3);
  const r1 = v(c1), l1 = v(c2);
  part.triangle(r0, r1, l1);
  part.triangle(r0, l1, l0);
  return [r1, l1];
}
