// Live data: a Foxglove WebSocket (protocol v1) server as a stream of canonical messages.

export { LiveClient, SUBPROTOCOL } from './client.js';
export type {
  LiveClientEvents, LiveClientOptions, LiveReset, LiveServerInfo, LiveState, LiveStateChange, LiveStats, LiveTopic, WebSocketConstructor,
} from './types.js';
export type { LiveStatus, LiveStatusLevel } from './status-log.js';
export type { LiveTopicStats } from './topic-stats.js';
export type { QueueLimits } from './message-queue.js';
export { backoffDelayMs, type BackoffOptions } from './backoff.js';
export { AssetFetchError } from './asset-requests.js';
export { describeChannel } from './channel.js';
export { TimeResetDetector, type TimeJump } from './time-reset.js';
