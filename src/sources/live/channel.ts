// An advertised channel in the decode seam's terms. The protocol sends every schema as a
// string: text for ROS and JSON schemas, base64 for binary ones (a protobuf FileDescriptorSet),
// while the decoders take the schema as bytes, exactly as an MCAP Schema record holds them.
// Old servers omit schemaEncoding; it follows from the message encoding then.

import type { Channel } from '@foxglove/ws-protocol';
import { base64ToBytes } from '../decode/json.js';
import type { ChannelDescription } from '../decode/types.js';

const DEFAULT_SCHEMA_ENCODING: Record<string, string> = {
  ros1: 'ros1msg', cdr: 'ros2msg', protobuf: 'protobuf', flatbuffer: 'flatbuffer', json: 'jsonschema',
};
const BINARY_SCHEMAS = new Set(['protobuf', 'flatbuffer']);
const encoder = new TextEncoder();

export interface DescribedChannel {
  description: ChannelDescription;
  /** Set when the advertisement itself is unusable (a schema that is not base64). */
  problem?: string;
}

export function describeChannel(ch: Channel): DescribedChannel {
  const schemaless = ch.encoding === 'json' && ch.schema === '';
  const schemaEncoding = schemaless ? '' : ch.schemaEncoding ?? DEFAULT_SCHEMA_ENCODING[ch.encoding] ?? '';
  const description: ChannelDescription = {
    topic: ch.topic, messageEncoding: ch.encoding, schemaName: ch.schemaName, schemaEncoding, schema: undefined,
  };
  if (schemaless) return { description };
  if (!BINARY_SCHEMAS.has(schemaEncoding)) {
    description.schema = { data: encoder.encode(ch.schema) };
    return { description };
  }
  try {
    description.schema = { data: base64ToBytes(ch.schema) };
    return { description };
  } catch {
    return { description, problem: `${ch.topic}: the ${schemaEncoding} schema of ${ch.schemaName} is not valid base64` };
  }
}
