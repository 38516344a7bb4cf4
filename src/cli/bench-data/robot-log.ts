// The large recording of the data-path benchmark, written straight to disk: McapBuilder holds
// its output in memory, so this drives @mcap/core's McapWriter with a file-backed IWritable
// and our ROS 2 schemas and CDR serializers. A robot log: /tf at 100 Hz, /tf_static once, a
// 32×1024-point lidar at 10 Hz (~0.6 MB a scan), a compressed camera at 10 Hz; zstd chunks
// with the full index. Messages are written until the file reaches the size asked for.

import { McapWriter } from '@mcap/core';
import { performance } from 'node:perf_hooks';
import { rosSchema } from '../../sources/mcap/schemas/ros-definitions.js';
import { cdrSerializer, type Serializer } from '../../sources/mcap/schemas/serializers.js';
import { fileWritable } from './file-io.js';
import { LidarSynth, cameraFrame, driveTf, pointCloud2, staticTf } from './synth.js';
import { prng } from './stats.js';
import { zstdChunks } from './zstd-chunks.js';

export const LIDAR_TOPIC = '/lidar/points';
export const CAMERA_TOPIC = '/camera/front/image/compressed';
const MS = 1_000_000n;
export const START_NS = 1_700_000_000n * 1_000_000_000n;
/** Lidar scans at START_NS + k × 100 ms; the camera 50 ms after each. */
export const LIDAR_PERIOD_NS = 100n * MS;

export interface RobotLogOptions {
  path: string;
  targetBytes: number;
  chunkBytes?: number;
  zstdLevel?: number;
  cameraBytes?: number;
  seed?: number;
  onProgress?: (bytesWritten: number) => void;
}

export interface RobotLogResult {
  bytes: number;
  messages: number;
  /** Serialized message bytes (before chunking and compression). */
  payloadBytes: number;
  lidarScans: number;
  startNs: bigint;
  endNs: bigint;
  chunks: number;
  /** Wall time of the whole write, and the parts of it spent synthesising points and compressing. */
  ms: number;
  synthMs: number;
  compressMs: number;
}

export async function writeRobotLog(opts: RobotLogOptions): Promise<RobotLogResult> {
  const t0 = performance.now();
  const zstd = await zstdChunks(opts.zstdLevel ?? 3);
  let synthMs = 0;
  const out = await fileWritable(opts.path);
  const writer = new McapWriter({ writable: out, useChunks: true, chunkSize: opts.chunkBytes ?? 4 << 20, compressChunk: zstd.compress });
  await writer.start({ profile: 'ros2', library: 'worldframe bench-data' });
  const channel = async (topic: string, type: string): Promise<{ id: number; serialize: Serializer }> => {
    const s = rosSchema(type, 2);
    const schemaId = await writer.registerSchema({ name: s.name, encoding: s.encoding, data: new TextEncoder().encode(s.text) });
    const id = await writer.registerChannel({ topic, schemaId, messageEncoding: 'cdr', metadata: new Map() });
    return { id, serialize: cdrSerializer(s.definitions) };
  };
  const tf = await channel('/tf', 'tf2_msgs/TFMessage');
  const tfStatic = await channel('/tf_static', 'tf2_msgs/TFMessage');
  const lidar = await channel(LIDAR_TOPIC, 'sensor_msgs/PointCloud2');
  const camera = await channel(CAMERA_TOPIC, 'sensor_msgs/CompressedImage');

  let messages = 0, payloadBytes = 0, lidarScans = 0;
  const sequences = new Map<number, number>();
  const write = async (ch: { id: number; serialize: Serializer }, logTime: bigint, message: object) => {
    const data = ch.serialize(message);
    const sequence = sequences.get(ch.id) ?? 0;
    sequences.set(ch.id, sequence + 1);
    await writer.addMessage({ channelId: ch.id, sequence, logTime, publishTime: logTime, data });
    messages++;
    payloadBytes += data.byteLength;
  };

  const synth = new LidarSynth(opts.seed ?? 1);
  const rand = prng((opts.seed ?? 1) + 1);
  await write(tfStatic, START_NS, staticTf(START_NS));
  let t = START_NS;
  for (let step = 0; ; step++) {
    t = START_NS + BigInt(step) * 10n * MS;
    await write(tf, t, driveTf(t, step / 100));
    if (step % 10 === 0) {
      const s0 = performance.now();
      const scan = synth.scan();
      synthMs += performance.now() - s0;
      await write(lidar, t, pointCloud2(t, scan));
      lidarScans++;
      if (Number(out.position()) >= opts.targetBytes) break;
      if (lidarScans % 100 === 0) opts.onProgress?.(Number(out.position()));
    }
    if (step % 10 === 5) await write(camera, t, cameraFrame(rand, t, opts.cameraBytes ?? 60_000));
  }
  await writer.end();
  await out.close();
  return {
    bytes: Number(out.position()), messages, payloadBytes, lidarScans, startNs: START_NS, endNs: t, chunks: zstd.chunks,
    ms: performance.now() - t0, synthMs, compressMs: zstd.ms,
  };
}
