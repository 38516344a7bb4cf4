// Flat land cover drawn over the ground: parks and lawns, ponds and fountain basins.
// (The sea is left out: the extract's coastline ways are cut off, so no closed shore exists.)

import type { LocalFrame } from './local-frame.js';
import type { OsmData, Tags } from './osm-read.js';
import { collectAreas, type Polygon } from './osm-polygons.js';

export type CoverKind = 'green' | 'water';

export interface CoverArea { id: string; kind: CoverKind; polygon: Polygon }

const GREEN_LEISURE = new Set(['park', 'garden', 'playground', 'pitch']);
const GREEN_LANDUSE = new Set(['grass', 'village_green', 'recreation_ground', 'meadow']);
const GREEN_NATURAL = new Set(['scrub', 'wood', 'heath', 'grassland']);
const WATER_LANDUSE = new Set(['basin', 'reservoir', 'pond']);

export function coverKind(t: Tags): CoverKind | undefined {
  if (t.natural === 'water' || WATER_LANDUSE.has(t.landuse ?? '') || t.waterway === 'riverbank') return 'water';
  if (GREEN_LEISURE.has(t.leisure ?? '') || GREEN_LANDUSE.has(t.landuse ?? '') || GREEN_NATURAL.has(t.natural ?? '')) return 'green';
  return undefined;
}

export function extractCover(osm: OsmData, frame: LocalFrame): CoverArea[] {
  // Buildings and highway areas are their own features even when they carry a landuse tag.
  const keep = (t: Tags) => coverKind(t) !== undefined && t.building === undefined && t.highway === undefined;
  return collectAreas(osm, frame, keep).map((a) => ({ id: a.id, kind: coverKind(a.tags)!, polygon: a.polygon }));
}
