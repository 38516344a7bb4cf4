// Reads an MCAP front to back without its index, through @mcap/core's McapStreamReader.
// We frame the top-level records ourselves (opcode + length) so each one is checked against
// the file size and the cap before its bytes are fetched, and so any failure names the
// byte offset of the record it happened in.

import { McapStreamReader, Opcode } from '@mcap/core';
import type { DecompressHandlers, TypedMcapRecord } from '@mcap/core';
import type { ByteSource } from './byte-source.js';
import { McapFormatError, errorMessage } from './errors.js';
import { RECORD_HEADER_BYTES, checkChunkPrefix, checkRecordLength, chunkPrefixBytes, opcodeName } from './record-checks.js';

const MAGIC_BYTES = 8;

export interface StreamOptions {
  cap: number;
  decompressHandlers: DecompressHandlers;
  validateCrcs: boolean;
  /** Read-ahead per source request (default 1 MiB). */
  windowBytes?: number;
  /** Called after each top-level record with the bytes read so far. */
  onProgress?: (bytesRead: number, totalBytes: number) => void;
}

export interface PlacedRecord {
  record: TypedMcapRecord;
  /** File offset of the top-level record it came from (the chunk, for records inside one). */
  offset: number;
}

/** Sequential reads with read-ahead, so a Blob or URL is not asked for every 9-byte header. */
class WindowReader {
  private start = 0;
  private bytes: Uint8Array = new Uint8Array(0);
  constructor(private readonly source: ByteSource, private readonly size: number, private readonly window: number) {}

  async read(offset: number, length: number): Promise<Uint8Array> {
    if (offset < this.start || offset + length > this.start + this.bytes.byteLength) {
      this.bytes = await this.source.read(offset, Math.min(this.size - offset, Math.max(length, this.window)));
      this.start = offset;
    }
    return this.bytes.subarray(offset - this.start, offset - this.start + length);
  }
}

export async function* streamRecords(source: ByteSource, size: number, options: StreamOptions): AsyncGenerator<PlacedRecord> {
  const { cap } = options;
  const win = new WindowReader(source, size, options.windowBytes ?? 1 << 20);
  const reader = new McapStreamReader({ decompressHandlers: options.decompressHandlers, validateCrcs: options.validateCrcs });

  // Feeds bytes to the library and collects what it can parse, attributing errors to `at`.
  const feed = (bytes: Uint8Array, at: number, what: string): TypedMcapRecord[] => {
    const out: TypedMcapRecord[] = [];
    try {
      reader.append(bytes);
      for (let r; (r = reader.nextRecord()); ) out.push(r);
    } catch (e) {
      throw new McapFormatError(at, `${what}: ${errorMessage(e)}`, { cause: e });
    }
    return out;
  };

  if (size < MAGIC_BYTES) throw new McapFormatError(0, `not an MCAP file: ${size} bytes is shorter than the magic`);
  feed(await win.read(0, MAGIC_BYTES), 0, 'not an MCAP file');

  let offset = MAGIC_BYTES;
  for (;;) {
    const remaining = size - offset;
    if (remaining === 0) {
      throw new McapFormatError(offset, 'unexpected end of file: the data stops after a complete record with no Footer (truncated?)');
    }
    if (remaining < RECORD_HEADER_BYTES) {
      throw new McapFormatError(offset, `unexpected end of file: ${remaining} bytes remain where a record header needs ${RECORD_HEADER_BYTES}`);
    }
    const head = await win.read(offset, RECORD_HEADER_BYTES);
    const opcode = head[0];
    const declared = new DataView(head.buffer, head.byteOffset, head.byteLength).getBigUint64(1, true);
    const length = checkRecordLength(offset, opcode, declared, remaining - RECORD_HEADER_BYTES, cap);

    if (opcode === Opcode.CHUNK) {
      const fixed = Math.min(RECORD_HEADER_BYTES + length, RECORD_HEADER_BYTES + 32);
      const start = await win.read(offset, fixed);
      const nameLength = fixed >= RECORD_HEADER_BYTES + 32 ? new DataView(start.buffer, start.byteOffset).getUint32(RECORD_HEADER_BYTES + 28, true) : 0;
      const prefix = Math.min(RECORD_HEADER_BYTES + length, chunkPrefixBytes(Math.min(nameLength, length)));
      checkChunkPrefix(await win.read(offset, prefix), offset, cap);
    }

    // The Footer is followed by the closing magic: hand the library both together.
    const isFooter = opcode === Opcode.FOOTER;
    const end = Math.min(size, offset + RECORD_HEADER_BYTES + length + (isFooter ? MAGIC_BYTES : 0));
    const records = feed(await win.read(offset, end - offset), offset, `${opcodeName(opcode)} record`);
    options.onProgress?.(end, size);
    for (const record of records) yield { record, offset };
    if (isFooter) {
      if (!reader.done()) {
        throw new McapFormatError(offset, 'unexpected end of file: the Footer is not followed by the closing magic');
      }
      if (end < size) throw new McapFormatError(end, `${size - end} unexpected bytes follow the closing magic`);
      return;
    }
    offset = end;
  }
}
