// PLY (ascii, binary little/big endian) to the canonical cloud through loaders.gl's PLY
// loader: the vertex element's x/y/z, red/green/blue (as one rgb word), normals and every
// other scalar vertex property (intensity, …) as float32 fields. Faces are not drawn.

import { parse } from '@loaders.gl/core';
import { PLYLoader } from '@loaders.gl/ply';
import { packColumns, packRgb, type Column } from './packed-columns.js';
import { count, HOST_LITTLE_ENDIAN, makeCloud, type DecodedFile } from './point-cloud-file.js';

interface PlyMeshLike {
  attributes: Record<string, { value: ArrayLike<number>; size: number } | undefined>;
  loaderData?: { format?: string; elements?: { name: string; count: number; properties: { name: string; type: string }[] }[] };
}

const RENAMED: Record<string, string[]> = { NORMAL: ['nx', 'ny', 'nz'], TEXCOORD_0: ['s', 't'] };

export function looksLikePly(bytes: Uint8Array): boolean {
  return bytes.length >= 4 && bytes[0] === 0x70 && bytes[1] === 0x6c && bytes[2] === 0x79 && (bytes[3] === 0x0a || bytes[3] === 0x0d);
}

/** The spacing of float32 values around magnitude m. */
const f32Step = (m: number) => 2 ** (Math.floor(Math.log2(m)) - 23);

export async function readPly(bytes: Uint8Array, frameId: string): Promise<DecodedFile> {
  const whole = bytes.slice().buffer; // loaders.gl wants an ArrayBuffer of exactly the file
  let mesh: PlyMeshLike;
  try {
    mesh = (await parse(whole, PLYLoader, { worker: false } as never)) as PlyMeshLike;
  } catch (e) {
    const why = (e as Error).message || String(e);
    throw new Error(e instanceof RangeError ? `PLY binary data is truncated or corrupt (${why})` : `loaders.gl could not read the PLY: ${why}`);
  }
  const elements = mesh.loaderData?.elements ?? [];
  const vertex = elements.find((e) => e.name === 'vertex');
  const position = mesh.attributes.POSITION?.value;
  if (!vertex || !['x', 'y', 'z'].every((p) => vertex.properties.some((q) => q.name === p))) {
    throw new Error('PLY has no vertex element with x, y and z properties');
  }
  const n = position ? position.length / 3 : 0;
  if (n !== vertex.count) throw new Error(`PLY is truncated: ${count(n)} of the ${count(vertex.count)} vertices the header states`);

  const warnings: string[] = [];
  const columns: Column[] = position ? ['x', 'y', 'z'].map((name, c) => ({ name, type: 'float32', values: position, start: c, step: 3 })) : [];
  for (const [key, attr] of Object.entries(mesh.attributes)) {
    if (!attr || key === 'POSITION' || attr.value.length === 0) continue;
    if (key === 'COLOR_0') {
      columns.push({ name: 'rgb', type: 'uint32', values: packRgb(attr.value, n, attr.size) });
      continue;
    }
    const names = RENAMED[key] ?? (attr.size === 1 ? [key] : []);
    if (names.length !== attr.size) {
      warnings.push(`vertex attribute ${key} (${attr.size} values) was left out`);
      continue;
    }
    names.forEach((name, c) => columns.push({ name, type: 'float32', values: attr.value, start: c, step: attr.size }));
  }
  const faces = elements.filter((e) => e.name !== 'vertex' && e.count > 0);
  for (const e of faces) warnings.push(`${count(e.count)} "${e.name}" elements were ignored: the vertices are drawn as points`);

  let extent = 0;
  for (let i = 0; i < n * 3; i++) extent = Math.max(extent, Math.abs(position![i]));
  if (extent > 65536 && Number.isFinite(extent)) {
    const doubles = vertex.properties.some((p) => ['x', 'y', 'z'].includes(p.name) && /double|float64/.test(p.type));
    warnings.push(`coordinates reach ${Math.round(extent)}: float32${doubles ? ' (loaders.gl reads the file\'s doubles as float32)' : ''} ` +
      `resolves only ${f32Step(extent)} there`);
  }
  const packed = packColumns(columns, n);
  return { cloud: makeCloud({ ...packed, width: n, height: 1, isBigEndian: !HOST_LITTLE_ENDIAN, frameId }), warnings };
}
