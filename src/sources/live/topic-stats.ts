// Per-topic counters for the stats panel: messages received, dropped by the queue, failed to
// decode, wire bytes, and the arrival rate over the last couple of seconds. The rate uses
// fixed time buckets, so its memory does not grow with the message rate.

export interface LiveTopicStats {
  topic: string;
  received: number;
  dropped: number;
  decodeErrors: number;
  bytes: number;
  /** Arrivals per second over the last RATE_WINDOW_MS (less while the topic is younger). */
  rateHz: number;
}

const BUCKET_MS = 250;
const BUCKETS = 8;
export const RATE_WINDOW_MS = BUCKET_MS * BUCKETS;

class TopicCounter {
  received = 0;
  dropped = 0;
  decodeErrors = 0;
  bytes = 0;
  private readonly counts = new Array<number>(BUCKETS).fill(0);
  private bucket = -1;
  private firstMs = NaN;

  private roll(nowMs: number): void {
    const b = Math.floor(nowMs / BUCKET_MS);
    if (this.bucket < 0) this.bucket = b;
    // Clear the buckets skipped since the last arrival (all of them after a long pause).
    for (let i = this.bucket + 1; i <= b && i <= this.bucket + BUCKETS; i++) this.counts[i % BUCKETS] = 0;
    if (b > this.bucket) this.bucket = b;
  }

  arrive(bytes: number, nowMs: number): void {
    if (Number.isNaN(this.firstMs)) this.firstMs = nowMs;
    this.roll(nowMs);
    this.counts[this.bucket % BUCKETS]++;
    this.received++;
    this.bytes += bytes;
  }

  rate(nowMs: number): number {
    if (Number.isNaN(this.firstMs)) return 0;
    this.roll(nowMs);
    const n = this.counts.reduce((a, c) => a + c, 0);
    // The window reaches back to the start of the oldest kept bucket; a young topic has less.
    const windowStart = (this.bucket - BUCKETS + 1) * BUCKET_MS;
    const spanMs = nowMs - Math.max(windowStart, this.firstMs);
    return spanMs > 0 ? (n * 1000) / Math.max(spanMs, BUCKET_MS) : 0;
  }
}

export class TopicStats {
  private readonly byTopic = new Map<string, TopicCounter>();

  constructor(private readonly now: () => number) {}

  private counter(topic: string): TopicCounter {
    let c = this.byTopic.get(topic);
    if (!c) { c = new TopicCounter(); this.byTopic.set(topic, c); }
    return c;
  }

  received(topic: string, bytes: number): void { this.counter(topic).arrive(bytes, this.now()); }
  dropped(topic: string, n: number): void { if (n > 0) this.counter(topic).dropped += n; }
  /** Counts a decode failure; true for the topic's first one (worth a status line). */
  decodeError(topic: string): boolean { return ++this.counter(topic).decodeErrors === 1; }

  /** A topic never seen reads as zeros (and is not added to all()). */
  get(topic: string): LiveTopicStats {
    const c = this.byTopic.get(topic) ?? new TopicCounter();
    return { topic, received: c.received, dropped: c.dropped, decodeErrors: c.decodeErrors, bytes: c.bytes, rateHz: c.rate(this.now()) };
  }

  all(): LiveTopicStats[] { return [...this.byTopic.keys()].sort().map((t) => this.get(t)); }
}
