// The IReadable handed to McapIndexedReader. Every read is bounds-checked against the file
// and the cap before anything is allocated, and reads of known chunk records are checked
// with checkChunkPrefix before the library decompresses them (so an absurd uncompressed size
// is refused with the chunk's byte offset rather than attempted).

import type { IReadable } from '@mcap/core';
import type { ByteSource } from './byte-source.js';
import { McapFormatError } from './errors.js';
import { checkChunkPrefix } from './record-checks.js';

export class GuardedReadable implements IReadable {
  /** Start offsets of chunk records listed in the summary. */
  chunkOffsets = new Set<number>();
  /** The most recent chunk read, to attribute errors the library raises while decoding it. */
  lastChunkOffset: number | undefined;

  constructor(
    private readonly source: ByteSource,
    private readonly fileSize: number,
    private readonly cap: number,
  ) {}

  async size(): Promise<bigint> {
    return BigInt(this.fileSize);
  }

  async read(offset: bigint, length: bigint): Promise<Uint8Array> {
    const at = Number(offset);
    if (offset + length > BigInt(this.fileSize)) {
      throw new McapFormatError(at,
        `unexpected end of file: a read of ${length} bytes runs past the end of the ${this.fileSize}-byte file (truncated, or a corrupt length or offset in the index)`);
    }
    if (length > BigInt(this.cap)) {
      throw new McapFormatError(at, `a read of ${length} bytes is beyond the cap of ${this.cap} bytes`);
    }
    const bytes = await this.source.read(at, Number(length));
    if (this.chunkOffsets.has(at)) {
      checkChunkPrefix(bytes, at, this.cap);
      this.lastChunkOffset = at;
    }
    return bytes;
  }
}
