// Node file I/O for the data-path benchmark: a ByteSource over a file on disk (positional
// reads, nothing loaded up front, every byte read counted) and an IWritable that appends to a
// file, so a recording larger than memory can be written and read back.

import { open, type FileHandle } from 'node:fs/promises';
import type { IWritable } from '@mcap/core';
import { checkRange, type ByteSource } from '../../sources/mcap/byte-source.js';

export interface FileByteSource extends ByteSource {
  /** Bytes handed out by read() since open (or the last resetCounters()). */
  readonly bytesRead: number;
  readonly reads: number;
  resetCounters(): void;
  close(): Promise<void>;
}

export async function fileSource(path: string): Promise<FileByteSource> {
  const fh: FileHandle = await open(path, 'r');
  const size = (await fh.stat()).size;
  let bytesRead = 0;
  let reads = 0;
  return {
    description: path,
    get bytesRead() { return bytesRead; },
    get reads() { return reads; },
    resetCounters() { bytesRead = 0; reads = 0; },
    size: async () => size,
    async read(offset, length) {
      checkRange(offset, length, size, path);
      const out = new Uint8Array(length);
      let at = 0;
      while (at < length) {
        const { bytesRead: n } = await fh.read(out, at, length - at, offset + at);
        if (n === 0) throw new Error(`${path}: short read at offset ${offset + at} (the file shrank?)`);
        at += n;
      }
      bytesRead += length;
      reads++;
      return out;
    },
    close: () => fh.close(),
  };
}

export interface FileWritable extends IWritable {
  close(): Promise<void>;
}

/** Appends every write to `path` (created or truncated); the writer may reuse its buffers after the await. */
export async function fileWritable(path: string): Promise<FileWritable> {
  const fh = await open(path, 'w');
  let length = 0;
  return {
    position: () => BigInt(length),
    async write(buffer: Uint8Array) {
      let at = 0;
      while (at < buffer.byteLength) {
        const { bytesWritten } = await fh.write(buffer, at, buffer.byteLength - at, length + at);
        at += bytesWritten;
      }
      length += buffer.byteLength;
    },
    close: () => fh.close(),
  };
}
