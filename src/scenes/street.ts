import { enuToEcefMatrix } from '../core/enu';
import { gridLines } from '../layers/grid/grid-geometry';
import { LineLayer } from '../layers/grid/line-layer';
import { SolidMeshLayer } from '../layers/mesh/solid-mesh-layer';
import { axisTriad } from '../layers/mesh/shapes';
import { num, type SceneDefinition } from './scene-types';

// Helsinki, Senate Square: a local ENU grid with an axis triad at street level. Both are drawn
// relative to the ENU origin; only the f64-folded clip matrix knows where on Earth they are.
export const HELSINKI = { lat: 60.16952, lng: 24.95253, height: 20 };

export const streetScene: SceneDefinition = {
  name: 'street',
  description: 'Street level in Helsinki: a 100 m ENU ground grid (1 m lines, 10 m majors) and an RGB axis triad.',
  options: () => ({ tonemap: 'aces', exposure: 1, background: [0.55, 0.62, 0.7] }),
  camera: (p) => ({
    globe: {
      lat: num(p, 'lat', HELSINKI.lat), lng: num(p, 'lng', HELSINKI.lng), altitude: HELSINKI.height,
      range: num(p, 'range', 28), heading: num(p, 'heading', 35), tilt: num(p, 'tilt', 62),
    },
  }),
  layers: () => {
    const frame = enuToEcefMatrix(HELSINKI.lat, HELSINKI.lng, HELSINKI.height);
    return [
      new LineLayer('street-grid', gridLines({ halfSize: 50, spacing: 1, majorEvery: 10 }), frame),
      new SolidMeshLayer('street-triad', [{ mesh: axisTriad(5, 0.25), ecefFromLocal: frame, kind: 'annotation', lit: true }]),
    ];
  },
};
