import type { SceneParams } from '../scenes/scene-types';

// The named benchmark scenarios, shared by the Chromium runner and the Deno runner.

export interface BenchScenario {
  name: string;
  scene: string;
  params?: SceneParams;
  width: number;
  height: number;
}

export const BENCH_SCENARIOS: BenchScenario[] = [
  { name: 'globe', scene: 'globe', width: 1280, height: 720 },
  { name: 'street', scene: 'street', width: 1280, height: 720 },
  { name: 'draw-calls-1000', scene: 'draw-calls', params: { n: 1000 }, width: 1280, height: 720 },
  { name: 'draw-calls-10000', scene: 'draw-calls', params: { n: 10000 }, width: 1280, height: 720 },
  // The same 10 000 draws with every draw recorded through TypeGPU (state re-applied per draw).
  { name: 'draw-calls-10000-typegpu', scene: 'draw-calls', params: { n: 10000, draw: 'typegpu' }, width: 1280, height: 720 },
];

export function scenariosByName(names: string[] | undefined): BenchScenario[] {
  if (!names?.length) return BENCH_SCENARIOS;
  return names.map((n) => {
    const s = BENCH_SCENARIOS.find((b) => b.name === n);
    if (!s) throw new Error(`unknown scenario '${n}' (known: ${BENCH_SCENARIOS.map((b) => b.name).join(', ')})`);
    return s;
  });
}
