// Reads an OSM PBF extract into plain maps. The extract is small (tens of thousands of nodes),
// so holding it in memory is simpler than streaming and lets ways resolve nodes in any order.

import { createOSMStream } from 'osm-pbf-parser-node';

export type Tags = Readonly<Record<string, string>>;

export interface OsmNode { lat: number; lon: number }
export interface OsmWay { id: number; refs: readonly number[]; tags: Tags }
export interface OsmMember { type: 'node' | 'way' | 'relation'; ref: number; role: string }
export interface OsmRelation { id: number; members: readonly OsmMember[]; tags: Tags }

/** Geographic bounds in degrees. */
export interface LatLonBox { west: number; south: number; east: number; north: number }

export interface OsmData {
  nodes: Map<number, OsmNode>;
  ways: Map<number, OsmWay>;
  relations: OsmRelation[];
  /** The header's bbox when present, else the bounds of the nodes. */
  bounds: LatLonBox;
}

interface RawItem {
  type?: string;
  id?: number;
  lat?: number;
  lon?: number;
  refs?: number[];
  members?: OsmMember[];
  tags?: Record<string, string>;
  bbox?: { left: number; right: number; top: number; bottom: number };
}

const NO_TAGS: Tags = Object.freeze({});

export async function readOsmPbf(path: string): Promise<OsmData> {
  const nodes = new Map<number, OsmNode>();
  const ways = new Map<number, OsmWay>();
  const relations: OsmRelation[] = [];
  let header: LatLonBox | undefined;
  // Node tags are never used (no trees or POIs yet); skipping them halves the work.
  const stream = createOSMStream(path, { withTags: { node: false, way: true, relation: true }, withInfo: false });
  for await (const raw of stream as AsyncGenerator<RawItem>) {
    switch (raw.type) {
      case 'node':
        nodes.set(raw.id!, { lat: raw.lat!, lon: raw.lon! });
        break;
      case 'way':
        ways.set(raw.id!, { id: raw.id!, refs: raw.refs ?? [], tags: raw.tags ?? NO_TAGS });
        break;
      case 'relation':
        relations.push({ id: raw.id!, members: raw.members ?? [], tags: raw.tags ?? NO_TAGS });
        break;
      default:
        // The OSMHeader block: its bbox is in nanodegrees.
        if (raw.bbox) {
          const b = raw.bbox;
          header = { west: b.left * 1e-9, east: b.right * 1e-9, south: b.bottom * 1e-9, north: b.top * 1e-9 };
        }
    }
  }
  return { nodes, ways, relations, bounds: header ?? nodeBounds(nodes) };
}

function nodeBounds(nodes: Map<number, OsmNode>): LatLonBox {
  const box = { west: Infinity, south: Infinity, east: -Infinity, north: -Infinity };
  for (const n of nodes.values()) {
    box.west = Math.min(box.west, n.lon); box.east = Math.max(box.east, n.lon);
    box.south = Math.min(box.south, n.lat); box.north = Math.max(box.north, n.lat);
  }
  return box;
}
