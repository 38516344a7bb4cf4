// Opening a recording from any input: bytes, a File/Blob, a URL, or a custom ByteSource.
// Indexed reading is tried first; a file with no index or a broken summary is read in order.

import type { DecompressHandlers } from '@mcap/core';
import { cachedSource, type BlockCacheOptions } from './block-cache.js';
import { blobSource, memorySource, type ByteSource } from './byte-source.js';
import { defaultDecompressHandlers, guardDecompressHandlers } from './decompress.js';
import { errorMessage } from './errors.js';
import { IndexUnusable, openIndexed } from './indexed.js';
import { DEFAULT_MAX_RECORD_BYTES } from './record-checks.js';
import { openStreamed } from './streamed.js';
import type { McapProblem, McapRecording } from './types.js';
import { urlSource, type UrlSourceOptions } from './url-source.js';

export type McapInput = ArrayBuffer | ArrayBufferView | Blob | URL | string | ByteSource;

export interface OpenMcapOptions {
  /** Largest record, chunk or uncompressed chunk accepted, in bytes (default 512 MiB). */
  maxRecordBytes?: number;
  /** 'auto' (default): indexed if the summary is usable, otherwise streamed. */
  mode?: 'auto' | 'indexed' | 'streamed';
  /** Added to (or replacing) the built-in zstd and lz4 handlers. */
  decompressHandlers?: DecompressHandlers;
  /** Check chunk and attachment CRCs (default true). */
  validateCrcs?: boolean;
  /** For URL inputs. */
  url?: UrlSourceOptions;
  /** Block cache for URL and Blob inputs. */
  cache?: BlockCacheOptions;
  /**
   * Progress of the one pass a file without a usable index needs at open (bytes read, total);
   * an indexed open only reads the summary and does not report.
   */
  onProgress?: (bytesRead: number, totalBytes: number) => void;
}

function isByteSource(x: unknown): x is ByteSource {
  return typeof x === 'object' && x !== null && typeof (x as ByteSource).read === 'function' && typeof (x as ByteSource).size === 'function';
}

export function toByteSource(input: McapInput, options: OpenMcapOptions = {}): ByteSource {
  if (isByteSource(input)) return input;
  if (typeof input === 'string' || input instanceof URL) return cachedSource(urlSource(input, options.url), options.cache);
  if (typeof Blob !== 'undefined' && input instanceof Blob) return cachedSource(blobSource(input), options.cache);
  if (input instanceof ArrayBuffer || ArrayBuffer.isView(input)) return memorySource(input);
  throw new TypeError('openMcap: expected bytes, a Blob/File, a URL or a ByteSource');
}

export async function openMcap(input: McapInput, options: OpenMcapOptions = {}): Promise<McapRecording> {
  const source = toByteSource(input, options);
  const cap = options.maxRecordBytes ?? DEFAULT_MAX_RECORD_BYTES;
  const decompressHandlers = guardDecompressHandlers({ ...defaultDecompressHandlers(), ...options.decompressHandlers }, cap);
  const readerOptions = { cap, decompressHandlers, validateCrcs: options.validateCrcs ?? true };
  const size = await source.size();
  const problems: McapProblem[] = [];
  const mode = options.mode ?? 'auto';

  if (mode !== 'streamed') {
    try {
      return await openIndexed(source, size, readerOptions, problems);
    } catch (e) {
      if (!(e instanceof IndexUnusable) || mode === 'indexed') throw e;
      problems.push({ severity: 'warning', message: `the index cannot be used (${errorMessage(e)}); reading the file front to back instead` });
    }
  }
  return openStreamed(source, size, readerOptions, problems, options.onProgress);
}
