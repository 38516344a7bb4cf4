// Makes a compressedDepth PNG stream decodable, or says exactly why it cannot be.
//
// Depth publishers are not always careful with the start of the stream. Some send the PNG
// without its 8-byte signature, some start at the IHDR chunk's type ('IHDR', length gone too),
// some leave a transport header in front of it. And because the canonical decoder drops the
// first 12 bytes of any compressedDepth payload that does not start with a PNG signature (it
// takes them for compressed_depth_image_transport's config header), a bare PNG without its
// signature reaches us cut 4 bytes into IHDR's data: the width is gone, the rest is intact.
//
// The repair touches the stream's start only. A lost width is taken only when IHDR's own CRC
// (over the chunk type and all 13 data bytes) confirms it; every other chunk's CRC is checked
// when the stream is decoded. After the repair every chunk is walked, so a truncated stream is
// refused here with the chunk and byte where it ends, not with a zlib error later.

const SIGNATURE = Uint8Array.of(0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a);
const IHDR = Uint8Array.of(0x49, 0x48, 0x44, 0x52);
const IHDR_LENGTH = 13;
/** How far into the stream a signature or an IHDR chunk is looked for. */
const SEARCH_BYTES = 64;
/** A lost IHDR width is searched over widths below 2^this (65536 pixels). */
const GUESSED_WIDTH_BITS = 16;

export type PngRepair =
  | {
    ok: true;
    png: Uint8Array;
    /** What was repaired, for status text; absent when nothing was. */
    repair?: string;
    /**
     * How many bytes of the stream's start were missing and rebuilt (0: none). Over 12, the
     * stream began inside IHDR's data, so 12 bytes taken off it as a config header were PNG.
     */
    rebuiltBytes: number;
  }
  | { ok: false; reason: string };

let crcTable: Uint32Array | undefined;

/** CRC-32 (ISO 3309, as PNG uses it) of `bytes`. */
export function crc32(bytes: Uint8Array): number {
  if (!crcTable) {
    crcTable = new Uint32Array(256);
    for (let n = 0; n < 256; n++) {
      let c = n;
      for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
      crcTable[n] = c >>> 0;
    }
  }
  let c = 0xffffffff;
  for (let i = 0; i < bytes.length; i++) c = crcTable[(c ^ bytes[i]) & 0xff] ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}

const u32 = (b: Uint8Array, at: number): number => ((b[at] << 24) | (b[at + 1] << 16) | (b[at + 2] << 8) | b[at + 3]) >>> 0;

function indexOf(haystack: Uint8Array, needle: Uint8Array, limit: number): number {
  const end = Math.min(haystack.length - needle.length, limit);
  outer: for (let i = 0; i <= end; i++) {
    for (let j = 0; j < needle.length; j++) if (haystack[i + j] !== needle[j]) continue outer;
    return i;
  }
  return -1;
}

function concat(...parts: Uint8Array[]): Uint8Array {
  const out = new Uint8Array(parts.reduce((n, p) => n + p.length, 0));
  let at = 0;
  for (const p of parts) {
    out.set(p, at);
    at += p.length;
  }
  return out;
}

/** A well-formed stream start: signature + IHDR length + the chunk from its type on. */
const rebuilt = (fromType: Uint8Array): Uint8Array => concat(SIGNATURE, Uint8Array.of(0, 0, 0, IHDR_LENGTH), fromType);

const isChunkType = (b: Uint8Array, at: number): boolean => {
  for (let i = at; i < at + 4; i++) {
    const c = b[i] | 0x20; // letters of either case
    if (i >= b.length || c < 0x61 || c > 0x7a) return false;
  }
  return true;
};

/**
 * The stream was cut `cut` bytes (1-4) into IHDR's data, inside the width. Tries every width
 * below 2^GUESSED_WIDTH_BITS that agrees with the width bytes still there, and keeps the one
 * IHDR's CRC confirms. CRC-32 is affine over GF(2) for messages of one length, so the CRC of
 * each candidate is the CRC with the lost bits zero XOR one precomputed term per lost bit set.
 */
function rebuildLostWidth(data: Uint8Array, cut: number): Uint8Array | undefined {
  const lowBits = 8 * (4 - cut); // width bits still present, the low-order ones
  const storedCrc = u32(data, IHDR_LENGTH - cut);
  const chunk = new Uint8Array(4 + IHDR_LENGTH); // 'IHDR' + its 13 data bytes
  chunk.set(IHDR, 0);
  chunk.set(data.subarray(0, IHDR_LENGTH - cut), 4 + cut);
  const kept = u32(chunk, 4);
  const lostBits = Math.max(0, Math.min(8 * cut, GUESSED_WIDTH_BITS - lowBits));
  const base = crc32(chunk) | 0;
  const terms = new Int32Array(lostBits);
  for (let j = 0; j < lostBits; j++) {
    const at = 7 - ((lowBits + j) >> 3);
    const mask = 1 << ((lowBits + j) & 7);
    chunk[at] ^= mask;
    terms[j] = crc32(chunk) ^ base;
    chunk[at] ^= mask;
  }
  // Visit the lost bits' values in Gray-code order: one bit, so one term, changes per step.
  // CRC-32 is a bijection on any 4-byte window, so at most one width fits.
  const target = storedCrc | 0;
  for (let i = 0, lost = 0, crc = base; i < 2 ** lostBits; i++) {
    if (i > 0) {
      const j = 31 - Math.clz32(i & -i);
      lost ^= 1 << j;
      crc ^= terms[j];
    }
    const width = kept + lost * 2 ** lowBits;
    if (crc !== target || width === 0) continue;
    new DataView(chunk.buffer).setUint32(4, width);
    return rebuilt(concat(chunk, data.subarray(IHDR_LENGTH - cut)));
  }
  return undefined;
}

/** Walks every chunk; a reason when the stream ends inside one or before IEND. */
function truncation(png: Uint8Array): string | undefined {
  let at = SIGNATURE.length;
  let last = 'the signature';
  while (at < png.length) {
    if (at + 8 > png.length) return `the PNG is truncated: ${png.length - at} stray bytes after ${last}, no IEND`;
    const length = u32(png, at);
    const type = String.fromCharCode(...png.subarray(at + 4, at + 8));
    if (!isChunkType(png, at + 4)) return `the PNG is corrupt: no chunk type at byte ${at + 4} (after ${last})`;
    const end = at + 12 + length;
    if (end > png.length) {
      return `the PNG is truncated: chunk ${type} at byte ${at} declares ${length} bytes, ${Math.max(0, png.length - at - 12)} remain`;
    }
    if (type === 'IEND') return undefined;
    last = `chunk ${type}`;
    at = end;
  }
  return `the PNG is truncated: it ends after ${last} at byte ${at}, with no IEND`;
}

function located(data: Uint8Array): PngRepair {
  const sig = indexOf(data, SIGNATURE, SEARCH_BYTES);
  if (sig === 0) return { ok: true, png: data, rebuiltBytes: 0 };
  if (sig > 0) return { ok: true, png: data.subarray(sig), repair: `skipped ${sig} bytes before the PNG signature`, rebuiltBytes: 0 };
  const ihdr = indexOf(data, IHDR, SEARCH_BYTES);
  if (ihdr >= 0) {
    const fromType = data.subarray(ihdr);
    const lengthThere = ihdr >= 4 && u32(data, ihdr - 4) === IHDR_LENGTH;
    const what = ihdr === 4 && lengthThere ? 'the missing PNG signature'
      : ihdr === 0 ? 'the missing PNG signature and IHDR length'
        : `a damaged PNG signature (${ihdr} bytes before IHDR)`;
    return { ok: true, png: rebuilt(fromType), repair: `restored ${what}`, rebuiltBytes: Math.max(0, 12 - ihdr) };
  }
  // Cut inside IHDR's width: the chunk's CRC then sits at 13 - cut, the next chunk's type 8 later.
  for (let cut = 1; cut <= 4; cut++) {
    if (!isChunkType(data, IHDR_LENGTH - cut + 8)) continue;
    const png = rebuildLostWidth(data, cut);
    const rebuiltBytes = 16 + cut;
    if (png) return { ok: true, png, repair: `restored the PNG's first ${rebuiltBytes} bytes (width confirmed by IHDR's CRC)`, rebuiltBytes };
  }
  return { ok: false, reason: `no PNG signature or IHDR chunk in the first ${SEARCH_BYTES} bytes (starts ${hex(data)})` };
}

const hex = (b: Uint8Array): string =>
  Array.from(b.subarray(0, 8), (x) => x.toString(16).padStart(2, '0')).join(' ') || 'empty';

/**
 * Returns a PNG stream that starts with its signature and IHDR and runs complete to IEND —
 * `data` itself when it already does — or the reason it cannot be made one.
 */
export function repairPng(data: Uint8Array): PngRepair {
  if (data.length === 0) return { ok: false, reason: 'the PNG stream is empty' };
  const found = located(data);
  if (!found.ok) return found;
  const { png } = found;
  if (u32(png, 8) !== IHDR_LENGTH || indexOf(png.subarray(12, 16), IHDR, 0) !== 0) {
    return { ok: false, reason: 'the PNG does not start with an IHDR chunk' };
  }
  const bad = truncation(png);
  return bad ? { ok: false, reason: bad } : found;
}
