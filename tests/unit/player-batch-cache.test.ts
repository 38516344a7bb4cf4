import { describe, expect, test } from 'vitest';
import { DecodedBatchCache } from '../../src/core/player/batch-cache';
import { estimateBytes } from '../../src/core/player/estimate-bytes';
import type { MessageRangeQuery, MessageSource, TimedMessage } from '../../src/core/player/source';
import type { CanonicalMessage } from '../../src/core/messages';

const MS = 1_000_000n;

function msg(topic: string, tMs: number): TimedMessage {
  const message = { kind: 'joint-states', stamp: BigInt(tMs) * MS, joints: [] } as unknown as CanonicalMessage;
  return { topic, logTime: BigInt(tMs) * MS, message };
}

/** A source over an in-memory list that records every query (a query = a decode). */
function fakeSource(all: TimedMessage[]): MessageSource & { queries: MessageRangeQuery[] } {
  const queries: MessageRangeQuery[] = [];
  return {
    queries,
    timeRange: { startNs: 0n, endNs: 10_000n * MS },
    async *readMessages(q) {
      queries.push(q);
      for (const m of all) if (q.topics.includes(m.topic) && m.logTime >= q.startNs && m.logTime <= q.endNs) yield m;
    },
  };
}

// 100 bytes per message + 64 per batch, so budgets are easy to reason about.
const sizeOf = () => 100;

describe('DecodedBatchCache', () => {
  test('buckets are fixed 250 ms slots from the origin', () => {
    const c = new DecodedBatchCache({ originNs: 1000n * MS });
    expect(c.bucketOf(1000n * MS)).toBe(0n);
    expect(c.bucketOf(1249n * MS)).toBe(0n);
    expect(c.bucketOf(1250n * MS)).toBe(1n);
    expect(c.bucketOf(999n * MS)).toBe(-1n);
    expect(c.bucketStart(3n)).toBe(1750n * MS);
  });

  test('scrubbing back re-uses decoded batches: hits and misses counted', async () => {
    const all = [msg('/a', 10), msg('/a', 100), msg('/a', 260), msg('/a', 600), msg('/b', 20)];
    const src = fakeSource(all);
    const c = new DecodedBatchCache({ sizeOf });
    const first = await c.readRange(src, '/a', 0n, 499n * MS); // buckets 0, 1
    expect(first.map((m) => m.logTime)).toEqual([10n * MS, 100n * MS, 260n * MS]);
    expect(src.queries).toHaveLength(2);
    expect(src.queries[0]).toEqual({ topics: ['/a'], startNs: 0n, endNs: 250n * MS - 1n });
    expect(c.stats).toMatchObject({ hits: 0, misses: 2, entries: 2, bytes: (64 + 200) + (64 + 100) });

    const again = await c.readRange(src, '/a', 50n * MS, 300n * MS);
    expect(again.map((m) => m.logTime)).toEqual([100n * MS, 260n * MS]);
    expect(again[0]).toBe(first[1]); // the same decoded object, not a re-parse
    expect(src.queries).toHaveLength(2);
    expect(c.stats).toMatchObject({ hits: 2, misses: 2 });

    await c.readRange(src, '/a', 500n * MS, 700n * MS); // bucket 2: miss
    expect(src.queries).toHaveLength(3);
    expect(c.stats).toMatchObject({ hits: 2, misses: 3, entries: 3 });
  });

  test('a topic is its own key: same bucket of another topic is a miss', async () => {
    const src = fakeSource([msg('/a', 10), msg('/b', 20)]);
    const c = new DecodedBatchCache({ sizeOf });
    await c.readRange(src, '/a', 0n, 100n * MS);
    const b = await c.readRange(src, '/b', 0n, 100n * MS);
    expect(b.map((m) => m.topic)).toEqual(['/b']);
    expect(c.stats).toMatchObject({ hits: 0, misses: 2, entries: 2 });
  });

  test('tiny budget evicts the least recently used batch and counts evicted bytes', () => {
    const c = new DecodedBatchCache({ sizeOf, budgetBytes: 400 }); // fits two 164-byte batches
    c.put('/a', 0n, [msg('/a', 0)]);
    c.put('/a', 1n, [msg('/a', 300)]);
    expect(c.stats.bytes).toBe(328);
    expect(c.get('/a', 0n)).toBeDefined(); // bucket 0 now most recent; bucket 1 is the LRU
    c.put('/a', 2n, [msg('/a', 600)]);
    expect(c.has('/a', 1n)).toBe(false);
    expect(c.has('/a', 0n)).toBe(true);
    expect(c.has('/a', 2n)).toBe(true);
    expect(c.stats).toMatchObject({ entries: 2, bytes: 328, evictedEntries: 1, evictedBytes: 164 });

    // A 264-byte batch needs both current ones gone (328 + 264 > 400, 164 + 264 > 400).
    c.put('/a', 3n, [msg('/a', 800), msg('/a', 900)]);
    expect(c.stats).toMatchObject({ entries: 1, bytes: 264, evictedEntries: 3, evictedBytes: 164 * 3 });
  });

  test('a batch bigger than the whole budget is returned but not kept', () => {
    const c = new DecodedBatchCache({ sizeOf, budgetBytes: 150 });
    const b = c.put('/a', 0n, [msg('/a', 0), msg('/a', 1)]);
    expect(b.messages).toHaveLength(2);
    expect(c.stats).toMatchObject({ entries: 0, bytes: 0, uncacheable: 1, evictedEntries: 0 });
  });

  test('re-putting a bucket replaces its bytes instead of double counting', () => {
    const c = new DecodedBatchCache({ sizeOf });
    c.put('/a', 0n, [msg('/a', 0)]);
    c.put('/a', 0n, [msg('/a', 0), msg('/a', 1)]);
    expect(c.stats).toMatchObject({ entries: 1, bytes: 264 });
  });
});

describe('estimateBytes', () => {
  test('counts binary payloads exactly and grows with content', () => {
    const small = estimateBytes({ data: new Uint8Array(10) });
    const big = estimateBytes({ data: new Uint8Array(10_010) });
    expect(big - small).toBe(10_000);
    expect(estimateBytes({ points: [1, 2, 3, 4] })).toBeGreaterThan(estimateBytes({ points: [1] }));
  });

  test('a shared buffer view is counted once', () => {
    const v = new Uint8Array(1000);
    expect(estimateBytes({ a: v, b: v })).toBeLessThan(estimateBytes({ a: v, b: new Uint8Array(1000) }));
  });
});
