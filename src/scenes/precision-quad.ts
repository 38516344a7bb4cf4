import { enuToEcefMatrix } from '../core/enu';
import { multiply } from '../core/mat4';
import { SolidMeshLayer } from '../layers/mesh/solid-mesh-layer';
import { quad } from '../layers/mesh/shapes';
import { num, type SceneDefinition } from './scene-types';

// A 1 m white quad on the ground of the Alps (ECEF ≈ 4.4e6, 0.6e6, 4.5e6 m) seen from 10 m,
// tilted 10° in its plane so its edges cross pixel rows at every sub-pixel phase. The precision
// test compares its edges with an independent projection and moves the eye by a millimetre.
export const PRECISION_SITE = { lat: 45.5, lng: 7.25, height: 1000, distance: 10, rollDeg: 10 };

/** ECEF from the quad's plane: x east, y up, z towards the camera (south), rolled in-plane. */
export function precisionQuadFrame(): Float64Array {
  const enu = enuToEcefMatrix(PRECISION_SITE.lat, PRECISION_SITE.lng, PRECISION_SITE.height);
  const r = (PRECISION_SITE.rollDeg * Math.PI) / 180;
  const c = Math.cos(r), s = Math.sin(r);
  // Columns in ENU: x' = (c, 0, s), y' = (-s, 0, c), z' = (0, -1, 0) — a right-handed basis.
  const local = new Float64Array([c, 0, s, 0, -s, 0, c, 0, 0, -1, 0, 0, 0, 0, 0, 1]);
  return multiply(new Float64Array(16), enu, local);
}

export const precisionQuadScene: SceneDefinition = {
  name: 'precision-quad',
  description: 'A 1 m quad at ECEF ~6.4e6 m seen from 10 m; `dx` shifts the eye east in millimetres.',
  options: () => ({ tonemap: 'none', exposure: 1, background: [0, 0, 0], fovY: 10, nearFar: { near: 0.5, far: 100 } }),
  camera: (p) => {
    const enu = enuToEcefMatrix(PRECISION_SITE.lat, PRECISION_SITE.lng, PRECISION_SITE.height);
    const dx = num(p, 'dx', 0) / 1000;
    const at = (e: number, n: number, u: number): [number, number, number] => [
      enu[12] + enu[0] * e + enu[4] * n + enu[8] * u,
      enu[13] + enu[1] * e + enu[5] * n + enu[9] * u,
      enu[14] + enu[2] * e + enu[6] * n + enu[10] * u,
    ];
    return { lookAt: { eye: at(dx, -PRECISION_SITE.distance, 0), target: at(dx, 0, 0), up: [enu[8], enu[9], enu[10]] } };
  },
  layers: () => [
    new SolidMeshLayer('precision-quad', [{ mesh: quad(1, 1, [1, 1, 1]), ecefFromLocal: precisionQuadFrame(), kind: 'annotation', lit: false }]),
  ],
};
