// Streamed reading for files without a usable summary: one pass at open learns the channels,
// counts and time range (and where the file breaks, if it does); each readMessages call reads
// the file again front to back, yielding messages in file order.

import type { Channel, Schema } from '@mcap/core';
import type { ByteSource } from './byte-source.js';
import { summarizeTopics, toChannel } from './channels.js';
import { McapFormatError } from './errors.js';
import { streamRecords, type StreamOptions } from './stream-records.js';
import type { McapChannel, McapProblem, McapRecording, ReadMessagesOptions } from './types.js';

export async function openStreamed(
  source: ByteSource, size: number, options: StreamOptions, problems: McapProblem[],
  onProgress?: (bytesRead: number, totalBytes: number) => void,
): Promise<McapRecording> {
  let header: { profile: string; library: string } | undefined;
  const schemas = new Map<number, Schema>();
  const channelRecords = new Map<number, Channel>();
  const counts = new Map<number, number>();
  const metadata = new Map<string, ReadonlyMap<string, string>>();
  let start: bigint | undefined, end: bigint | undefined;
  let failure: McapFormatError | undefined;

  try {
    for await (const { record } of streamRecords(source, size, { ...options, onProgress })) {
      switch (record.type) {
        case 'Header': header = { profile: record.profile, library: record.library }; break;
        case 'Schema': schemas.set(record.id, record); break;
        case 'Channel': channelRecords.set(record.id, record); break;
        case 'Metadata': metadata.set(record.name, record.metadata); break;
        case 'Message':
          counts.set(record.channelId, (counts.get(record.channelId) ?? 0) + 1);
          if (start === undefined || record.logTime < start) start = record.logTime;
          if (end === undefined || record.logTime > end) end = record.logTime;
          break;
        default: break;
      }
    }
  } catch (e) {
    // Without even a Header this is not an MCAP we can show anything of.
    if (!(e instanceof McapFormatError) || header === undefined) throw e;
    failure = e;
    problems.push({ severity: 'error', message: e.message, offset: e.offset });
  }
  if (!header) throw new McapFormatError(8, 'no Header record after the magic');

  const channels: McapChannel[] = [...channelRecords.values()]
    .map((ch) => toChannel(ch, schemas, counts.get(ch.id) ?? 0))
    .sort((a, b) => a.id - b.id);
  const byId = new Map(channels.map((c) => [c.id, c]));

  async function* readMessages(opts: ReadMessagesOptions = {}) {
    const topics = opts.topics ? new Set(opts.topics) : undefined;
    for await (const { record } of streamRecords(source, size, options)) {
      if (record.type !== 'Message') continue;
      const channel = byId.get(record.channelId);
      // A channel first seen past the break of a truncated file is not in the scan.
      if (!channel || (topics && !topics.has(channel.topic))) continue;
      if (opts.startNs !== undefined && record.logTime < opts.startNs) continue;
      if (opts.endNs !== undefined && record.logTime > opts.endNs) continue;
      yield {
        topic: channel.topic, channel, sequence: record.sequence,
        logTime: record.logTime, publishTime: record.publishTime, data: record.data,
      };
    }
  }

  return {
    description: source.description,
    mode: 'streamed',
    header,
    sizeBytes: size,
    channels,
    topics: summarizeTopics(channels),
    timeRange: start !== undefined && end !== undefined ? { startNs: start, endNs: end } : undefined,
    messageCount: failure ? undefined : [...counts.values()].reduce((a, b) => a + b, 0),
    metadata,
    problems,
    readMessages,
  };
}
