// Small helpers of the data-path benchmark: medians, timing, units, a seeded PRNG, a GC.

import { performance } from 'node:perf_hooks';
import v8 from 'node:v8';
import vm from 'node:vm';

/** Median of the values (mean of the middle two for an even count); NaN for none. */
export function median(values: readonly number[]): number {
  if (!values.length) return Number.NaN;
  const s = [...values].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
}

/** Milliseconds `fn` took (awaited). */
export async function timeMs(fn: () => Promise<unknown>): Promise<number> {
  const t0 = performance.now();
  await fn();
  return performance.now() - t0;
}

export const MB = 1e6;
export const MIB = 2 ** 20;
export const GIB = 2 ** 30;

/** MB (10^6 bytes) per second. */
export function mbPerS(bytes: number, ms: number): number {
  return bytes / MB / (ms / 1000);
}

/** Two decimals below 10, one below 100, none above: 4.567 → '4.57', 45.67 → '45.7', 1234.5 → '1235'. */
export function fmt(v: number): string {
  if (!Number.isFinite(v)) return 'n/a';
  const a = Math.abs(v);
  return v.toFixed(a >= 100 ? 0 : a >= 10 ? 1 : 2);
}

export function fmtBytes(bytes: number): string {
  return bytes >= GIB ? `${(bytes / GIB).toFixed(2)} GiB` : bytes >= MIB ? `${(bytes / MIB).toFixed(1)} MiB` : `${(bytes / 1024).toFixed(1)} KiB`;
}

/** A seeded PRNG uniform in [0, 1) (mulberry32, shared with the demo tiles): same seed, same sequence. */
export { seededRandom as prng } from '../demo-tiles/textures.js';

let gcFn: (() => void) | undefined | null = null;

/** A full garbage collection before a timed step, so one step's garbage is not billed to the next (no-op if V8 refuses). */
export function collectGarbage(): void {
  if (gcFn === null) {
    try {
      v8.setFlagsFromString('--expose-gc');
      gcFn = vm.runInNewContext('gc') as () => void;
    } catch {
      gcFn = undefined;
    }
  }
  gcFn?.();
}
