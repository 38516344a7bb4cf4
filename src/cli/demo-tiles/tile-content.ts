// Builds one tile's mesh from the features assigned to it under a level policy, and measures the
// tile's geometric error against the full-detail picture of the same area (see lod.ts).

import type { Features, StreetQuad } from './features.js';
import { streetZ } from './features.js';
import type { LevelPolicy } from './lod.js';
import { Mesh } from './mesh.js';
import { addFlat, extrudePrism } from './extrude.js';
import { addRibbonQuad } from './ribbon.js';
import { clipPolygon } from './clip.js';
import { simplifyPolygon } from './simplify.js';
import { material } from './materials.js';
import type { Rect } from './rings.js';
import type { Building } from './buildings.js';
import type { Polygon } from './osm-polygons.js';
import { PartyWalls } from './party-walls.js';

export interface TileContent {
  mesh: Mesh;
  geometricError: number;
  buildings: number;
  streetQuads: number;
}

export function buildTileContent(f: Features, rect: Rect, policy: LevelPolicy): TileContent {
  const mesh = new Mesh();
  let error = 0;
  let buildings = 0, streetQuads = 0;

  const groundRing: [number, number][] = [[rect.minE, rect.minN], [rect.maxE, rect.minN], [rect.maxE, rect.maxN], [rect.minE, rect.maxN]];
  addFlat(mesh.part('ground'), { outer: groundRing, holes: [] }, 0, material('ground').periodM);

  for (const fa of f.flats) {
    const clipped = clipPolygon(fa.polygon, rect);
    if (!clipped) continue;
    if (fa.size < policy.minFlatSize) { error = Math.max(error, fa.size / 2); continue; }
    addFlat(mesh.part(fa.material), clipped, fa.z, material(fa.material).periodM);
  }

  // Consecutive quads of one line share their common edge's two vertices.
  let prev: StreetQuad | undefined;
  let prevEnd: [number, number] | undefined;
  for (const q of f.quads) {
    if (q.width < policy.minStreetWidth) { error = Math.max(error, q.width / 2); prev = undefined; continue; }
    const key = q.cls.surface;
    const follows = prev !== undefined && prev.line === q.line && prev.seg + 1 === q.seg;
    prevEnd = addRibbonQuad(mesh.part(key), q, streetZ(q.cls), material(key).periodM, follows ? prevEnd : undefined);
    prev = q;
    streetQuads++;
  }

  const kept: { b: Building; polygon: Polygon }[] = [];
  const party = new PartyWalls();
  for (const b of f.buildings) {
    const v = b.vertical;
    if (v.height < policy.minBuildingHeight) { error = Math.max(error, v.height); continue; }
    const s = simplifyPolygon(b.polygon, policy.simplifyM);
    error = Math.max(error, s.error);
    kept.push({ b, polygon: s.polygon });
    party.add([s.polygon.outer, ...s.polygon.holes], v.minHeight, v.height);
  }
  for (const { b, polygon } of kept) {
    const v = b.vertical;
    const roofKey = `roof-${b.roof}`;
    extrudePrism(mesh.part(`facade-${b.facade}`), mesh.part(roofKey),
      { polygon, minHeight: v.minHeight, height: v.height, floorHeight: v.floorHeight }, material(roofKey).periodM, party);
    buildings++;
  }
  return { mesh, geometricError: error, buildings, streetQuads };
}
