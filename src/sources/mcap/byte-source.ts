// Random-access byte sources an MCAP can be read from. Everything downstream only needs
// `size()` and `read(offset, length)`, so memory, File/Blob and HTTP ranges look the same.

import { ByteSourceError } from './errors.js';

export interface ByteSource {
  /** Total length in bytes. */
  size(): Promise<number>;
  /**
   * Exactly `length` bytes starting at `offset`. The result may be a view of shared
   * storage: callers must not write to it.
   */
  read(offset: number, length: number): Promise<Uint8Array>;
  /** For messages: a file name or URL. */
  readonly description: string;
}

/** Bytes already in memory; reads are zero-copy views. */
export function memorySource(data: ArrayBuffer | ArrayBufferView, description = 'in-memory bytes'): ByteSource {
  const bytes = data instanceof ArrayBuffer
    ? new Uint8Array(data)
    : new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
  return {
    description,
    size: async () => bytes.byteLength,
    read: async (offset, length) => {
      checkRange(offset, length, bytes.byteLength, description);
      return bytes.subarray(offset, offset + length);
    },
  };
}

/** A Blob or File (drag-and-drop, file picker): each read slices, nothing is loaded up front. */
export function blobSource(blob: Blob, description?: string): ByteSource {
  const name = description ?? ((blob as { name?: string }).name || 'blob');
  return {
    description: name,
    size: async () => blob.size,
    read: async (offset, length) => {
      checkRange(offset, length, blob.size, name);
      return new Uint8Array(await blob.slice(offset, offset + length).arrayBuffer());
    },
  };
}

export function checkRange(offset: number, length: number, size: number, description: string): void {
  if (!Number.isSafeInteger(offset) || !Number.isSafeInteger(length) || offset < 0 || length < 0 || offset + length > size) {
    throw new ByteSourceError(`read of ${length} bytes at offset ${offset} is outside ${description} (${size} bytes)`);
  }
}
