import { readFileSync } from 'node:fs';
import { describe, expect, test } from 'vitest';
import { DecodedBatchCache } from '../../src/core/player/batch-cache';
import { openMcap } from '../../src/sources/mcap/index';
import { recordingMessageSource } from '../../src/sources/mcap/message-source';

// The real ROS 1 recording through the decode seam into the player's view of data.
const bytes = new Uint8Array(readFileSync('/work/shared/data/mcap/compressed.mcap'));

describe('recordingMessageSource', () => {
  test('/tf arrives as 774 canonical frame transforms in time order; /diagnostics is skipped with a reason', async () => {
    const rec = await openMcap(bytes);
    const src = recordingMessageSource(rec);
    const { startNs, endNs } = src.timeRange!;
    let n = 0;
    let last = -1n;
    const kinds = new Set<string>();
    for await (const m of src.readMessages({ topics: ['/tf', '/diagnostics'], startNs, endNs })) {
      expect(m.logTime >= last).toBe(true);
      last = m.logTime;
      kinds.add(m.message.kind);
      expect(m.topic).toBe('/tf');
      n++;
    }
    expect(n).toBe(774);
    expect([...kinds]).toEqual(['frame-transforms']);
    expect(src.decoder.skipped().map((s) => s.topic)).toEqual(['/diagnostics']);
  });

  test('the decoded-batch cache serves a second scrub over the same span from memory', async () => {
    const src = recordingMessageSource(await openMcap(bytes));
    const { startNs, endNs } = src.timeRange!;
    const cache = new DecodedBatchCache({ originNs: startNs, budgetBytes: 64 * 2 ** 20 });
    const first = await cache.readRange(src, '/tf', startNs, endNs);
    const missesAfterFirst = cache.stats.misses;
    const second = await cache.readRange(src, '/tf', startNs, endNs);
    expect(first.length).toBe(774);
    expect(second.length).toBe(774);
    expect(cache.stats.misses).toBe(missesAfterFirst);
    expect(cache.stats.hits).toBeGreaterThan(0);
  });
});
