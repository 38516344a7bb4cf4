import type { Time } from '../../core/messages/time.js';

// Point decay: a layer may draw the clouds of the last N seconds, not only the newest one.
// This is the GPU-free bookkeeping: which clouds are visible at time `now`, and a key per
// cloud that survives re-decoding (the player may hand the same message back as a new
// object after a cache eviction or a seek), so the GPU half can keep what it already
// uploaded in an LRU with a byte budget instead of uploading every visible cloud each frame.

export interface DecayCloud {
  stamp: Time;
  frameId: string;
  data: Uint8Array;
  /** What the cloud costs once uploaded, when that differs from data.byteLength (CPU path). */
  bytes?: number;
}

/**
 * Stable identity of a cloud within one layer (one topic): frame, stamp and size. Two
 * messages with all three equal are treated as one (a re-delivered message).
 */
export function cloudKey(c: DecayCloud): string {
  return `${c.frameId}|${c.stamp}|${c.data.byteLength}`;
}

const bytesOf = (c: DecayCloud) => c.bytes ?? c.data.byteLength;

export interface DecayPlanEntry<T> {
  key: string;
  cloud: T;
  /** now - stamp, seconds (for fading older clouds). */
  ageSeconds: number;
}

export interface DecayPlan<T> {
  /** Visible clouds, oldest first (draw order). */
  keep: DecayPlanEntry<T>[];
  /** Why the others are not drawn. */
  dropped: { future: number; expired: number; duplicate: number; overBudget: number };
  /** Sum of the kept clouds' bytes. */
  bytes: number;
}

export interface DecayOptions {
  /** Window length; 0 draws only the newest cloud at or before `now`. */
  decaySeconds: number;
  /** Most bytes of clouds to keep visible; the newest cloud is kept even when it alone exceeds it. */
  budgetBytes?: number;
}

/**
 * Visible clouds at `now`: the newest one at or before `now` always (however old: a sensor
 * that stopped publishing still shows its last cloud), and every other with
 * now - stamp < decaySeconds, newest first until the byte budget is spent. Clouds stamped
 * after `now` (seen before a seek back) are not drawn.
 */
export function planDecay<T extends DecayCloud>(clouds: readonly T[], now: Time, opts: DecayOptions): DecayPlan<T> {
  const dropped = { future: 0, expired: 0, duplicate: 0, overBudget: 0 };
  const windowNs = BigInt(Math.max(0, Math.round(opts.decaySeconds * 1e9)));
  const budget = opts.budgetBytes ?? Infinity;

  // Newest first; for equal stamps the later list entry counts as newer (arrival order).
  const order = clouds.map((c, i) => ({ c, i })).filter(({ c }) => {
    if (c.stamp > now) { dropped.future++; return false; }
    return true;
  });
  order.sort((a, b) => (a.c.stamp === b.c.stamp ? b.i - a.i : a.c.stamp < b.c.stamp ? 1 : -1));

  const seen = new Set<string>();
  const keep: DecayPlanEntry<T>[] = [];
  let bytes = 0;
  for (const { c } of order) {
    const key = cloudKey(c);
    if (seen.has(key)) { dropped.duplicate++; continue; }
    seen.add(key);
    const newest = keep.length === 0;
    if (!newest && !(now - c.stamp < windowNs)) { dropped.expired++; continue; }
    if (!newest && bytes + bytesOf(c) > budget) { dropped.overBudget++; continue; }
    bytes += bytesOf(c);
    keep.push({ key, cloud: c, ageSeconds: Number(now - c.stamp) / 1e9 });
  }
  keep.reverse();
  return { keep, dropped, bytes };
}

/**
 * GPU buffers by cloud key, least recently used evicted first while over the byte budget.
 * Entries acquired since the last endFrame() are in use and never evicted, so a frame's
 * visible set stays resident even if it alone exceeds the budget (planDecay bounds that).
 */
export class DecayBufferCache<V> {
  private readonly entries = new Map<string, { value: V; bytes: number }>();
  private readonly inUse = new Set<string>();
  private total = 0;
  /** Evictions since construction, for the layer's stats. */
  evictions = 0;

  constructor(readonly budgetBytes: number, private readonly release: (value: V, key: string) => void) {}

  get bytes(): number { return this.total; }
  get size(): number { return this.entries.size; }
  has(key: string): boolean { return this.entries.has(key); }
  keys(): string[] { return [...this.entries.keys()]; }

  /** The value for `key`, made by `create` on a miss; marks it used this frame. */
  acquire(key: string, bytes: number, create: () => V): V {
    let e = this.entries.get(key);
    if (e) {
      this.entries.delete(key); // re-insert: Map order is the recency order
    } else {
      e = { value: create(), bytes };
      this.total += bytes;
    }
    this.entries.set(key, e);
    this.inUse.add(key);
    this.evict();
    return e.value;
  }

  /** Ends a frame: nothing is in use any more; trims to the budget. */
  endFrame(): void {
    this.inUse.clear();
    this.evict();
  }

  /** Releases everything (dispose, device loss). */
  clear(): void {
    for (const [key, e] of this.entries) this.release(e.value, key);
    this.entries.clear();
    this.inUse.clear();
    this.total = 0;
  }

  private evict(): void {
    if (this.total <= this.budgetBytes) return;
    for (const [key, e] of this.entries) {
      if (this.total <= this.budgetBytes) break;
      if (this.inUse.has(key)) continue;
      this.entries.delete(key);
      this.total -= e.bytes;
      this.evictions++;
      this.release(e.value, key);
    }
  }
}
