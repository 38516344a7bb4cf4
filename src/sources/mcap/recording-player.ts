// A recording opened for playback: the MCAP reader, the decode seam and the player joined, with
// every topic listed (type, count, rate) and the undecodable ones named with their reason.

import { Player, type PlayerOptions, type TopicMode } from '../../core/player/player.js';
import { MessageDecoder } from '../decode/index.js';
import { normalizeSchemaName } from '../decode/schema-name.js';
import { recordingMessageSource } from './message-source.js';
import { openMcap, type McapInput, type OpenMcapOptions } from './open.js';
import type { McapRecording } from './types.js';

/** Normalised schema names of clouds and scans (drawn as points). */
export const CLOUD_SCHEMAS: ReadonlySet<string> = new Set(['sensor_msgs/PointCloud2', 'foxglove.PointCloud', 'sensor_msgs/LaserScan', 'foxglove.LaserScan']);
/** Normalised schema names of images (depth among them). */
export const IMAGE_SCHEMAS: ReadonlySet<string> = new Set(['sensor_msgs/Image', 'foxglove.RawImage', 'sensor_msgs/CompressedImage', 'foxglove.CompressedImage']);
/** Large, high-rate messages: decoded around the playhead only, never all at open. */
const STREAMED_SCHEMAS = new Set([...CLOUD_SCHEMAS, ...IMAGE_SCHEMAS]);

export function topicModeForSchema(schemaName: string): TopicMode {
  return STREAMED_SCHEMAS.has(normalizeSchemaName(schemaName)) ? 'stream' : 'preload';
}

export interface RecordingTopic {
  topic: string;
  schemaName: string;
  messageEncoding: string;
  messageCount: number | undefined;
  /** Mean rate over the recording, Hz; undefined when the count is unknown. */
  rateHz: number | undefined;
  mode: TopicMode | 'skipped';
  /** Why the topic is not played (no decoder, no canonical form). */
  skipReason?: string;
}

export interface RecordingPlayer {
  recording: McapRecording;
  player: Player;
  topics: RecordingTopic[];
  decoder: MessageDecoder;
  /** Per-topic decode errors seen so far (first reason per topic). */
  decodeErrors: Map<string, string>;
}

export interface OpenRecordingOptions extends OpenMcapOptions, Pick<PlayerOptions, 'cacheBudgetBytes' | 'decayNs' | 'loop'> {
  onError?: (reason: string) => void;
}

export async function openRecordingPlayer(input: McapInput, opts: OpenRecordingOptions = {}): Promise<RecordingPlayer> {
  const recording = await openMcap(input, opts);
  const decoder = new MessageDecoder();
  const decodeErrors = new Map<string, string>();
  const spanS = recording.timeRange ? Number(recording.timeRange.endNs - recording.timeRange.startNs) / 1e9 : 0;
  const topics: RecordingTopic[] = recording.topics.map((t) => {
    const channel = recording.channels.find((c) => c.topic === t.topic)!;
    const skipReason = decoder.unsupportedReason(channel);
    return {
      topic: t.topic, schemaName: t.schemaName, messageEncoding: t.messageEncoding, messageCount: t.messageCount,
      rateHz: t.messageCount !== undefined && spanS > 0 ? (t.messageCount - 1) / spanS : undefined,
      // A file without an index is read front to back per query: hold it all instead.
      mode: skipReason ? 'skipped' : recording.mode === 'streamed' ? 'preload' : topicModeForSchema(t.schemaName),
      ...(skipReason ? { skipReason } : {}),
    };
  });
  const source = recordingMessageSource(recording, {
    decoder,
    onError: (topic, reason) => {
      if (decodeErrors.has(topic)) return;
      decodeErrors.set(topic, reason);
      opts.onError?.(reason);
    },
  });
  const player = new Player({
    source,
    topics: topics.filter((t) => t.mode !== 'skipped').map((t) => ({ topic: t.topic, mode: t.mode as TopicMode })),
    cacheBudgetBytes: opts.cacheBudgetBytes, decayNs: opts.decayNs, loop: opts.loop,
    onError: (r) => opts.onError?.(`${recording.description}: ${r}`),
  });
  return { recording, player, topics, decoder, decodeErrors };
}
