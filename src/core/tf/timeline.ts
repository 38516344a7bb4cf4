// The time-ordered samples of one dynamic parent→child edge.
//
// Struct-of-arrays: stamps in a plain bigint[] (reading a bigint from a JS
// array allocates nothing, unlike BigInt64Array), and the 7 f64 values of each
// sample (tx ty tz qx qy qz qw) packed in one Float64Array at the same index.
// Eviction advances a head index instead of shifting, and compacts only once
// the dead prefix is at least half the storage, so live streams pay O(1)
// amortised per sample.

import { interpolateTransforms, type Transform } from './transform.js';

const STRIDE = 7;

/** Outcome of reading a timeline at a time. */
export type TimelineRead = 'ok' | 'empty' | 'before-first' | 'stale';

export type TimelineInsert = 'appended' | 'inserted' | 'replaced';

// Scratch copies of the two samples around t, for interpolateTransforms
// (a subarray view per read would allocate).
interface SlotView { translation: Float64Array; rotation: Float64Array }

export class TfTimeline {
  private stamps: bigint[] = [];
  private head = 0;
  private values = new Float64Array(STRIDE * 8);
  // Index of the last read: playback moves forward a little per frame, so the
  // next read usually lands on the same or the next sample (skips the search).
  private hint = 0;
  private readonly a: SlotView = { translation: new Float64Array(3), rotation: new Float64Array(4) };
  private readonly b: SlotView = { translation: new Float64Array(3), rotation: new Float64Array(4) };

  get size(): number {
    return this.stamps.length - this.head;
  }

  get firstStamp(): bigint | undefined {
    return this.size > 0 ? this.stamps[this.head] : undefined;
  }

  get latestStamp(): bigint | undefined {
    return this.size > 0 ? this.stamps[this.stamps.length - 1] : undefined;
  }

  /** Stamp of the i-th live sample (0 = oldest kept). */
  stampAt(i: number): bigint {
    return this.stamps[this.head + i];
  }

  /** Approximate heap bytes held (stamps ~16 B each as boxed bigints + values). */
  get approxBytes(): number {
    return this.stamps.length * 16 + this.values.byteLength;
  }

  /**
   * Insert keeping time order. A sample with an existing stamp replaces it
   * (a re-sent message must not create a zero-length interpolation interval).
   * Expects a unit quaternion (the buffer normalises before calling).
   */
  insert(stamp: bigint, t: ArrayLike<number>, q: ArrayLike<number>): TimelineInsert {
    const stamps = this.stamps;
    const n = stamps.length;
    let pos: number;
    let result: TimelineInsert;
    if (n === this.head || stamps[n - 1] < stamp) {
      pos = n; result = 'appended'; // the common case: samples arrive in order
    } else {
      pos = this.upperBound(stamp);
      if (pos > this.head && stamps[pos - 1] === stamp) {
        this.write(pos - 1, t, q);
        return 'replaced';
      }
      result = 'inserted';
    }
    this.reserve(n + 1);
    if (pos < n) this.values.copyWithin((pos + 1) * STRIDE, pos * STRIDE, n * STRIDE);
    if (pos === n) stamps.push(stamp); else stamps.splice(pos, 0, stamp);
    this.write(pos, t, q);
    return result;
  }

  /**
   * Drop samples no longer needed to answer lookups at or after `cutoff`: all
   * those older than the newest sample at or before `cutoff`. That one is kept
   * because a zero-order hold at `cutoff` still reads it, and the latest sample
   * is always kept, so a frame that stopped publishing stays resolvable.
   */
  evictBefore(cutoff: bigint): number {
    const keep = this.indexAtOrBefore(cutoff);
    if (keep <= this.head) return 0;
    const removed = keep - this.head;
    this.head = keep;
    if (this.head >= 32 && this.head * 2 >= this.stamps.length) this.compact();
    return removed;
  }

  clear(): void {
    this.stamps.length = 0;
    this.head = 0;
    this.hint = 0;
  }

  /**
   * Value at time t into `out`. Zero-order hold: the newest sample at or
   * before t. With `interpolate`, lerp/slerp towards the next sample when t
   * falls strictly between two. Past the newest sample both modes hold it (no
   * linear extrapolation), for at most `maxHoldNs` when that is not null.
   * Before the oldest sample there is no answer ('before-first').
   */
  read(out: Transform, t: bigint, interpolate: boolean, maxHoldNs: bigint | null): TimelineRead {
    const n = this.stamps.length;
    if (n === this.head) return 'empty';
    const i = this.indexAtOrBefore(t);
    if (i < this.head) return 'before-first';
    const stamps = this.stamps;
    if (i === n - 1) {
      if (maxHoldNs !== null && t - stamps[i] > maxHoldNs) return 'stale';
      this.load(out, i);
      return 'ok';
    }
    const s0 = stamps[i];
    if (!interpolate || s0 === t) {
      this.load(out, i);
      return 'ok';
    }
    const f = Number(t - s0) / Number(stamps[i + 1] - s0);
    this.load(this.a, i);
    this.load(this.b, i + 1);
    interpolateTransforms(out, this.a, this.b, f);
    return 'ok';
  }

  /** The newest sample into `out`; false when empty. */
  readLatest(out: Transform): boolean {
    if (this.stamps.length === this.head) return false;
    this.load(out, this.stamps.length - 1);
    return true;
  }

  // Absolute index of the newest sample with stamp <= t, or head - 1 if none.
  private indexAtOrBefore(t: bigint): number {
    const stamps = this.stamps;
    const n = stamps.length;
    const h = this.hint;
    if (h >= this.head && h < n && stamps[h] <= t) {
      if (h + 1 === n || stamps[h + 1] > t) return h;
      // Here stamps[h + 1] <= t: try one step forward before searching.
      if (h + 2 === n || stamps[h + 2] > t) return (this.hint = h + 1);
    }
    const i = this.upperBound(t) - 1;
    if (i >= this.head) this.hint = i;
    return i;
  }

  // First absolute index in [head, n) whose stamp is > t.
  private upperBound(t: bigint): number {
    const stamps = this.stamps;
    let lo = this.head, hi = stamps.length;
    while (lo < hi) {
      const mid = (lo + hi) >>> 1;
      if (stamps[mid] <= t) lo = mid + 1; else hi = mid;
    }
    return lo;
  }

  private reserve(count: number): void {
    if (count * STRIDE <= this.values.length) return;
    const grown = new Float64Array(Math.max(count * STRIDE, this.values.length * 2));
    grown.set(this.values.subarray(0, this.stamps.length * STRIDE));
    this.values = grown;
  }

  private compact(): void {
    const h = this.head;
    this.values.copyWithin(0, h * STRIDE, this.stamps.length * STRIDE);
    this.stamps.splice(0, h);
    this.hint = Math.max(0, this.hint - h);
    this.head = 0;
  }

  private write(i: number, t: ArrayLike<number>, q: ArrayLike<number>): void {
    const v = this.values, o = i * STRIDE;
    v[o] = t[0]; v[o + 1] = t[1]; v[o + 2] = t[2];
    v[o + 3] = q[0]; v[o + 4] = q[1]; v[o + 5] = q[2]; v[o + 6] = q[3];
  }

  private load(view: SlotView | Transform, i: number): void {
    const v = this.values, o = i * STRIDE;
    view.translation[0] = v[o]; view.translation[1] = v[o + 1]; view.translation[2] = v[o + 2];
    view.rotation[0] = v[o + 3]; view.rotation[1] = v[o + 4]; view.rotation[2] = v[o + 5]; view.rotation[3] = v[o + 6];
  }
}
