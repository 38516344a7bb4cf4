// The decode seam: wire bytes of any supported encoding to canonical messages.

export { MessageDecoder, type SkippedChannel } from './message-decoder.js';
export { DecoderRegistry, defaultDecoderRegistry } from './registry.js';
export { normalizeSchemaName } from './schema-name.js';
export { canonicalMapperFor, canonicalSchemaNames, type CanonicalMapper } from './canonical/index.js';
export { markerEntityId } from './canonical/markers.js';
export type { ChannelDescription, DecodeResult, DecoderFactory, RawDecoder } from './types.js';
