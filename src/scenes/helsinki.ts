import { GlobeLayer } from '../layers/globe/globe-layer';
import { TilesLayer } from '../layers/tiles/tiles-layer';
import { TilesetSource } from '../sources/tiles/tileset-source';
import { num, type SceneDefinition, type SceneParams } from './scene-types';

// The default scene: central Helsinki, generated offline from OpenStreetMap
// (npm run build:demo-tiles), served under /demo-tiles/. Views: street level, a drone at
// ~300 m, and orbit.

export const HELSINKI_TILES = '/demo-tiles/helsinki-tiles/tileset.json';
export const NATURAL_EARTH = '/imagery/natural-earth-ii';
/** Senate Square area, at street level (the tileset's ground is 25.7 m above WGS84). */
const CENTRE = { lat: 60.1699, lng: 24.9469, altitude: 25.7 };

export const HELSINKI_VIEWS = {
  street: { ...CENTRE, range: 140, heading: 200, tilt: 78 },
  drone: { ...CENTRE, range: 420, heading: 160, tilt: 45 },
  orbit: { ...CENTRE, range: 1.2e7, heading: 0, tilt: 0 },
};

function view(p: SceneParams) {
  const name = String(p.view ?? 'drone') as keyof typeof HELSINKI_VIEWS;
  const v = HELSINKI_VIEWS[name];
  if (!v) throw new Error(`unknown Helsinki view '${name}' (known: ${Object.keys(HELSINKI_VIEWS).join(', ')})`);
  return v;
}

export const helsinkiScene: SceneDefinition = {
  name: 'helsinki',
  description: 'Central Helsinki as 3D Tiles generated from OpenStreetMap (param view: street | drone | orbit).',
  // Until the physical sky arrives: a daylight grey-blue near the ground, space from orbit.
  options: (p) => ({ tonemap: 'aces', exposure: 1, background: p.view === 'orbit' ? [0.01, 0.012, 0.02] : [0.55, 0.62, 0.7] }),
  camera: (p) => {
    const v = view(p);
    return {
      globe: {
        lat: num(p, 'lat', v.lat), lng: num(p, 'lng', v.lng), altitude: v.altitude,
        range: num(p, 'range', v.range), heading: num(p, 'heading', v.heading), tilt: num(p, 'tilt', v.tilt),
      },
    };
  },
  layers: (p) => {
    const url = typeof p.url === 'string' ? p.url : HELSINKI_TILES;
    const absolute = new URL(url, typeof location !== 'undefined' ? location.href : 'http://127.0.0.1/').href;
    const budget = num(p, 'budget', 256 * 2 ** 20);
    const maxRequests = num(p, 'maxRequests', 16);
    return [
      // The bare globe with Natural Earth II beyond the city; not drawn near the ground, where
      // its coarse facets would stand out under the tiles.
      new GlobeLayer({ imagery: { baseUrl: NATURAL_EARTH, level: 2 }, minEyeAltitude: 5000 }),
      new TilesLayer(TilesetSource.open(absolute, { memoryBudgetBytes: budget, maxRequests }), { id: 'helsinki' }),
    ];
  },
};

/** A scripted flight: street level, up to a drone, across town, high, and down again. */
export const HELSINKI_FLIGHT = [
  HELSINKI_VIEWS.street,
  HELSINKI_VIEWS.drone,
  { ...CENTRE, lng: CENTRE.lng + 0.012, range: 900, heading: 90, tilt: 55 },
  { ...CENTRE, lat: CENTRE.lat + 0.004, range: 3000, heading: 30, tilt: 30 },
  { ...CENTRE, lat: CENTRE.lat - 0.003, lng: CENTRE.lng - 0.006, range: 200, heading: 300, tilt: 70 },
];
