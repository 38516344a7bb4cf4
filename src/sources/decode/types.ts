// The decode seam's vocabulary. A channel is described by its encodings and schema, whether
// it comes from an MCAP file or a live WebSocket advertisement.

import type { CanonicalMessage } from '../../core/messages/index.js';

export interface ChannelDescription {
  topic: string;
  /** 'ros1', 'cdr', 'protobuf', 'json'. */
  messageEncoding: string;
  schemaName: string;
  /** 'ros1msg', 'ros2msg', 'ros2idl', 'protobuf', 'jsonschema', or '' when schemaless. */
  schemaEncoding: string;
  schema?: { data: Uint8Array } | undefined;
}

/** Wire bytes to the decoding library's plain object. Throws on malformed input. */
export type RawDecoder = (data: Uint8Array) => unknown;

export interface DecoderFactory {
  messageEncoding: string;
  schemaEncodings: readonly string[];
  /** Parses the schema once; the returned function decodes each message. */
  create(schemaName: string, schemaEncoding: string, schemaData: Uint8Array): RawDecoder;
}

export type DecodeResult =
  | { status: 'ok'; message: CanonicalMessage }
  /** The channel has no decoder or no canonical form: every message of it gets this. */
  | { status: 'skipped'; reason: string }
  /** This one message failed (truncated payload, values that contradict each other, ...). */
  | { status: 'error'; reason: string };
