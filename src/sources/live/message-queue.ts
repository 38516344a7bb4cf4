// Messages waiting for the next frame, bounded per topic by count and bytes. A topic that
// outruns the consumer loses its oldest messages first (the newest state is what a live view
// wants), and every loss is counted. Entries hold wire bytes: decoding waits for drain(), so
// what is dropped under overload costs no decode work.

import type { Time } from '../../core/messages/index.js';
import type { ChannelDescription } from '../decode/types.js';

export interface QueuedMessage {
  topic: string;
  channel: ChannelDescription;
  logTime: Time;
  data: Uint8Array;
}

export interface QueueLimits {
  /** Per topic (default 500). */
  maxMessagesPerTopic?: number;
  /** Per topic, wire bytes (default 64 MiB). The newest message is kept even when larger. */
  maxBytesPerTopic?: number;
}

interface Entry { seq: number; m: QueuedMessage }

class TopicQueue {
  items: Entry[] = [];
  head = 0;
  bytes = 0;
  get length(): number { return this.items.length - this.head; }
  shift(): Entry {
    const e = this.items[this.head++];
    this.bytes -= e.m.data.byteLength;
    // Compact now and then instead of shifting the array on every drop.
    if (this.head > 1024 && this.head * 2 > this.items.length) { this.items = this.items.slice(this.head); this.head = 0; }
    return e;
  }
  take(): Entry[] {
    const out = this.head === 0 ? this.items : this.items.slice(this.head);
    this.items = []; this.head = 0; this.bytes = 0;
    return out;
  }
}

export class MessageQueue {
  private readonly topics = new Map<string, TopicQueue>();
  private readonly maxCount: number;
  private readonly maxBytes: number;
  private seq = 0;

  constructor(limits: QueueLimits = {}) {
    this.maxCount = Math.max(1, limits.maxMessagesPerTopic ?? 500);
    this.maxBytes = Math.max(0, limits.maxBytesPerTopic ?? 64 * 2 ** 20);
  }

  /** Appends; returns how many older messages of the topic were dropped to make room. */
  push(m: QueuedMessage): number {
    let q = this.topics.get(m.topic);
    if (!q) { q = new TopicQueue(); this.topics.set(m.topic, q); }
    q.items.push({ seq: this.seq++, m });
    q.bytes += m.data.byteLength;
    let dropped = 0;
    while (q.length > 1 && (q.length > this.maxCount || q.bytes > this.maxBytes)) { q.shift(); dropped++; }
    return dropped;
  }

  /** Everything queued, in arrival order across topics; the queue is left empty. */
  drain(): QueuedMessage[] {
    const all: Entry[] = [];
    for (const q of this.topics.values()) for (const e of q.take()) all.push(e);
    all.sort((a, b) => a.seq - b.seq);
    return all.map((e) => e.m);
  }

  /** Drops everything (a time reset); returns how many messages were discarded. */
  clear(): number {
    let n = 0;
    for (const q of this.topics.values()) n += q.take().length;
    return n;
  }

  length(topic?: string): number {
    if (topic !== undefined) return this.topics.get(topic)?.length ?? 0;
    let n = 0;
    for (const q of this.topics.values()) n += q.length;
    return n;
  }

  bytes(topic?: string): number {
    if (topic !== undefined) return this.topics.get(topic)?.bytes ?? 0;
    let n = 0;
    for (const q of this.topics.values()) n += q.bytes;
    return n;
  }
}
