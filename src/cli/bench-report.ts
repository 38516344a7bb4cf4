import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import type { BenchResult } from '../scenes/bench-runner';

// Writes benchmark results into BENCHMARKS.md: one dated section per run, newest first,
// below the file's fixed introduction (everything above the first '## ' heading).

/** The introduction of a new BENCHMARKS.md. */
export const BENCH_INTRO = `# Benchmarks

Medians over repeated frames; each frame is drawn and awaited to GPU completion. "CPU encode"
is the time to prepare, encode and submit a frame; "GPU" comes from timestamp queries (n/a
where the adapter has none). These machines are shared and noisy: compare numbers only
within one run and one adapter. A benchmark is never a pass/fail test.

- In Chromium (WebGPU on SwiftShader here): \`npm run bench\`.
- On a GPU machine, in Deno (WebGPU on wgpu): \`bash ../shared/gpu/prepare.sh\`, then
  \`npm run bench:deno-bundle\` (writes \`.gpu/bench.js\`), then run
  \`bash .gpu/run.sh .gpu/bench.js\` there with \`.gpu\` carried (the device tool); it prints one
  JSON line per scenario and writes \`$OUT/bench.json\`; record it with
  \`npm run bench -- --from-json bench.json --runtime "Deno 2.x / wgpu" --machine "..."\`.
- The data path in Node (MCAP index open, decode throughput, seeks; no browser or GPU):
  \`npm run bench:data\` (\`-- --size-gb N\` for the size of the generated recording).
`;

export interface BenchRun {
  date: string;
  runtime: string;
  machine: string;
  results: Array<BenchResult & { scenario: string }>;
  /** Extra lines under the table (streaming figures and the like). */
  notes?: string[];
}

const fmt = (v: number | null) => (v === null ? 'n/a' : v.toFixed(v < 10 ? 2 : 1));

export function runToMarkdown(run: BenchRun): string {
  const adapters = [...new Set(run.results.map((r) => r.adapter))].join('; ');
  const rows = run.results.map(
    (r) => `| ${r.scenario} | ${r.width}×${r.height} | ${r.frames} | ${fmt(r.frameMs)} | ${fmt(r.cpuMs)} | ${fmt(r.gpuMs)} |`,
  );
  return [
    `## ${run.date} — ${run.runtime}`,
    '',
    `Machine: ${run.machine}. Adapter: ${adapters}.`,
    '',
    '| scenario | size | frames | frame ms (median) | CPU encode ms (median) | GPU ms (median) |',
    '|---|---|---|---|---|---|',
    ...rows,
    '',
    ...(run.notes?.length ? [...run.notes.map((n) => `- ${n}`), ''] : []),
  ].join('\n');
}

export function appendRun(file: string, run: BenchRun, intro: string): void {
  insertSection(file, runToMarkdown(run), intro);
}

/** Puts a section (markdown starting with '## ') above the newest one, below the introduction. */
export function insertSection(file: string, markdown: string, intro: string): void {
  const current = existsSync(file) ? readFileSync(file, 'utf8') : intro;
  const i = current.indexOf('\n## ');
  const head = i >= 0 ? current.slice(0, i + 1) : `${current.trimEnd()}\n\n`;
  const tail = i >= 0 ? current.slice(i + 1) : '';
  writeFileSync(file, `${head}${markdown.trimEnd()}\n\n${tail}`);
}

/** "CPU model, N cores, M GiB, platform" for the Machine: line. */
export function machineDescription(): string {
  const cpu = os.cpus()[0]?.model ?? 'unknown CPU';
  return `${cpu}, ${os.cpus().length} cores, ${(os.totalmem() / 2 ** 30).toFixed(0)} GiB, ${os.platform()}`;
}
