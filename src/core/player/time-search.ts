// Binary search over time-sorted arrays, shared by state lookups and render keys.

import type { Time } from '../messages/index.js';

/** Index of the last element with time(e) <= t, or -1 when every element is later. */
export function lastIndexAtOrBefore<T>(sorted: readonly T[], t: Time, time: (e: T) => Time): number {
  let lo = 0, hi = sorted.length; // first index with time > t lies in [lo, hi]
  while (lo < hi) {
    const mid = (lo + hi) >>> 1;
    if (time(sorted[mid]) <= t) lo = mid + 1; else hi = mid;
  }
  return lo - 1;
}

/** Number of sorted times <= t. */
export function countAtOrBefore(sorted: readonly Time[], t: Time): number {
  return lastIndexAtOrBefore(sorted, t, (x) => x) + 1;
}
