// lz4js ships no types; only the two calls we use.
declare module 'lz4js' {
  /** Decompresses one LZ4 frame into a buffer of `maxSize` bytes (trimmed to the real size). */
  export function decompress(src: Uint8Array, maxSize?: number): Uint8Array;
  /** Compresses into one LZ4 frame. */
  export function compress(src: Uint8Array, maxSize?: number): Uint8Array;
  const lz4: { decompress: typeof decompress; compress: typeof compress };
  export default lz4;
}
