import {
  findField, numericTypeSize, pointCount, type NumericType, type PackedField, type PointCloud,
} from '../../core/messages/point-cloud.js';

// Which clouds the GPU can draw straight from the message bytes. The fast path uploads
// `cloud.data` verbatim as an array<u32> and the vertex shader bitcasts words: so x, y, z must
// be little-endian float32 on word boundaries, points a whole number of words apart, and rows
// unpadded (point i starts at word i·strideWords). Everything else goes through the CPU
// decoder (cloud-decode.ts), and `reason` says why, for the layer's status line.

/** Scalar types a shader can pull out of one u32 word (float64 spans two and is CPU-only). */
export type WordScalarType = Exclude<NumericType, 'float64'>;

/** Where the point colour lives, resolved from a field name. */
export type ColorSource =
  | { kind: 'scalar'; field: PackedField }
  /** A 4-byte field holding 0x00RRGGBB ('rgb') or 0xAARRGGBB ('rgba'), PointCloud2 style. */
  | { kind: 'rgb' | 'rgba'; field: PackedField }
  /** Separate channel fields (Foxglove red/green/blue/alpha). */
  | { kind: 'channels'; r: PackedField; g: PackedField; b: PackedField; a?: PackedField };

/** Colour as the shader reads it: word index within the point, and byte positions in it. */
export type FastColor =
  | { kind: 'scalar'; word: number; type: WordScalarType; byteInWord: number }
  | { kind: 'rgb' | 'rgba'; word: number }
  /** uint8 channels that share one word; r/g/b/a are byte indices (0 = lowest byte). */
  | { kind: 'channels'; word: number; r: number; g: number; b: number; a?: number };

export interface FastCloudLayout {
  path: 'fast';
  strideWords: number;
  xWord: number;
  yWord: number;
  zWord: number;
  color?: FastColor;
  count: number;
  /** The cloud is not dense: a point whose scalar is NaN/±Inf is dropped, as the CPU path does. */
  dropNonFiniteScalar: boolean;
}

export interface CpuCloudLayout {
  path: 'cpu';
  reason: string;
}

export type CloudLayout = FastCloudLayout | CpuCloudLayout;

export interface CloudColorOptions {
  /**
   * Field to colour by. 'rgb' and 'rgba' mean "the point's own colour": a packed field of
   * either name, else red/green/blue(/alpha) channel fields. Absent or missing: no colour.
   */
  colorField?: string;
}

/** Bytes a field occupies; PointCloud2 count 0 is read as one element. */
function fieldBytes(f: PackedField): number {
  return numericTypeSize(f.type) * Math.max(f.count, 1);
}

function describe(f: PackedField): string {
  return `field "${f.name}" (${f.type}${f.count > 1 ? `×${f.count}` : ''} at byte ${f.offset})`;
}

/** x, y, z, or an Error naming the one that is missing. */
export function xyzFields(cloud: PointCloud): [PackedField, PackedField, PackedField] {
  const out = (['x', 'y', 'z'] as const).map((name) => {
    const f = findField(cloud.fields, name);
    if (!f) throw new Error(`point cloud has no "${name}" field`);
    return f;
  });
  return out as [PackedField, PackedField, PackedField];
}

export function resolveColorSource(cloud: PointCloud, colorField?: string): ColorSource | undefined {
  if (!colorField) return undefined;
  if (colorField !== 'rgb' && colorField !== 'rgba') {
    const field = findField(cloud.fields, colorField);
    return field && { kind: 'scalar', field };
  }
  const other = colorField === 'rgb' ? 'rgba' : 'rgb';
  const packed = findField(cloud.fields, colorField) ?? findField(cloud.fields, other);
  if (packed) {
    if (numericTypeSize(packed.type) !== 4) {
      throw new Error(`${describe(packed)} cannot hold a packed colour: it needs 4 bytes`);
    }
    return { kind: packed.name === 'rgba' ? 'rgba' : 'rgb', field: packed };
  }
  const r = findField(cloud.fields, 'red');
  const g = findField(cloud.fields, 'green');
  const b = findField(cloud.fields, 'blue');
  if (!r || !g || !b) return undefined;
  return { kind: 'channels', r, g, b, a: findField(cloud.fields, 'alpha') };
}

export function colorSourceFields(src: ColorSource | undefined): PackedField[] {
  if (!src) return [];
  if (src.kind === 'channels') return [src.r, src.g, src.b, ...(src.a ? [src.a] : [])];
  return [src.field];
}

/**
 * Throws an Error naming the problem when the cloud's declared shape cannot be read: a used
 * field that runs past the point stride, rows that overlap, or data shorter than declared.
 */
export function checkCloud(cloud: PointCloud, used: readonly PackedField[]): void {
  const { width, height, pointStride, rowStride } = cloud;
  for (const [name, v] of [['width', width], ['height', height], ['point stride', pointStride], ['row stride', rowStride]] as const) {
    if (!Number.isInteger(v) || v < 0) throw new Error(`point cloud ${name} ${v} is not a whole number ≥ 0`);
  }
  if (pointCount(cloud) === 0) return;
  for (const f of used) {
    if (!Number.isInteger(f.offset) || f.offset < 0) throw new Error(`${describe(f)} has a bad offset`);
    const end = f.offset + fieldBytes(f);
    if (end > pointStride) {
      throw new Error(`${describe(f)} ends at byte ${end}, past the point stride ${pointStride}`);
    }
  }
  if (height > 1 && rowStride < width * pointStride) {
    throw new Error(`row stride ${rowStride} is shorter than ${width} points of ${pointStride} bytes`);
  }
  const need = requiredBytes(cloud);
  if (cloud.data.byteLength < need) {
    throw new Error(
      `point cloud data is ${cloud.data.byteLength} bytes; ${width}×${height} points of ${pointStride} bytes` +
      ` in rows of ${rowStride} need ${need}`,
    );
  }
}

/** Bytes up to the end of the last point (the last row's padding is not required). */
export function requiredBytes(cloud: PointCloud): number {
  if (pointCount(cloud) === 0) return 0;
  return (cloud.height - 1) * cloud.rowStride + cloud.width * cloud.pointStride;
}

/** Byte offset of point (col, row) from the start of data. */
export function pointByteOffset(cloud: PointCloud, col: number, row: number): number {
  return row * cloud.rowStride + col * cloud.pointStride;
}

function fastColor(src: ColorSource): FastColor | string {
  if (src.kind === 'channels') {
    const chans = colorSourceFields(src);
    const bad = chans.find((f) => f.type !== 'uint8');
    if (bad) return `${describe(bad)} is not uint8`;
    const word = chans[0].offset >> 2;
    if (chans.some((f) => f.offset >> 2 !== word)) return 'colour channels are not bytes of one 4-byte word';
    return { kind: 'channels', word, r: src.r.offset & 3, g: src.g.offset & 3, b: src.b.offset & 3, a: src.a && src.a.offset & 3 };
  }
  const f = src.field;
  const size = numericTypeSize(f.type);
  if (f.type === 'float64') return `${f.name} is float64`;
  if (f.offset % size !== 0) return `${describe(f)} is not ${size}-byte aligned`;
  if (src.kind === 'scalar') return { kind: 'scalar', word: f.offset >> 2, type: f.type, byteInWord: f.offset & 3 };
  return { kind: src.kind, word: f.offset >> 2 };
}

/**
 * The fast path's layout, or why the cloud needs the CPU decoder. Throws (as checkCloud)
 * when the cloud cannot be read at all.
 */
export function analyzeCloudLayout(cloud: PointCloud, opts: CloudColorOptions = {}): CloudLayout {
  const xyz = xyzFields(cloud);
  const src = resolveColorSource(cloud, opts.colorField);
  checkCloud(cloud, [...xyz, ...colorSourceFields(src)]);
  const cpu = (reason: string): CpuCloudLayout => ({ path: 'cpu', reason });

  if (cloud.isBigEndian) return cpu('big-endian');
  for (const f of xyz) {
    if (f.type !== 'float32') return cpu(`${f.name} is ${f.type}`);
    if (f.count !== 1) return cpu(`${f.name} has count ${f.count}`);
  }
  const { pointStride, rowStride, width, height } = cloud;
  if (pointStride % 4 !== 0) return cpu(`stride ${pointStride} is not a multiple of 4`);
  for (const f of xyz) {
    if (f.offset % 4 !== 0) return cpu(`${f.name} at byte ${f.offset} is not 4-byte aligned`);
  }
  if (height > 1 && rowStride !== pointStride * width) {
    return cpu(`rows are padded (row stride ${rowStride}, ${width} points of ${pointStride} bytes)`);
  }
  let color: FastColor | undefined;
  if (src) {
    const c = fastColor(src);
    if (typeof c === 'string') return cpu(c);
    color = c;
  }
  return {
    path: 'fast',
    strideWords: pointStride / 4,
    xWord: xyz[0].offset / 4,
    yWord: xyz[1].offset / 4,
    zWord: xyz[2].offset / 4,
    ...(color && { color }),
    count: pointCount(cloud),
    dropNonFiniteScalar: !cloud.isDense && color?.kind === 'scalar',
  };
}
