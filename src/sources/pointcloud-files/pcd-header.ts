// The PCD header (PCL's Point Cloud Data, v0.5–0.7): text lines up to and including `DATA`,
// after which the payload starts. FIELDS/SIZE/TYPE/COUNT describe one packed record, in order,
// with no padding between fields; WIDTH × HEIGHT (organised when HEIGHT > 1) = POINTS.

export type PcdEncoding = 'ascii' | 'binary' | 'binary_compressed';

export interface PcdField {
  name: string;
  /** Bytes per element. */
  size: number;
  /** F float, I signed integer, U unsigned integer. */
  type: 'F' | 'I' | 'U';
  count: number;
}

export interface PcdHeader {
  version?: string;
  fields: PcdField[];
  width: number;
  height: number;
  points: number;
  /** tx ty tz qw qx qy qz: the sensor's pose in the cloud's frame. */
  viewpoint: number[];
  data: PcdEncoding;
  /** Byte where the payload starts (just after the DATA line's newline). */
  dataOffset: number;
}

const MAX_HEADER_BYTES = 64 * 1024;
const KEYS = new Set(['VERSION', 'FIELDS', 'COLUMNS', 'SIZE', 'TYPE', 'COUNT', 'WIDTH', 'HEIGHT', 'VIEWPOINT', 'POINTS', 'DATA']);
const SIZES: Record<PcdField['type'], number[]> = { F: [4, 8], I: [1, 2, 4, 8], U: [1, 2, 4, 8] };

/** Whether the bytes start like a PCD header: comments, then a PCD keyword line. */
export function looksLikePcd(bytes: Uint8Array): boolean {
  const head = latin1(bytes.subarray(0, 512));
  for (const line of head.split('\n')) {
    const t = line.trim();
    if (t === '' || t.startsWith('#')) continue;
    return /^(VERSION|FIELDS)\s/.test(t);
  }
  return false;
}

function latin1(b: Uint8Array): string {
  let s = '';
  for (let i = 0; i < b.length; i += 4096) s += String.fromCharCode(...b.subarray(i, i + 4096));
  return s;
}

function whole(key: string, v: string | undefined): number {
  const n = Number(v);
  if (v === undefined || !Number.isInteger(n) || n < 0) throw new Error(`PCD header ${key} "${v ?? ''}" is not a whole number`);
  return n;
}

/** Parses the header; throws an Error naming the line or keyword that is wrong. */
export function parsePcdHeader(bytes: Uint8Array): PcdHeader {
  const entries = new Map<string, string[]>();
  let pos = 0;
  let dataOffset = -1;
  while (pos < bytes.length && pos < MAX_HEADER_BYTES) {
    let end = bytes.indexOf(10, pos);
    if (end < 0) end = bytes.length;
    const line = latin1(bytes.subarray(pos, end)).trim();
    pos = end + 1;
    if (line === '' || line.startsWith('#')) continue;
    const [key, ...values] = line.split(/\s+/);
    if (!KEYS.has(key)) throw new Error(`PCD header line "${line.slice(0, 60)}" has unknown keyword ${key}`);
    entries.set(key === 'COLUMNS' ? 'FIELDS' : key, values);
    if (key === 'DATA') {
      dataOffset = Math.min(pos, bytes.length);
      break;
    }
  }
  if (dataOffset < 0) throw new Error(`PCD header has no DATA line${pos >= MAX_HEADER_BYTES ? ` in its first ${MAX_HEADER_BYTES} bytes` : ''}`);

  const names = entries.get('FIELDS');
  if (!names?.length) throw new Error('PCD header has no FIELDS');
  const list = (key: string, fallback?: string): string[] => {
    const v = entries.get(key) ?? (fallback !== undefined ? names.map(() => fallback) : undefined);
    if (!v) throw new Error(`PCD header has no ${key}`);
    if (v.length !== names.length) throw new Error(`PCD header ${key} has ${v.length} entries for ${names.length} FIELDS`);
    return v;
  };
  const sizes = list('SIZE'), types = list('TYPE'), counts = list('COUNT', '1');
  const fields = names.map((name, i): PcdField => {
    const type = types[i].toUpperCase() as PcdField['type'];
    const size = whole('SIZE', sizes[i]);
    if (!(type in SIZES)) throw new Error(`PCD field "${name}" has TYPE ${types[i]} (expected F, I or U)`);
    if (!SIZES[type].includes(size)) throw new Error(`PCD field "${name}" has TYPE ${type} with SIZE ${size}`);
    return { name, size, type, count: whole('COUNT', counts[i]) };
  });

  const pointsEntry = entries.get('POINTS')?.[0];
  const widthEntry = entries.get('WIDTH')?.[0];
  const width = widthEntry !== undefined ? whole('WIDTH', widthEntry) : whole('POINTS', pointsEntry);
  const height = entries.has('HEIGHT') ? whole('HEIGHT', entries.get('HEIGHT')?.[0]) : 1;
  const points = pointsEntry !== undefined ? whole('POINTS', pointsEntry) : width * height;
  if (points !== width * height) throw new Error(`PCD header POINTS ${points} is not WIDTH ${width} × HEIGHT ${height}`);

  const viewpoint = (entries.get('VIEWPOINT') ?? ['0', '0', '0', '1', '0', '0', '0']).map(Number);
  if (viewpoint.length !== 7 || viewpoint.some((v) => !Number.isFinite(v))) {
    throw new Error(`PCD header VIEWPOINT "${entries.get('VIEWPOINT')?.join(' ')}" is not 7 numbers`);
  }
  const data = (entries.get('DATA')?.[0] ?? '').toLowerCase();
  if (data !== 'ascii' && data !== 'binary' && data !== 'binary_compressed') {
    throw new Error(`PCD DATA "${data}" is not a supported encoding (ascii, binary, binary_compressed)`);
  }
  return { version: entries.get('VERSION')?.[0], fields, width, height, points, viewpoint, data, dataOffset };
}
