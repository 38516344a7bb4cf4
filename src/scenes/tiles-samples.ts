import { enuToEcefMatrix } from '../core/enu';
import { multiply } from '../core/mat4';
import { ecefToGeodetic } from '../core/wgs84';
import { TilesLayer } from '../layers/tiles/tiles-layer';
import { TilesetSource } from '../sources/tiles/tileset-source';
import type { CameraSpec } from '../engine/renderer';
import { num, type SceneDefinition, type SceneParams } from './scene-types';

// The CesiumGS 3D Tiles samples (../shared/data/3d-tiles-samples, served under /data/).
// The dragon is placed in ECEF by its own tileset; the 1.1 samples are in local coordinates
// (a unit square at the Earth's centre), so they are placed on an ENU frame and scaled.

interface Sample {
  url: string;
  /** For tilesets in local coordinates: metres per unit and where they stand. */
  local?: { scale: number };
  camera: CameraSpec;
}

const DRAGON_ECEF = [1215107.7612304366, -4736682.902037748, 4081926.095098698];
const dragon = ecefToGeodetic(DRAGON_ECEF[0], DRAGON_ECEF[1], DRAGON_ECEF[2]);
const SITE = { lat: 60.17, lng: 24.94, height: 0 };
/** Looks at the point (east, north, up) metres from SITE. */
const localCamera = (east: number, north: number, up: number, range: number, tilt = 50, heading = 20): CameraSpec => ({
  globe: {
    lat: SITE.lat + north / 111_320,
    lng: SITE.lng + east / (111_320 * Math.cos((SITE.lat * Math.PI) / 180)),
    altitude: SITE.height + up,
    range,
    heading,
    tilt,
  },
});

export const TILE_SAMPLES: Record<string, Sample> = {
  dragon: {
    url: '/data/3d-tiles-samples/1.0/TilesetWithDiscreteLOD/tileset.json',
    camera: { globe: { lat: dragon.lat, lng: dragon.lon, altitude: dragon.height, range: 2600, heading: 0, tilt: 45 } },
  },
  // Unit squares and boxes, scaled to metres: the camera looks at each one's centre.
  implicit: { url: '/data/3d-tiles-samples/1.1/SparseImplicitQuadtree/tileset.json', local: { scale: 100 }, camera: localCamera(50, 50, 0, 160, 0, 0) },
  multiple: { url: '/data/3d-tiles-samples/1.1/MultipleContents/tileset.json', local: { scale: 100 }, camera: localCamera(50, -50, 0, 220, 35) },
  bbox: { url: '/data/3d-tiles-samples/1.1/BoundingBoxTests/0_0_2-1_1_4/tileset.json', local: { scale: 20 }, camera: localCamera(10, 10, 60, 160, 55) },
};

function sampleOf(p: SceneParams): Sample {
  const name = String(p.sample ?? 'dragon');
  const s = TILE_SAMPLES[name];
  if (!s) throw new Error(`unknown tiles sample '${name}' (known: ${Object.keys(TILE_SAMPLES).join(', ')})`);
  return s;
}

/** ECEF from a local tileset frame: ENU at SITE, scaled. */
export function localPlacement(scale: number): Float64Array {
  const s = new Float64Array([scale, 0, 0, 0, 0, scale, 0, 0, 0, 0, scale, 0, 0, 0, 0, 1]);
  return multiply(new Float64Array(16), enuToEcefMatrix(SITE.lat, SITE.lng, SITE.height), s);
}

export const tilesSampleScene: SceneDefinition = {
  name: 'tiles-sample',
  description: 'A 3D Tiles sample tileset (param sample: dragon | implicit | multiple | bbox; url overrides).',
  options: () => ({ tonemap: 'aces', exposure: 1, background: [0.55, 0.62, 0.7] }),
  camera: (p) => {
    const c = sampleOf(p).camera;
    if (!('globe' in c)) return c;
    return { globe: { ...c.globe, range: num(p, 'range', c.globe.range), heading: num(p, 'heading', c.globe.heading), tilt: num(p, 'tilt', c.globe.tilt) } };
  },
  layers: (p) => {
    const s = sampleOf(p);
    const url = typeof p.url === 'string' ? p.url : s.url;
    const absolute = new URL(url, typeof location !== 'undefined' ? location.href : 'http://127.0.0.1/').href;
    return [new TilesLayer(TilesetSource.open(absolute, s.local ? { modelMatrix: localPlacement(s.local.scale) } : {}))];
  },
};
