// A footprint extruded into a prism: walls with a storey-by-bay window grid, a flat roof
// (earcut), and a floor slab when the part floats (min_height > 0). Faces are counter-clockwise
// seen from outside and every face has its own vertices, so normals stay flat.

import earcut from 'earcut';
import type { Polygon } from './osm-polygons.js';
import type { MeshPart } from './mesh.js';
import type { Ring } from './rings.js';
import { FACADE_BAY_M } from './textures.js';
import type { PartyWalls } from './party-walls.js';

export interface Prism {
  polygon: Polygon;
  minHeight: number;
  height: number;
  floorHeight: number;
}

/** Walls shorter than this get no window: plain wall texture instead of a squeezed window. */
const MIN_WINDOW_WALL_M = 2;
/** u on the wall texture that lies in the pier between windows. */
const PIER_U = 0.1;

/**
 * Wall UVs are in metres: u counts window bays along the wall (a whole number of bays close to
 * 3 m each, so windows are centred on every facade segment), v = -height / storey height, so one
 * texture repeat is one storey and the window rows line up with the ground-based storeys.
 */
export function addWalls(part: MeshPart, p: Prism, party?: PartyWalls): void {
  for (const ring of [p.polygon.outer, ...p.polygon.holes]) addRingWalls(part, ring, p, party);
}

function addRingWalls(part: MeshPart, ring: Ring, p: Prism, party?: PartyWalls): void {
  for (let i = 0; i < ring.length; i++) {
    const a = ring[i], b = ring[(i + 1) % ring.length];
    const dx = b[0] - a[0], dy = b[1] - a[1];
    const len = Math.hypot(dx, dy);
    if (len < 1e-3) continue;
    // Outer rings run counter-clockwise and holes clockwise, so the solid is always on the left
    // and the outward normal is the right-hand perpendicular.
    const nx = dy / len, ny = -dx / len;
    const bays = len >= MIN_WINDOW_WALL_M ? Math.max(1, Math.round(len / FACADE_BAY_M)) : 0;
    const ua = bays ? 0 : PIER_U, ub = bays ? bays : PIER_U;
    const spans = party ? party.visible(a, b, p.minHeight, p.height) : [[p.minHeight, p.height]];
    for (const [z0, z1] of spans) {
      const v0 = -z0 / p.floorHeight, v1 = -z1 / p.floorHeight;
      const ab = part.vertex(a[0], a[1], z0, nx, ny, 0, ua, v0);
      const bb = part.vertex(b[0], b[1], z0, nx, ny, 0, ub, v0);
      const bt = part.vertex(b[0], b[1], z1, nx, ny, 0, ub, v1);
      const at = part.vertex(a[0], a[1], z1, nx, ny, 0, ua, v1);
      part.triangle(ab, bb, bt);
      part.triangle(ab, bt, at);
    }
  }
}

/** Triangles of a polygon as index triples into its rings' concatenated points, CCW from above. */
export function triangulate(polygon: Polygon): { points: Ring; triangles: number[] } {
  const points: Ring = [];
  const flat: number[] = [];
  const holeIndices: number[] = [];
  for (const ring of [polygon.outer, ...polygon.holes]) {
    if (points.length > 0) holeIndices.push(points.length);
    for (const q of ring) { points.push(q); flat.push(q[0], q[1]); }
  }
  const tri = earcut(flat, holeIndices, 2);
  for (let i = 0; i < tri.length; i += 3) {
    const a = points[tri[i]], b = points[tri[i + 1]], c = points[tri[i + 2]];
    const cross = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    if (cross < 0) { const t = tri[i + 1]; tri[i + 1] = tri[i + 2]; tri[i + 2] = t; }
  }
  return { points, triangles: tri };
}

/**
 * A horizontal face at height z with planar UVs of `periodM` metres per repeat (v grows
 * southwards, as image rows grow downwards). `up` false gives the downward-facing slab.
 */
export function addFlat(part: MeshPart, polygon: Polygon, z: number, periodM: number, up = true): number {
  const { points, triangles } = triangulate(polygon);
  const base = part.vertexCount;
  const nz = up ? 1 : -1;
  for (const q of points) part.vertex(q[0], q[1], z, 0, 0, nz, q[0] / periodM, -q[1] / periodM);
  for (let i = 0; i < triangles.length; i += 3) {
    const a = base + triangles[i], b = base + triangles[i + 1], c = base + triangles[i + 2];
    if (up) part.triangle(a, b, c); else part.triangle(a, c, b);
  }
  return triangles.length / 3;
}

/** The whole prism: walls into `walls`, roof (and floor slab if floating) into `roof`. */
export function extrudePrism(walls: MeshPart, roof: MeshPart, p: Prism, roofPeriodM: number, party?: PartyWalls): void {
  addWalls(walls, p, party);
  addFlat(roof, p.polygon, p.height, roofPeriodM, true);
  if (p.minHeight > 0) addFlat(roof, p.polygon, p.minHeight, roofPeriodM, false);
}
