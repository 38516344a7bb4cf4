// Turns OSM ways and multipolygon relations into polygons (outer ring + holes) in local metres.
// Extracts are cut at a bbox, so members or nodes can be missing: such rings are dropped
// rather than guessed, and counted by the caller.

import type { OsmData, OsmWay, Tags } from './osm-read.js';
import type { LocalFrame, Vec2 } from './local-frame.js';
import { cleanRing, orient, pointInRing, signedArea, type Ring } from './rings.js';

export interface Polygon {
  /** Counter-clockwise seen from above. */
  outer: Ring;
  /** Clockwise seen from above. */
  holes: Ring[];
}

export interface OsmArea {
  /** "w123" for a way, "r123" for a relation; polygons of one relation share it. */
  id: string;
  /** Numeric OSM id, for stable colour choices. */
  osmId: number;
  tags: Tags;
  polygon: Polygon;
}

const MIN_RING_AREA_M2 = 0.5;

/** Node ids -> local points, or undefined when any node is missing from the extract. */
export function wayPoints(osm: OsmData, frame: LocalFrame, refs: readonly number[]): Vec2[] | undefined {
  const pts: Vec2[] = [];
  for (const r of refs) {
    const n = osm.nodes.get(r);
    if (!n) return undefined;
    pts.push(frame.toEnu(n.lat, n.lon));
  }
  return pts;
}

function toRing(pts: Vec2[] | undefined, ccw: boolean): Ring | undefined {
  if (!pts) return undefined;
  const r = cleanRing(pts);
  if (r.length < 3 || Math.abs(signedArea(r)) < MIN_RING_AREA_M2) return undefined;
  return orient(r, ccw);
}

/** A closed way as a polygon without holes. */
export function wayPolygon(osm: OsmData, frame: LocalFrame, way: OsmWay): Polygon | undefined {
  if (way.refs.length < 4 || way.refs[0] !== way.refs[way.refs.length - 1]) return undefined;
  const outer = toRing(wayPoints(osm, frame, way.refs), true);
  return outer ? { outer, holes: [] } : undefined;
}

/**
 * Joins member ways end to end into closed rings (OSM lets one ring be split over many ways,
 * in either direction). Returns node-id rings; an unclosable chain is discarded.
 */
export function joinRings(chains: readonly (readonly number[])[]): number[][] {
  const pending = chains.filter((c) => c.length >= 2).map((c) => c.slice());
  const rings: number[][] = [];
  while (pending.length > 0) {
    const ring = pending.shift()!;
    let extended = true;
    while (ring[0] !== ring[ring.length - 1] && extended) {
      extended = false;
      const end = ring[ring.length - 1];
      for (let i = 0; i < pending.length; i++) {
        const c = pending[i];
        if (c[0] === end) ring.push(...c.slice(1));
        else if (c[c.length - 1] === end) ring.push(...c.slice(0, -1).reverse());
        else continue;
        pending.splice(i, 1);
        extended = true;
        break;
      }
    }
    if (ring[0] === ring[ring.length - 1] && ring.length >= 4) rings.push(ring);
  }
  return rings;
}

/** A multipolygon relation as polygons: each inner ring goes to the outer ring containing it. */
export function relationPolygons(osm: OsmData, frame: LocalFrame, members: OsmData['relations'][number]['members']): Polygon[] {
  const outerChains: number[][] = [];
  const innerChains: number[][] = [];
  for (const m of members) {
    if (m.type !== 'way') continue;
    const w = osm.ways.get(m.ref);
    if (!w) continue; // outside the extract: its ring will not close and is dropped
    (m.role === 'inner' ? innerChains : outerChains).push(w.refs.slice());
  }
  const outers = joinRings(outerChains)
    .map((r) => toRing(wayPoints(osm, frame, r), true))
    .filter((r): r is Ring => r !== undefined);
  const polygons: Polygon[] = outers.map((outer) => ({ outer, holes: [] }));
  for (const ids of joinRings(innerChains)) {
    const inner = toRing(wayPoints(osm, frame, ids), false);
    if (!inner) continue;
    const home = polygons.find((p) => pointInRing(inner[0], p.outer));
    if (home) home.holes.push(inner);
  }
  return polygons;
}

/**
 * Every area feature accepted by `keep`: closed ways and multipolygon relations, in id order
 * (ways first) so the output never depends on the order of the file.
 */
export function collectAreas(
  osm: OsmData,
  frame: LocalFrame,
  keep: (tags: Tags) => boolean,
  onSkipped: (id: string) => void = () => {},
): OsmArea[] {
  const out: OsmArea[] = [];
  const ways = [...osm.ways.values()].filter((w) => keep(w.tags)).sort((a, b) => a.id - b.id);
  for (const w of ways) {
    const p = wayPolygon(osm, frame, w);
    if (p) out.push({ id: `w${w.id}`, osmId: w.id, tags: w.tags, polygon: p });
    else onSkipped(`w${w.id}`);
  }
  const rels = osm.relations
    .filter((r) => r.tags.type === 'multipolygon' && keep(r.tags))
    .sort((a, b) => a.id - b.id);
  for (const r of rels) {
    const polys = relationPolygons(osm, frame, r.members);
    if (polys.length === 0) onSkipped(`r${r.id}`);
    for (const p of polys) out.push({ id: `r${r.id}`, osmId: r.id, tags: r.tags, polygon: p });
  }
  return out;
}
