import { readFileSync } from 'node:fs';
import path from 'node:path';
import { parseArgs } from 'node:util';
import { appendRun, BENCH_INTRO, machineDescription, type BenchRun } from './bench-report';
import { scenariosByName } from './bench-scenarios';
import { ensureBuilt } from './ensure-build';
import { openHarness } from './harness-driver';
import { findRepoRoot } from './serve-options';
import { HELSINKI_FLIGHT } from '../scenes/helsinki';

// npm run bench [-- --frames 30 --warmup 3 --scenario globe --no-write]
// Runs the benchmark scenarios in headless Chromium and records medians in BENCHMARKS.md.
// `--from-json FILE` records a Deno run from a GPU machine instead (see BENCHMARKS.md).

async function main(): Promise<void> {
  const { values } = parseArgs({
    options: {
      frames: { type: 'string', default: '30' },
      warmup: { type: 'string', default: '3' },
      scenario: { type: 'string', multiple: true },
      'no-write': { type: 'boolean' },
      'from-json': { type: 'string' },
      runtime: { type: 'string' },
      machine: { type: 'string' },
    },
  });
  const file = path.join(findRepoRoot(), 'BENCHMARKS.md');
  const date = new Date().toISOString().slice(0, 10);
  if (values['from-json']) {
    const results = JSON.parse(readFileSync(values['from-json'], 'utf8')) as BenchRun['results'];
    appendRun(file, { date, runtime: values.runtime ?? 'Deno (wgpu)', machine: values.machine ?? 'GPU machine', results }, BENCH_INTRO);
    console.log(`recorded ${results.length} results in ${file}`);
    return;
  }
  const session = await openHarness({ dist: ensureBuilt() });
  const results: BenchRun['results'] = [];
  try {
    const browser = session.page.context().browser();
    for (const s of scenariosByName(values.scenario)) {
      const r = await session.call('bench', { scene: s.scene, params: s.params, width: s.width, height: s.height, frames: Number(values.frames), warmup: Number(values.warmup) });
      results.push({ ...r, scenario: s.name });
      console.log(JSON.stringify({ scenario: s.name, ...r }));
    }
    const notes: string[] = [];
    if (!values.scenario?.length || values.scenario.includes('helsinki-flight')) {
      const f = await session.call('fly', { scene: 'helsinki', params: {}, width: 1280, height: 720, path: HELSINKI_FLIGHT, framesPerLeg: 10, settleMs: 180_000 });
      results.push({ scenario: 'helsinki-flight', frames: f.frames, frameMs: f.frameMs, cpuMs: f.cpuMs, gpuMs: f.gpuMs, adapter: f.adapter, width: 1280, height: 720 });
      notes.push(
        `helsinki-flight: first full-detail street-level frame ${(f.firstFullFrameMs / 1000).toFixed(1)} s after start; ` +
          `${f.counts.completed} tiles loaded (${f.counts.requested} requests: ${f.counts.cancelled} cancelled, ${f.counts.failed} failed), ` +
          `${f.uploads} uploaded in ${f.uploadMs.toFixed(0)} ms; peak cached ${(f.peakBytes / 2 ** 20).toFixed(1)} MiB of a 256 MiB budget; ` +
          `frame/encode/GPU medians above are while flying the ${HELSINKI_FLIGHT.length}-view path (${f.frames} frames).`,
      );
      console.log(JSON.stringify({ scenario: 'helsinki-flight', ...f, errors: f.errors.length }));
    }
    const run: BenchRun = {
      date,
      runtime: `Chromium ${browser?.version() ?? ''} (headless)`.trim(),
      machine: machineDescription(),
      results,
      notes,
    };
    if (!values['no-write']) {
      appendRun(file, run, BENCH_INTRO);
      console.log(`recorded in ${file}`);
    }
  } finally {
    await session.close();
  }
}

main().catch((err) => {
  console.error(`bench failed: ${err instanceof Error ? err.message : err}`);
  process.exit(1);
});
