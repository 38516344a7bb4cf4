// Channel bookkeeping shared by both readers.

import type { Channel, Schema } from '@mcap/core';
import type { McapChannel, TopicSummary } from './types.js';

export function toChannel(ch: Channel, schemas: ReadonlyMap<number, Schema>, count: number | undefined): McapChannel {
  const s = schemas.get(ch.schemaId);
  return {
    id: ch.id,
    topic: ch.topic,
    messageEncoding: ch.messageEncoding,
    metadata: ch.metadata,
    schema: s ? { id: s.id, name: s.name, encoding: s.encoding, data: s.data } : undefined,
    schemaName: s?.name ?? '',
    schemaEncoding: s?.encoding ?? '',
    messageCount: count,
  };
}

/** One row per topic (a topic may span several channels). */
export function summarizeTopics(channels: readonly McapChannel[]): TopicSummary[] {
  const byTopic = new Map<string, TopicSummary>();
  for (const ch of channels) {
    const t = byTopic.get(ch.topic);
    if (!t) {
      byTopic.set(ch.topic, {
        topic: ch.topic, schemaName: ch.schemaName, schemaEncoding: ch.schemaEncoding,
        messageEncoding: ch.messageEncoding, messageCount: ch.messageCount, channelIds: [ch.id],
      });
    } else {
      t.channelIds.push(ch.id);
      t.messageCount = t.messageCount === undefined || ch.messageCount === undefined ? undefined : t.messageCount + ch.messageCount;
    }
  }
  return [...byTopic.values()].sort((a, b) => a.topic.localeCompare(b.topic));
}

export function totalCount(channels: readonly McapChannel[]): number | undefined {
  let n = 0;
  for (const ch of channels) {
    if (ch.messageCount === undefined) return undefined;
    n += ch.messageCount;
  }
  return n;
}
