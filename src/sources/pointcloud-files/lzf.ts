// LZF decompression (liblzf's format, as PCL writes `DATA binary_compressed`). A control byte
// below 32 starts a run of ctrl + 1 literal bytes; otherwise its top 3 bits are a length (7:
// one more length byte follows) and its low 5 bits, with the next byte, a distance back into
// the output; the copy is len + 2 bytes and may overlap what it writes.

/** Inflates `src` to exactly `outLength` bytes; throws on corrupt or short input. */
export function lzfDecompress(src: Uint8Array, outLength: number): Uint8Array {
  const out = new Uint8Array(outLength);
  let ip = 0, op = 0;
  const n = src.length;
  while (ip < n) {
    const ctrl = src[ip++];
    if (ctrl < 32) {
      const len = ctrl + 1;
      if (ip + len > n) throw new Error(`LZF literal run of ${len} bytes at input byte ${ip - 1} passes the end of the input`);
      if (op + len > outLength) throw new Error(`LZF data inflates past the stated ${outLength} bytes`);
      out.set(src.subarray(ip, ip + len), op);
      ip += len;
      op += len;
      continue;
    }
    let len = ctrl >> 5;
    if (len === 7) {
      if (ip >= n) throw new Error('LZF data ends inside a back reference');
      len += src[ip++];
    }
    if (ip >= n) throw new Error('LZF data ends inside a back reference');
    const ref = op - ((ctrl & 0x1f) << 8) - 1 - src[ip++];
    len += 2;
    if (ref < 0) throw new Error(`LZF back reference at input byte ${ip - 2} points before the start of the output`);
    if (op + len > outLength) throw new Error(`LZF data inflates past the stated ${outLength} bytes`);
    for (let k = 0; k < len; k++) out[op + k] = out[ref + k];
    op += len;
  }
  if (op !== outLength) throw new Error(`LZF data inflates to ${op} bytes, not the stated ${outLength}`);
  return out;
}
