// `npm run build:demo-tiles [-- --input F.osm.pbf] [--out DIR] [--bbox W,S,E,N] [--max-depth N]`
// Writes the offline default scene: central Helsinki as 3D Tiles from the vendored OSM extract.

import { fileURLToPath } from 'node:url';
import { dirname, resolve } from 'node:path';
import { parseArgs } from 'node:util';
import { DEFAULT_MAX_DEPTH, generateTileset } from './generate.js';

const repo = resolve(dirname(fileURLToPath(import.meta.url)), '../../..');
const DEFAULT_INPUT = resolve(repo, 'assets/osm/helsinki.osm.pbf');
const DEFAULT_OUT = resolve(repo, 'assets/generated/helsinki-tiles');

async function main(): Promise<void> {
  const { values } = parseArgs({
    options: {
      input: { type: 'string', default: DEFAULT_INPUT },
      out: { type: 'string', default: DEFAULT_OUT },
      bbox: { type: 'string' },
      'max-depth': { type: 'string', default: String(DEFAULT_MAX_DEPTH) },
    },
  });
  let bbox;
  if (values.bbox) {
    const [west, south, east, north] = values.bbox.split(',').map(Number);
    if (![west, south, east, north].every(Number.isFinite) || west >= east || south >= north) {
      throw new Error(`--bbox must be west,south,east,north in degrees, got "${values.bbox}"`);
    }
    bbox = { west, south, east, north };
  }
  const maxDepth = Number(values['max-depth']);
  if (!Number.isInteger(maxDepth) || maxDepth < 0 || maxDepth > 8) throw new Error('--max-depth must be an integer 0..8');

  const r = await generateTileset({ input: values.input!, outDir: values.out!, bbox, maxDepth });
  const b = r.buildingStats;
  console.log(`Helsinki tiles -> ${values.out}`);
  console.log(`  buildings ${r.buildings} (outlines ${b.outlines}, parts ${b.parts}, outlines drawn by their parts ${b.replacedByParts}, incomplete skipped ${b.incomplete})`);
  console.log(`  heights: tagged ${b.bySource.height}, from levels ${b.bySource.levels}, default ${b.bySource.default}`);
  console.log(`  street ways ${r.streetWays} (${r.streetQuads} ribbon segments), flat areas ${r.flatAreas}`);
  console.log(`  drawn per level: buildings ${r.buildingsPerLevel.join(' / ')}, street segments ${r.streetQuadsPerLevel.join(' / ')}`);
  console.log(`  tiles ${r.tiles} in ${r.levels} levels (${r.tilesPerLevel.join(' / ')}), max error per level ${r.errorPerLevel.map((e) => e.toFixed(2)).join(' / ')} m`);
  console.log(`  leaf triangles ${r.leafTriangles}, ${(r.totalBytes / 1e6).toFixed(2)} MB (${r.glbBytes} bytes of GLB), ${r.millis.toFixed(0)} ms`);
  console.log(`  origin ${r.origin.lat.toFixed(6)} N ${r.origin.lon.toFixed(6)} E, ground ${r.origin.height} m above WGS84`);
}

main().catch((e: unknown) => {
  console.error(e instanceof Error ? e.message : e);
  process.exit(1);
});
