// Which topics draw as point clouds, and which of their messages show at the playhead.

import type { CameraCalibration, CompressedImage, LaserScan, PointCloud, RawImage } from '../../core/messages/index';
import { isDepthImage } from '../../layers/depth/depth-image';
import type { Player } from '../../core/player/player';
import { normalizeSchemaName } from '../../sources/decode/schema-name';
import { CLOUD_SCHEMAS, IMAGE_SCHEMAS, type RecordingTopic } from '../../sources/mcap/recording-player';

function topicsWithSchema(topics: readonly RecordingTopic[], schemas: ReadonlySet<string>): string[] {
  return topics.filter((t) => t.mode !== 'skipped' && schemas.has(normalizeSchemaName(t.schemaName))).map((t) => t.topic);
}

export const cloudTopicsOf = (topics: readonly RecordingTopic[]) => topicsWithSchema(topics, CLOUD_SCHEMAS);

/** The latest cloud, or with decay every cloud of the last N seconds, oldest first. */
export function cloudsAtPlayhead(player: Player, topic: string): (PointCloud | LaserScan)[] {
  const msgs = player.decay > 0n ? player.window(topic).map((m) => m.message) : [player.latest(topic)?.message];
  return msgs.filter((m): m is PointCloud | LaserScan => m?.kind === 'point-cloud' || m?.kind === 'laser-scan');
}

const CALIBRATION_SCHEMAS = new Set(['sensor_msgs/CameraInfo', 'foxglove.CameraCalibration']);

/** Image topics that may carry depth (each message is checked by its encoding). */
export const imageTopicsOf = (topics: readonly RecordingTopic[]) => topicsWithSchema(topics, IMAGE_SCHEMAS);

export const calibrationTopicsOf = (topics: readonly RecordingTopic[]) => topicsWithSchema(topics, CALIBRATION_SCHEMAS);

/** The depth image at the playhead, if the topic's current message is one. */
export function depthAtPlayhead(player: Player, topic: string): RawImage | CompressedImage | undefined {
  const m = player.latest(topic)?.message;
  return (m?.kind === 'raw-image' || m?.kind === 'compressed-image') && isDepthImage(m) ? m : undefined;
}

/** The calibrations current at the playhead, for joining depth images by frame_id. */
export function calibrationsAtPlayhead(player: Player, topics: readonly string[]): CameraCalibration[] {
  const out: CameraCalibration[] = [];
  for (const t of topics) {
    const m = player.latest(t)?.message;
    if (m?.kind === 'camera-calibration') out.push(m);
  }
  return out;
}
