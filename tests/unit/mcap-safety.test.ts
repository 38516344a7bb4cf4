import { describe, expect, test, vi } from 'vitest';
import { openMcap, McapFormatError, type McapMessage, type McapRecording } from '../../src/sources/mcap/index';
import { McapBuilder } from '../../src/sources/mcap/write';
import { readUntilError } from '../support/mcap';

// Hostile and broken files, crafted byte by byte or patched from a written file: absurd
// lengths are refused with their offset before anything is allocated, and files without a
// usable index still read.

const MAGIC = [0x89, 0x4d, 0x43, 0x41, 0x50, 0x30, 0x0d, 0x0a];
const enc = new TextEncoder();

function cat(...parts: (Uint8Array | number[])[]): Uint8Array {
  const out = new Uint8Array(parts.reduce((n, p) => n + p.length, 0));
  let at = 0;
  for (const p of parts) { out.set(p, at); at += p.length; }
  return out;
}
const u32 = (n: number) => { const b = new Uint8Array(4); new DataView(b.buffer).setUint32(0, n, true); return b; };
const u64 = (n: bigint) => { const b = new Uint8Array(8); new DataView(b.buffer).setBigUint64(0, n, true); return b; };
const str = (s: string) => cat(u32(enc.encode(s).length), enc.encode(s));
const record = (opcode: number, content: Uint8Array, declared?: bigint) => cat([opcode], u64(declared ?? BigInt(content.length)), content);
const HEADER = record(0x01, cat(str('test'), str('crafted')));

function chunk(uncompressedSize: bigint, compression: string, records: Uint8Array): Uint8Array {
  return record(0x06, cat(u64(0n), u64(0n), u64(uncompressedSize), u32(0), str(compression), u64(BigInt(records.length)), records));
}

/** Top-level records of a file: offset, opcode and content length. */
function walk(bytes: Uint8Array): { offset: number; opcode: number; length: number }[] {
  const v = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const out = [];
  for (let o = 8; o + 9 <= bytes.length - 8;) {
    const length = Number(v.getBigUint64(o + 1, true));
    out.push({ offset: o, opcode: bytes[o], length });
    o += 9 + length;
  }
  return out;
}


async function smallFile(options: Parameters<typeof McapBuilder.create>[0] = {}, count = 20, payload = 64): Promise<Uint8Array> {
  const b = await McapBuilder.create(options);
  const a = await b.addChannel({ topic: '/a', encoding: 'json', schemaName: 'foxglove.Log' });
  const c = await b.addChannel({ topic: '/b', encoding: 'json', schemaName: 'foxglove.Log' });
  for (let i = 0; i < count; i++) {
    await b.write(i % 3 === 0 ? c : a, BigInt(1000 + i), { timestamp: { sec: i, nsec: 0 }, level: 2, message: 'x'.repeat(payload), name: 'n', file: 'f', line: i });
  }
  return b.finish();
}

/** Runs `f` and checks it neither took long nor grew ArrayBuffer memory by more than 64 MiB. */
async function withoutHugeAllocation<T>(f: () => Promise<T>): Promise<T> {
  const before = process.memoryUsage().arrayBuffers;
  const t0 = performance.now();
  const r = await f();
  expect(performance.now() - t0).toBeLessThan(2000);
  expect(process.memoryUsage().arrayBuffers - before).toBeLessThan(64 * 1024 * 1024);
  return r;
}

describe('absurd lengths are refused before allocation', () => {
  test('a chunk declaring 400 MiB uncompressed under a 1 MiB cap: refused at its offset, decompressor never called', async () => {
    const zstd = vi.fn((d: Uint8Array) => d);
    const chunkAt = 8 + HEADER.length;
    const file = cat(MAGIC, HEADER, chunk(400n * 1024n * 1024n, 'zstd', new Uint8Array(32)));
    const { rec, messages, error } = await withoutHugeAllocation(async () => {
      const rec = await openMcap(file, { maxRecordBytes: 1 << 20, decompressHandlers: { zstd } });
      return { rec, ...(await readUntilError(rec)) };
    });
    expect(messages).toEqual([]);
    expect(error).toBeInstanceOf(McapFormatError);
    expect((error as McapFormatError).offset).toBe(chunkAt);
    expect((error as Error).message).toMatch(/Chunk record declares an uncompressed size of 419430400 bytes, beyond the cap of 1\.0 MiB/);
    expect(rec.problems.at(-1)?.offset).toBe(chunkAt);
    expect(zstd).not.toHaveBeenCalled();
  });

  test('a chunk declaring 1 TiB under the default cap is refused the same way', async () => {
    const zstd = vi.fn((d: Uint8Array) => d);
    const file = cat(MAGIC, HEADER, chunk(1n << 40n, 'zstd', new Uint8Array(32)));
    const rec = await openMcap(file, { decompressHandlers: { zstd } });
    const { error } = await withoutHugeAllocation(() => readUntilError(rec));
    expect((error as McapFormatError).offset).toBe(8 + HEADER.length);
    expect((error as Error).message).toMatch(/uncompressed size of 1099511627776 bytes, beyond the cap of 512\.0 MiB/);
    expect(zstd).not.toHaveBeenCalled();
  });

  test('a record longer than the rest of the file is an unexpected end at its offset (no waiting for data)', async () => {
    const at = 8 + HEADER.length;
    const file = cat(MAGIC, HEADER, record(0x05, new Uint8Array(30), 1n << 40n));
    const rec = await withoutHugeAllocation(() => openMcap(file));
    const { error } = await readUntilError(rec);
    expect((error as McapFormatError).offset).toBe(at);
    expect((error as Error).message).toMatch(/unexpected end of file: the Message record declares 1099511627776 content bytes but only 30 remain/);
  });

  test('a record that fits in the file but exceeds the cap is refused', async () => {
    const at = 8 + HEADER.length;
    const file = cat(MAGIC, HEADER, record(0x80, new Uint8Array(4096)), record(0x0f, u32(0)), record(0x02, new Uint8Array(20)), MAGIC);
    const rec = await openMcap(file, { maxRecordBytes: 1024 });
    const { error } = await readUntilError(rec);
    expect((error as McapFormatError).offset).toBe(at);
    expect((error as Error).message).toMatch(/unknown opcode 0x80 record declares 4096 bytes, beyond the cap of 1024 bytes/);
    // The same file under the default cap is fine (an unknown record is skipped).
    expect((await readUntilError(await openMcap(file))).error).toBeUndefined();
  });

  test('an indexed file whose chunk record (not its index) claims 1 TiB: refused at the chunk before decompression', async () => {
    const file = await smallFile({ compression: 'lz4' });
    const chunkAt = walk(file).find((r) => r.opcode === 0x06)!.offset;
    new DataView(file.buffer, file.byteOffset).setBigUint64(chunkAt + 9 + 16, 1n << 40n, true);
    const lz4 = vi.fn((d: Uint8Array) => d);
    const rec = await openMcap(file, { decompressHandlers: { lz4 } });
    expect(rec.mode).toBe('indexed');
    const { messages, error } = await withoutHugeAllocation(() => readUntilError(rec));
    expect(messages).toEqual([]);
    expect(error).toBeInstanceOf(McapFormatError);
    expect((error as McapFormatError).offset).toBe(chunkAt);
    expect((error as Error).message).toMatch(/uncompressed size of 1099511627776 bytes, beyond the cap/);
    expect(lz4).not.toHaveBeenCalled();
  });

  test('a legitimate chunk larger than the configured cap is refused too', async () => {
    const file = await smallFile({ compression: 'none' }, 20, 2000); // one ~40 KiB chunk
    const chunkAt = walk(file).find((r) => r.opcode === 0x06)!.offset;
    const rec = await openMcap(file, { maxRecordBytes: 16 * 1024 });
    expect(rec.mode).toBe('streamed'); // the index itself lists the oversize chunk
    const { messages, error } = await readUntilError(rec);
    expect(messages).toEqual([]);
    expect((error as McapFormatError).offset).toBe(chunkAt);
    expect((error as Error).message).toMatch(/beyond the cap of 16384 bytes/);
  });

  test('a chunk that decompresses to fewer bytes than it declares is an error at the chunk', async () => {
    const file = await smallFile({ compression: 'lz4', index: false });
    const chunkAt = walk(file).find((r) => r.opcode === 0x06)!.offset;
    const v = new DataView(file.buffer, file.byteOffset);
    v.setBigUint64(chunkAt + 9 + 16, v.getBigUint64(chunkAt + 9 + 16, true) + 10n, true);
    const { error } = await readUntilError(await openMcap(file));
    expect((error as McapFormatError).offset).toBe(chunkAt);
    expect((error as Error).message).toMatch(/decompressed to \d+ bytes instead of the declared \d+/);
  });

  test('bytes that are not an MCAP are refused at offset 0', async () => {
    const file = cat(enc.encode('#ROSBAG V2.0\n'), new Uint8Array(100));
    await expect(openMcap(file)).rejects.toMatchObject({ name: 'McapFormatError', offset: 0 });
    await expect(openMcap(file)).rejects.toThrow(/not an MCAP file/);
  });
});

describe('files without a usable index', () => {
  test('no summary at all: streamed, with counts, time range and progress from the scan', async () => {
    const file = await smallFile({ index: false, chunkSize: 500 });
    const progress: number[] = [];
    const rec = await openMcap(file, { onProgress: (read, total) => { expect(total).toBe(file.length); progress.push(read); } });
    expect(progress.length).toBeGreaterThan(3);
    expect(progress).toEqual([...progress].sort((a, b) => a - b));
    expect(progress.at(-1)).toBe(file.length);
    expect(rec.mode).toBe('streamed');
    expect(rec.problems[0].message).toMatch(/not indexed/);
    expect(rec.channels.map((c) => [c.topic, c.messageCount])).toEqual([['/a', 13], ['/b', 7]]);
    expect(rec.timeRange).toEqual({ startNs: 1000n, endNs: 1019n });
    const { messages, error } = await readUntilError(rec);
    expect(error).toBeUndefined();
    expect(messages.map((m) => m.logTime)).toEqual(Array.from({ length: 20 }, (_, i) => BigInt(1000 + i)));
  });

  test('messages outside chunks (nothing for the indexed reader to find): streamed', async () => {
    const file = await smallFile({ useChunks: false });
    const rec = await openMcap(file);
    expect(rec.mode).toBe('streamed');
    expect(rec.problems[0].message).toMatch(/no chunk indexes/);
    expect((await readUntilError(rec)).messages).toHaveLength(20);
  });

  test('a summary with an absurd chunk index: falls back to streaming, which reads every message', async () => {
    const file = await smallFile({ compression: 'lz4' });
    const v = new DataView(file.buffer, file.byteOffset);
    const footerAt = file.length - 8 - 29;
    const summaryStart = Number(v.getBigUint64(footerAt + 9, true));
    v.setUint32(footerAt + 9 + 16, 0, true); // summary CRC 0 = not checked, so the patch is "valid"
    const chunkIndexAt = walk(file).find((r) => r.opcode === 0x08 && r.offset >= summaryStart)!.offset;
    // ChunkIndex: start, end, chunk offset, chunk length, message index map, index length, compression, compressed, uncompressed size.
    const mapLength = v.getUint32(chunkIndexAt + 9 + 32, true);
    const nameAt = chunkIndexAt + 9 + 36 + mapLength + 8;
    const uncompressedAt = nameAt + 4 + v.getUint32(nameAt, true) + 8;
    v.setBigUint64(uncompressedAt, 1n << 40n, true);
    const rec = await openMcap(file);
    expect(rec.mode).toBe('streamed');
    expect(rec.problems[0].message).toMatch(/chunk index for byte offset \d+ declares 1099511627776 uncompressed bytes/);
    const { messages, error } = await readUntilError(rec);
    expect(error).toBeUndefined();
    expect(messages).toHaveLength(20);
  });

  test('without a Statistics record, counts come from the chunk indexes', async () => {
    const file = await smallFile({ statistics: false, chunkSize: 300 }, 40);
    const rec = await openMcap(file);
    expect(rec.mode).toBe('indexed');
    expect(walk(file).filter((r) => r.opcode === 0x06).length).toBeGreaterThan(5);
    expect(rec.channels.map((c) => [c.topic, c.messageCount])).toEqual([['/a', 26], ['/b', 14]]);
    expect(rec.messageCount).toBe(40);
    expect(rec.timeRange).toEqual({ startNs: 1000n, endNs: 1039n });
  });
});
