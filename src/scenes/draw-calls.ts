import { enuToEcefMatrix } from '../core/enu';
import { multiply, translation } from '../core/mat4';
import { SolidMeshLayer, type PlacedMesh } from '../layers/mesh/solid-mesh-layer';
import { box } from '../layers/mesh/shapes';
import { HELSINKI } from './street';
import { num, type SceneDefinition } from './scene-types';

// A synthetic scene of N separate draws (a square field of boxes, each its own mesh and its
// own f64-placed transform), for measuring per-draw CPU and GPU cost.
export const drawCallsScene: SceneDefinition = {
  name: 'draw-calls',
  description: 'N boxes, one draw each (param n, default 1000; draw=raw|typegpu), in a square field in Helsinki.',
  options: () => ({ tonemap: 'aces', exposure: 1, background: [0.55, 0.62, 0.7] }),
  camera: (p) => {
    const side = Math.ceil(Math.sqrt(num(p, 'n', 1000)));
    return { globe: { lat: HELSINKI.lat, lng: HELSINKI.lng, altitude: HELSINKI.height, range: side * 2.2, heading: 20, tilt: 50 } };
  },
  layers: (p) => {
    const n = Math.max(1, Math.floor(num(p, 'n', 1000)));
    const side = Math.ceil(Math.sqrt(n));
    const base = enuToEcefMatrix(HELSINKI.lat, HELSINKI.lng, HELSINKI.height);
    const meshes: PlacedMesh[] = [];
    for (let i = 0; i < n; i++) {
      const x = (i % side) - side / 2;
      const y = Math.floor(i / side) - side / 2;
      const h = 0.5 + ((i * 7919) % 13) / 6;
      const color: [number, number, number] = [0.2 + ((i * 31) % 7) / 10, 0.35, 0.2 + ((i * 17) % 5) / 8];
      const t = translation(new Float64Array(16), x * 1.6, y * 1.6, 0);
      meshes.push({ mesh: box([-0.5, -0.5, 0], [0.5, 0.5, h], color), ecefFromLocal: multiply(new Float64Array(16), base, t) });
    }
    return [new SolidMeshLayer('draw-calls', meshes, p.draw === 'typegpu' ? 'typegpu' : 'raw')];
  },
};
