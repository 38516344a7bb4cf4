// Which topics draw as point clouds, and which of their messages show at the playhead.

import type { LaserScan, PointCloud } from '../../core/messages/index';
import type { Player } from '../../core/player/player';
import { normalizeSchemaName } from '../../sources/decode/schema-name';
import type { RecordingTopic } from '../../sources/mcap/recording-player';

const CLOUD_SCHEMAS = new Set(['sensor_msgs/PointCloud2', 'foxglove.PointCloud', 'sensor_msgs/LaserScan', 'foxglove.LaserScan']);

export function cloudTopicsOf(topics: readonly RecordingTopic[]): string[] {
  return topics.filter((t) => t.mode !== 'skipped' && CLOUD_SCHEMAS.has(normalizeSchemaName(t.schemaName))).map((t) => t.topic);
}

/** The latest cloud, or with decay every cloud of the last N seconds, oldest first. */
export function cloudsAtPlayhead(player: Player, topic: string): (PointCloud | LaserScan)[] {
  const msgs = player.decay > 0n ? player.window(topic).map((m) => m.message) : [player.latest(topic)?.message];
  return msgs.filter((m): m is PointCloud | LaserScan => m?.kind === 'point-cloud' || m?.kind === 'laser-scan');
}
