// Decode throughput of one lidar cloud type through each wire encoding. A recording of N
// identical-shape clouds is built in memory per case (McapBuilder, generated schemas), then
// read in three stages, each timed over every message: read (chunk CRC + decompress + record
// parse), + raw decode (the encoding's library object), + canonical (recordingMessageSource,
// the player's decode seam). Stages alternate within each run, so their ratios share the
// machine's load at that moment.

import { MessageDecoder } from '../../sources/decode/index.js';
import { recordingMessageSource } from '../../sources/mcap/message-source.js';
import { openMcap } from '../../sources/mcap/open.js';
import type { McapRecording } from '../../sources/mcap/types.js';
import { McapBuilder, type ChunkCompression, type WireEncoding } from '../../sources/mcap/write.js';
import { START_NS, LIDAR_PERIOD_NS } from './robot-log.js';
import { collectGarbage, timeMs } from './stats.js';
import { AZIMUTHS, BEAMS, LidarSynth, foxglovePointCloud, pointCloud2 } from './synth.js';
import { wasmZstdHandler, zstdChunks } from './zstd-chunks.js';

export type Stage = 'read' | 'raw' | 'canonical';
export const STAGES: readonly Stage[] = ['read', 'raw', 'canonical'];

export interface DecodeCase {
  encoding: WireEncoding;
  schemaName: string;
  compression: 'zstd' | 'lz4' | 'none';
  stages: readonly Stage[];
  /** Reader variants: zstd through the wasm decoder instead of fzstd; chunk CRCs not checked. */
  reader?: 'wasm-zstd' | 'no-crc';
}

const ros = (stampNs: bigint, data: Uint8Array) => pointCloud2(stampNs, data);
const foxglove = (stampNs: bigint, data: Uint8Array) => foxglovePointCloud(stampNs, data);

const ENCODINGS: readonly [WireEncoding, string][] = [
  ['ros1', 'sensor_msgs/PointCloud2'], ['cdr', 'sensor_msgs/msg/PointCloud2'], ['protobuf', 'foxglove.PointCloud'], ['json', 'foxglove.PointCloud'],
];

/**
 * Each encoding in uncompressed chunks (the decode cost alone shows), then in zstd chunks (as
 * the large file; the raw stage is skipped there, it costs the same as uncompressed), then CDR
 * in lz4 chunks, zstd through the wasm decoder, and uncompressed without the CRC check.
 */
export const DECODE_CASES: readonly DecodeCase[] = [
  ...ENCODINGS.map(([encoding, schemaName]): DecodeCase => ({ encoding, schemaName, compression: 'none', stages: STAGES })),
  ...ENCODINGS.map(([encoding, schemaName]): DecodeCase => ({ encoding, schemaName, compression: 'zstd', stages: ['read', 'canonical'] })),
  { encoding: 'cdr', schemaName: 'sensor_msgs/msg/PointCloud2', compression: 'lz4', stages: ['read', 'canonical'] },
  { encoding: 'cdr', schemaName: 'sensor_msgs/msg/PointCloud2', compression: 'zstd', stages: ['read', 'canonical'], reader: 'wasm-zstd' },
  { encoding: 'cdr', schemaName: 'sensor_msgs/msg/PointCloud2', compression: 'none', stages: ['read', 'canonical'], reader: 'no-crc' },
];

export interface DecodeResult {
  c: DecodeCase;
  clouds: number;
  fileBytes: number;
  payloadBytes: number;
  buildMs: number;
  /** Milliseconds per run, per stage. */
  ms: Partial<Record<Stage, number[]>>;
}

async function compression(c: DecodeCase['compression']): Promise<ChunkCompression> {
  return c === 'zstd' ? (await zstdChunks(3)).compress : c;
}

async function build(c: DecodeCase, clouds: number): Promise<{ bytes: Uint8Array; payloadBytes: number }> {
  const b = await McapBuilder.create({ compression: await compression(c.compression), chunkSize: 4 << 20 });
  const ch = await b.addChannel({ topic: '/lidar/points', encoding: c.encoding, schemaName: c.schemaName });
  const synth = new LidarSynth(7);
  const message = c.schemaName.startsWith('foxglove.') ? foxglove : ros;
  let payloadBytes = 0;
  for (let i = 0; i < clouds; i++) {
    const t = START_NS + BigInt(i) * LIDAR_PERIOD_NS;
    const data = ch.serialize(message(t, synth.scan()));
    payloadBytes += data.byteLength;
    await b.writeBytes(ch, t, data, { sequence: i });
  }
  return { bytes: await b.finish(), payloadBytes };
}

const POINTS = BEAMS * AZIMUTHS;

async function runStage(stage: Stage, rec: McapRecording, decoder: MessageDecoder, clouds: number): Promise<void> {
  let n = 0;
  if (stage === 'canonical') {
    const source = recordingMessageSource(rec, { decoder, onError: (_t, reason) => { throw new Error(reason); } });
    for await (const m of source.readMessages({ topics: ['/lidar/points'], ...rec.timeRange! })) {
      if (m.message.kind !== 'point-cloud' || m.message.width * m.message.height !== POINTS) throw new Error('not the cloud written');
      n++;
    }
  } else {
    for await (const m of rec.readMessages()) {
      if (stage === 'raw') {
        const r = decoder.decodeRaw(m.channel, m.data);
        if (r.status !== 'ok') throw new Error(r.reason);
      } else if (m.data.byteLength === 0) throw new Error('empty message');
      n++;
    }
  }
  if (n !== clouds) throw new Error(`${stage}: read ${n} of ${clouds} clouds`);
}

/** `runs` per stage; uncompressed cases run 3× as many (they are cheap, and their stages differ little). */
export async function measureDecode(c: DecodeCase, clouds: number, runs: number): Promise<DecodeResult> {
  if (c.compression === 'none' && !c.reader) runs *= 3;
  let built: Awaited<ReturnType<typeof build>> | undefined;
  const buildMs = await timeMs(async () => { built = await build(c, clouds); });
  const { bytes, payloadBytes } = built!;
  const rec = await openMcap(bytes, {
    validateCrcs: c.reader !== 'no-crc',
    ...(c.reader === 'wasm-zstd' ? { decompressHandlers: { zstd: await wasmZstdHandler() } } : {}),
  });
  const decoder = new MessageDecoder();
  await runStage('canonical', rec, decoder, clouds); // warm-up: JIT and the per-channel decoder
  const ms: DecodeResult['ms'] = {};
  for (let r = 0; r < runs; r++) {
    // Rotating the order keeps a stage from always running right after the same one.
    for (let k = 0; k < c.stages.length; k++) {
      const s = c.stages[(k + r) % c.stages.length];
      collectGarbage();
      (ms[s] ??= []).push(await timeMs(() => runStage(s, rec, decoder, clouds)));
    }
  }
  return { c, clouds, fileBytes: bytes.byteLength, payloadBytes, buildMs, ms };
}
