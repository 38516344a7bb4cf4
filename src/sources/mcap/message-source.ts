import type { MessageSource, TimedMessage } from '../../core/player/source';
import { MessageDecoder } from '../decode/index';
import type { McapRecording } from './types';

// A recording seen by the player: time-ordered canonical messages. Wire bytes stop here;
// messages that decode to nothing canonical are skipped (the decoder lists why), and a
// message that fails to decode is reported to `onError` and skipped, never thrown.

export function recordingMessageSource(
  recording: McapRecording,
  opts: { decoder?: MessageDecoder; onError?: (topic: string, reason: string) => void } = {},
): MessageSource & { decoder: MessageDecoder } {
  const decoder = opts.decoder ?? new MessageDecoder();
  return {
    decoder,
    timeRange: recording.timeRange,
    async *readMessages({ topics, startNs, endNs }): AsyncIterable<TimedMessage> {
      for await (const m of recording.readMessages({ topics, startNs, endNs })) {
        // The channel object itself is the decoder's cache key: one schema parse per channel.
        const r = decoder.decode(m.channel, m.data);
        if (r.status === 'ok') yield { topic: m.topic, logTime: m.logTime, message: r.message };
        else if (r.status === 'error') opts.onError?.(m.topic, r.reason);
      }
    },
  };
}
