// The streets a wheeled robot may take, as a graph over OSM nodes: every surface `highway=*` way
// of a class with a carriageway or a pedestrian street (no footways, cycleways, paths or steps:
// their centre lines hug kerbs and buildings, and steps are not drivable).

import type { OsmData } from '../demo-tiles/osm-read.js';
import type { LocalFrame, Vec2 } from '../demo-tiles/local-frame.js';
import { isSurfaceHighway } from '../demo-tiles/streets.js';

export const DRIVABLE = new Set([
  'primary', 'primary_link', 'secondary', 'secondary_link', 'tertiary', 'tertiary_link',
  'residential', 'unclassified', 'living_street', 'service', 'pedestrian',
]);

export interface StreetEdge {
  to: number;
  /** The way's `name` (or its class when unnamed), for the waypoint labels. */
  name: string;
  wayId: number;
}

export interface StreetGraph {
  /** Node id -> map position. */
  position: Map<number, Vec2>;
  /** Node id -> edges out of it (both directions of every way segment). */
  edges: Map<number, StreetEdge[]>;
}

export function buildStreetGraph(osm: OsmData, frame: LocalFrame): StreetGraph {
  const position = new Map<number, Vec2>();
  const edges = new Map<number, StreetEdge[]>();
  const ways = [...osm.ways.values()]
    .filter((w) => isSurfaceHighway(w.tags) && DRIVABLE.has(w.tags.highway) && w.tags.area !== 'yes')
    .sort((a, b) => a.id - b.id);
  const link = (a: number, b: number, name: string, wayId: number) => {
    let list = edges.get(a);
    if (!list) edges.set(a, (list = []));
    if (!list.some((e) => e.to === b)) list.push({ to: b, name, wayId });
  };
  for (const w of ways) {
    if (!w.refs.every((r) => osm.nodes.has(r))) continue; // cut by the extract's edge
    for (const r of w.refs) {
      if (!position.has(r)) { const n = osm.nodes.get(r)!; position.set(r, frame.toEnu(n.lat, n.lon)); }
    }
    const name = w.tags.name ?? w.tags.highway;
    for (let i = 1; i < w.refs.length; i++) {
      const a = w.refs[i - 1], b = w.refs[i];
      if (a === b) continue;
      link(a, b, name, w.id);
      link(b, a, name, w.id);
    }
  }
  return { position, edges };
}

/** The graph node closest to a point. */
export function nearestNode(g: StreetGraph, p: Vec2): number {
  let best = -1, bestD = Infinity;
  for (const [id, q] of g.position) {
    const d = Math.hypot(q[0] - p[0], q[1] - p[1]);
    if (d < bestD || (d === bestD && id < best)) { best = id; bestD = d; }
  }
  if (best < 0) throw new Error('the street graph is empty');
  return best;
}
