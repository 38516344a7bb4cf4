import { enuToEcefMatrix } from '../core/enu';
import { multiply, translation } from '../core/mat4';
import { SolidMeshLayer, type PlacedMesh } from '../layers/mesh/solid-mesh-layer';
import { quad } from '../layers/mesh/shapes';
import type { SceneDefinition } from './scene-types';

// A chart of HDR swatches: rows of hues, columns of radiance from 1/16 to 16 (two stops apart).
// Under each tonemap the highlights roll off differently; the background stays exact.
const HUES: Array<[number, number, number]> = [
  [1, 1, 1],
  [1, 0.18, 0.08],
  [0.12, 0.8, 0.2],
  [0.1, 0.3, 1],
];
const STOPS = [-4, -2, 0, 2, 4];

export const tonemapSwatchesScene: SceneDefinition = {
  name: 'tonemap-swatches',
  description: 'HDR swatches (4 hues × radiance 1/16 … 16) for comparing tonemaps.',
  options: () => ({ tonemap: 'aces', exposure: 1, background: [0.25, 0.25, 0.25], fovY: 40, nearFar: { near: 1, far: 100 } }),
  camera: () => {
    const e = enuToEcefMatrix(0, 0, 0);
    const at = (x: number, y: number, z: number): [number, number, number] => [
      e[12] + e[0] * x + e[4] * y + e[8] * z, e[13] + e[1] * x + e[5] * y + e[9] * z, e[14] + e[2] * x + e[6] * y + e[10] * z,
    ];
    return { lookAt: { eye: at(0, 0, 9), target: at(0, 0, 0), up: [e[4], e[5], e[6]] } };
  },
  layers: () => {
    const base = enuToEcefMatrix(0, 0, 0);
    const meshes: PlacedMesh[] = [];
    HUES.forEach((hue, row) => {
      STOPS.forEach((stop, col) => {
        const k = 2 ** stop;
        const t = translation(new Float64Array(16), (col - 2) * 1.1, (1.5 - row) * 1.1, 0);
        meshes.push({ mesh: quad(1, 1, [hue[0] * k, hue[1] * k, hue[2] * k]), ecefFromLocal: multiply(new Float64Array(16), base, t), kind: 'data', lit: false });
      });
    });
    return [new SolidMeshLayer('swatches', meshes)];
  },
};
