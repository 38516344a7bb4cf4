// Rolling frame statistics: medians over the last frames, robust to the odd slow frame.

export interface FrameStats {
  frames: number;
  /** Median submit-to-GPU-done time of recent frames, ms. */
  frameMs: number;
  /** Median CPU time to encode and submit a frame, ms. */
  cpuMs: number;
  /** Median GPU time from timestamp queries, ms; null where the adapter has none. */
  gpuMs: number | null;
  /** Frames drawn during the last second (0 when idle: nothing changed, nothing drawn). */
  fps: number;
}

const WINDOW = 60;

export function median(xs: readonly number[]): number {
  if (xs.length === 0) return 0;
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
}

export class FrameStatsTracker {
  #frames = 0;
  #frame: number[] = [];
  #cpu: number[] = [];
  #gpu: number[] = [];
  #starts: number[] = [];
  /** Longer history of GPU times for benchmarks. */
  #gpuHistory: number[] = [];
  lastCpuMs = 0;

  #push(list: number[], v: number): void {
    list.push(v);
    if (list.length > WINDOW) list.shift();
  }

  frameSubmitted(startMs: number, cpuMs: number): void {
    this.#frames++;
    this.#push(this.#cpu, cpuMs);
    this.lastCpuMs = cpuMs;
    // Keep a second of starts, not WINDOW of them: fps must be able to exceed 60.
    this.#starts.push(startMs);
    while (startMs - this.#starts[0] > 1000) this.#starts.shift();
  }

  frameDone(totalMs: number): void {
    this.#push(this.#frame, totalMs);
  }

  gpuTime(ms: number | null): void {
    if (ms === null) return;
    this.#push(this.#gpu, ms);
    this.#gpuHistory.push(ms);
    if (this.#gpuHistory.length > 1000) this.#gpuHistory.shift();
  }

  recentGpu(n: number): number[] {
    return this.#gpuHistory.slice(-n);
  }

  snapshot(now = performance.now()): FrameStats {
    return {
      frames: this.#frames,
      frameMs: median(this.#frame),
      cpuMs: median(this.#cpu),
      gpuMs: this.#gpu.length ? median(this.#gpu) : null,
      fps: this.#starts.filter((t) => now - t <= 1000).length,
    };
  }
}
