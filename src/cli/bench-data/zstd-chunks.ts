// zstd chunk compression for written recordings (the wasm build: fast, Node only), timed.

import zstd from '@foxglove/wasm-zstd';
import { performance } from 'node:perf_hooks';

export interface TimedCompressor {
  compress: (data: Uint8Array) => { compression: string; compressedData: Uint8Array };
  /** Milliseconds spent compressing and chunks compressed so far. */
  readonly ms: number;
  readonly chunks: number;
}

export async function zstdChunks(level = 3): Promise<TimedCompressor> {
  await zstd.isLoaded;
  let ms = 0, chunks = 0;
  return {
    get ms() { return ms; },
    get chunks() { return chunks; },
    compress: (data) => {
      const t0 = performance.now();
      const compressedData = new Uint8Array(zstd.compress(data, level));
      ms += performance.now() - t0;
      chunks++;
      return { compression: 'zstd', compressedData };
    },
  };
}

/** The wasm zstd decoder as an openMcap decompress handler, to compare with the default (fzstd, pure JS). */
export async function wasmZstdHandler(): Promise<(data: Uint8Array, size: bigint) => Uint8Array> {
  await zstd.isLoaded;
  return (data, size) => new Uint8Array(zstd.decompress(data, Number(size)));
}
