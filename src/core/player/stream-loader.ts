// High-rate topics (clouds, scans, images) are never held whole: around the playhead the
// player keeps the buckets it needs in the decoded-batch cache. One source query per bucket
// covers every streamed topic at once, so a chunk of the recording is decompressed once per
// bucket rather than once per topic, and every topic's share is cached (empty ones too, so a
// quiet topic costs no re-read).

import type { Time } from '../messages/index.js';
import type { DecodedBatchCache } from './batch-cache.js';
import type { MessageSource, TimedMessage } from './source.js';

export class StreamLoader {
  private readonly inFlight = new Map<bigint, Promise<void>>();
  /** Generation: bumped by clear() so a load that started before it does not write back. */
  private gen = 0;
  loadedBuckets = 0;

  constructor(
    private readonly source: MessageSource,
    private readonly cache: DecodedBatchCache,
    private readonly topics: readonly string[],
    private readonly onError: (reason: string) => void,
  ) {}

  /** True when every topic's share of every bucket overlapping [s, e] is cached. */
  has(s: Time, e: Time): boolean {
    for (let b = this.cache.bucketOf(s), last = this.cache.bucketOf(e); b <= last; b++) {
      for (const t of this.topics) if (!this.cache.has(t, b)) return false;
    }
    return true;
  }

  /** Loads the buckets overlapping [s, e] that are missing; resolves when all are cached. */
  load(s: Time, e: Time): Promise<void> {
    const waits: Promise<void>[] = [];
    for (let b = this.cache.bucketOf(s), last = this.cache.bucketOf(e); b <= last; b++) {
      if (this.topics.every((t) => this.cache.has(t, b))) continue;
      waits.push(this.loadBucket(b));
    }
    return waits.length ? Promise.all(waits).then(() => undefined) : Promise.resolve();
  }

  /** Messages of a topic in [s, e] from the cache only (what is not loaded is not there). */
  cached(topic: string, s: Time, e: Time): TimedMessage[] {
    const out: TimedMessage[] = [];
    for (let b = this.cache.bucketOf(s), last = this.cache.bucketOf(e); b <= last; b++) {
      const batch = this.cache.get(topic, b);
      if (batch) for (const m of batch.messages) if (m.logTime >= s && m.logTime <= e) out.push(m);
    }
    return out;
  }

  clear(): void { this.gen++; this.inFlight.clear(); }

  private loadBucket(b: bigint): Promise<void> {
    const existing = this.inFlight.get(b);
    if (existing) return existing;
    const gen = this.gen;
    const p = (async () => {
      const start = this.cache.bucketStart(b);
      const byTopic = new Map<string, TimedMessage[]>(this.topics.map((t) => [t, []]));
      try {
        for await (const m of this.source.readMessages({ topics: this.topics, startNs: start, endNs: start + this.cache.bucketNs - 1n })) {
          byTopic.get(m.topic)?.push(m);
        }
      } catch (err) {
        // Keep what was read before the break (a truncated file): the rest of the bucket is
        // unreadable anyway, and caching it stops the same error repeating every frame.
        this.onError(err instanceof Error ? err.message : String(err));
      }
      if (gen !== this.gen) return;
      for (const [t, msgs] of byTopic) this.cache.put(t, b, msgs);
      this.loadedBuckets++;
    })().finally(() => { if (this.inFlight.get(b) === p) this.inFlight.delete(b); });
    this.inFlight.set(b, p);
    return p;
  }
}
