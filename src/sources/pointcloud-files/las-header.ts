// The LAS public header block (ASPRS LAS 1.0–1.4) and its variable-length records: what the
// point records look like and where they are, the scale/offset that turns their int32 x/y/z
// into coordinates, and the VLRs (and 1.4 EVLRs) that carry the coordinate reference system.
// loaders.gl's LAS loaders decode the points but expose neither the VLRs nor LAS 1.4's
// 64-bit point count, so the header is read here.

export interface LasVlr {
  userId: string;
  recordId: number;
  description: string;
  data: Uint8Array;
}

export interface LasHeader {
  versionMajor: number;
  versionMinor: number;
  globalEncoding: number;
  headerSize: number;
  pointOffset: number;
  /** Point data record format 0–10 (the LAZ compression bits masked off). */
  pointFormat: number;
  /** LAZ: the format byte's compression bit (7) is set, or a laszip VLR is present. */
  compressed: boolean;
  recordLength: number;
  pointCount: number;
  scale: [number, number, number];
  offset: [number, number, number];
  min: [number, number, number];
  max: [number, number, number];
  vlrs: LasVlr[];
}

const VLR_HEADER = 54;
const EVLR_HEADER = 60;

/** Record length each point format needs at least (extra bytes may follow). */
export const LAS_RECORD_LENGTH = [20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67];

export function looksLikeLas(bytes: Uint8Array): boolean {
  return bytes.length >= 4 && bytes[0] === 0x4c && bytes[1] === 0x41 && bytes[2] === 0x53 && bytes[3] === 0x46; // LASF
}

function text(b: Uint8Array): string {
  const end = b.indexOf(0);
  return new TextDecoder('latin1').decode(end < 0 ? b : b.subarray(0, end)).trim();
}

/** Parses the header and VLRs; throws an Error saying which part is missing or wrong. */
export function parseLasHeader(bytes: Uint8Array): LasHeader {
  if (!looksLikeLas(bytes)) throw new Error('not a LAS file (no LASF signature)');
  if (bytes.length < 227) throw new Error(`LAS header is truncated: the file has ${bytes.length} bytes, the header needs 227`);
  const dv = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const u16 = (o: number) => dv.getUint16(o, true), u32 = (o: number) => dv.getUint32(o, true), f64 = (o: number) => dv.getFloat64(o, true);
  const versionMajor = dv.getUint8(24), versionMinor = dv.getUint8(25);
  const headerSize = u16(94);
  const formatByte = dv.getUint8(104);
  const pointFormat = formatByte & 0x3f;
  const is14 = versionMajor === 1 && versionMinor >= 4;
  if (headerSize > bytes.length || (is14 && headerSize < 375)) {
    throw new Error(`LAS ${versionMajor}.${versionMinor} header size ${headerSize} does not fit (file ${bytes.length} bytes${is14 ? ', LAS 1.4 needs 375' : ''})`);
  }
  let pointCount = u32(107);
  if (is14) {
    const big = dv.getBigUint64(247, true);
    if (big > BigInt(Number.MAX_SAFE_INTEGER)) throw new Error(`LAS point count ${big} is too large`);
    if (big > 0n) pointCount = Number(big);
  }
  const vlrs = readVlrs(bytes, dv, headerSize, u32(100), false);
  if (is14) {
    const at = dv.getBigUint64(235, true), n = u32(243);
    if (n > 0 && at > 0n && at < BigInt(bytes.length)) vlrs.push(...readVlrs(bytes, dv, Number(at), n, true));
  }
  const header: LasHeader = {
    versionMajor, versionMinor,
    globalEncoding: u16(6),
    headerSize,
    pointOffset: u32(96),
    pointFormat,
    compressed: (formatByte & 0x80) !== 0 || vlrs.some((v) => v.userId === 'laszip encoded'),
    recordLength: u16(105),
    pointCount,
    scale: [f64(131), f64(139), f64(147)],
    offset: [f64(155), f64(163), f64(171)],
    max: [f64(179), f64(195), f64(211)],
    min: [f64(187), f64(203), f64(219)],
    vlrs,
  };
  if (pointFormat >= LAS_RECORD_LENGTH.length) throw new Error(`LAS point data format ${pointFormat} is not one of 0–10`);
  if (header.recordLength < LAS_RECORD_LENGTH[pointFormat]) {
    throw new Error(`LAS point records of ${header.recordLength} bytes are shorter than format ${pointFormat}'s ${LAS_RECORD_LENGTH[pointFormat]}`);
  }
  if (header.scale.some((s) => !Number.isFinite(s) || s === 0)) throw new Error(`LAS scale factors ${header.scale.join(', ')} are not usable`);
  return header;
}

function readVlrs(bytes: Uint8Array, dv: DataView, start: number, n: number, extended: boolean): LasVlr[] {
  const out: LasVlr[] = [];
  let at = start;
  const size = extended ? EVLR_HEADER : VLR_HEADER;
  for (let i = 0; i < n; i++) {
    if (at + size > bytes.length) throw new Error(`LAS ${extended ? 'EVLR' : 'VLR'} ${i + 1} of ${n} starts past the end of the file (byte ${at})`);
    const length = extended ? Number(dv.getBigUint64(at + 20, true)) : dv.getUint16(at + 20, true);
    const dataStart = at + size;
    if (dataStart + length > bytes.length) throw new Error(`LAS ${extended ? 'EVLR' : 'VLR'} ${i + 1} of ${n} (${length} bytes) runs past the end of the file`);
    out.push({
      userId: text(bytes.subarray(at + 2, at + 18)),
      recordId: dv.getUint16(at + 18, true),
      description: text(bytes.subarray(at + (extended ? 28 : 22), at + (extended ? 60 : 54))),
      data: bytes.subarray(dataStart, dataStart + length),
    });
    at = dataStart + length;
  }
  return out;
}
