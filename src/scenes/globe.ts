import { GlobeLayer } from '../layers/globe/globe-layer';
import { num, type SceneDefinition } from './scene-types';

export const globeScene: SceneDefinition = {
  name: 'globe',
  description: 'The WGS84 globe from orbit, lit by a fixed sun, with a 15° graticule.',
  options: () => ({ tonemap: 'aces', exposure: 1, background: [0.01, 0.012, 0.02] }),
  camera: (p) => ({
    globe: { lat: num(p, 'lat', 25), lng: num(p, 'lng', 15), altitude: 0, range: num(p, 'range', 2.0e7), heading: num(p, 'heading', 0), tilt: num(p, 'tilt', 0) },
  }),
  layers: () => [new GlobeLayer()],
};
