import type { SceneParams } from '../scenes/scene-types';

// The named benchmark scenarios, shared by the Chromium runner and the Deno runner.

export interface BenchScenario {
  name: string;
  scene: string;
  params?: SceneParams;
  width: number;
  height: number;
  /** Too big for a software rasteriser: run on a GPU machine only (Deno). */
  gpuOnly?: boolean;
}

export const BENCH_SCENARIOS: BenchScenario[] = [
  { name: 'globe', scene: 'globe', width: 1280, height: 720 },
  { name: 'street', scene: 'street', width: 1280, height: 720 },
  { name: 'draw-calls-1000', scene: 'draw-calls', params: { n: 1000 }, width: 1280, height: 720 },
  { name: 'draw-calls-10000', scene: 'draw-calls', params: { n: 10000 }, width: 1280, height: 720 },
  // The same 10 000 draws with every draw recorded through TypeGPU (state re-applied per draw).
  { name: 'draw-calls-10000-typegpu', scene: 'draw-calls', params: { n: 10000, draw: 'typegpu' }, width: 1280, height: 720 },
  // Points into the HDR chain: 1 px points are a point list, 2 px points a quad each.
  { name: 'points-1m', scene: 'synthetic-points', params: { n: 1e6, size: 1 }, width: 1280, height: 720 },
  { name: 'points-1m-2px', scene: 'synthetic-points', params: { n: 1e6, size: 2 }, width: 1280, height: 720 },
  { name: 'points-1m-replaced', scene: 'synthetic-points', params: { n: 1e6, size: 1, replace: 1 }, width: 1280, height: 720 },
  { name: 'points-1m-ssao-edl', scene: 'synthetic-points', params: { n: 1e6, size: 1, look: 'robot' }, width: 1280, height: 720 },
  { name: 'points-10m', scene: 'synthetic-points', params: { n: 1e7, size: 1 }, width: 1920, height: 1080, gpuOnly: true },
  { name: 'points-100m', scene: 'synthetic-points', params: { n: 1e8, size: 1 }, width: 1920, height: 1080, gpuOnly: true },
];

export function scenariosByName(names: string[] | undefined): BenchScenario[] {
  if (!names?.length) return BENCH_SCENARIOS.filter((s) => !s.gpuOnly);
  return names.map((n) => {
    const s = BENCH_SCENARIOS.find((b) => b.name === n);
    if (!s) throw new Error(`unknown scenario '${n}' (known: ${BENCH_SCENARIOS.map((b) => b.name).join(', ')})`);
    return s;
  });
}
