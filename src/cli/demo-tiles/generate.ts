// The generator: OSM extract -> features -> quadtree -> GLBs + tileset.json in one folder.
// Pure apart from reading the input and writing the output folder; same input, same bytes.

import { mkdir, rm, writeFile } from 'node:fs/promises';
import { join } from 'node:path';
import { readOsmPbf, type LatLonBox } from './osm-read.js';
import { LocalFrame } from './local-frame.js';
import { extractBuildings, type BuildingStats } from './buildings.js';
import { extractStreets } from './streets.js';
import { extractCover } from './landcover.js';
import { prepareFeatures } from './features.js';
import { buildQuadtree, walk } from './quadtree.js';
import { tileCentre, tileJson, tilePath } from './tileset-json.js';
import { writeGlb } from './glb.js';
import type { Rect } from './rings.js';
import {
  GEOID_UNDULATION_M, GROUND_ELLIPSOID_HEIGHT_M, OSM_ATTRIBUTION, OSM_LICENSE, OSM_SOURCE, STREET_LEVEL_N2000_M,
} from './site.js';

export interface GenerateOptions {
  input: string;
  outDir: string;
  /** Area to build (degrees); default: the extract's header bbox. */
  bbox?: LatLonBox;
  /** Deepest quadtree level (root = 0). */
  maxDepth?: number;
}

export interface GenerateReport {
  buildings: number;
  buildingStats: BuildingStats;
  streetWays: number;
  /** Street ribbon segments in the area, and how many each level draws (leaves: all). */
  streetQuads: number;
  streetQuadsPerLevel: number[];
  /** Buildings drawn per level (leaves: all). */
  buildingsPerLevel: number[];
  flatAreas: number;
  tiles: number;
  /** Number of levels present (deepest level + 1). */
  levels: number;
  tilesPerLevel: number[];
  /** Largest geometric error per level, root first. */
  errorPerLevel: number[];
  leafTriangles: number;
  totalBytes: number;
  glbBytes: number;
  millis: number;
  origin: { lat: number; lon: number; height: number };
}

export const DEFAULT_MAX_DEPTH = 3;

export async function generateTileset(opts: GenerateOptions): Promise<GenerateReport> {
  const t0 = performance.now();
  const osm = await readOsmPbf(opts.input);
  const box = opts.bbox ?? osm.bounds;
  const frame = new LocalFrame((box.south + box.north) / 2, (box.west + box.east) / 2, GROUND_ELLIPSOID_HEIGHT_M);

  // The area in local metres: the bounds of the bbox corners (a near-rectangle; its meridians
  // converge by ~0.2 m over the extract, so the outer rectangle covers it).
  const corners = [[box.south, box.west], [box.south, box.east], [box.north, box.west], [box.north, box.east]].map(([la, lo]) => frame.toEnu(la, lo));
  const area: Rect = {
    minE: Math.min(...corners.map((c) => c[0])), maxE: Math.max(...corners.map((c) => c[0])),
    minN: Math.min(...corners.map((c) => c[1])), maxN: Math.max(...corners.map((c) => c[1])),
  };

  const { buildings, stats: buildingStats } = extractBuildings(osm, frame);
  const streets = extractStreets(osm, frame);
  const cover = extractCover(osm, frame);
  const features = prepareFeatures(buildings, streets.lines, streets.areas, cover, area);
  const root = buildQuadtree(features, area, opts.maxDepth ?? DEFAULT_MAX_DEPTH);

  // Replace only what we own in the folder, so a mistyped --out cannot wipe anything else.
  await rm(join(opts.outDir, 'tiles'), { recursive: true, force: true });
  await mkdir(join(opts.outDir, 'tiles'), { recursive: true });

  const tilesPerLevel: number[] = [];
  const errorPerLevel: number[] = [];
  const streetQuadsPerLevel: number[] = [];
  const buildingsPerLevel: number[] = [];
  let glbBytes = 0, leafTriangles = 0, tiles = 0;
  for (const node of walk(root)) {
    const glb = writeGlb(node.content.mesh, tileCentre(node.bounds), `${node.level}-${node.x}-${node.y}`);
    await writeFile(join(opts.outDir, tilePath(node)), glb.bytes);
    glbBytes += glb.bytes.byteLength;
    tiles++;
    tilesPerLevel[node.level] = (tilesPerLevel[node.level] ?? 0) + 1;
    errorPerLevel[node.level] = Math.max(errorPerLevel[node.level] ?? 0, node.geometricError);
    streetQuadsPerLevel[node.level] = (streetQuadsPerLevel[node.level] ?? 0) + node.content.streetQuads;
    buildingsPerLevel[node.level] = (buildingsPerLevel[node.level] ?? 0) + node.content.buildings;
    if (node.children.length === 0) leafTriangles += glb.triangles;
  }

  const maxTop = Math.max(0, ...features.buildings.map((b) => b.vertical.height));
  const tileset = {
    asset: {
      version: '1.1',
      tilesetVersion: 'helsinki-osm-1',
      extras: {
        attribution: OSM_ATTRIBUTION,
        license: OSM_LICENSE,
        source: OSM_SOURCE,
        generator: 'Worldframe npm run build:demo-tiles',
        groundEllipsoidHeightM: GROUND_ELLIPSOID_HEIGHT_M,
        groundNote: `flat ground: ${STREET_LEVEL_N2000_M} m street level (N2000) + ${GEOID_UNDULATION_M} m geoid undulation`,
        refinement: 'REPLACE quadtree; errors measured from dropped/simplified features, leaves 0',
      },
    },
    // Showing nothing leaves the bare ellipsoid: the ground's height plus the tallest roof.
    geometricError: Math.ceil(GROUND_ELLIPSOID_HEIGHT_M + maxTop),
    root: tileJson(root, frame),
  };
  // Indented for people, with number arrays (boxes, transforms) kept on one line.
  const json = JSON.stringify(tileset, null, 1).replace(/\[[-\d.e\s,]+\]/g, (a) => a.replace(/\s+/g, '')) + '\n';
  await writeFile(join(opts.outDir, 'tileset.json'), json);
  const notice = attributionText();
  await writeFile(join(opts.outDir, 'ATTRIBUTION.txt'), notice);

  return {
    buildings: features.buildings.length,
    buildingStats,
    streetWays: streets.lines.length,
    streetQuads: features.quads.length,
    streetQuadsPerLevel,
    buildingsPerLevel,
    flatAreas: features.flats.length,
    tiles,
    levels: tilesPerLevel.length,
    tilesPerLevel,
    errorPerLevel,
    leafTriangles,
    totalBytes: glbBytes + Buffer.byteLength(json) + Buffer.byteLength(notice),
    glbBytes,
    millis: performance.now() - t0,
    origin: { lat: frame.lat, lon: frame.lon, height: frame.height },
  };
}

export function attributionText(): string {
  return [
    'Helsinki demo tileset (3D Tiles 1.1), generated by Worldframe `npm run build:demo-tiles`.',
    '',
    `Map data ${OSM_ATTRIBUTION}, available under the Open Database Licence (${OSM_LICENSE}):`,
    'https://www.openstreetmap.org/copyright . This tileset is a Produced Work from that database;',
    `its source is the extract shipped with ${OSM_SOURCE} (see assets/osm/NOTICE.md).`,
    '',
  ].join('\n');
}
