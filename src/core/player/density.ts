// Message density over a time range, as bin counts for the timeline's strip.

import type { Time } from '../messages/index.js';

/** Counts of times in `bins` equal slices of [startNs, endNs]; the end time falls in the last bin. */
export function densityBins(times: readonly Time[], startNs: Time, endNs: Time, bins: number): Uint32Array {
  const out = new Uint32Array(Math.max(1, bins));
  const span = endNs - startNs;
  for (const t of times) {
    if (t < startNs || t > endNs) continue;
    const i = span > 0n ? Number(((t - startNs) * BigInt(out.length)) / span) : 0;
    out[Math.min(out.length - 1, i)]++;
  }
  return out;
}
