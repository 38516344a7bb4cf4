// The player's only view of data: time-ordered decoded messages over a time range. Kept this
// small so an MCAP recording (decode seam on top of `readMessages`) or a live buffer can be
// adapted to it without core/player importing sources/, the GPU or the DOM.

import type { CanonicalMessage, Time } from '../messages/index.js';

/** One decoded message at the time the player schedules it by (log/ingest time, ns). */
export interface TimedMessage {
  topic: string;
  /** Ingest (log) time: the clock playback, caching and entity lifetimes run on. */
  logTime: Time;
  message: CanonicalMessage;
}

export interface MessageRangeQuery {
  topics: readonly string[];
  /** Inclusive bounds, ns. */
  startNs: Time;
  endNs: Time;
}

export interface MessageSource {
  /** Undefined when the source holds no messages. */
  readonly timeRange: { startNs: Time; endNs: Time } | undefined;
  /** Messages with startNs <= logTime <= endNs, in non-decreasing logTime order. */
  readMessages(query: MessageRangeQuery): AsyncIterable<TimedMessage>;
}
