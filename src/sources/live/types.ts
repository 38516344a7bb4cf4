// The live client's public vocabulary: options, connection states, events and stats.

import type { IWebSocket } from '@foxglove/ws-protocol';
import type { Time } from '../../core/messages/index.js';
import type { MessageDecoder } from '../decode/message-decoder.js';
import type { BackoffOptions } from './backoff.js';
import type { QueueLimits } from './message-queue.js';
import type { LiveStatus } from './status-log.js';
import type { LiveTopicStats } from './topic-stats.js';

/** The browser's WebSocket, or the `ws` package's in Node. */
export type WebSocketConstructor = new (url: string, protocols?: string | string[]) => IWebSocket;

export type LiveState = 'connecting' | 'connected' | 'reconnecting' | 'closed';

export interface LiveClientOptions {
  /** Default: globalThis.WebSocket. */
  WebSocket?: WebSocketConstructor;
  /** Subscribe to these topics only (default: every advertised topic that decodes). */
  topics?: readonly string[];
  decoder?: MessageDecoder;
  queue?: QueueLimits;
  backoff?: BackoffOptions;
  /** A time this far behind the latest one resets the consumer (default 1000 ms). */
  resetThresholdMs?: number;
  /** Status entries kept (default 100). */
  maxStatuses?: number;
  /** Default timeout of fetchAsset (default 10 000 ms). */
  assetTimeoutMs?: number;
  /** A socket not open after this long is given up and retried (default 10 000 ms). */
  connectTimeoutMs?: number;
  /** Wall clock in ms (default performance.timeOrigin + performance.now()). */
  now?: () => number;
}

export interface LiveStateChange {
  state: LiveState;
  previous: LiveState;
  /** Reconnect attempt this wait precedes (1 = the first retry); 0 otherwise. */
  attempt: number;
  /** With 'reconnecting': how long until the next try. */
  delayMs?: number;
  /** Why the connection went away (redacted). */
  reason?: string;
}

export interface LiveTopic {
  topic: string;
  schemaName: string;
  messageEncoding: string;
  subscribed: boolean;
  /** Why it yields nothing (no decoder, no canonical form, a bad schema). */
  skippedReason?: string;
  messageCount: number;
  rateHz: number;
}

export interface LiveReset {
  /** 'time-backwards': a time more than the threshold behind; 'new-session': a restarted server. */
  reason: 'time-backwards' | 'new-session';
  fromNs?: Time;
  toNs?: Time;
  /** Resets so far, this one included. */
  resets: number;
  /** Queued messages of the old timeline thrown away. */
  discarded: number;
}

export interface LiveServerInfo {
  name: string;
  capabilities: readonly string[];
  supportedEncodings?: readonly string[];
  metadata?: Readonly<Record<string, string>>;
  sessionId?: string;
}

export interface LiveStats {
  state: LiveState;
  /** Successful connections (1 + reconnections that got through). */
  connects: number;
  reconnectAttempts: number;
  resets: number;
  received: number;
  dropped: number;
  decodeErrors: number;
  discardedOnReset: number;
  receivedBytes: number;
  queued: number;
  queuedBytes: number;
  assetsInFlight: number;
  topics: (LiveTopicStats & { queued: number })[];
}

export interface LiveClientEvents extends Record<string, unknown> {
  state: LiveStateChange;
  status: LiveStatus;
  /** After every advertise and unadvertise: the topics now on offer. */
  advertise: { topics: LiveTopic[] };
  /** Clear TF and scene state: the next drained messages start a new timeline. */
  reset: LiveReset;
  /** The queue went from empty to non-empty: worth a frame (repaint on demand). */
  data: { queued: number };
}
