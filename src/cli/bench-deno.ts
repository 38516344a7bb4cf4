import { runBenchmark, type BenchResult } from '../scenes/bench-runner';
import { createSceneRenderer } from '../scenes/mount';
import { BENCH_SCENARIOS } from './bench-scenarios';

// The benchmark scenarios in Deno, whose navigator.gpu is WebGPU on wgpu: the same engine code
// as in the browser, rendering into offscreen textures. Bundled by scripts/bundle-deno-bench.mjs.
// Args: [frames] [warmup] [scenario ...]. One JSON line per scenario; $OUT/bench.json at the end.

declare const Deno: {
  args: string[];
  env: { get(k: string): string | undefined };
  writeTextFile(path: string, text: string): Promise<void>;
  exit(code: number): never;
};

async function main(): Promise<void> {
  const [framesArg, warmupArg, ...names] = Deno.args;
  const frames = Number(framesArg ?? 60);
  const warmup = Number(warmupArg ?? 5);
  const scenarios = names.length ? BENCH_SCENARIOS.filter((s) => names.includes(s.name)) : BENCH_SCENARIOS;
  const out = Deno.env.get('OUT');
  const results: Array<BenchResult & { scenario: string }> = [];
  for (const s of scenarios) {
    try {
      const r = await createSceneRenderer({ width: s.width, height: s.height }, s.scene, s.params ?? {});
      const errors: string[] = [];
      r.events.on('error', (e) => errors.push(`${e.source}: ${e.message}`));
      const res = await runBenchmark(r, { frames, warmup });
      // Proof that frames really drew: the share of pixels unlike the top-left (background) one.
      const px = await r.readPixels();
      let differing = 0;
      for (let i = 0; i < px.data.length; i += 4) {
        if (Math.abs(px.data[i] - px.data[0]) + Math.abs(px.data[i + 1] - px.data[1]) + Math.abs(px.data[i + 2] - px.data[2]) > 6) differing++;
      }
      r.dispose();
      results.push({ ...res, scenario: s.name });
      console.log(JSON.stringify({ scenario: s.name, ...res, drawnFraction: differing / (px.width * px.height), errors }));
    } catch (err) {
      console.log(JSON.stringify({ scenario: s.name, failed: String(err) }));
    }
    if (out) await Deno.writeTextFile(`${out}/bench.json`, JSON.stringify(results, null, 2));
  }
}

main().then(() => Deno.exit(0), (err) => {
  console.error(err);
  Deno.exit(1);
});
