// One MCAP file from a set of streams: channels declared with their encoding and schema name
// (McapBuilder generates the schemas), messages merged by stamp (ties in stream order, so the
// file is the same every run), zstd chunks, full index, the metadata records.

import zstd from '@foxglove/wasm-zstd';
import { McapBuilder, type ChunkCompression, type WireEncoding } from '../../sources/mcap/write.js';
import type { Stream } from './streams.js';

const ZSTD_LEVEL = 9;
const CHUNK_BYTES = 2 << 20;

async function zstdChunks(): Promise<ChunkCompression> {
  await zstd.isLoaded;
  return (data) => ({ compression: 'zstd', compressedData: new Uint8Array(zstd.compress(data, ZSTD_LEVEL)) });
}

export interface WriteOptions {
  encoding: WireEncoding;
  profile: string;
  streams: Stream[];
  metadata: Record<string, Record<string, string>>;
}

export async function writeRecording(opts: WriteOptions): Promise<{ bytes: Uint8Array; messages: number }> {
  const b = await McapBuilder.create({ profile: opts.profile, compression: await zstdChunks(), chunkSize: CHUNK_BYTES });
  const channels = [];
  for (const s of opts.streams) channels.push(await b.addChannel({ topic: s.topic, encoding: opts.encoding, schemaName: s.schemaName }));
  for (const [name, record] of Object.entries(opts.metadata)) await b.addMetadata(name, record);

  const order: [number, number][] = [];
  opts.streams.forEach((s, k) => s.stamps.forEach((_, i) => order.push([k, i])));
  order.sort((a, b) => {
    const ta = opts.streams[a[0]].stamps[a[1]], tb = opts.streams[b[0]].stamps[b[1]];
    return ta < tb ? -1 : ta > tb ? 1 : a[0] - b[0] || a[1] - b[1];
  });
  const sequence = opts.streams.map(() => 0);
  for (const [k, i] of order) {
    const s = opts.streams[k];
    await b.write(channels[k], s.stamps[i], s.message(i), { sequence: sequence[k]++ });
  }
  return { bytes: await b.finish(), messages: order.length };
}
