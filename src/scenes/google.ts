import { TilesLayer } from '../layers/tiles/tiles-layer';
import { TilesetSource } from '../sources/tiles/tileset-source';
import { HELSINKI } from './street';
import { num, type SceneDefinition } from './scene-types';

// Google Photorealistic 3D Tiles, when a Map Tiles API key is given (?key= or
// VITE_GOOGLE_MAPS_API_KEY). Without one, the scene says so instead of showing a black screen.

export const GOOGLE_ROOT = 'https://tile.googleapis.com/v1/3dtiles/root.json';

export const NO_KEY_MESSAGE =
  'Google Photorealistic 3D Tiles need a Google Maps Platform API key with the Map Tiles API enabled: ' +
  'give it as the viewer\'s "key" URL parameter (with scene=google), or set VITE_GOOGLE_MAPS_API_KEY when building.';

export const googleScene: SceneDefinition = {
  name: 'google',
  description: 'Google Photorealistic 3D Tiles over Helsinki (param key, or VITE_GOOGLE_MAPS_API_KEY).',
  options: () => ({ tonemap: 'aces', exposure: 1, background: [0.55, 0.62, 0.7] }),
  camera: (p) => ({
    globe: {
      lat: num(p, 'lat', HELSINKI.lat), lng: num(p, 'lng', HELSINKI.lng), altitude: HELSINKI.height,
      range: num(p, 'range', 450), heading: num(p, 'heading', 30), tilt: num(p, 'tilt', 60),
    },
  }),
  layers: (p) => {
    const key = typeof p.key === 'string' && p.key ? p.key : (import.meta.env?.VITE_GOOGLE_MAPS_API_KEY as string | undefined);
    const root = typeof p.url === 'string' ? p.url : GOOGLE_ROOT;
    const stream = key
      ? TilesetSource.open(`${root}?key=${encodeURIComponent(key)}`, { maximumScreenSpaceError: 16 })
      : Promise.reject(new Error(NO_KEY_MESSAGE));
    return [new TilesLayer(stream, { id: 'google-tiles' })];
  },
};
