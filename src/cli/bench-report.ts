import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import type { BenchResult } from '../scenes/bench-runner';

// Writes benchmark results into BENCHMARKS.md: one dated section per run, newest first,
// below the file's fixed introduction (everything above the first '## ' heading).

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
  const current = existsSync(file) ? readFileSync(file, 'utf8') : intro;
  const i = current.indexOf('\n## ');
  const head = i >= 0 ? current.slice(0, i + 1) : `${current.trimEnd()}\n\n`;
  const tail = i >= 0 ? current.slice(i + 1) : '';
  writeFileSync(file, `${head}${runToMarkdown(run)}\n${tail}`);
}
