// The quadtree: each tile covers a quarter of its parent's rectangle (x grows east, y north),
// features go to the child holding their anchor point (street quads: their midpoint; flat areas:
// every child they overlap, clipped there). A tile whose coarse content already equals full
// detail (error 0) is a leaf, whatever its depth.

import type { Features } from './features.js';
import { overlaps } from './features.js';
import { policyForLevel } from './lod.js';
import { buildTileContent, type TileContent } from './tile-content.js';
import type { Rect } from './rings.js';

export type Bounds3 = { min: [number, number, number]; max: [number, number, number] };

export interface TileNode {
  level: number;
  x: number;
  y: number;
  rect: Rect;
  content: TileContent;
  /** Max of the tile's own measured error and its children's: errors never grow with depth. */
  geometricError: number;
  /** Bounds of this tile's content, and of its content plus all descendants', in local ENU. */
  contentBounds: Bounds3;
  bounds: Bounds3;
  children: TileNode[];
}

function union(a: Bounds3, b: Bounds3): Bounds3 {
  return {
    min: [Math.min(a.min[0], b.min[0]), Math.min(a.min[1], b.min[1]), Math.min(a.min[2], b.min[2])],
    max: [Math.max(a.max[0], b.max[0]), Math.max(a.max[1], b.max[1]), Math.max(a.max[2], b.max[2])],
  };
}

/** Splits features among the four quadrants: index = east (1) + north (2). */
function partition(f: Features, rect: Rect, midE: number, midN: number): Features[] {
  const q = (e: number, n: number) => (e >= midE ? 1 : 0) + (n >= midN ? 2 : 0);
  const out: Features[] = [0, 1, 2, 3].map(() => ({ buildings: [], quads: [], flats: [] }));
  for (const b of f.buildings) out[q(b.anchor[0], b.anchor[1])].buildings.push(b);
  for (const s of f.quads) out[q(s.mid[0], s.mid[1])].quads.push(s);
  const rects = childRects(rect, midE, midN);
  for (const a of f.flats) rects.forEach((r, i) => { if (overlaps(a.bounds, r)) out[i].flats.push(a); });
  return out;
}

function childRects(r: Rect, midE: number, midN: number): Rect[] {
  return [
    { minE: r.minE, minN: r.minN, maxE: midE, maxN: midN },
    { minE: midE, minN: r.minN, maxE: r.maxE, maxN: midN },
    { minE: r.minE, minN: midN, maxE: midE, maxN: r.maxN },
    { minE: midE, minN: midN, maxE: r.maxE, maxN: r.maxN },
  ];
}

export function buildQuadtree(f: Features, rect: Rect, maxDepth: number, level = 0, x = 0, y = 0): TileNode {
  const content = buildTileContent(f, rect, policyForLevel(level, maxDepth));
  const contentBounds = content.mesh.bounds()!; // every tile has its ground
  const node: TileNode = {
    level, x, y, rect, content, geometricError: content.geometricError, contentBounds, bounds: contentBounds, children: [],
  };
  if (level >= maxDepth || content.geometricError === 0) return node;
  const midE = (rect.minE + rect.maxE) / 2, midN = (rect.minN + rect.maxN) / 2;
  const parts = partition(f, rect, midE, midN);
  childRects(rect, midE, midN).forEach((r, i) => {
    const child = buildQuadtree(parts[i], r, maxDepth, level + 1, 2 * x + (i & 1), 2 * y + (i >> 1));
    node.children.push(child);
    node.geometricError = Math.max(node.geometricError, child.geometricError);
    node.bounds = union(node.bounds, child.bounds);
  });
  return node;
}

export function* walk(node: TileNode): Generator<TileNode> {
  yield node;
  for (const c of node.children) yield* walk(c);
}
