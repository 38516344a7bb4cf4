// Indexed reading: the summary (channels, statistics, chunk indexes) is read once at open;
// messages come chunk by chunk, fetched and decompressed only when a read reaches them.

import { McapIndexedReader } from '@mcap/core';
import type { ChunkIndex, DecompressHandlers } from '@mcap/core';
import type { ByteSource } from './byte-source.js';
import { summarizeTopics, toChannel, totalCount } from './channels.js';
import { ByteSourceError, McapFormatError, errorMessage } from './errors.js';
import { GuardedReadable } from './guarded-readable.js';
import type { McapChannel, McapProblem, McapRecording, ReadMessagesOptions } from './types.js';

export interface IndexedOptions {
  cap: number;
  decompressHandlers: DecompressHandlers;
  validateCrcs: boolean;
}

/** The summary cannot be trusted or does not cover the messages: read the file in order instead. */
export class IndexUnusable extends Error {
  override readonly name = 'IndexUnusable';
}

/**
 * Message counts per channel from the chunk indexes alone: each chunk lists where its
 * per-channel MessageIndex records start, and a MessageIndex holds 16 bytes per message after
 * 15 bytes of framing, so the record lengths give the counts without any read.
 */
function countsFromChunkIndexes(chunks: readonly ChunkIndex[]): Map<number, number> | undefined {
  const counts = new Map<number, number>();
  for (const c of chunks) {
    const entries = [...c.messageIndexOffsets].sort((a, b) => Number(a[1] - b[1]));
    const regionEnd = c.chunkStartOffset + c.chunkLength + c.messageIndexLength;
    for (let i = 0; i < entries.length; i++) {
      const [channelId, start] = entries[i];
      const end = i + 1 < entries.length ? entries[i + 1][1] : regionEnd;
      const n = (Number(end - start) - 15) / 16;
      if (!Number.isInteger(n) || n < 0) return undefined;
      counts.set(channelId, (counts.get(channelId) ?? 0) + n);
    }
  }
  return counts;
}

function checkChunkIndexes(chunks: readonly ChunkIndex[], size: number, cap: number): void {
  for (const c of chunks) {
    const start = Number(c.chunkStartOffset);
    if (c.chunkStartOffset + c.chunkLength + c.messageIndexLength > BigInt(size)) {
      throw new IndexUnusable(`the chunk index for byte offset ${start} points past the end of the file`);
    }
    if (c.uncompressedSize > BigInt(cap) || c.chunkLength > BigInt(cap)) {
      throw new IndexUnusable(`the chunk index for byte offset ${start} declares ${c.uncompressedSize} uncompressed bytes, beyond the cap`);
    }
    const indexStart = c.chunkStartOffset + c.chunkLength;
    for (const off of c.messageIndexOffsets.values()) {
      if (off < indexStart || off >= indexStart + c.messageIndexLength) {
        throw new IndexUnusable(`the chunk index for byte offset ${start} lists a message index outside its region`);
      }
    }
  }
}

export async function openIndexed(
  source: ByteSource, size: number, options: IndexedOptions, problems: McapProblem[],
): Promise<McapRecording> {
  const guard = new GuardedReadable(source, size, options.cap);
  let reader: McapIndexedReader;
  try {
    reader = await McapIndexedReader.Initialize({ readable: guard, decompressHandlers: options.decompressHandlers });
  } catch (e) {
    if (e instanceof ByteSourceError) throw e; // a transport failure: streaming would fail too
    throw new IndexUnusable(errorMessage(e), { cause: e });
  }
  const { chunkIndexes, statistics } = reader;
  checkChunkIndexes(chunkIndexes, size, options.cap);
  // McapIndexedReader finds messages through chunk indexes only: messages written outside
  // chunks (or a summary without chunk indexes) need the streamed reader.
  if (chunkIndexes.length === 0 && (statistics === undefined || statistics.messageCount > 0n)) {
    throw new IndexUnusable('the summary has no chunk indexes');
  }
  guard.chunkOffsets = new Set(chunkIndexes.map((c) => Number(c.chunkStartOffset)));

  const unsupported = new Set(chunkIndexes.map((c) => c.compression).filter((c) => c !== '' && !options.decompressHandlers[c]));
  for (const c of unsupported) {
    problems.push({ severity: 'error', message: `chunks compressed with '${c}' cannot be read (supported: ${Object.keys(options.decompressHandlers).join(', ')})` });
  }

  const counts = statistics
    ? new Map([...statistics.channelMessageCounts].map(([id, n]) => [id, Number(n)]))
    : countsFromChunkIndexes(chunkIndexes);
  const channels: McapChannel[] = [...reader.channelsById.values()]
    .map((ch) => toChannel(ch, reader.schemasById, counts ? (counts.get(ch.id) ?? 0) : undefined))
    .sort((a, b) => a.id - b.id);
  const byId = new Map(channels.map((c) => [c.id, c]));

  let timeRange: McapRecording['timeRange'];
  if (statistics && statistics.messageCount > 0n) {
    timeRange = { startNs: statistics.messageStartTime, endNs: statistics.messageEndTime };
  } else if (chunkIndexes.length > 0) {
    let s = chunkIndexes[0].messageStartTime, e = chunkIndexes[0].messageEndTime;
    for (const c of chunkIndexes) {
      if (c.messageStartTime < s) s = c.messageStartTime;
      if (c.messageEndTime > e) e = c.messageEndTime;
    }
    timeRange = { startNs: s, endNs: e };
  }

  const metadata = new Map<string, ReadonlyMap<string, string>>();
  try {
    for await (const m of reader.readMetadata()) metadata.set(m.name, m.metadata);
  } catch (e) {
    problems.push({ severity: 'warning', message: `metadata records could not be read: ${errorMessage(e)}` });
  }

  async function* readMessages(opts: ReadMessagesOptions = {}) {
    try {
      for await (const m of reader.readMessages({
        topics: opts.topics, startTime: opts.startNs, endTime: opts.endNs, validateCrcs: options.validateCrcs,
      })) {
        const channel = byId.get(m.channelId);
        if (!channel) throw new McapFormatError(guard.lastChunkOffset ?? 0, `a message refers to channel ${m.channelId}, which the summary does not list`);
        yield { topic: channel.topic, channel, sequence: m.sequence, logTime: m.logTime, publishTime: m.publishTime, data: m.data };
      }
    } catch (e) {
      if (e instanceof McapFormatError || e instanceof ByteSourceError) throw e;
      throw new McapFormatError(guard.lastChunkOffset ?? 0, `reading the chunk at this offset failed: ${errorMessage(e)}`, { cause: e });
    }
  }

  return {
    description: source.description,
    mode: 'indexed',
    header: { profile: reader.header.profile, library: reader.header.library },
    sizeBytes: size,
    channels,
    topics: summarizeTopics(channels),
    timeRange,
    messageCount: statistics ? Number(statistics.messageCount) : totalCount(channels),
    metadata,
    problems,
    readMessages,
  };
}
