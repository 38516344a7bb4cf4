import type { Renderer } from '../engine/renderer';
import { median } from '../engine/frame/frame-stats';

// One benchmark scenario: draw `frames` frames back to back (after a warm-up), each awaited to
// GPU completion, and report medians. Runs unchanged in Chromium and in Deno.

export interface BenchResult {
  frames: number;
  /** Median wall time from the start of a frame to the GPU finishing it, ms. */
  frameMs: number;
  /** Median CPU time to prepare, encode and submit a frame, ms. */
  cpuMs: number;
  /** Median GPU time from timestamp queries, ms; null where the adapter has none. */
  gpuMs: number | null;
  adapter: string;
  width: number;
  height: number;
}

export async function runBenchmark(r: Renderer, opts: { frames: number; warmup: number }): Promise<BenchResult> {
  for (let i = 0; i < opts.warmup; i++) await r.renderNow();
  const wall: number[] = [];
  const cpu: number[] = [];
  const gpu: number[] = [];
  for (let i = 0; i < opts.frames; i++) {
    const t0 = performance.now();
    await r.renderNow();
    wall.push(performance.now() - t0);
    cpu.push(r.lastFrame.cpuMs);
  }
  // GPU timestamps are read asynchronously; give the last reads a moment to land.
  await new Promise((res) => setTimeout(res, 50));
  for (const ms of r.recentGpuMs(opts.frames)) gpu.push(ms);
  const { width, height } = r.size;
  return {
    frames: opts.frames,
    frameMs: median(wall),
    cpuMs: median(cpu),
    gpuMs: gpu.length ? median(gpu) : null,
    adapter: r.adapterLabel,
    width,
    height,
  };
}
