// LAS/LAZ to the canonical cloud. Coordinates are scaled int32 at projected magnitudes (UTM
// metres ~1e5–1e7), which float32 would round to decimetres; so the points are made relative
// to an f64 origin (the centre of their box) before they become float32: within ±1 km of it
// float32 keeps ~0.1 mm. x, y, z, intensity, classification and rgb are carried.

import { lasCrs } from './las-crs.js';
import { parseLasHeader } from './las-header.js';
import { decodeWithLoadersGl, lasRecordBytes, loadersGlReads, readLasRecords, type LasPoints } from './las-points.js';
import { packColumns, type Column } from './packed-columns.js';
import { count, HOST_LITTLE_ENDIAN, makeCloud, type DecodedFile, type Vec3Tuple } from './point-cloud-file.js';

/** The centre of the points' box, in f64 file coordinates (the header's offset when empty). */
function centre(p: LasPoints, fallback: Vec3Tuple): Vec3Tuple {
  if (p.count === 0) return fallback;
  const min = [Infinity, Infinity, Infinity], max = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < p.positions.length; i += 3) {
    for (let c = 0; c < 3; c++) {
      const v = p.positions[i + c];
      if (v < min[c]) min[c] = v;
      if (v > max[c]) max[c] = v;
    }
  }
  return [0, 1, 2].map((c) => (min[c] + max[c]) / 2) as Vec3Tuple;
}

export async function readLas(bytes: Uint8Array, frameId: string): Promise<DecodedFile & { compressed: boolean }> {
  const h = parseLasHeader(bytes);
  const version = `${h.versionMajor}.${h.versionMinor}`;
  if (h.pointOffset < h.headerSize) throw new Error(`LAS point data offset ${h.pointOffset} lies inside the ${h.headerSize}-byte header`);
  if (!h.compressed) {
    const need = lasRecordBytes(h);
    if (bytes.length < need) {
      throw new Error(`LAS point records are truncated: the file has ${count(bytes.length)} bytes; ` +
        `${count(h.pointCount)} records of ${h.recordLength} bytes from byte ${h.pointOffset} need ${count(need)}`);
    }
  }
  const points = h.compressed || loadersGlReads(h) ? await decodeWithLoadersGl(bytes, h) : readLasRecords(bytes, h);
  const origin = centre(points, h.offset);
  const n = points.count;
  const rel = new Float32Array(n * 3);
  for (let i = 0; i < n * 3; i += 3) {
    rel[i] = points.positions[i] - origin[0];
    rel[i + 1] = points.positions[i + 1] - origin[1];
    rel[i + 2] = points.positions[i + 2] - origin[2];
  }
  const columns: Column[] = [
    { name: 'x', type: 'float32', values: rel, start: 0, step: 3 },
    { name: 'y', type: 'float32', values: rel, start: 1, step: 3 },
    { name: 'z', type: 'float32', values: rel, start: 2, step: 3 },
    { name: 'intensity', type: 'uint16', values: points.intensity },
    { name: 'classification', type: 'uint8', values: points.classification },
    ...(points.rgb ? [{ name: 'rgb', type: 'uint32', values: points.rgb } satisfies Column] : []),
  ];
  const packed = packColumns(columns, n);
  const { crs, warnings } = lasCrs(h);
  if (h.versionMajor !== 1 || h.versionMinor > 4) warnings.unshift(`LAS version ${version} is newer than 1.4; read as 1.4`);
  return {
    cloud: makeCloud({ ...packed, width: n, height: 1, isBigEndian: !HOST_LITTLE_ENDIAN, frameId }),
    ...(crs && { crs }),
    origin,
    warnings,
    compressed: h.compressed,
  };
}
