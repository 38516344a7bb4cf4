// Building features: outlines (`building=*`) and their parts (`building:part=*`), as in OSM's
// Simple 3D Buildings scheme: an outline that has parts inside it is drawn by its parts only.

import type { LocalFrame, Vec2 } from './local-frame.js';
import type { OsmData, Tags } from './osm-read.js';
import { collectAreas, type OsmArea, type Polygon } from './osm-polygons.js';
import { buildingVertical, type Vertical } from './heights.js';
import { interiorPoint, pointInRing } from './rings.js';
import { facadeColourIndex, roofColourIndex } from './palettes.js';

export interface Building {
  id: string;
  polygon: Polygon;
  vertical: Vertical;
  /** Index into FACADE_COLOURS / ROOF_COLOURS. */
  facade: number;
  roof: number;
  /** A point inside the footprint: decides which tile the building belongs to. */
  anchor: Vec2;
}

export interface BuildingStats {
  outlines: number;
  parts: number;
  /** Outlines not drawn because their parts draw them. */
  replacedByParts: number;
  /** Ways/relations whose rings could not be closed inside the extract. */
  incomplete: number;
  bySource: Record<Vertical['source'], number>;
}

const isPart = (t: Tags) => t['building:part'] !== undefined && t['building:part'] !== 'no';
const isOutline = (t: Tags) => t.building !== undefined && t.building !== 'no' && !isPart(t);

function contains(p: Polygon, q: Vec2): boolean {
  return pointInRing(q, p.outer) && !p.holes.some((h) => pointInRing(q, h));
}

export function extractBuildings(osm: OsmData, frame: LocalFrame): { buildings: Building[]; stats: BuildingStats } {
  let incomplete = 0;
  const skipped = () => { incomplete++; };
  const outlines = collectAreas(osm, frame, isOutline, skipped);
  const parts = collectAreas(osm, frame, isPart, skipped);

  const partPoints = parts.map((p) => interiorPoint(p.polygon.outer, p.polygon.holes));
  // The outline each part stands in (first in id order), for tag inheritance and replacement.
  const hostOf = partPoints.map((pt) => outlines.find((o) => contains(o.polygon, pt)));
  const hosts = new Set(hostOf.filter((h): h is OsmArea => h !== undefined));

  const buildings: Building[] = [];
  const stats: BuildingStats = {
    outlines: outlines.length, parts: parts.length, replacedByParts: 0, incomplete,
    bySource: { height: 0, levels: 0, default: 0 },
  };
  const add = (f: OsmArea, inherited?: Tags) => {
    const vertical = buildingVertical(f.tags, inherited);
    stats.bySource[vertical.source]++;
    // Colours also fall back to the host outline's tags, as heights do.
    const colourTags = inherited ? { ...inherited, ...f.tags } : f.tags;
    buildings.push({
      id: f.id,
      polygon: f.polygon,
      vertical,
      facade: facadeColourIndex(colourTags['building:colour'], f.osmId),
      roof: roofColourIndex(colourTags['roof:colour'], f.osmId),
      anchor: interiorPoint(f.polygon.outer, f.polygon.holes),
    });
  };
  for (const o of outlines) {
    if (hosts.has(o)) stats.replacedByParts++;
    else add(o);
  }
  parts.forEach((p, i) => add(p, hostOf[i]?.tags));
  return { buildings, stats };
}
