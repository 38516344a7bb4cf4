// Everything the tiles are cut from, in local metres, prepared once: buildings with their
// anchor points, street ribbons already split into quads, and flat areas with their sizes.

import type { Vec2 } from './local-frame.js';
import type { Building } from './buildings.js';
import type { Polygon } from './osm-polygons.js';
import type { StreetClass, StreetLine, StreetArea } from './streets.js';
import type { CoverArea } from './landcover.js';
import { ribbonQuads, type RibbonQuad } from './ribbon.js';
import { ringBounds, type Rect } from './rings.js';

export interface StreetQuad extends RibbonQuad {
  width: number;
  cls: StreetClass;
  /** Which line and which of its segments: consecutive quads can share vertices. */
  line: number;
  seg: number;
}

export interface FlatArea {
  id: string;
  material: string;
  /** Height above the ground: stacks cover < squares < streets without z-fighting. */
  z: number;
  polygon: Polygon;
  bounds: Rect;
  /** Smaller side of the bounding box: an upper bound on how far inside it a point can be. */
  size: number;
}

export interface Features {
  buildings: Building[];
  quads: StreetQuad[];
  flats: FlatArea[];
}

/** Heights of flat layers above the ground plane, metres. */
export const Z_GREEN = 0.02;
export const Z_WATER = 0.03;
export const Z_SQUARE = 0.04;
export const streetZ = (cls: StreetClass) => 0.04 + 0.01 * cls.rank;

function flat(id: string, material: string, z: number, polygon: Polygon): FlatArea {
  const bounds = ringBounds(polygon.outer);
  return { id, material, z, polygon, bounds, size: Math.min(bounds.maxE - bounds.minE, bounds.maxN - bounds.minN) };
}

export function inRect(p: Vec2, r: Rect): boolean {
  return p[0] >= r.minE && p[0] <= r.maxE && p[1] >= r.minN && p[1] <= r.maxN;
}

export function overlaps(a: Rect, b: Rect): boolean {
  return a.minE <= b.maxE && b.minE <= a.maxE && a.minN <= b.maxN && b.minN <= a.maxN;
}

/** Features whose anchor lies in `area` (flat areas: whose bounds overlap it; they get clipped). */
export function prepareFeatures(
  buildings: Building[], lines: StreetLine[], squares: StreetArea[], cover: CoverArea[], area: Rect,
): Features {
  const quads: StreetQuad[] = [];
  lines.forEach((l, line) => {
    ribbonQuads(l.points, l.width).forEach((q, seg) => {
      if (inRect(q.mid, area)) quads.push({ ...q, width: l.width, cls: l.cls, line, seg });
    });
  });
  const flats = [
    ...cover.map((c) => flat(c.id, c.kind, c.kind === 'water' ? Z_WATER : Z_GREEN, c.polygon)),
    ...squares.map((s) => flat(s.id, s.cls.surface, Z_SQUARE, s.polygon)),
  ].filter((f) => overlaps(f.bounds, area));
  return { buildings: buildings.filter((b) => inRect(b.anchor, area)), quads, flats };
}
