import { readFileSync } from 'node:fs';
import { describe, expect, test } from 'vitest';
import { openMcap, McapFormatError, type McapMessage, type McapRecording } from '../../src/sources/mcap/index';
import { streamRecords } from '../../src/sources/mcap/stream-records';
import { memorySource } from '../../src/sources/mcap/byte-source';
import { defaultDecompressHandlers } from '../../src/sources/mcap/decompress';
import { MessageDecoder } from '../../src/sources/decode/index';
import type { FrameTransforms } from '../../src/core/messages/index';
import { readUntilError } from '../support/mcap';

// The real recordings in shared/data/mcap: a ROS 1 bag converted to MCAP (413 zstd chunks with
// full index) and a writer-crash file whose only chunk was never closed.

const DATA = '/work/shared/data/mcap';
const compressed = new Uint8Array(readFileSync(`${DATA}/compressed.mcap`));
const notClosed = new Uint8Array(readFileSync(`${DATA}/chunk_not_closed.mcap`));

async function collect(rec: McapRecording, opts?: Parameters<McapRecording['readMessages']>[0]): Promise<McapMessage[]> {
  const out: McapMessage[] = [];
  for await (const m of rec.readMessages(opts)) out.push(m);
  return out;
}


/**
 * An independent little reader of ROS 1 tf2_msgs/TFMessage bytes (uint32 count; per transform:
 * header{uint32 seq, uint32 sec, uint32 nsec, string frame_id}, string child_frame_id,
 * 7 float64), to check the library-based decode against.
 */
function parseTfMessage(bytes: Uint8Array) {
  const v = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  let o = 0;
  const u32 = () => { const x = v.getUint32(o, true); o += 4; return x; };
  const f64 = () => { const x = v.getFloat64(o, true); o += 8; return x; };
  const s = () => { const n = u32(); const t = new TextDecoder().decode(bytes.subarray(o, o + n)); o += n; return t; };
  const n = u32();
  const out = [];
  for (let i = 0; i < n; i++) {
    u32();
    const sec = u32(), nsec = u32();
    const parent = s(), child = s();
    out.push({ stamp: BigInt(sec) * 1_000_000_000n + BigInt(nsec), parent, child, t: [f64(), f64(), f64()], q: [f64(), f64(), f64(), f64()] });
  }
  expect(o).toBe(bytes.byteLength);
  return out;
}

describe('compressed.mcap (real ROS 1 recording)', () => {
  test('opens through its index with channels, schemas, counts and time range', async () => {
    const rec = await openMcap(compressed);
    expect(rec.mode).toBe('indexed');
    expect(rec.problems).toEqual([]);
    expect(rec.header.profile).toBe('ros1');
    expect(rec.channels.map((c) => [c.id, c.topic, c.messageEncoding, c.schemaName, c.schemaEncoding, c.messageCount])).toEqual([
      [0, '/diagnostics', 'ros1', 'diagnostic_msgs/DiagnosticArray', 'ros1msg', 52],
      [2, '/tf', 'ros1', 'tf2_msgs/TFMessage', 'ros1msg', 774],
    ]);
    expect(rec.channels.map((c) => c.schema?.id)).toEqual([1, 3]);
    expect(rec.messageCount).toBe(826);
    expect(rec.topics.map((t) => [t.topic, t.messageCount])).toEqual([['/diagnostics', 52], ['/tf', 774]]);
    expect(rec.timeRange).toEqual({ startNs: 1490149580103843113n, endNs: 1490149587884601617n });
    // 7.78 s, as the data README says.
    expect(Number(rec.timeRange!.endNs - rec.timeRange!.startNs) / 1e9).toBeCloseTo(7.78, 2);
  });

  test('every message of every channel decodes; /tf becomes base_link→radar transforms matching the bytes', async () => {
    const rec = await openMcap(compressed);
    const decoder = new MessageDecoder();
    const messages = await collect(rec);
    expect(messages).toHaveLength(826);
    const perTopic = new Map<string, number>();
    let last = -1n, transforms = 0;
    for (const m of messages) {
      perTopic.set(m.topic, (perTopic.get(m.topic) ?? 0) + 1);
      expect(m.logTime >= last).toBe(true); // indexed reads come in log-time order
      last = m.logTime;
      const raw = decoder.decodeRaw(m.channel, m.data);
      expect(raw.status).toBe('ok');
      const res = decoder.decode(m.channel, m.data);
      if (m.topic === '/tf') {
        expect(res.status).toBe('ok');
        const tf = (res as { message: FrameTransforms }).message;
        expect(tf.kind).toBe('frame-transforms');
        expect(tf.isStatic).toBe(false);
        const reference = parseTfMessage(m.data);
        expect(tf.transforms).toHaveLength(reference.length);
        tf.transforms.forEach((t, i) => {
          const r = reference[i];
          expect([t.parentFrameId, t.childFrameId]).toEqual(['base_link', 'radar']);
          expect(t.stamp).toBe(r.stamp);
          expect([t.translation.x, t.translation.y, t.translation.z]).toEqual(r.t);
          expect([t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w]).toEqual(r.q);
          transforms++;
        });
      } else {
        // Decodes (above) but has no canonical form: skipped with a reason, never thrown.
        expect(res).toEqual({ status: 'skipped', reason: 'no canonical form for diagnostic_msgs/DiagnosticArray' });
        const status = (raw as { value: { status: { hardware_id: string }[] } }).value.status;
        expect(status.length).toBeGreaterThan(0);
        expect(status.every((s) => typeof s.hardware_id === 'string')).toBe(true);
      }
    }
    expect(Object.fromEntries(perTopic)).toEqual({ '/diagnostics': 52, '/tf': 774 });
    expect(transforms).toBeGreaterThanOrEqual(774);
    expect(decoder.skipped()).toEqual([{ topic: '/diagnostics', schemaName: 'diagnostic_msgs/DiagnosticArray', reason: 'no canonical form for diagnostic_msgs/DiagnosticArray' }]);
  });

  test('indexed and streamed readers agree message for message', async () => {
    const indexed = await openMcap(compressed, { mode: 'indexed' });
    const streamed = await openMcap(compressed, { mode: 'streamed' });
    expect(streamed.mode).toBe('streamed');
    expect(streamed.channels.map((c) => [c.id, c.topic, c.schemaName, c.messageCount]))
      .toEqual(indexed.channels.map((c) => [c.id, c.topic, c.schemaName, c.messageCount]));
    expect(streamed.timeRange).toEqual(indexed.timeRange);
    const key = (m: McapMessage) => `${m.logTime}|${m.topic}|${m.sequence}|${m.publishTime}|${Buffer.from(m.data).toString('base64')}`;
    const a = (await collect(indexed)).map(key);
    const b = (await collect(streamed)).map(key);
    expect(b).toHaveLength(826);
    // The streamed reader yields file order; compare as sorted lists so the test does not
    // depend on the writer having kept chunks in time order.
    expect([...b].sort()).toEqual([...a].sort());
  });

  test('topic and time filters give the same subset in both modes', async () => {
    for (const mode of ['indexed', 'streamed'] as const) {
      const rec = await openMcap(compressed, { mode });
      expect(await collect(rec, { topics: ['/diagnostics'] })).toHaveLength(52);
      const all = await collect(rec);
      const startNs = all[100].logTime, endNs = all[400].logTime;
      const expected = all.filter((m) => m.topic === '/tf' && m.logTime >= startNs && m.logTime <= endNs).length;
      const got = await collect(rec, { topics: ['/tf'], startNs, endNs });
      expect(got.length).toBe(expected);
      expect(got.every((m) => m.topic === '/tf' && m.logTime >= startNs && m.logTime <= endNs)).toBe(true);
    }
  });

  test('a truncated copy yields the messages before the break, then an error naming its offset', async () => {
    const cut = 300_000;
    const rec = await openMcap(compressed.subarray(0, cut));
    expect(rec.mode).toBe('streamed');
    expect(rec.problems[0]).toMatchObject({ severity: 'warning' });
    expect(rec.problems[0].message).toMatch(/index cannot be used/);
    const { messages, error } = await readUntilError(rec);
    expect(error).toBeInstanceOf(McapFormatError);
    const e = error as McapFormatError;
    expect(e.message).toMatch(/unexpected end of file/);
    expect(e.message).toContain(`byte offset ${e.offset}`);
    expect(rec.problems[1]).toEqual({ severity: 'error', message: e.message, offset: e.offset });
    // The break is inside the record that starts at the offset.
    const v = new DataView(compressed.buffer, compressed.byteOffset);
    expect(e.offset).toBeLessThan(cut);
    expect(e.offset + 9 + Number(v.getBigUint64(e.offset + 1, true))).toBeGreaterThan(cut);
    // Exactly the messages of the records that start before it, per the full file.
    const placed = [];
    for await (const p of streamRecords(memorySource(compressed), compressed.byteLength, { cap: 1 << 29, decompressHandlers: defaultDecompressHandlers(), validateCrcs: true })) {
      if (p.record.type === 'Message') placed.push(p);
    }
    const before = placed.filter((p) => p.offset < e.offset);
    expect(messages.length).toBe(before.length);
    expect(messages.length).toBeGreaterThan(300);
    expect(messages.map((m) => m.logTime)).toEqual(before.map((p) => (p.record as { logTime: bigint }).logTime));
  });
});

describe('chunk_not_closed.mcap (a writer that died mid-chunk)', () => {
  test('the Header reads, then a clean unexpected-end error at the chunk, quickly and without a huge allocation', async () => {
    const before = process.memoryUsage().arrayBuffers;
    const t0 = performance.now();
    const rec = await openMcap(notClosed);
    expect(rec.mode).toBe('streamed');
    expect(rec.header).toEqual({ profile: '', library: 'mcap-rs-0.23.3' });
    expect(rec.channels).toEqual([]);
    // magic (8) + Header record (9 + 4 + 0 + 4 + 14) = 39: where the Chunk starts.
    const problem = rec.problems.find((p) => p.severity === 'error');
    expect(problem?.offset).toBe(39);
    const { messages, error } = await readUntilError(rec);
    expect(messages).toEqual([]);
    expect(error).toBeInstanceOf(McapFormatError);
    expect((error as McapFormatError).offset).toBe(39);
    expect((error as Error).message).toMatch(/unexpected end of file: the Chunk record declares 18446744073709551615 content bytes but only 44 remain/);
    expect(performance.now() - t0).toBeLessThan(2000);
    expect(process.memoryUsage().arrayBuffers - before).toBeLessThan(64 * 1024 * 1024);
  });

  test('forcing indexed mode reports why the index is unusable instead of hanging', async () => {
    await expect(openMcap(notClosed, { mode: 'indexed' })).rejects.toThrow(/magic/);
  });
});
