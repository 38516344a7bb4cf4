// Decoded messages in fixed time buckets per topic, under a byte budget with LRU eviction.
// Scrubbing back and forth asks for the same buckets again; a hit hands back the already
// decoded objects instead of re-reading and re-parsing (embedded meshes, clouds). Buckets
// are aligned to a fixed origin so the same time always maps to the same key.

import type { Time } from '../messages/index.js';
import { estimateBytes } from './estimate-bytes.js';
import type { MessageSource, TimedMessage } from './source.js';

export const DEFAULT_BUCKET_NS = 250_000_000n;
export const DEFAULT_CACHE_BUDGET_BYTES = 256 * 1024 * 1024;

export interface DecodedBatch {
  topic: string;
  bucket: bigint;
  /** Messages with bucketStart <= logTime < bucketStart + bucketNs, in time order. */
  messages: readonly TimedMessage[];
  bytes: number;
}

export interface BatchCacheStats {
  hits: number;
  misses: number;
  entries: number;
  bytes: number;
  evictedEntries: number;
  evictedBytes: number;
  /** Batches larger than the whole budget: returned to the caller but never kept. */
  uncacheable: number;
}

export interface DecodedBatchCacheOptions {
  bucketNs?: Time;
  budgetBytes?: number;
  /** Bucket 0 starts here (e.g. the recording's start). */
  originNs?: Time;
  /** Override the size estimate (tests, or a source that knows its decoded sizes). */
  sizeOf?: (m: TimedMessage) => number;
}

function floorDiv(a: bigint, b: bigint): bigint {
  const q = a / b;
  return (a % b !== 0n && (a < 0n) !== (b < 0n)) ? q - 1n : q;
}

export class DecodedBatchCache {
  readonly bucketNs: Time;
  readonly budgetBytes: number;
  readonly originNs: Time;
  private readonly sizeOf: (m: TimedMessage) => number;
  // Map iteration order is insertion order: re-inserting on use makes the first key the LRU.
  private readonly entries = new Map<string, DecodedBatch>();
  private totalBytes = 0;
  private readonly counters = { hits: 0, misses: 0, evictedEntries: 0, evictedBytes: 0, uncacheable: 0 };

  constructor(opts: DecodedBatchCacheOptions = {}) {
    this.bucketNs = opts.bucketNs ?? DEFAULT_BUCKET_NS;
    if (this.bucketNs <= 0n) throw new RangeError('bucketNs must be > 0');
    this.budgetBytes = opts.budgetBytes ?? DEFAULT_CACHE_BUDGET_BYTES;
    this.originNs = opts.originNs ?? 0n;
    this.sizeOf = opts.sizeOf ?? ((m) => 64 + m.topic.length * 2 + estimateBytes(m.message));
  }

  bucketOf(tNs: Time): bigint { return floorDiv(tNs - this.originNs, this.bucketNs); }
  bucketStart(bucket: bigint): Time { return this.originNs + bucket * this.bucketNs; }

  get stats(): BatchCacheStats {
    return { ...this.counters, entries: this.entries.size, bytes: this.totalBytes };
  }

  /** A cached batch (counted as hit or miss) and marks it most recently used. */
  get(topic: string, bucket: bigint): DecodedBatch | undefined {
    const key = keyOf(topic, bucket);
    const e = this.entries.get(key);
    if (!e) { this.counters.misses++; return undefined; }
    this.counters.hits++;
    this.entries.delete(key);
    this.entries.set(key, e);
    return e;
  }

  has(topic: string, bucket: bigint): boolean { return this.entries.has(keyOf(topic, bucket)); }

  /** Stores a decoded batch, evicting least recently used batches until it fits. */
  put(topic: string, bucket: bigint, messages: readonly TimedMessage[]): DecodedBatch {
    let bytes = 64;
    for (const m of messages) bytes += this.sizeOf(m);
    const batch: DecodedBatch = { topic, bucket, messages, bytes };
    const key = keyOf(topic, bucket);
    const old = this.entries.get(key);
    if (old) { this.entries.delete(key); this.totalBytes -= old.bytes; }
    if (bytes > this.budgetBytes) { this.counters.uncacheable++; return batch; }
    while (this.totalBytes + bytes > this.budgetBytes) {
      const [lruKey, lru] = this.entries.entries().next().value as [string, DecodedBatch];
      this.entries.delete(lruKey);
      this.totalBytes -= lru.bytes;
      this.counters.evictedEntries++;
      this.counters.evictedBytes += lru.bytes;
    }
    this.entries.set(key, batch);
    this.totalBytes += bytes;
    return batch;
  }

  clear(): void { this.entries.clear(); this.totalBytes = 0; }

  /**
   * Messages of `topic` with startNs <= logTime <= endNs, reading only the buckets that are not
   * cached (each missing bucket is one source query, so it is decoded once).
   */
  async readRange(source: MessageSource, topic: string, startNs: Time, endNs: Time): Promise<TimedMessage[]> {
    const out: TimedMessage[] = [];
    if (endNs < startNs) return out;
    for (let b = this.bucketOf(startNs), last = this.bucketOf(endNs); b <= last; b++) {
      let batch = this.get(topic, b);
      if (!batch) {
        const s = this.bucketStart(b);
        const msgs: TimedMessage[] = [];
        for await (const m of source.readMessages({ topics: [topic], startNs: s, endNs: s + this.bucketNs - 1n })) {
          if (m.topic === topic) msgs.push(m);
        }
        batch = this.put(topic, b, msgs);
      }
      for (const m of batch.messages) if (m.logTime >= startNs && m.logTime <= endNs) out.push(m);
    }
    return out;
  }
}

function keyOf(topic: string, bucket: bigint): string { return `${bucket}\u0000${topic}`; }
