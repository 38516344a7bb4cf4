// Aligned-block LRU cache in front of a slow source (HTTP, Blob). The indexed reader asks for
// many small pieces (a chunk, then its message indexes right after it); rounding them to
// blocks turns hundreds of tiny range requests into a few, within a fixed byte budget.

import type { ByteSource } from './byte-source.js';
import { checkRange } from './byte-source.js';

export interface BlockCacheOptions {
  /** Bytes per block (default 256 KiB). Reads larger than two blocks bypass the cache. */
  blockSize?: number;
  /** Most bytes held (default 16 MiB); the least recently used blocks go first. */
  budgetBytes?: number;
}

export interface CachedByteSource extends ByteSource {
  /** Bytes currently held, for the stats panel. */
  readonly cachedBytes: number;
}

export function cachedSource(inner: ByteSource, options: BlockCacheOptions = {}): CachedByteSource {
  const blockSize = options.blockSize ?? 256 * 1024;
  const budget = options.budgetBytes ?? 16 * 1024 * 1024;
  const blocks = new Map<number, Uint8Array>(); // insertion order = recency order
  const pending = new Map<number, Promise<Uint8Array>>();
  let held = 0;
  let size: number | undefined;

  const getSize = async () => (size ??= await inner.size());

  async function block(index: number): Promise<Uint8Array> {
    const hit = blocks.get(index);
    if (hit) {
      blocks.delete(index);
      blocks.set(index, hit);
      return hit;
    }
    let p = pending.get(index);
    if (!p) {
      p = (async () => {
        const total = await getSize();
        const start = index * blockSize;
        const bytes = await inner.read(start, Math.min(blockSize, total - start));
        blocks.set(index, bytes);
        held += bytes.byteLength;
        for (const [k, v] of blocks) {
          if (held <= budget) break;
          blocks.delete(k);
          held -= v.byteLength;
        }
        return bytes;
      })().finally(() => pending.delete(index));
      pending.set(index, p);
    }
    return p;
  }

  return {
    description: inner.description,
    get cachedBytes() { return held; },
    size: getSize,
    async read(offset, length) {
      checkRange(offset, length, await getSize(), inner.description);
      if (length === 0) return new Uint8Array(0);
      if (length > 2 * blockSize) return inner.read(offset, length);
      const first = Math.floor(offset / blockSize);
      const last = Math.floor((offset + length - 1) / blockSize);
      if (first === last) {
        const b = await block(first);
        const at = offset - first * blockSize;
        return b.subarray(at, at + length);
      }
      const out = new Uint8Array(length);
      const parts = await Promise.all(Array.from({ length: last - first + 1 }, (_, i) => block(first + i)));
      parts.forEach((b, i) => {
        const blockStart = (first + i) * blockSize;
        const from = Math.max(offset, blockStart) - blockStart;
        const to = Math.min(offset + length, blockStart + b.byteLength) - blockStart;
        out.set(b.subarray(from, to), blockStart + from - offset);
      });
      return out;
    },
  };
}
