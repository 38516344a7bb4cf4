import { enuToEcefMatrix } from '../core/enu';
import { ROBOT_LOOK } from '../engine/look/look';
import { COLOR_KIND } from '../layers/points/point-shader';
import { PointCloudLayer } from '../layers/points/point-cloud-layer';
import type { CloudWords } from '../layers/points/cloud-words';
import { num, type SceneDefinition } from './scene-types';

// N synthetic points (x, y, z, intensity as float32 words) in a 200 m box at street level, for
// the point benchmarks. Params: n (default 1e6), size (px; 1 = point list), replace=1 (a new
// cloud every frame, as a 10 Hz lidar at full rate would be: re-uploaded each time).

const ORIGIN = { lat: 60.1699, lng: 24.9469, altitude: 25.7 };
const IDENTITY = new Float64Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);

function syntheticWords(n: number, seed: number): CloudWords {
  const f = new Float32Array(n * 4);
  let s = seed >>> 0;
  const rand = () => ((s = (s * 1664525 + 1013904223) >>> 0) / 4294967296);
  for (let i = 0; i < n; i++) {
    const a = rand() * Math.PI * 2, r = 5 + rand() * 95;
    f[i * 4] = Math.cos(a) * r;
    f[i * 4 + 1] = Math.sin(a) * r;
    f[i * 4 + 2] = rand() * rand() * 20;
    f[i * 4 + 3] = rand() * 255;
  }
  return {
    source: new Uint8Array(f.buffer), byteLength: f.byteLength, strideWords: 4, xWord: 0, yWord: 1, zWord: 2, count: n,
    color: { kind: COLOR_KIND.scalarF32, word: 3, byte: 0 }, path: 'fast', frameFromPoints: IDENTITY,
  };
}

export const syntheticPointsScene: SceneDefinition = {
  name: 'synthetic-points',
  description: 'N synthetic points at street level for benchmarks (params n, size, replace).',
  options: (p) => ({ tonemap: 'aces', exposure: 1, background: [0.1, 0.11, 0.13], ...(p.look === 'robot' ? { look: ROBOT_LOOK } : {}) }),
  camera: () => ({ globe: { ...ORIGIN, range: 260, heading: 20, tilt: 50 } }),
  layers: (p, renderer) => {
    const n = Math.max(1, Math.round(num(p, 'n', 1e6)));
    const layer = new PointCloudLayer('synthetic-points', { mode: 'field', field: 'intensity', pointSize: num(p, 'size', 1), range: [0, 255] });
    const ecef = enuToEcefMatrix(ORIGIN.lat, ORIGIN.lng, ORIGIN.altitude);
    const clouds = [syntheticWords(n, 1)];
    if (p.replace) clouds.push(syntheticWords(n, 2));
    let frame = 0;
    layer.setClouds([{ words: clouds[0], ecefFromCloud: ecef }]);
    // Replacing: a fresh words object each frame is a cache miss, i.e. a full upload.
    if (p.replace) {
      renderer.hook('prepare', 'synthetic-points-replace', () => {
        const w = clouds[++frame % 2];
        layer.setClouds([{ words: { ...w }, ecefFromCloud: ecef }], { requestRender: false });
      });
    }
    return [layer];
  },
};
