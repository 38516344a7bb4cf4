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
        const r = decoder.decode(
          { topic: m.topic, messageEncoding: m.channel.messageEncoding, schemaName: m.channel.schemaName, schemaEncoding: m.channel.schemaEncoding, schema: m.channel.schema },
          m.data,
        );
        if (r.status === 'ok') yield { topic: m.topic, logTime: m.logTime, message: r.message };
        else if (r.status === 'error') opts.onError?.(m.topic, r.reason);
      }
    },
  };
}
