import { readFileSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { afterEach, describe, expect, test } from 'vitest';
import { ByteSourceError, openMcap, type McapRecording } from '../../src/sources/mcap/index';

// Reading recordings lazily over HTTP from a real server on loopback, and from a Blob.

const compressed = new Uint8Array(readFileSync('/work/shared/data/mcap/compressed.mcap'));

interface Served { url: string; ranges: (string | undefined)[]; bytesSent: () => number; server: Server }
const servers: Server[] = [];

afterEach(async () => {
  for (const s of servers.splice(0)) {
    s.closeAllConnections();
    await new Promise((r) => s.close(r));
  }
});

/** Serves `bytes` at /rec.mcap; with `ranges` false it ignores Range like a naive static server. */
async function serve(bytes: Uint8Array, ranges = true): Promise<Served> {
  const seen: (string | undefined)[] = [];
  let sent = 0;
  const server = createServer((req, res) => {
    if (req.url !== '/rec.mcap') { res.writeHead(404); res.end('not here'); return; }
    seen.push(req.headers.range);
    const m = /^bytes=(\d+)-(\d+)$/.exec(req.headers.range ?? '');
    if (!ranges || !m) {
      res.writeHead(200, { 'Content-Length': bytes.length });
      sent += bytes.length;
      res.end(bytes);
      return;
    }
    const start = Number(m[1]), end = Math.min(Number(m[2]), bytes.length - 1);
    const body = bytes.subarray(start, end + 1);
    sent += body.length;
    res.writeHead(206, { 'Content-Range': `bytes ${start}-${end}/${bytes.length}`, 'Content-Length': body.length });
    res.end(body);
  });
  servers.push(server);
  await new Promise<void>((r) => server.listen(0, '127.0.0.1', r));
  const { port } = server.address() as AddressInfo;
  return { url: `http://127.0.0.1:${port}/rec.mcap`, ranges: seen, bytesSent: () => sent, server };
}

async function count(rec: McapRecording, opts?: Parameters<McapRecording['readMessages']>[0]): Promise<number> {
  let n = 0;
  for await (const _ of rec.readMessages(opts)) n++;
  return n;
}

describe('HTTP range reading', () => {
  test('opens from the index, then fetches only the chunks a read needs', async () => {
    const s = await serve(compressed);
    const rec = await openMcap(s.url, { cache: { blockSize: 16 * 1024 } });
    expect(rec.mode).toBe('indexed');
    expect(rec.description).toBe(s.url);
    expect(rec.messageCount).toBe(826);
    const atOpen = s.bytesSent();
    expect(atOpen).toBeLessThan(compressed.length / 4);
    // One second of /diagnostics from the start: a few chunks, not the file.
    const startNs = rec.timeRange!.startNs;
    const n = await count(rec, { topics: ['/diagnostics'], startNs, endNs: startNs + 1_000_000_000n });
    expect(n).toBeGreaterThan(0);
    expect(n).toBeLessThan(52);
    expect(s.bytesSent()).toBeLessThan(compressed.length / 2);
    expect(s.ranges.every((r) => r !== undefined && /^bytes=\d+-\d+$/.test(r))).toBe(true);
  });

  test('reading everything over HTTP gives the same messages as from memory, in few requests', async () => {
    const s = await serve(compressed);
    const rec = await openMcap(s.url);
    const fromUrl = [];
    for await (const m of rec.readMessages()) fromUrl.push(`${m.logTime}:${m.topic}:${m.data.length}`);
    const local = [];
    for await (const m of (await openMcap(compressed)).readMessages()) local.push(`${m.logTime}:${m.topic}:${m.data.length}`);
    expect(fromUrl).toEqual(local);
    // 413 chunks and their message indexes, served from 256 KiB cached blocks: each byte once.
    expect(s.ranges.length).toBeLessThan(8);
    expect(s.bytesSent()).toBeLessThanOrEqual(compressed.length + 1);
  });

  test('a server that ignores Range is a readable error, and the body is not downloaded', async () => {
    const s = await serve(compressed, false);
    const err = await openMcap(s.url).catch((e: unknown) => e);
    expect(err).toBeInstanceOf(ByteSourceError);
    expect((err as Error).message).toMatch(/ignored the Range header \(HTTP 200 instead of 206\)/);
    expect((err as Error).message).toContain(s.url);
    expect(s.ranges).toHaveLength(1);
  });

  test("…or, when asked with ifRangesUnsupported: 'download', the whole file is fetched once and read", async () => {
    const s = await serve(compressed, false);
    const rec = await openMcap(s.url, { url: { ifRangesUnsupported: 'download' } });
    expect(await count(rec)).toBe(826);
    expect(s.ranges).toHaveLength(1);
  });

  test('HTTP errors and unreachable servers are readable errors', async () => {
    const s = await serve(compressed);
    await expect(openMcap(s.url.replace('rec.mcap', 'missing.mcap'))).rejects.toThrow(/HTTP 404 Not Found for http:\/\/127\.0\.0\.1:\d+\/missing\.mcap/);
    const { port } = s.server.address() as AddressInfo;
    s.server.closeAllConnections();
    await new Promise((r) => s.server.close(r));
    servers.splice(servers.indexOf(s.server), 1);
    await expect(openMcap(`http://127.0.0.1:${port}/rec.mcap`)).rejects.toThrow(/could not fetch http:\/\/127\.0\.0\.1/);
  });
});

describe('Blob / File', () => {
  test('a Blob reads lazily through slices, indexed', async () => {
    const blob = new Blob([compressed]);
    const rec = await openMcap(blob);
    expect(rec.mode).toBe('indexed');
    expect(await count(rec)).toBe(826);
  });
});
