// Street features from `highway=*` ways: centre lines drawn as flat ribbons, and pedestrian
// squares mapped as areas (`area=yes` or multipolygons). Underground and indoor ways are left out.

import type { LocalFrame, Vec2 } from './local-frame.js';
import type { OsmData, Tags } from './osm-read.js';
import { collectAreas, wayPoints, type Polygon } from './osm-polygons.js';
import { cleanRing } from './rings.js';
import { parseLength } from './heights.js';

export type StreetSurface = 'asphalt' | 'paving';

export interface StreetClass {
  /** Carriageway width in metres when the way has no usable `width` tag. */
  width: number;
  surface: StreetSurface;
  /** Draw order: a higher rank sits a centimetre higher, so main roads win at crossings. */
  rank: number;
}

/** Typical widths of central Helsinki streets by class (kerb to kerb for roads). */
export const STREET_CLASSES: Readonly<Record<string, StreetClass>> = {
  primary: { width: 12, surface: 'asphalt', rank: 6 },
  primary_link: { width: 7, surface: 'asphalt', rank: 6 },
  secondary: { width: 10, surface: 'asphalt', rank: 5 },
  secondary_link: { width: 7, surface: 'asphalt', rank: 5 },
  tertiary: { width: 8, surface: 'asphalt', rank: 4 },
  tertiary_link: { width: 6, surface: 'asphalt', rank: 4 },
  residential: { width: 7, surface: 'asphalt', rank: 3 },
  unclassified: { width: 6, surface: 'asphalt', rank: 3 },
  living_street: { width: 6, surface: 'paving', rank: 3 },
  service: { width: 4, surface: 'asphalt', rank: 2 },
  pedestrian: { width: 8, surface: 'paving', rank: 2 },
  cycleway: { width: 2.5, surface: 'asphalt', rank: 1 },
  footway: { width: 2.5, surface: 'paving', rank: 1 },
  path: { width: 1.5, surface: 'paving', rank: 1 },
  trail: { width: 1.5, surface: 'paving', rank: 1 },
  steps: { width: 2, surface: 'paving', rank: 1 },
  track: { width: 3, surface: 'paving', rank: 1 },
};

export interface StreetLine { id: string; points: Vec2[]; width: number; cls: StreetClass }
export interface StreetArea { id: string; polygon: Polygon; cls: StreetClass }

/** Tunnels, indoor corridors and ways below ground level are not visible from above. */
export function isSurfaceHighway(tags: Tags): boolean {
  if (!tags.highway || !STREET_CLASSES[tags.highway]) return false;
  const tunnel = tags.tunnel;
  if (tunnel !== undefined && tunnel !== 'no' && tunnel !== 'building_passage') return false;
  if (tags.indoor !== undefined && tags.indoor !== 'no') return false;
  const level = Number(tags.level ?? '0');
  return !(level < 0);
}

function streetWidth(tags: Tags, cls: StreetClass): number {
  const w = parseLength(tags.width);
  return w !== undefined && w >= 1 && w <= 40 ? w : cls.width;
}

export function extractStreets(osm: OsmData, frame: LocalFrame): { lines: StreetLine[]; areas: StreetArea[]; incomplete: number } {
  const lines: StreetLine[] = [];
  let incomplete = 0;
  const isArea = (t: Tags) => t.area === 'yes';
  const ways = [...osm.ways.values()].filter((w) => isSurfaceHighway(w.tags) && !isArea(w.tags)).sort((a, b) => a.id - b.id);
  for (const w of ways) {
    const pts = wayPoints(osm, frame, w.refs);
    if (!pts) { incomplete++; continue; }
    const points = cleanRing(pts, 0.05);
    // cleanRing also drops a closing point; put it back for closed loops (roundabouts).
    if (w.refs[0] === w.refs[w.refs.length - 1] && points.length >= 3) points.push(points[0]);
    if (points.length < 2) continue;
    const cls = STREET_CLASSES[w.tags.highway];
    lines.push({ id: `w${w.id}`, points, width: streetWidth(w.tags, cls), cls });
  }
  const areas = collectAreas(osm, frame, (t) => isSurfaceHighway(t) && (isArea(t) || t.type === 'multipolygon'), () => incomplete++)
    .map((a) => ({ id: a.id, polygon: a.polygon, cls: STREET_CLASSES[a.tags.highway] }));
  return { lines, areas, incomplete };
}
