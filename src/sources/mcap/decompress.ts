// Chunk decompression. We use the pure-JS fzstd and lz4js rather than the @foxglove/wasm-*
// packages: those locate their .wasm file with `require('./x.wasm')` (a webpack convention)
// and use Node's Buffer, which a Vite bundle cannot serve without extra plugins. Pure JS works
// in the browser, a worker and Node unchanged; zstd via fzstd is fast enough for playback.
// Every handler refuses a declared size above the cap before allocating its output, and
// checks that the output has exactly the declared size.

import type { DecompressHandlers } from '@mcap/core';
import { decompress as zstdDecompress } from 'fzstd';
import lz4 from 'lz4js';

export function defaultDecompressHandlers(): DecompressHandlers {
  return {
    zstd: (data, size) => zstdDecompress(data, new Uint8Array(Number(size))),
    lz4: (data, size) => lz4.decompress(data, Number(size)),
  };
}

/** Wraps handlers with the size cap and the exact-size check. */
export function guardDecompressHandlers(handlers: DecompressHandlers, cap: number): DecompressHandlers {
  const out: DecompressHandlers = {};
  for (const [name, fn] of Object.entries(handlers)) {
    out[name] = (data, size) => {
      if (size > BigInt(cap)) {
        throw new Error(`a ${name} chunk declares ${size} uncompressed bytes, beyond the cap of ${cap}`);
      }
      const result = fn(data, size);
      if (BigInt(result.byteLength) !== size) {
        throw new Error(`a ${name} chunk decompressed to ${result.byteLength} bytes instead of the declared ${size}`);
      }
      return result;
    };
  }
  return out;
}
