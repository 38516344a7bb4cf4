// Which library decodes a channel, chosen by (message encoding, schema encoding, schema name).
// A factory may be registered for one schema name (a special-cased type) or for every name of
// its encodings; the more specific one wins.

import { cdrDecoders } from './cdr.js';
import { jsonDecoders } from './json.js';
import { protobufDecoders } from './protobuf.js';
import { ros1Decoders } from './ros1.js';
import type { DecoderFactory, RawDecoder } from './types.js';

const key = (messageEncoding: string, schemaEncoding: string, schemaName = '*') => `${messageEncoding}\0${schemaEncoding}\0${schemaName}`;

export class DecoderRegistry {
  private readonly factories = new Map<string, DecoderFactory>();

  register(factory: DecoderFactory, options: { schemaName?: string } = {}): this {
    for (const enc of factory.schemaEncodings) this.factories.set(key(factory.messageEncoding, enc, options.schemaName), factory);
    return this;
  }

  /** Builds the raw decoder for a channel, or says why there is none. Never throws. */
  build(messageEncoding: string, schemaEncoding: string, schemaName: string, schemaData: Uint8Array): RawDecoder | { reason: string } {
    const factory = this.factories.get(key(messageEncoding, schemaEncoding, schemaName))
      ?? this.factories.get(key(messageEncoding, schemaEncoding));
    if (!factory) {
      const known = [...new Set([...this.factories.keys()].map((k) => k.split('\0').slice(0, 2).join('/')))].join(', ');
      return { reason: `no decoder for message encoding '${messageEncoding}' with schema encoding '${schemaEncoding || 'none'}' (known: ${known})` };
    }
    try {
      return factory.create(schemaName, schemaEncoding, schemaData);
    } catch (e) {
      return { reason: `the ${schemaEncoding || messageEncoding} schema of ${schemaName || 'the channel'} could not be parsed: ${e instanceof Error ? e.message : String(e)}` };
    }
  }
}

/** ros1 (ros1msg), cdr (ros2msg, ros2idl), protobuf (FileDescriptorSet), json (jsonschema or none). */
export function defaultDecoderRegistry(): DecoderRegistry {
  return new DecoderRegistry().register(ros1Decoders).register(cdrDecoders).register(protobufDecoders).register(jsonDecoders);
}
