// The world the robot drives through, in the `map` frame: the same OpenStreetMap extract and the
// same building extrusions as the default Helsinki tileset, but in an ENU frame whose origin is
// the scene centre at street level (the viewer's Helsinki camera target), so `map` needs no
// offset of its own. The tileset's frame sits at the extract's bbox centre, ~240 m away; its
// ground plane and ours differ by under 2 cm within 300 m of the centre (d²/2R).

import { readOsmPbf, type OsmData } from '../demo-tiles/osm-read.js';
import { LocalFrame } from '../demo-tiles/local-frame.js';
import { extractBuildings } from '../demo-tiles/buildings.js';
import { GROUND_ELLIPSOID_HEIGHT_M } from '../demo-tiles/site.js';
import type { Ring } from '../demo-tiles/rings.js';

/** `map` = ENU at the scene centre (src/scenes/helsinki.ts) on the flat ground; x east, y north. */
export const MAP_ORIGIN = { lat: 60.1699, lng: 24.9469, alt: GROUND_ELLIPSOID_HEIGHT_M, yaw: 0 } as const;

/** A building as the ray caster and the occupancy grid see it: a prism over its footprint. */
export interface Solid {
  id: string;
  /** Outer ring (counter-clockwise) then holes (clockwise), open rings in map metres. */
  rings: Ring[];
  minHeight: number;
  height: number;
  /** Footprint bounds. */
  minX: number; minY: number; maxX: number; maxY: number;
}

export interface World {
  osm: OsmData;
  frame: LocalFrame;
  solids: Solid[];
}

export function mapFrame(): LocalFrame {
  return new LocalFrame(MAP_ORIGIN.lat, MAP_ORIGIN.lng, MAP_ORIGIN.alt);
}

export async function loadWorld(osmPath: string): Promise<World> {
  const osm = await readOsmPbf(osmPath);
  const frame = mapFrame();
  const { buildings } = extractBuildings(osm, frame);
  const solids = buildings.map((b): Solid => {
    const rings = [b.polygon.outer, ...b.polygon.holes];
    const xs = b.polygon.outer.map((p) => p[0]), ys = b.polygon.outer.map((p) => p[1]);
    return {
      id: b.id, rings, minHeight: b.vertical.minHeight, height: b.vertical.height,
      minX: Math.min(...xs), minY: Math.min(...ys), maxX: Math.max(...xs), maxY: Math.max(...ys),
    };
  });
  return { osm, frame, solids };
}
