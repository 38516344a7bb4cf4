// Length checks made on raw record bytes before @mcap/core parses them. The library trusts
// declared lengths: a record or chunk claiming terabytes would make it wait for data forever
// (streaming) or try to allocate it (decompression). We refuse such records first, naming
// their byte offset.

import { Opcode } from '@mcap/core';
import { McapFormatError } from './errors.js';

export const DEFAULT_MAX_RECORD_BYTES = 512 * 1024 * 1024;

/** opcode + u64 content length */
export const RECORD_HEADER_BYTES = 9;

// Record names as the MCAP specification spells them, by opcode.
const OPCODE_NAMES = ['', 'Header', 'Footer', 'Schema', 'Channel', 'Message', 'Chunk', 'MessageIndex', 'ChunkIndex',
  'Attachment', 'AttachmentIndex', 'Statistics', 'Metadata', 'MetadataIndex', 'SummaryOffset', 'DataEnd'];

export function opcodeName(opcode: number): string {
  return OPCODE_NAMES[opcode] || `unknown opcode 0x${opcode.toString(16).padStart(2, '0')}`;
}

function mib(n: number | bigint): string {
  const x = Number(n);
  return x < 1048576 ? `${x} bytes` : `${(x / 1048576).toFixed(1)} MiB`;
}

/**
 * A top-level record's declared content length against what is left of the file and the cap.
 * `remaining` counts the bytes after the 9-byte record header.
 */
export function checkRecordLength(offset: number, opcode: number, length: bigint, remaining: number, cap: number): number {
  const what = `${opcodeName(opcode)} record`;
  if (length > BigInt(remaining)) {
    // All ones is what a writer leaves when it dies before closing the record.
    const hint = length === 0xffff_ffff_ffff_ffffn ? 'a record the writer never closed' : 'the file is truncated or the length is corrupt';
    throw new McapFormatError(offset,
      `unexpected end of file: the ${what} declares ${length} content bytes but only ${remaining} remain (${hint})`);
  }
  if (length > BigInt(cap)) {
    throw new McapFormatError(offset, `the ${what} declares ${length} bytes, beyond the cap of ${mib(cap)} on one record`);
  }
  return Number(length);
}

export interface ChunkPrefix {
  uncompressedSize: number;
  compression: string;
  /** Bytes of (compressed) records that follow the prefix. */
  recordsLength: number;
}

/**
 * Parses and checks a Chunk record's fixed prefix (times, sizes, compression name) from the
 * record's bytes (`bytes[0]` is the opcode at file offset `offset`).
 */
export function checkChunkPrefix(bytes: Uint8Array, offset: number, cap: number): ChunkPrefix {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const fail = (why: string): never => { throw new McapFormatError(offset, `Chunk record ${why}`); };
  if (bytes.byteLength < RECORD_HEADER_BYTES + 32) fail('is too short for its fixed fields');
  if (view.getUint8(0) !== Opcode.CHUNK) fail(`expected, found ${opcodeName(view.getUint8(0))}`);
  const contentLength = view.getBigUint64(1, true);
  const uncompressed = view.getBigUint64(RECORD_HEADER_BYTES + 16, true);
  if (uncompressed > BigInt(cap)) {
    fail(`declares an uncompressed size of ${uncompressed} bytes, beyond the cap of ${mib(cap)}`);
  }
  const nameLength = view.getUint32(RECORD_HEADER_BYTES + 28, true);
  const prefixLength = 28 + 4 + nameLength + 8;
  if (BigInt(prefixLength) > contentLength || bytes.byteLength < RECORD_HEADER_BYTES + prefixLength) {
    fail(`compression name of ${nameLength} bytes runs past the record`);
  }
  const compression = new TextDecoder().decode(bytes.subarray(RECORD_HEADER_BYTES + 32, RECORD_HEADER_BYTES + 32 + nameLength));
  const recordsLength = view.getBigUint64(RECORD_HEADER_BYTES + 32 + nameLength, true);
  if (recordsLength > contentLength - BigInt(prefixLength)) {
    fail(`declares ${recordsLength} bytes of records but holds only ${contentLength - BigInt(prefixLength)}`);
  }
  if (compression === '' && recordsLength !== uncompressed) {
    fail(`is uncompressed but its records length ${recordsLength} differs from its uncompressed size ${uncompressed}`);
  }
  return { uncompressedSize: Number(uncompressed), compression, recordsLength: Number(recordsLength) };
}

/** Bytes of the chunk prefix needed by checkChunkPrefix, for a compression name of `nameLength`. */
export function chunkPrefixBytes(nameLength: number): number {
  return RECORD_HEADER_BYTES + 32 + nameLength + 8;
}
