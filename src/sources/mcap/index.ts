// MCAP recordings: open from bytes, File/Blob or URL; list channels; read messages.

export { openMcap, toByteSource, type McapInput, type OpenMcapOptions } from './open.js';
export type { McapChannel, McapMessage, McapProblem, McapRecording, McapSchema, ReadMessagesOptions, TopicSummary } from './types.js';
export { memorySource, blobSource, type ByteSource } from './byte-source.js';
export { urlSource, type UrlSourceOptions } from './url-source.js';
export { cachedSource, type BlockCacheOptions, type CachedByteSource } from './block-cache.js';
export { McapFormatError, ByteSourceError } from './errors.js';
export { DEFAULT_MAX_RECORD_BYTES } from './record-checks.js';
export { IndexUnusable } from './indexed.js';
export { defaultDecompressHandlers } from './decompress.js';
